// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The learned shallow layer (issue 11, part 3): cells of the zone's grid where the
// vehicle found the bottom too shallow to keep the minimum altitude (where the
// minimum-altitude reflex acts, i.e. with the depth envelope at its shallowest depth).
// Plans test straight legs against it, so that a search pattern whose path runs over a
// bank, an island or a shoal is followed around the water learned reachable instead of
// sending the vehicle against the same bank again and again (safety.learned_shallow).
//
// A cell is marked with its neighbours (a (2r+1) x (2r+1) block around the cell of the
// vehicle's estimated position): the reflex acts at the edge of the shallow water, the
// water beyond it is shallower still. The layer only grows; it is cleared with the maps.
//
// The constructor allocates (setup); every other member is real-time safe and bounded:
// blocked() samples at most kMaxLegSamples points.
#pragma once

#include <cstdint>
#include <vector>

#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/geometry.h"
#include "trench_finder/core/grid_geometry.h"

namespace trench_finder::core {

class ShallowMap {
 public:
  /// Samples of one blocked() test: legs longer than kMaxLegSamples half cells are tested
  /// over their first kMaxLegSamples half cells only.
  static constexpr int kMaxLegSamples = 1024;

  /// Setup: one byte per cell of `geometry`, none shallow.
  explicit ShallowMap(const GridGeometry& geometry);

  void clear() noexcept;
  /// Marks the cell holding `p` and its neighbours within `radius_cells` (clamped to
  /// [0, 3]) shallow. Points off the grid (or not finite) are ignored. Returns the number of
  /// cells newly marked.
  int mark(const Point2& p, int radius_cells) noexcept;
  /// True when `p` lies in a shallow cell (false off the grid).
  [[nodiscard]] bool shallow(const Point2& p) const noexcept;
  /// True when `to` is shallow, or the straight leg from `from` to `to` enters a shallow cell
  /// after water. The shallow cells the leg starts in do not block it: the vehicle, in
  /// shallow water when the reflex acts, may always leave. Sampled every half cell.
  [[nodiscard]] bool blocked(const Point2& from, const Point2& to) const noexcept;
  [[nodiscard]] int count() const noexcept { return count_; }
  [[nodiscard]] const GridGeometry& geometry() const noexcept { return geometry_; }

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  GridGeometry geometry_;
  std::vector<std::uint8_t> cells_;
  int count_ = 0;
};

}  // namespace trench_finder::core
