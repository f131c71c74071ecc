// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/baselines/follow_turn.h"

#include <cmath>

#include "../checkpoint_fields.h"

namespace trench_finder::core {

void FollowTurn::init(const MissionConfig& mission, double turn_timeout_s) noexcept {
  follower_.speed_mps = mission.cruise_speed_mps;
  follower_.depth_m = mission.vehicle_depth_m;
  follower_.arrival_radius_m = mission.arrival_radius_m;
  pass_distance_m_ = mission.follow_pass_distance_m;
  turn_timeout_s_ = turn_timeout_s;
}

void FollowTurn::engage(const Blackboard& board, const Point2& detection_m) noexcept {
  phase_ = Phase::kFollow;
  held_heading_rad_ = wrapAngle(board.pose.heading_rad);
  pass_from_m_ = detection_m;
  detected_since_follow_ = true;
  path_since_turn_m_ = 0.0;
}

void FollowTurn::onDetection(const Point2& detection_m) noexcept {
  if (phase_ == Phase::kIdle) return;
  pass_from_m_ = detection_m;
  if (phase_ == Phase::kFollow) detected_since_follow_ = true;
}

FollowTurn::Event FollowTurn::update(const Blackboard& board, Command* out) noexcept {
  const Pose2& pose = board.pose;
  Event event = Event::kNone;
  if (phase_ == Phase::kFollow) {
    if (!detected_since_follow_) {
      path_since_turn_m_ += (pose.position_m - last_position_m_).norm();
      last_position_m_ = pose.position_m;
    } else if ((pose.position_m - pass_from_m_).norm() >= pass_distance_m_) {
      // The feature was passed: reverse course, alternating the side.
      phase_ = Phase::kTurn;
      side_ = next_side_;
      next_side_ = -next_side_;
      reversed_heading_rad_ = wrapAngle(held_heading_rad_ + kPi);
      turned_rad_ = 0.0;
      last_heading_rad_ = pose.heading_rad;
      turn_started_ = board.now;
      ++turns_;
      event = Event::kTurnStarted;
    }
  }
  if (phase_ == Phase::kTurn) {
    turned_rad_ += side_ * wrapAngle(pose.heading_rad - last_heading_rad_);
    last_heading_rad_ = pose.heading_rad;
    const bool done = turned_rad_ > kPi / 2.0 &&
                      std::abs(wrapAngle(pose.heading_rad - reversed_heading_rad_)) <= kTurnDoneRad;
    const bool timed_out = (board.now - turn_started_).seconds() > turn_timeout_s_;
    if (done || timed_out) {
      phase_ = Phase::kFollow;
      held_heading_rad_ = done ? reversed_heading_rad_ : wrapAngle(pose.heading_rad);
      detected_since_follow_ = false;
      path_since_turn_m_ = 0.0;
      last_position_m_ = pose.position_m;
      event = Event::kTurnEnded;
    } else {
      // First half: force the direction; second half: the reversed heading
      // is less than 90 deg away on the turning side.
      const double heading =
          turned_rad_ < kPi / 2.0 ? pose.heading_rad + side_ * kPi / 2.0 : reversed_heading_rad_;
      *out = follower_.hold(heading);
      return event;
    }
  }
  if (phase_ == Phase::kFollow) *out = follower_.hold(held_heading_rad_);
  return event;
}

void FollowTurn::checkpoint(CheckpointArchive& a) noexcept {
  a.enumeration(phase_, 3);
  a.field(held_heading_rad_);
  a.field(pass_from_m_);
  a.field(detected_since_follow_);
  a.field(side_);
  a.field(next_side_);
  a.field(reversed_heading_rad_);
  a.field(turned_rad_);
  a.field(last_heading_rad_);
  a.field(turn_started_);
  a.field(last_position_m_);
  a.field(path_since_turn_m_);
  a.field(turns_);
}

}  // namespace trench_finder::core
