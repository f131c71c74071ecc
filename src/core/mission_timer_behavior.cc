// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/mission_timer_behavior.h"

namespace trench_finder::core {

std::optional<Command> MissionTimerBehavior::tick(const Blackboard& board) noexcept {
  if (!started_) {
    started_ = true;
    start_ = board.now;
  }
  elapsed_ = board.now - start_;
  if (!expired_ && elapsed_ >= limit_) expired_ = true;
  if (!expired_) return std::nullopt;
  return Command{board.pose.heading_rad, 0.0, 0.0};
}

void MissionTimerBehavior::checkpoint(CheckpointArchive& a) noexcept {
  a.field(limit_);
  a.field(started_);
  a.field(start_);
  a.field(elapsed_);
  a.field(expired_);
}

}  // namespace trench_finder::core
