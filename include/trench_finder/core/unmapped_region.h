// Copyright 2026 trench_finder developers. Apache-2.0.
//
// "The largest unmapped region" of the paper's seek-new-features rule
// (Sec. V): defined here as the largest disc of cells that are neither
// visited nor already covered by a completed search, inside the zone. Its
// centre is the cell farthest (exact Euclidean distance transform,
// Felzenszwalb & Huttenlocher) from every visited/covered cell and from the
// zone edge; its radius is that distance, centre to centre: the ring of cells
// just outside the grid counts as mapped, so on an empty map the radius is
// half the shorter side of the grid. A spiral of that radius centred there
// "covers the area".
// When no such disc reaches the minimum radius, a strip along the zone edge
// can still lie far from every track (the edge is not a track, so the "tracks
// passed within half a lap" argument does not hold there): find() then
// measures the distance to visited and covered cells only, and returns the
// cell farthest from them with that distance as the radius (at most the
// zone's diagonal); the search pattern there is clipped to the zone.
// Ties (a plateau of equal distance, e.g. the long axis of an empty
// rectangular zone) break to the cell nearest the grid centre, then to the
// lowest cell index, so the result is deterministic and an empty zone gives
// its centre (to within half a cell).
//
// init() allocates; find() and markCovered() are real-time safe
// (O(cells), run only when the candidate list has just emptied).
#pragma once

#include <cstdint>
#include <vector>

#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/grid_map.h"

namespace trench_finder::core {

struct UnmappedRegion {
  Point2 centre_m{0.0, 0.0};  ///< [m] centre of the largest empty disc
  double radius_m = 0.0;  ///< [m] its radius (distance to the nearest mapped/covered cell or edge)
  Cell centre_cell{};
};

class UnmappedRegionFinder {
 public:
  /// Setup: allocates work buffers and the "covered" layer for `geometry`.
  void init(const GridGeometry& geometry);
  void clear() noexcept;

  /// Marks every cell whose centre lies within `radius_m` of `centre_m` as
  /// covered (a completed search there found nothing).
  void markCovered(const Point2& centre_m, double radius_m) noexcept;
  [[nodiscard]] bool covered(const Cell& c) const noexcept;

  /// Finds the largest unmapped region. Returns false (and `out` untouched)
  /// when no cell is left with a radius of at least `min_radius_m` (the zone
  /// is fully searched), or when `maps` is of another grid. A free cell next
  /// to a mapped one has a radius of one cell.
  [[nodiscard]] bool find(const FeatureMaps& maps, double min_radius_m,
                          UnmappedRegion* out) noexcept;

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  /// dist_ <- squared distance [cells^2] of each cell to the nearest visited or covered cell,
  /// and to the ring of cells outside the grid when `edge_is_mapped`.
  void transform(const std::vector<std::uint16_t>& visits, bool edge_is_mapped) noexcept;
  /// The free cell with the largest dist_ (ties: nearest the grid centre, then lowest index);
  /// -1 when there is none. `*best_d2` its dist_.
  int farthest(double* best_d2) const noexcept;

  GridGeometry geometry_;
  std::vector<std::uint8_t> covered_;
  std::vector<double> dist_;      // work buffer: squared distance transform [cells^2]
  std::vector<double> tmp_;       // work buffer: one grid line plus the ring cell at each end
  std::vector<double> line_out_;  // work buffer: the 1-D transform of that line
  std::vector<int> v_;            // work buffers of the 1-D Felzenszwalb transform
  std::vector<double> z_;
};

}  // namespace trench_finder::core
