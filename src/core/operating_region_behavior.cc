// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/operating_region_behavior.h"

namespace trench_finder::core {

std::optional<Command> OperatingRegionBehavior::tick(const Blackboard& board) noexcept {
  if (!board.navigation_valid) return std::nullopt;
  const Point2& p = board.pose.position_m;
  if (!engaged_ && !outer_.contains(p)) engaged_ = true;
  if (engaged_ && release_.contains(p)) engaged_ = false;
  if (!engaged_) return std::nullopt;
  return Command{bearing(p, zone_.centre()), speed_mps_, depth_m_};
}

void OperatingRegionBehavior::checkpoint(CheckpointArchive& a) noexcept { a.field(engaged_); }

}  // namespace trench_finder::core
