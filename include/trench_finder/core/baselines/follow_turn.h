// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The two behaviors of the paper's simple reactive system (Sec. V, Fig. 5),
// shared by the reactive and the SCLC baselines: "follow, which held a
// steady course over a feature, and turn, which reversed vehicle heading,
// alternating left and right, in an attempt to re-acquire the feature".
//
//  - engage(): a detection while idle: follow starts, holding the vehicle's
//    heading of that moment.
//  - onDetection(): every detection while following moves the "passed"
//    reference to the detection point (the heading held does not change).
//  - Follow, once a detection came since the follow (re)started and the
//    vehicle is follow_pass_distance_m past the latest one ("the feature was
//    passed"): turn.
//  - Turn: reverse the held heading by pi, turning left (CCW) on the first
//    turn and then alternately right, left, ... The direction is forced by
//    commanding +/- 90 deg from the current heading until half the turn is
//    done, then the reversed heading itself. The turn ends when the vehicle
//    is within kTurnDoneRad of the reversed heading (or after
//    turn_timeout_s, when a safety behavior holds the helm: then the heading
//    the vehicle has is held). Detections during the turn are noted but do
//    not end it.
//  - After a turn: follow again on the reversed heading, without a detection
//    yet: pathSinceTurn() is how far the vehicle went since the turn ended.
//    Whether and when this counts as losing the feature is the owner's rule
//    (reactive: a path length; SCLC: a timeout).
//
// Alternation: the direction alternates over the whole mission (the paper's
// system has no other memory); a fresh engage() does not reset it.
// Real-time safe.
#pragma once

#include <cstdint>

#include "trench_finder/core/blackboard.h"
#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/command.h"
#include "trench_finder/core/config.h"
#include "trench_finder/core/waypoint_follower.h"

namespace trench_finder::core {

/// [rad] A turn is done within this of the reversed heading.
constexpr double kTurnDoneRad = 5.0 * kPi / 180.0;

class FollowTurn {
 public:
  enum class Phase { kIdle, kFollow, kTurn };
  /// What update() did this tick.
  enum class Event { kNone, kTurnStarted, kTurnEnded };

  /// Setup (noexcept): speed, depth, pass distance from `mission`.
  void init(const MissionConfig& mission, double turn_timeout_s) noexcept;
  /// Follow from now on, holding the board's heading; `detection_m` is the
  /// detection that started it.
  void engage(const Blackboard& board, const Point2& detection_m) noexcept;
  /// A detection while following or turning.
  void onDetection(const Point2& detection_m) noexcept;
  /// Advances follow/turn; `*out` is the command (unless idle).
  Event update(const Blackboard& board, Command* out) noexcept;
  /// Back to idle (the owner searches); the turn direction is kept.
  void release() noexcept { phase_ = Phase::kIdle; }

  [[nodiscard]] Phase phase() const noexcept { return phase_; }
  /// True when following since a turn and no detection came yet.
  [[nodiscard]] bool seeking() const noexcept {
    return phase_ == Phase::kFollow && !detected_since_follow_;
  }
  /// [m] Path since the last turn ended (0 when not seeking).
  [[nodiscard]] double pathSinceTurn() const noexcept {
    return seeking() ? path_since_turn_m_ : 0.0;
  }
  /// +1 when the next turn is to the left (CCW), -1 to the right.
  [[nodiscard]] int nextSide() const noexcept { return next_side_; }
  [[nodiscard]] double heldHeading() const noexcept { return held_heading_rad_; }
  [[nodiscard]] std::uint64_t turns() const noexcept { return turns_; }

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  WaypointFollower follower_;
  double pass_distance_m_ = 10.0;
  double turn_timeout_s_ = 120.0;
  Phase phase_ = Phase::kIdle;
  double held_heading_rad_ = 0.0;
  Point2 pass_from_m_{0.0, 0.0};
  bool detected_since_follow_ = false;
  // Turn.
  int side_ = 1;
  int next_side_ = 1;
  double reversed_heading_rad_ = 0.0;
  double turned_rad_ = 0.0;
  double last_heading_rad_ = 0.0;
  Time turn_started_;
  // Seeking.
  Point2 last_position_m_{0.0, 0.0};
  double path_since_turn_m_ = 0.0;
  std::uint64_t turns_ = 0;
};

}  // namespace trench_finder::core
