// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Open ends of the feature map, for re-acquiring a feature whose tracking
// front died (an extension beyond the paper; `search.seek: ends_first`).
//
// Why: the paper's planner follows a contour by visiting every unvisited
// cell within the adjacency radius of a feature cell. Where the vehicle
// runs along the contour without crossing it (a contour that turns parallel
// to a leg), it visits all candidates ahead of the last feature cell and the
// tracking front dies while another front still has candidates. When C
// finally empties, the paper's rule sends the vehicle to the largest
// unmapped region, and the narrow unmapped gap between the two dead fronts
// is never the largest: it stays unmapped for the rest of the mission.
// (Merimbula, seed 1: 0.74 coverage at 10 h against 0.84 for the others.)
//
// An end is a feature cell whose feature neighbours within
// kFeatureEndRadiusCells (Chebyshev) lie mostly to one side of it: the mean
// of the unit vectors from the cell to those neighbours is at least
// kFeatureEndOneSidedness long (about 0 inside a straight or gently curved
// chain, at a one-cell gap of it, or at a junction; 1 at the tip of a
// chain). Cells with no feature neighbour (isolated detections) are not
// ends: the candidate rule has already explored around them. The test also
// takes a right-angled corner (0.71) and a detection just beside a chain
// (0.56); on Merimbula the re-acquisition spirals there fill cells of the
// chain that the zig-zag never crossed, and stricter tests measured lower
// (seeds 1-20 at 10 h: 0.856 with this test; 0.852 at 0.65, 0.851 at 0.8,
// 0.847 with "one run of feature cells on the rings at 2 and 3 cells").
// The feature presumably continues past the end, away from the chain:
// `outward` is the opposite of that mean vector, and the restart point lies
// `lead_m` beyond the end cell's centre along it (clamped into the zone).
//
// Each end is tried once: markTried() blocks a square of cells around it.
// Ties in distance break to the lowest cell index, so the result is
// deterministic.
//
// init() allocates; find() and markTried() are real-time safe and bounded
// (O(cells x (2r+1)^2), run only when the candidate list has just emptied).
#pragma once

#include <cstdint>
#include <vector>

#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/grid_map.h"

namespace trench_finder::core {

constexpr int kFeatureEndRadiusCells = 3;        ///< neighbourhood of the end test [cells]
constexpr double kFeatureEndOneSidedness = 0.5;  ///< mean unit vector length that makes an end
/// markTried() blocks this Chebyshev radius around a tried end, so the cells
/// next to it (ends of the same tip) are not tried again.
constexpr int kFeatureEndTriedRadiusCells = 2;

struct FeatureEnd {
  Cell cell{};                 ///< the feature cell at the end of the chain
  Point2 outward{1.0, 0.0};    ///< unit vector away from the chain (x East, y North)
  Point2 restart_m{0.0, 0.0};  ///< [m] where to re-acquire: lead_m past the cell centre
};

class FeatureEndFinder {
 public:
  /// Setup: allocates the "tried" layer for `geometry`.
  void init(const GridGeometry& geometry);
  void clear() noexcept;

  /// The untried end nearest `from_m` (cell centre distance). Returns false
  /// (and `out` untouched) when there is none or `maps` is of another grid.
  [[nodiscard]] bool find(const FeatureMaps& maps, const Point2& from_m, double lead_m,
                          FeatureEnd* out) const noexcept;
  /// True when `c` is a feature cell of `maps` that is an end; `*outward`
  /// (if given) is then its unit direction away from the chain.
  [[nodiscard]] bool isEnd(const FeatureMaps& maps, const Cell& c,
                           Point2* outward = nullptr) const noexcept;
  /// Blocks the cells within kFeatureEndTriedRadiusCells of `c`.
  void markTried(const Cell& c) noexcept;
  [[nodiscard]] bool tried(const Cell& c) const noexcept;

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  GridGeometry geometry_;
  std::vector<std::uint8_t> tried_;
};

}  // namespace trench_finder::core
