// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Baseline 1: the simple reactive system the paper tried first (Sec. V,
// Figs. 5-7): two behaviors, "follow" (hold a steady course while the
// feature is being detected) and "turn" (reverse course, alternating left
// and right, whenever the feature was passed). No memory, no maps used for
// decisions: it "found a feature through random motion" and lost it when a
// turn went the wrong way ("approximately half of the simulated missions
// ... ended unsuccessfully in this way").
//
// States (static names for logs): delay -> wander -> follow <-> turn; follow
// -> wander when the feature is lost.
//   delay   inactive until mission.delay_s has elapsed and navigation is
//           valid (as trench_finder's delay state: the filters settle).
//   wander  "random motion": hold the heading the vehicle has (at the start
//           its launch heading; after a loss the heading it was holding)
//           until it leaves the search zone, then the reactive search
//           pattern of the Appendix (reactive_pattern.h: a random heading,
//           a new random inward heading at each zone edge). Shallow water
//           (filtered altitude below safety.min_altitude_m, where the
//           minimum-altitude reflex acts) is an edge too: the straight course
//           turns back, the reactive pattern draws a new heading; without
//           this the vehicle would steer into the same bank for ever.
//   follow  follow_turn.h: hold the heading of the first detection; every
//           detection is the latest "feature" point; follow_pass_distance_m
//           past it -> turn.
//   turn    reverse course, alternately left (first) and right.
// Transitions: any detection in wander -> follow. Follow after a turn
// that finds no detection within adaptive.reactive.lost_distance_m of path
// -> wander ("feature lost", counted in AdaptiveStatus::features_lost).
//
// Choices the paper leaves open, made here:
//  - What a detection is: every detection on the blackboard (CONTOUR: a
//    crossing of the threshold), mapped before or not: the system has no
//    memory. Detections outside the zone count too (it knows no zone).
//  - "Lost": the paper's system has no such notion (follow just holds its
//    course). The rule above only names the moment for the counts and hands
//    over to the wander state, which keeps the same heading; only at the
//    zone edge does wander differ from an endless straight course. With no
//    wander at all the vehicle would leave the zone and be bounced by the
//    operating-region safety behavior alone (Fig. 7: "travels outside the
//    search area"); the reactive pattern keeps it inside the zone, which can
//    only help it find the feature again.
//  - Turn direction: left (CCW) first, then alternating for the whole
//    mission (never reset); a turn is 180 deg of heading.
//  - No boundary behavior: the zone edge matters only in wander; while
//    following, the operating-region safety behavior is the only limit.
//
// Maps: kept exactly as trench_finder keeps them (map_recorder.h), for the
// metrics. The constructor allocates them (setup); tick() is real-time safe.
#pragma once

#include "trench_finder/core/adaptive_behavior.h"
#include "trench_finder/core/baselines/follow_turn.h"
#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/config.h"
#include "trench_finder/core/map_recorder.h"
#include "trench_finder/core/reactive_pattern.h"
#include "trench_finder/core/waypoint_follower.h"

namespace trench_finder::core {

class ReactiveBaselineBehavior final : public AdaptiveBehavior {
 public:
  enum class State { kDelay, kWander, kFollow, kTurn };

  /// Setup: `config` must have passed validate().
  explicit ReactiveBaselineBehavior(const TrenchFinderConfig& config);

  [[nodiscard]] const char* name() const noexcept override { return "reactive_baseline"; }
  std::optional<Command> tick(const Blackboard& board) noexcept override;

  [[nodiscard]] const FeatureMaps& adaptiveMaps() const noexcept override {
    return recorder_.maps();
  }
  /// The maps only (the baseline does not plan with them).
  void rebuildMaps(const MapHistory& history, const Point2& drift_rate_mps) noexcept override {
    recorder_.rebuild(history, drift_rate_mps);
  }
  [[nodiscard]] AdaptiveStatus adaptiveStatus() const noexcept override { return status_; }
  [[nodiscard]] bool adaptiveTransitioned() const noexcept override { return transitioned_; }
  [[nodiscard]] AdaptiveTransition adaptiveTransition() const noexcept override {
    return last_transition_;
  }

  [[nodiscard]] State state() const noexcept { return state_; }
  [[nodiscard]] const FeatureMaps& maps() const noexcept { return recorder_.maps(); }
  [[nodiscard]] const FollowTurn& followTurn() const noexcept { return follow_; }
  /// True while wander runs the reactive pattern (after the first zone exit).
  [[nodiscard]] bool bouncing() const noexcept { return bouncing_; }

  static const char* toString(State s) noexcept;

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  void enter(State to, const Blackboard& board, const char* reason) noexcept;

  TrenchFinderConfig config_;
  MapRecorder recorder_;
  FollowTurn follow_;
  ReactivePattern pattern_;
  WaypointFollower follower_;
  State state_ = State::kDelay;
  AdaptiveStatus status_;
  AdaptiveTransition last_transition_;
  bool transitioned_ = false;
  bool started_ = false;
  Time started_at_;
  double wander_heading_rad_ = 0.0;
  bool bouncing_ = false;
  bool shallow_ = false;
};

}  // namespace trench_finder::core
