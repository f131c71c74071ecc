// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/min_altitude_behavior.h"

#include <algorithm>

namespace trench_finder::core {

void MinAltitudeBehavior::latch(const Blackboard& board) noexcept {
  latched_at_ = board.now;
  has_peak_ = false;
  if (board.altitude_valid) {
    altitude_at_latch_m_ = judgedAltitude_m(board);
    min_since_latch_m_ = altitude_at_latch_m_;
  }
}

std::optional<Command> MinAltitudeBehavior::tick(const Blackboard& board) noexcept {
  const double judged_m = judgedAltitude_m(board);
  const bool low = board.altitude_valid && judged_m < safety_.min_altitude_m;
  if (!engaged_) {
    if (!low) return std::nullopt;
    engaged_ = true;
    ++triggers_;
    engaged_at_ = board.now;
    heading_rad_ = wrapAngle(board.pose.heading_rad + kPi);
    latch(board);
  } else {
    const bool recovered =
        board.altitude_valid && judged_m >= safety_.min_altitude_release_m;
    const bool held = (board.now - engaged_at_).seconds() >= safety_.turn_away_hold_s;
    if (recovered && held) {
      engaged_ = false;
      return std::nullopt;
    }
    // The latched heading must lead to deeper water. Once the turn has had
    // time to complete, it does not if the bottom is (a) still at its
    // shallowest since the latch and shallower than at the latch, or (b)
    // shallower than the deepest reading since the turn settled, or (c) there
    // is no valid return at all (too shallow to measure): try the next
    // quarter. A bottom that shoaled during the turn but is getting deeper
    // again is (a) not: the turn only carried the vehicle a little further in.
    const double since_latch_s = (board.now - latched_at_).seconds();
    if (board.altitude_valid) {
      min_since_latch_m_ = std::min(min_since_latch_m_, judged_m);
      if (since_latch_s >= kTurnSettleS) {
        peak_since_settle_m_ = has_peak_ ? std::max(peak_since_settle_m_, judged_m) : judged_m;
        has_peak_ = true;
      }
    }
    if (since_latch_s >= kTurnSettleS) {
      const double alt = judged_m;
      const bool still_shoaling = board.altitude_valid &&
                                  alt < altitude_at_latch_m_ - kShallowerMarginM &&
                                  alt <= min_since_latch_m_ + 0.5 * kShallowerMarginM;
      const bool shoaling_again =
          board.altitude_valid && has_peak_ && alt < peak_since_settle_m_ - kShallowerMarginM;
      if (still_shoaling || shoaling_again || !board.altitude_valid) {
        heading_rad_ = wrapAngle(heading_rad_ + 0.5 * kPi);
        latch(board);
        ++escalations_;
      }
    }
  }
  return Command{heading_rad_, speed_mps_, depth_m_};
}

}  // namespace trench_finder::core
