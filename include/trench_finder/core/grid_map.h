// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The trench_finder behavior's memory (paper Sec. V, Figs. 11, 16-18):
// the visitation map V (every cell the vehicle has sensed, with a visit
// count) and the feature map F (cells where the feature was detected), with
// the invariant F subset of V.
//
// init() allocates (setup); every other member is real-time safe.
#pragma once

#include <cstdint>
#include <vector>

#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/grid_geometry.h"

namespace trench_finder::core {

class FeatureMaps {
 public:
  /// Setup: allocates both layers for `geometry`, all cells unvisited.
  void init(const GridGeometry& geometry);
  /// Clears both layers without reallocating.
  void clear() noexcept;

  [[nodiscard]] const GridGeometry& geometry() const noexcept { return geometry_; }

  /// Records a valid sample in cell `c`: the visit count goes up by one (saturating).
  /// Returns true when `c` was not visited before. Off-grid cells are ignored (returns false).
  bool markVisited(const Cell& c) noexcept;
  /// Records a feature detection in cell `c` (also marks it visited, keeping F within V:
  /// an unvisited cell gets a visit count of 1; a visited cell's count is unchanged, so
  /// call markVisited() for the sample itself). Returns true when `c` was not a feature
  /// cell before (then call CandidateSet::onFeature). Off-grid cells are ignored (false).
  bool markFeature(const Cell& c) noexcept;

  [[nodiscard]] bool visited(const Cell& c) const noexcept;
  [[nodiscard]] bool feature(const Cell& c) const noexcept;
  /// Number of valid samples that fell in `c` (saturates at 65535).
  [[nodiscard]] std::uint16_t visitCount(const Cell& c) const noexcept;
  [[nodiscard]] int visitedCount() const noexcept { return visited_count_; }
  [[nodiscard]] int featureCount() const noexcept { return feature_count_; }
  /// Increments whenever the set of visited cells or of feature cells changes (and on
  /// init() and on a clear() of a non-empty map): a cheap "maps changed" test. A repeat
  /// visit of a visited cell raises its count but not the version.
  [[nodiscard]] std::uint64_t version() const noexcept { return version_; }

  /// Raw row-major layers (index = GridGeometry::index), for export.
  [[nodiscard]] const std::vector<std::uint16_t>& visitLayer() const noexcept { return visits_; }
  [[nodiscard]] const std::vector<std::uint8_t>& featureLayer() const noexcept { return features_; }

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  GridGeometry geometry_;
  std::vector<std::uint16_t> visits_;
  std::vector<std::uint8_t> features_;
  int visited_count_ = 0;
  int feature_count_ = 0;
  std::uint64_t version_ = 0;
};

}  // namespace trench_finder::core
