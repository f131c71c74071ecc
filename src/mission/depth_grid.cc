// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/depth_grid.h"

#include <cmath>
#include <limits>

namespace trench_finder::mission {

DepthGrid::DepthGrid(const core::GridGeometry& geometry)
    : geometry_(geometry),
      sum_m_(static_cast<std::size_t>(geometry.cellCount()), 0.0),
      count_(static_cast<std::size_t>(geometry.cellCount()), 0U) {}

void DepthGrid::add(const core::Point2& estimated_m, double depth_m) {
  if (!std::isfinite(depth_m)) return;
  core::Cell c;
  if (!geometry_.cellAt(estimated_m, &c)) return;  // off the grid or a non-finite position
  const auto i = static_cast<std::size_t>(geometry_.index(c));
  sum_m_[i] += depth_m;
  ++count_[i];
  ++samples_;
}

std::vector<float> DepthGrid::means() const {
  std::vector<float> out(sum_m_.size(), std::numeric_limits<float>::quiet_NaN());
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (count_[i] > 0) out[i] = static_cast<float>(sum_m_[i] / static_cast<double>(count_[i]));
  }
  return out;
}

void DepthGrid::checkpoint(core::CheckpointArchive& a) noexcept {
  a.field(sum_m_);
  a.field(count_);
  a.field(samples_);
}

}  // namespace trench_finder::mission
