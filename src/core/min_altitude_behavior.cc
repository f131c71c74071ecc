// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/min_altitude_behavior.h"

#include <algorithm>
#include <cmath>

namespace trench_finder::core {

void MinAltitudeBehavior::latch(const Blackboard& board) noexcept {
  latched_at_ = board.now;
  has_peak_ = false;
  if (board.altitude_valid) {
    altitude_at_latch_m_ = judgedAltitude_m(board);
    min_since_latch_m_ = altitude_at_latch_m_;
  }
}

void MinAltitudeBehavior::updateShoaling(const Blackboard& board) noexcept {
  if (!(safety_.shoaling_lookahead_s > 0.0)) return;
  if (!board.altitude_valid || !std::isfinite(board.bottom_depth_m)) {
    ring_size_ = 0;  // a gap: start the window again
    shoaling_rate_mps_ = 0.0;
    return;
  }
  if (ring_size_ > 0 && board.now < last_ring_sample_) ring_size_ = 0;  // time went back
  if (ring_size_ > 0 && (board.now - last_ring_sample_).seconds() < kShoalingSampleS) return;
  last_ring_sample_ = board.now;
  bottom_ring_m_[static_cast<std::size_t>(ring_next_)] = board.bottom_depth_m;
  ring_next_ = (ring_next_ + 1) % kShoalingSamples;
  ring_size_ = std::min(ring_size_ + 1, kShoalingSamples);
  if (ring_size_ < kShoalingSamples) {
    shoaling_rate_mps_ = 0.0;
    return;
  }
  const double oldest = bottom_ring_m_[static_cast<std::size_t>(ring_next_)];
  const double newest = bottom_ring_m_[static_cast<std::size_t>(
      (ring_next_ + kShoalingSamples - 1) % kShoalingSamples)];
  shoaling_rate_mps_ = std::max(0.0, (oldest - newest) / kShoalingWindowS);
}

bool MinAltitudeBehavior::low(const Blackboard& board, double judged_m) noexcept {
  if (!board.altitude_valid) return false;
  if (judged_m < safety_.min_altitude_m) return true;
  if (judged_m - shoaling_rate_mps_ * safety_.shoaling_lookahead_s < safety_.min_altitude_m) {
    ++anticipated_;
    return true;
  }
  return false;
}

std::optional<Command> MinAltitudeBehavior::tick(const Blackboard& board) noexcept {
  updateShoaling(board);
  return safety_.escape == EscapeMode::kReciprocal ? tickReciprocal(board) : tickRetrace(board);
}

std::optional<Command> MinAltitudeBehavior::tickReciprocal(const Blackboard& board) noexcept {
  const double judged_m = judgedAltitude_m(board);
  if (!engaged_) {
    if (!low(board, judged_m)) return std::nullopt;
    engaged_ = true;
    ++triggers_;
    engaged_at_ = board.now;
    heading_rad_ = wrapAngle(board.pose.heading_rad + kPi);
    latch(board);
  } else {
    const bool recovered = board.altitude_valid && judged_m >= safety_.min_altitude_release_m;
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

void MinAltitudeBehavior::engageRetrace(const Blackboard& board) noexcept {
  engaged_ = true;
  ++triggers_;
  engaged_at_ = board.now;
  critical_ = false;
  rising_ = false;
  critical_armed_ = true;
  heading_rad_ = wrapAngle(board.pose.heading_rad + kPi);  // no crumb: the reciprocal
  latch(board);
  has_target_ = !crumbs_.empty();
  if (!has_target_) return;
  cursor_ = crumbs_.newestSeq();
  if (!crumbs_.findDeep(cursor_, safeBottomDepth_m(), &target_)) {
    target_ = crumbs_.deepest(cursor_);  // none safely deep: the deepest known
  }
}

void MinAltitudeBehavior::steerRetrace(const Blackboard& board) noexcept {
  if (!has_target_ || !board.navigation_valid) return;
  if (!crumbs_.contains(cursor_) || !crumbs_.contains(target_)) {  // overwritten
    has_target_ = false;
    latch(board);
    return;
  }
  const Point2& p = board.pose.position_m;
  const double lookahead_m = 2.0 * crumbs_.spacing_m();
  const auto near = [&](std::uint64_t seq) {
    return (crumbs_.at(seq).position_m - p).norm() < lookahead_m;
  };
  // Walk back past the crumbs within the lookahead and those the vehicle has passed (the
  // older one nearer than the current one).
  const auto advance = [&]() {
    while (cursor_ > target_ &&
           (near(cursor_) || (crumbs_.at(cursor_ - 1).position_m - p).norm() <
                                 (crumbs_.at(cursor_).position_m - p).norm())) {
      --cursor_;
    }
  };
  advance();
  if (cursor_ == target_ && near(target_)) {
    // Back at the target: on to the next safely deep crumb further back, else to an older one
    // deeper than this; none: the crumbs know no deeper water.
    std::uint64_t next = 0;
    const bool older = target_ > crumbs_.oldestSeq();
    bool deeper = older && crumbs_.findDeep(target_ - 1, safeBottomDepth_m(), &next);
    if (older && !deeper) {
      next = crumbs_.deepest(target_ - 1);
      deeper =
          crumbs_.at(next).bottom_depth_m > crumbs_.at(target_).bottom_depth_m + kShallowerMarginM;
    }
    if (deeper) {
      target_ = next;
      advance();
    } else {
      has_target_ = false;
      latch(board);
      return;
    }
  }
  heading_rad_ = bearing(p, crumbs_.at(cursor_).position_m);
}

void MinAltitudeBehavior::escalateIfShoaling(const Blackboard& board, double judged_m) noexcept {
  // The reciprocal escape's test that the held heading leads deeper (see tickReciprocal).
  const double since_latch_s = (board.now - latched_at_).seconds();
  if (board.altitude_valid) {
    min_since_latch_m_ = std::min(min_since_latch_m_, judged_m);
    if (since_latch_s >= kTurnSettleS) {
      peak_since_settle_m_ = has_peak_ ? std::max(peak_since_settle_m_, judged_m) : judged_m;
      has_peak_ = true;
    }
  }
  if (since_latch_s < kTurnSettleS) return;
  const bool still_shoaling = board.altitude_valid &&
                              judged_m < altitude_at_latch_m_ - kShallowerMarginM &&
                              judged_m <= min_since_latch_m_ + 0.5 * kShallowerMarginM;
  const bool shoaling_again =
      board.altitude_valid && has_peak_ && judged_m < peak_since_settle_m_ - kShallowerMarginM;
  if (still_shoaling || shoaling_again) {
    heading_rad_ = wrapAngle(heading_rad_ + 0.5 * kPi);
    latch(board);
    ++escalations_;
  }
}

std::optional<Command> MinAltitudeBehavior::tickRetrace(const Blackboard& board) noexcept {
  if (board.navigation_valid && board.altitude_valid) {
    (void)crumbs_.record(board.pose.position_m, board.bottom_depth_m);
  }
  const double judged_m = judgedAltitude_m(board);
  const double critical_m = safety_.critical_altitude_fraction * safety_.min_altitude_m;
  const bool too_close = board.altitude_valid && board.filtered_altitude_m < critical_m;
  const bool recovered = board.altitude_valid && judged_m >= safety_.min_altitude_release_m;
  if (!engaged_) {
    if (!too_close && !low(board, judged_m)) return std::nullopt;
    engageRetrace(board);
  } else if (recovered && (board.now - engaged_at_).seconds() >= safety_.turn_away_hold_s) {
    engaged_ = false;
    has_target_ = false;
    critical_ = false;
    rising_ = false;
    return std::nullopt;
  }
  // Last resort: on reaching the critical altitude (or with none valid), stop and rise for
  // kCriticalStopS (the heading still turns to the crumbs), then creep back along them. A
  // new stop: the altitude below the critical one after having been kCriticalRearmM above
  // it, or kCriticalRearmM below the altitude of the last stop (noise about the threshold
  // must not hold the vehicle for ever).
  if (board.altitude_valid && board.filtered_altitude_m >= critical_m + kCriticalRearmM) {
    critical_armed_ = true;
  }
  const bool worse = critical_stops_ > 0 && rising_ && board.altitude_valid &&
                     board.filtered_altitude_m < stop_altitude_m_ - kCriticalRearmM;
  if ((too_close && critical_armed_) || worse || !board.altitude_valid) {
    if (!critical_) ++critical_stops_;
    critical_ = true;
    critical_armed_ = false;
    critical_at_ = board.now;
    rising_ = true;
    if (board.altitude_valid) stop_altitude_m_ = board.filtered_altitude_m;
  } else if (critical_ && (board.now - critical_at_).seconds() >= kCriticalStopS) {
    critical_ = false;
  }
  steerRetrace(board);
  if (!has_target_) escalateIfShoaling(board, judged_m);
  // Slow while below the minimum or still turning (a tighter turn), cruise once on course.
  const bool slow = (board.altitude_valid && judged_m < safety_.min_altitude_m) ||
                    headingChange(board.pose.heading_rad, heading_rad_) > kEscapeTurningRad;
  const double speed_mps =
      critical_ ? 0.0 : (slow ? safety_.escape_speed_fraction * speed_mps_ : speed_mps_);
  const double depth_m = rising_ ? std::min(depth_m_, safety_.min_vehicle_depth_m) : depth_m_;
  return Command{heading_rad_, speed_mps, depth_m};
}

void MinAltitudeBehavior::checkpoint(CheckpointArchive& a) noexcept {
  a.field(engaged_);
  a.field(heading_rad_);
  a.field(engaged_at_);
  a.field(triggers_);
  a.field(escalations_);
  a.field(latched_at_);
  a.field(altitude_at_latch_m_);
  a.field(min_since_latch_m_);
  a.field(peak_since_settle_m_);
  a.field(has_peak_);
  crumbs_.checkpoint(a);
  a.field(has_target_);
  a.field(cursor_);
  a.field(target_);
  a.field(critical_);
  a.field(rising_);
  a.field(critical_armed_);
  a.field(stop_altitude_m_);
  a.field(critical_at_);
  a.field(critical_stops_);
  a.field(bottom_ring_m_);
  a.bounded(ring_size_, 0, kShoalingSamples);
  a.bounded(ring_next_, 0, kShoalingSamples - 1);
  a.field(last_ring_sample_);
  a.field(shoaling_rate_mps_);
  a.field(anticipated_);
}

}  // namespace trench_finder::core
