// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/baselines/sclc_baseline_behavior.h"

#include "../checkpoint_fields.h"

namespace trench_finder::core {

SclcBaselineBehavior::SclcBaselineBehavior(const TrenchFinderConfig& config) : config_(config) {
  recorder_.init(config_.mission.zone, config_.mission.cell_size_m);
  follow_.init(config_.mission, config_.adaptive.reactive.turn_timeout_s);
  driver_.init(config_.search.lookahead_m, config_.safety.min_altitude_m);
  follower_.speed_mps = config_.mission.cruise_speed_mps;
  follower_.depth_m = config_.mission.vehicle_depth_m;
  follower_.arrival_radius_m = config_.mission.arrival_radius_m;
  status_.state = toString(state_);
}

const char* SclcBaselineBehavior::toString(State s) noexcept {
  switch (s) {
    case State::kDelay:
      return "delay";
    case State::kTransit:
      return "transit";
    case State::kSpiral:
      return "spiral";
    case State::kFollow:
      return "follow";
    case State::kTurn:
      return "turn";
  }
  return "unknown";
}

AdaptiveStatus SclcBaselineBehavior::adaptiveStatus() const noexcept {
  AdaptiveStatus s = status_;
  s.turns = follow_.turns();
  s.pattern_skips = driver_.skips();
  return s;
}

Point2 SclcBaselineBehavior::searchOrigin() const noexcept {
  return config_.mission.has_search_origin ? config_.mission.search_origin_m
                                           : config_.mission.zone.centre();
}

void SclcBaselineBehavior::enter(State to, const Blackboard& board, const char* reason) noexcept {
  last_transition_ = AdaptiveTransition{board.now, toString(state_), toString(to), reason};
  transitioned_ = true;
  ++status_.transitions;
  state_ = to;
  state_entered_ = board.now;
  status_.state = toString(to);
  if (to == State::kTransit) {
    const double d = (searchOrigin() - board.pose.position_m).norm();
    transit_deadline_ =
        board.now + Duration::fromSeconds(2.0 * d / config_.mission.cruise_speed_mps +
                                          config_.planner.waypoint_timeout_s);
  } else if (to == State::kSpiral) {
    follow_.release();
    spiral_centre_m_ = board.pose.position_m;
    PatternParams p;
    p.centre_m = spiral_centre_m_;
    p.interval_m = config_.search.interval_m;
    p.max_radius_m = config_.search.max_radius_m;
    p.bounds = config_.mission.zone;
    p.lookahead_m = config_.search.lookahead_m;
    driver_.start(spiral_, p, board);
    ++status_.searches;
  }
}

std::optional<Command> SclcBaselineBehavior::tick(const Blackboard& board) noexcept {
  transitioned_ = false;
  if (!started_) {
    started_ = true;
    state_entered_ = board.now;
  }
  const MapUpdate u = recorder_.update(board);
  if (u.detections > 0) last_detection_ = board.now;
  const Pose2& pose = board.pose;
  const bool inside = config_.mission.zone.contains(pose.position_m);

  // At most one phase change per tick, by the first rule that applies.
  switch (state_) {
    case State::kDelay:
      if ((board.now - state_entered_).seconds() >= config_.mission.delay_s &&
          board.navigation_valid) {
        enter(State::kTransit, board, "delay elapsed");
      }
      break;
    case State::kTransit:
      if (u.detections > 0 && inside) {
        follow_.engage(board, u.last_detection_m);
        enter(State::kFollow, board, "feature detected");
      } else if (follower_.arrived(pose, searchOrigin())) {
        enter(State::kSpiral, board, "arrived at the search origin");
      } else if (board.now > transit_deadline_) {
        enter(State::kSpiral, board, "transit timed out");
      }
      break;
    case State::kSpiral:
      if (u.detections > 0) {
        follow_.engage(board, u.last_detection_m);
        enter(State::kFollow, board, "feature detected");
      }
      break;
    case State::kFollow:
    case State::kTurn:
      if (u.detections > 0) {
        follow_.onDetection(u.last_detection_m);
      } else if ((board.now - last_detection_).seconds() >= config_.adaptive.sclc.lost_timeout_s) {
        ++status_.features_lost;
        enter(State::kSpiral, board, "feature lost");
      }
      break;
  }

  status_.has_target = false;
  switch (state_) {
    case State::kDelay:
      return std::nullopt;
    case State::kTransit:
      status_.has_target = true;
      status_.target_m = searchOrigin();
      return follower_.steer(pose, status_.target_m);
    case State::kSpiral: {
      PatternGoal goal = driver_.update(board);
      if (goal.kind == PatternGoal::Kind::kDone) {
        enter(State::kSpiral, board, "spiral complete");
        goal = driver_.update(board);
      }
      if (goal.kind == PatternGoal::Kind::kPoint) {
        status_.has_target = true;
        status_.target_m = goal.point_m;
        return follower_.steer(pose, goal.point_m);
      }
      return follower_.hold(pose.heading_rad);
    }
    case State::kFollow:
    case State::kTurn: {
      Command c = follower_.hold(pose.heading_rad);
      const FollowTurn::Event e = follow_.update(board, &c);
      if (e == FollowTurn::Event::kTurnStarted) {
        enter(State::kTurn, board, "feature passed");
      } else if (e == FollowTurn::Event::kTurnEnded) {
        enter(State::kFollow, board, "course reversed");
      }
      return c;
    }
  }
  return std::nullopt;
}

void SclcBaselineBehavior::checkpoint(CheckpointArchive& a) noexcept {
  recorder_.checkpoint(a);
  follow_.checkpoint(a);
  spiral_.checkpoint(a);
  SearchPattern* const patterns[] = {&spiral_};
  driver_.checkpoint(a, patterns, 1);
  a.enumeration(state_, 5);
  a.field(status_);
  a.field(last_transition_);
  a.field(transitioned_);
  a.field(started_);
  a.field(state_entered_);
  a.field(transit_deadline_);
  a.field(last_detection_);
  a.field(spiral_centre_m_);
  if (a.loading()) status_.state = toString(state_);
}

}  // namespace trench_finder::core
