// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/baselines/lawnmower_survey_behavior.h"

#include "../checkpoint_fields.h"

namespace trench_finder::core {

LawnmowerSurveyBehavior::LawnmowerSurveyBehavior(const TrenchFinderConfig& config)
    : config_(config) {
  recorder_.init(config_.mission.zone, config_.mission.cell_size_m);
  driver_.init(config_.search.lookahead_m, config_.safety.min_altitude_m);
  follower_.speed_mps = config_.mission.cruise_speed_mps;
  follower_.depth_m = config_.mission.vehicle_depth_m;
  follower_.arrival_radius_m = config_.mission.arrival_radius_m;
  status_.state = toString(state_);
}

const char* LawnmowerSurveyBehavior::toString(State s) noexcept {
  switch (s) {
    case State::kDelay:
      return "delay";
    case State::kSurvey:
      return "survey";
    case State::kDone:
      return "done";
  }
  return "unknown";
}

AdaptiveStatus LawnmowerSurveyBehavior::adaptiveStatus() const noexcept {
  AdaptiveStatus s = status_;
  s.pattern_skips = driver_.skips();
  return s;
}

void LawnmowerSurveyBehavior::enter(State to, const Blackboard& board,
                                    const char* reason) noexcept {
  last_transition_ = AdaptiveTransition{board.now, toString(state_), toString(to), reason};
  transitioned_ = true;
  ++status_.transitions;
  state_ = to;
  state_entered_ = board.now;
  status_.state = toString(to);
  if (to == State::kSurvey) {
    PatternParams p;
    p.centre_m = config_.mission.zone.centre();
    p.interval_m = config_.search.interval_m;
    p.max_radius_m = 0.0;
    p.bounds = config_.mission.zone;
    p.lookahead_m = config_.search.lookahead_m;
    driver_.start(pattern_, p, board);
    ++status_.searches;
  }
}

std::optional<Command> LawnmowerSurveyBehavior::tick(const Blackboard& board) noexcept {
  transitioned_ = false;
  if (!started_) {
    started_ = true;
    state_entered_ = board.now;
  }
  (void)recorder_.update(board);
  const Pose2& pose = board.pose;
  if (state_ == State::kDelay) {
    if ((board.now - state_entered_).seconds() < config_.mission.delay_s ||
        !board.navigation_valid) {
      status_.has_target = false;
      return std::nullopt;
    }
    enter(State::kSurvey, board, "delay elapsed");
  }
  if (state_ == State::kSurvey) {
    const PatternGoal goal = driver_.update(board);
    if (goal.kind == PatternGoal::Kind::kPoint) {
      status_.has_target = true;
      status_.target_m = goal.point_m;
      return follower_.steer(pose, goal.point_m);
    }
    enter(State::kDone, board, "survey complete");
  }
  status_.has_target = true;
  status_.target_m = config_.mission.zone.centre();
  return follower_.steer(pose, status_.target_m);
}

void LawnmowerSurveyBehavior::checkpoint(CheckpointArchive& a) noexcept {
  recorder_.checkpoint(a);
  pattern_.checkpoint(a);
  SearchPattern* const patterns[] = {&pattern_};
  driver_.checkpoint(a, patterns, 1);
  a.enumeration(state_, 3);
  a.field(status_);
  a.field(last_transition_);
  a.field(transitioned_);
  a.field(started_);
  a.field(state_entered_);
  if (a.loading()) status_.state = toString(state_);
}

}  // namespace trench_finder::core
