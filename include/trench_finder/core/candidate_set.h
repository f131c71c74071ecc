// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The waypoint candidates C of the paper (Fig. 11): cells within the
// adjacency radius (Chebyshev, in cells) of any feature cell that are not
// visited (C intersect V = empty). Maintained incrementally from the map
// changes: O(radius^2) per new feature cell, O(1) per newly visited cell.
//
// init() allocates; everything else is real-time safe.
#pragma once

#include <cstdint>
#include <vector>

#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/grid_map.h"

namespace trench_finder::core {

class CandidateSet {
 public:
  /// Setup: capacity for every cell of `geometry`. The radius is clamped to
  /// [0, max(cols, rows)] (0: no candidates at all).
  void init(const GridGeometry& geometry, int adjacency_radius_cells);
  /// Empties the set and forgets every abandoned cell.
  void clear() noexcept;

  /// Call after maps.markVisited(c) returned true: removes `c`. Off-grid: no-op.
  void onVisited(const Cell& c) noexcept;
  /// Call after maps.markFeature(c) returned true: removes `c` itself (a feature
  /// cell is visited) and adds every in-grid, unvisited, not abandoned cell within
  /// the radius of `c`. `maps` must be of the same grid. Off-grid: no-op.
  void onFeature(const FeatureMaps& maps, const Cell& c) noexcept;
  /// Removes a candidate without visiting it (e.g. abandoned after a timeout) and
  /// marks it abandoned: later onFeature()/rebuild() calls never add it again
  /// (until clear()). No-op if absent (an absent cell is not marked).
  void remove(const Cell& c) noexcept;
  /// Rebuilds from scratch from `maps` (same grid), keeping abandoned cells out
  /// (tests compare it with the incremental result). O(cells * radius^2).
  void rebuild(const FeatureMaps& maps) noexcept;

  [[nodiscard]] bool contains(const Cell& c) const noexcept;
  [[nodiscard]] int size() const noexcept { return static_cast<int>(count_); }
  [[nodiscard]] bool empty() const noexcept { return count_ == 0; }
  /// The i-th candidate's cell index (GridGeometry::index), 0 <= i < size(), in no particular
  /// order.
  [[nodiscard]] int indexAt(int i) const noexcept { return list_[static_cast<std::size_t>(i)]; }
  /// Increments on every change of the set (and on init(), clear(), rebuild()).
  [[nodiscard]] std::uint64_t version() const noexcept { return version_; }
  [[nodiscard]] const GridGeometry& geometry() const noexcept { return geometry_; }

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  void add(int index) noexcept;
  void removeIndex(int index) noexcept;

  GridGeometry geometry_;
  int radius_ = 2;
  std::vector<int> list_;                // dense list of candidate cell indices
  std::vector<int> position_;            // cell index -> position in list_, -1 if absent
  std::vector<std::uint8_t> abandoned_;  // removed without a visit: not re-added
  std::size_t count_ = 0;
  std::uint64_t version_ = 0;
};

}  // namespace trench_finder::core
