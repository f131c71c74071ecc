// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The true target contour the metrics judge against (docs/METRICS.md).
//  - selectTarget: all contour polylines, or only the one passing nearest a
//    given point (a mission about one feature, e.g. the paper's Mission 1
//    "maps the entire main trench").
//  - targetCells: the cells of the behavior's map grid whose CENTRE lies
//    within half a cell size of the target contour: a strip one cell wide
//    along the line, so a contour of length L holds about L / cell_size
//    cells whatever its orientation.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "trench_finder/core/grid_geometry.h"
#include "trench_finder/sim/contour.h"

namespace trench_finder::mission {

[[nodiscard]] std::vector<sim::Polyline> selectTarget(const std::vector<sim::Polyline>& lines,
                                                      const std::optional<core::Point2>& near_m);

/// Row-major over `geometry`: 1 = target contour cell.
[[nodiscard]] std::vector<std::uint8_t> targetCells(const std::vector<sim::Polyline>& lines,
                                                    const core::GridGeometry& geometry);

/// Length [m] of the parts of `lines` inside `zone`.
[[nodiscard]] double lengthInside(const std::vector<sim::Polyline>& lines, const core::Box2& zone);

}  // namespace trench_finder::mission
