// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Ground-truth contour geometry from a bathymetry grid, for metrics and
// figures (never for behaviors):
//  - contourCells: the cells of a core::GridGeometry (the behavior's map
//    grid) that the true depth contour passes through: a cell is a contour
//    cell when the true depth, sampled on a regular sub-grid of the cell
//    (corners included, `samples_per_side` per side), has valid values on
//    both sides of the level.
//    A sample counts as deeper when depth >= level, shallower when depth <
//    level; NaN samples (land, off the bathymetry) are ignored.
//  - contourLines: the contour as polylines (marching squares on the
//    bathymetry's cell centres, segments joined end to end), in the grid's
//    frame, for figures and GeoJSON. Also usable on any scalar grid (e.g.
//    depths measured during a mission, NaN where unmeasured).
//    Corners with value >= level are "inside". Squares with a NaN corner
//    are skipped (the line stops there). Saddle squares are resolved by the
//    mean of the four corners (mean >= level: the two inside corners are
//    connected). Every polyline keeps the inside (larger values, deeper
//    water) on its LEFT, so a loop around a pit runs counter-clockwise.
//    Closed loops repeat their first point at the end (front() == back(),
//    bit for bit); open lines end at the grid edge or at a NaN square.
//    Open lines come first, then loops, each in row-major scan order.
// Not real-time: these allocate freely.
#pragma once

#include <cstdint>
#include <vector>

#include "trench_finder/core/grid_geometry.h"
#include "trench_finder/sim/bathymetry.h"

namespace trench_finder::sim {

/// Row-major over `geometry` (index = GridGeometry::index): 1 = contour cell.
/// `samples_per_side` < 2 is taken as 2 (the corners only). An empty
/// geometry gives an empty vector; a non-finite level gives all zeros.
[[nodiscard]] std::vector<std::uint8_t> contourCells(const Bathymetry& bathymetry,
                                                     const core::GridGeometry& geometry,
                                                     double level_m, int samples_per_side = 5);

using Polyline = std::vector<core::Point2>;

/// Marching squares over `values` (row-major, row 0 = north, as Bathymetry),
/// whose cell (r, c) centre is at (x0 + (c + 0.5) * cell, y0 + (rows - r - 0.5) * cell).
/// Empty when rows or cols < 2, values.size() != rows * cols, the cell size
/// is not positive or the level is not finite.
[[nodiscard]] std::vector<Polyline> contourLines(const std::vector<float>& values, int rows,
                                                 int cols, double cell_size_m, double x0_m,
                                                 double y0_m, double level);
[[nodiscard]] std::vector<Polyline> contourLines(const Bathymetry& bathymetry, double level_m);

/// Total length of polylines [m].
[[nodiscard]] double totalLength_m(const std::vector<Polyline>& lines);

}  // namespace trench_finder::sim
