// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The measured depths of a mission, binned on a grid as they arrive: the data of the
// contour estimated from the mission (output_writers.h estimatedContour(), the paper's
// Fig. 27), held in memory of the grid's size whatever the mission's length.
#pragma once

#include <cstdint>
#include <vector>

#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/geometry.h"
#include "trench_finder/core/grid_geometry.h"

namespace trench_finder::mission {

/// The measured depths binned as they arrive into the cells of a grid (the behavior's map
/// grid) by their ESTIMATED position: a sum and a count per cell, so its size is the grid's
/// whatever the mission's length. Samples off the grid or with a non-finite position or
/// depth are ignored.
class DepthGrid {
 public:
  DepthGrid() = default;
  explicit DepthGrid(const core::GridGeometry& geometry);
  void add(const core::Point2& estimated_m, double depth_m);
  /// The mean depth per cell, NaN where a cell has no sample; row-major in
  /// GridGeometry::index order (row 0 = SOUTH, as FeatureMaps).
  [[nodiscard]] std::vector<float> means() const;
  [[nodiscard]] const core::GridGeometry& geometry() const { return geometry_; }
  [[nodiscard]] std::int64_t samples() const { return samples_; }
  /// The sums, counts and sample count (mission_checkpoint.h); the geometry is not saved.
  void checkpoint(core::CheckpointArchive& a) noexcept;

 private:
  core::GridGeometry geometry_;
  std::vector<double> sum_m_;
  std::vector<std::uint32_t> count_;
  std::int64_t samples_ = 0;
};

}  // namespace trench_finder::mission
