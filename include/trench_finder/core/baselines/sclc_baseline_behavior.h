// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Baseline 2: state-configured layered control (SCLC, Bellingham & Consi
// 1990), the paper's second attempt (Sec. V, Figs. 8-9): the mission split
// into predefined phases with simple rules between them: "An initial
// transit phase and a spiral search phase were added [to the detect and
// follow phases of the simple reactive system]". It "did much better in not
// losing a feature once it found it, but ... was prone to repeatedly
// revisit positions of the feature that were previously mapped": it has no
// map-based waypoints.
//
// States (static names for logs): delay -> transit -> spiral -> follow <->
// turn; follow/turn -> spiral when the feature is lost.
//   delay   inactive until mission.delay_s has elapsed and navigation is valid.
//   transit steer to the search origin (mission.search_origin, or the zone
//           centre when it is `auto`), as trench_finder's transit; a
//           detection inside the zone breaks it off (-> follow); arrival
//           (mission.arrival_radius_m) or a timeout of 2 d / v +
//           planner.waypoint_timeout_s -> spiral.
//   spiral  the Archimedean spiral of the search settings (search.interval_m,
//           search.max_radius_m; spiral_pattern.h) centred where the vehicle
//           is when the phase starts, clipped to the zone; a detection ->
//           follow; spiral complete -> a new spiral where the vehicle is.
//   follow, turn  the simple reactive system's two behaviors (follow_turn.h).
// Lost: no detection for adaptive.sclc.lost_timeout_s while in follow or
// turn -> spiral (counted in AdaptiveStatus::features_lost).
//
// Choices the paper leaves open, made here:
//  - A detection is any detection on the blackboard (new feature cell or
//    not): the phase rules do not look at the maps. Outside the zone only
//    transit ignores detections (as trench_finder's transit).
//  - The spiral after a loss is centred at the vehicle's position at the
//    moment of the loss (a phase starts where the vehicle is; going back
//    to the last detection would need a memory of the feature the SCLC
//    behaviors do not have). search.mode is not consulted: SCLC's search
//    phase is the spiral (Fig. 8).
//  - Loss is a timeout since the latest detection (brief: "spiral again
//    when lost (for a timeout)"); the reactive baseline's path rule is not
//    used.
//  - No boundary phase (Fig. 8 has none): the spiral is clipped to the zone,
//    and while following the operating-region safety behavior is the limit.
//  - Pattern stalls and shallow water skip the spiral ahead as in
//    trench_finder (pattern_driver.h).
//
// Maps: kept exactly as trench_finder keeps them (map_recorder.h), for the
// metrics only. The constructor allocates them (setup); tick() is real-time
// safe.
#pragma once

#include "trench_finder/core/adaptive_behavior.h"
#include "trench_finder/core/baselines/follow_turn.h"
#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/config.h"
#include "trench_finder/core/map_recorder.h"
#include "trench_finder/core/pattern_driver.h"
#include "trench_finder/core/spiral_pattern.h"
#include "trench_finder/core/waypoint_follower.h"

namespace trench_finder::core {

class SclcBaselineBehavior final : public AdaptiveBehavior {
 public:
  enum class State { kDelay, kTransit, kSpiral, kFollow, kTurn };

  /// Setup: `config` must have passed validate().
  explicit SclcBaselineBehavior(const TrenchFinderConfig& config);

  [[nodiscard]] const char* name() const noexcept override { return "sclc_baseline"; }
  std::optional<Command> tick(const Blackboard& board) noexcept override;

  [[nodiscard]] const FeatureMaps& adaptiveMaps() const noexcept override {
    return recorder_.maps();
  }
  /// The maps only (the baseline does not plan with them).
  void rebuildMaps(const MapHistory& history, const Point2& drift_rate_mps) noexcept override {
    recorder_.rebuild(history, drift_rate_mps);
  }
  [[nodiscard]] AdaptiveStatus adaptiveStatus() const noexcept override;
  [[nodiscard]] bool adaptiveTransitioned() const noexcept override { return transitioned_; }
  [[nodiscard]] AdaptiveTransition adaptiveTransition() const noexcept override {
    return last_transition_;
  }

  [[nodiscard]] State state() const noexcept { return state_; }
  [[nodiscard]] const FeatureMaps& maps() const noexcept { return recorder_.maps(); }
  [[nodiscard]] const FollowTurn& followTurn() const noexcept { return follow_; }
  /// Centre of the current (or last) spiral.
  [[nodiscard]] const Point2& spiralCentre() const noexcept { return spiral_centre_m_; }

  static const char* toString(State s) noexcept;

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  void enter(State to, const Blackboard& board, const char* reason) noexcept;
  [[nodiscard]] Point2 searchOrigin() const noexcept;

  TrenchFinderConfig config_;
  MapRecorder recorder_;
  FollowTurn follow_;
  SpiralPattern spiral_;
  PatternDriver driver_;
  WaypointFollower follower_;
  State state_ = State::kDelay;
  AdaptiveStatus status_;
  AdaptiveTransition last_transition_;
  bool transitioned_ = false;
  bool started_ = false;
  Time state_entered_;
  Time transit_deadline_;
  Time last_detection_;
  Point2 spiral_centre_m_{0.0, 0.0};
};

}  // namespace trench_finder::core
