// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/min_altitude_behavior.h"

namespace trench_finder::core {

std::optional<Command> MinAltitudeBehavior::tick(const Blackboard& board) noexcept {
  const bool low = board.altitude_valid && board.filtered_altitude_m < safety_.min_altitude_m;
  if (!engaged_) {
    if (!low) return std::nullopt;
    engaged_ = true;
    ++triggers_;
    engaged_at_ = board.now;
    heading_rad_ = wrapAngle(board.pose.heading_rad + kPi);
  } else {
    const bool recovered =
        board.altitude_valid && board.filtered_altitude_m >= safety_.min_altitude_release_m;
    const bool held = (board.now - engaged_at_).seconds() >= safety_.turn_away_hold_s;
    if (recovered && held) {
      engaged_ = false;
      return std::nullopt;
    }
  }
  return Command{heading_rad_, speed_mps_, depth_m_};
}

}  // namespace trench_finder::core
