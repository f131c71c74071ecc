// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Baseline 3: what an operator would do without any adaptive behavior: a
// full lawnmower survey of the search zone at the search interval, then go
// home. The paper names the lawnmower among its search patterns (Sec. V,
// Appendix: "interval between laps of a lawnmower-type search"); it does not
// run it as a baseline. This is the yardstick for "how long does it take to
// map the contour when nothing adapts".
//
// States (static names for logs): delay -> survey -> done.
//   delay   inactive until mission.delay_s has elapsed and navigation is valid.
//   survey  lawnmower_pattern.h over the whole zone (PatternParams centre =
//           zone centre, max_radius_m = 0), lanes East-West
//           search.interval_m apart, starting at the corner nearest the
//           vehicle (the carrot brings the vehicle there); stalls and
//           shallow water skip ahead along the path as in trench_finder
//           (pattern_driver.h).
//   done    the survey is complete: steer to the zone centre and circle it.
//
// Choices the paper leaves open, made here:
//  - Detections change nothing: the survey does not adapt.
//  - The lane spacing is search.interval_m (Table I: 15.75 m), i.e. the
//    spacing trench_finder's search would use, not a coarse survey.
//  - search.mode is not consulted (this behavior is the lawnmower).
//
// Maps: kept exactly as trench_finder keeps them (map_recorder.h), for the
// metrics only. The constructor allocates them (setup); tick() is real-time
// safe.
#pragma once

#include "trench_finder/core/adaptive_behavior.h"
#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/config.h"
#include "trench_finder/core/lawnmower_pattern.h"
#include "trench_finder/core/map_recorder.h"
#include "trench_finder/core/pattern_driver.h"
#include "trench_finder/core/waypoint_follower.h"

namespace trench_finder::core {

class LawnmowerSurveyBehavior final : public AdaptiveBehavior {
 public:
  enum class State { kDelay, kSurvey, kDone };

  /// Setup: `config` must have passed validate().
  explicit LawnmowerSurveyBehavior(const TrenchFinderConfig& config);

  [[nodiscard]] const char* name() const noexcept override { return "lawnmower_survey"; }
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
  [[nodiscard]] const LawnmowerPattern& pattern() const noexcept { return pattern_; }
  /// Fraction of the survey path done, 0..1.
  [[nodiscard]] double progress() const noexcept { return driver_.progress(); }

  static const char* toString(State s) noexcept;

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  void enter(State to, const Blackboard& board, const char* reason) noexcept;

  TrenchFinderConfig config_;
  MapRecorder recorder_;
  LawnmowerPattern pattern_;
  PatternDriver driver_;
  WaypointFollower follower_;
  State state_ = State::kDelay;
  AdaptiveStatus status_;
  AdaptiveTransition last_transition_;
  bool transitioned_ = false;
  bool started_ = false;
  Time state_entered_;
};

}  // namespace trench_finder::core
