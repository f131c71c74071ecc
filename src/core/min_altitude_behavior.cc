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
    latched_at_ = board.now;
    altitude_at_latch_m_ = board.filtered_altitude_m;
  } else {
    const bool recovered =
        board.altitude_valid && board.filtered_altitude_m >= safety_.min_altitude_release_m;
    const bool held = (board.now - engaged_at_).seconds() >= safety_.turn_away_hold_s;
    if (recovered && held) {
      engaged_ = false;
      return std::nullopt;
    }
    // The latched heading must lead to deeper water. Once the turn has had
    // time to complete, a bottom still getting shallower (or no valid return
    // at all: too shallow to measure) means it does not: try the next quarter.
    const double since_latch_s = (board.now - latched_at_).seconds();
    const bool shallower = board.altitude_valid &&
                           board.filtered_altitude_m < altitude_at_latch_m_ - kShallowerMarginM;
    if (since_latch_s >= kTurnSettleS && (shallower || !board.altitude_valid)) {
      heading_rad_ = wrapAngle(heading_rad_ + 0.5 * kPi);
      latched_at_ = board.now;
      if (board.altitude_valid) altitude_at_latch_m_ = board.filtered_altitude_m;
      ++escalations_;
    }
  }
  return Command{heading_rad_, speed_mps_, depth_m_};
}

}  // namespace trench_finder::core
