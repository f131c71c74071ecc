// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/baselines/reactive_baseline_behavior.h"

#include "../checkpoint_fields.h"

namespace trench_finder::core {

ReactiveBaselineBehavior::ReactiveBaselineBehavior(const TrenchFinderConfig& config)
    : config_(config), pattern_(config.search.random_seed) {
  recorder_.init(config_.mission.zone, config_.mission.cell_size_m);
  follow_.init(config_.mission, config_.adaptive.reactive.turn_timeout_s);
  follower_.speed_mps = config_.mission.cruise_speed_mps;
  follower_.depth_m = config_.mission.vehicle_depth_m;
  follower_.arrival_radius_m = config_.mission.arrival_radius_m;
  status_.state = toString(state_);
}

const char* ReactiveBaselineBehavior::toString(State s) noexcept {
  switch (s) {
    case State::kDelay:
      return "delay";
    case State::kWander:
      return "wander";
    case State::kFollow:
      return "follow";
    case State::kTurn:
      return "turn";
  }
  return "unknown";
}

void ReactiveBaselineBehavior::enter(State to, const Blackboard& board,
                                     const char* reason) noexcept {
  last_transition_ = AdaptiveTransition{board.now, toString(state_), toString(to), reason};
  transitioned_ = true;
  ++status_.transitions;
  state_ = to;
  status_.state = toString(to);
  if (to == State::kWander) {
    wander_heading_rad_ = board.pose.heading_rad;
    bouncing_ = false;
  }
}

std::optional<Command> ReactiveBaselineBehavior::tick(const Blackboard& board) noexcept {
  transitioned_ = false;
  if (!started_) {
    started_ = true;
    started_at_ = board.now;
  }
  const MapUpdate u = recorder_.update(board);
  status_.has_target = false;
  const bool shallow =
      board.altitude_valid && board.filtered_altitude_m < config_.safety.min_altitude_m;
  const bool shallow_onset = shallow && !shallow_;
  shallow_ = shallow;

  if (state_ == State::kDelay) {
    if ((board.now - started_at_).seconds() >= config_.mission.delay_s && board.navigation_valid) {
      enter(State::kWander, board, "delay elapsed");
    } else {
      return std::nullopt;
    }
  }
  if (u.detections > 0) {
    if (state_ == State::kWander) {
      follow_.engage(board, u.last_detection_m);
      enter(State::kFollow, board, "feature detected");
    } else {
      follow_.onDetection(u.last_detection_m);
    }
  }
  if (state_ == State::kFollow && follow_.seeking() &&
      follow_.pathSinceTurn() >= config_.adaptive.reactive.lost_distance_m) {
    follow_.release();
    ++status_.features_lost;
    enter(State::kWander, board, "feature lost");
  }

  if (state_ == State::kWander) {
    const Box2& zone = config_.mission.zone;
    if (!bouncing_ && !zone.contains(board.pose.position_m)) {
      PatternParams p;
      p.centre_m = zone.centre();
      p.bounds = zone;
      p.lookahead_m = config_.search.lookahead_m;
      pattern_.start(p, board.pose);
      bouncing_ = true;
      ++status_.searches;
    }
    if (shallow_onset) {
      // A bank is a boundary too: turn back (straight course), or draw a new
      // random heading (reactive pattern).
      if (bouncing_) {
        pattern_.skipAhead(0.0);
      } else {
        wander_heading_rad_ = wrapAngle(board.pose.heading_rad + kPi);
      }
    }
    if (!bouncing_) return follower_.hold(wander_heading_rad_);
    return follower_.hold(pattern_.update(board.pose).heading_rad);
  }

  Command c;
  const FollowTurn::Event e = follow_.update(board, &c);
  if (e == FollowTurn::Event::kTurnStarted) {
    enter(State::kTurn, board, "feature passed");
  } else if (e == FollowTurn::Event::kTurnEnded) {
    enter(State::kFollow, board, "course reversed");
  }
  status_.turns = follow_.turns();
  return c;
}

void ReactiveBaselineBehavior::checkpoint(CheckpointArchive& a) noexcept {
  recorder_.checkpoint(a);
  follow_.checkpoint(a);
  pattern_.checkpoint(a);
  a.enumeration(state_, 4);
  a.field(status_);
  a.field(last_transition_);
  a.field(transitioned_);
  a.field(started_);
  a.field(started_at_);
  a.field(wander_heading_rad_);
  a.field(bouncing_);
  a.field(shallow_);
  if (a.loading()) status_.state = toString(state_);
}

}  // namespace trench_finder::core
