// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The complete layered-control stack of the paper, wired once so that the
// simulator, the ROS node and a firmware build embed the same thing:
//
//   altimeter + navigation samples -> SensorProcessor -> Blackboard
//     -> behaviors, by fixed priority (higher wins):
//          mission_timer    400  (end of mission: surface)
//          min_altitude     300  (shallow water, banks: turn away)
//          operating_region 200  (hard box around the zone)
//          adaptive         100  (trench_finder, or a baseline: adaptive.kind)
//     -> Arbiter -> DepthEnvelope -> Command (heading, speed, depth)
//
// The depth envelope (depth_envelope.h, safety.depth_envelope) limits the
// winner's depth, whichever behavior won, so that the vehicle rises over
// shoaling ground; the minimum-altitude reflex then turns away only where it
// cannot rise any further. depthEnvelope() gives its current limit and the
// count of ticks it limited; disabled, the commands are the arbiter's.
//
// The minimum-altitude reflex outranks the operating region because the
// bottom is the nearer danger; the timer outranks both because a vehicle
// whose battery is spent must surface wherever it is.
//
// The adaptive slot holds the behavior chosen by config.adaptive.kind: the
// paper's trench_finder (default) or one of the baselines it is compared
// with (reactive_baseline_behavior.h, sclc_baseline_behavior.h,
// lawnmower_survey_behavior.h). adaptive() gives what every one of them has
// (maps, state name, target, transitions). The trench_finder object always
// exists, so trenchFinder() is always valid; with another kind it is never
// ticked (it stays in its initialize state with empty maps). The baselines
// are held in fixed storage (std::optional), only the chosen one built.
//
// Setup: the constructor (allocates the maps; the config must have passed
// validate()). Real-time: addNavigation(), addAltimeter(), tick().
#pragma once

#include <optional>

#include "trench_finder/core/adaptive_behavior.h"
#include "trench_finder/core/arbiter.h"
#include "trench_finder/core/baselines/lawnmower_survey_behavior.h"
#include "trench_finder/core/baselines/reactive_baseline_behavior.h"
#include "trench_finder/core/baselines/sclc_baseline_behavior.h"
#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/depth_envelope.h"
#include "trench_finder/core/drift_estimator.h"
#include "trench_finder/core/map_history.h"
#include "trench_finder/core/min_altitude_behavior.h"
#include "trench_finder/core/mission_timer_behavior.h"
#include "trench_finder/core/operating_region_behavior.h"
#include "trench_finder/core/sensor_processor.h"
#include "trench_finder/core/trench_finder_adapter.h"
#include "trench_finder/core/trench_finder_behavior.h"

namespace trench_finder::core {

constexpr int kPriorityMissionTimer = 400;
constexpr int kPriorityMinAltitude = 300;
constexpr int kPriorityOperatingRegion = 200;
constexpr int kPriorityTrenchFinder = 100;  ///< the adaptive slot, whichever behavior holds it
/// [m/s] How fast the drift correction may move the position the behaviors see (a new
/// estimate is taken in gradually, so that neither the maps nor the navigation jump gate see
/// a jump).
constexpr double kCorrectionSlewMps = 1.0;
/// [m] The correction has reached the estimate's (the maps may then be rebuilt under it).
constexpr double kSettledCorrectionM = 0.01;

class BehaviorStack {
 public:
  explicit BehaviorStack(const TrenchFinderConfig& config);
  BehaviorStack(const BehaviorStack&) = delete;
  BehaviorStack& operator=(const BehaviorStack&) = delete;

  /// Sensor input; false when the sample was rejected (and counted). With drift.enabled the
  /// navigation's position is corrected by the drift estimate (drift()) before any behavior
  /// sees it; the correction moves towards a new estimate at kCorrectionSlewMps at most.
  bool addNavigation(const NavigationSample& s) noexcept;
  bool addAltimeter(const AltimeterSample& s) noexcept { return sensors_.addAltimeter(s); }

  /// One control cycle at `now` (call once per period()). The command is the
  /// winner's with its depth limited by the depth envelope.
  ArbiterResult tick(Time now) noexcept;

  [[nodiscard]] Duration period() const noexcept { return arbiter_.period(); }
  [[nodiscard]] const Blackboard& blackboard() const noexcept { return board_; }
  /// The behavior in the adaptive slot (priority kPriorityTrenchFinder).
  [[nodiscard]] BehaviorKind kind() const noexcept { return kind_; }
  [[nodiscard]] const AdaptiveBehavior& adaptive() const noexcept { return *adaptive_; }
  /// trench_finder itself; only ticked when kind() is kTrenchFinder.
  [[nodiscard]] const TrenchFinderBehavior& trenchFinder() const noexcept { return trench_finder_; }
  [[nodiscard]] TrenchFinderBehavior& trenchFinder() noexcept { return trench_finder_; }
  /// The baseline of that kind, or nullptr when another kind was chosen.
  [[nodiscard]] const ReactiveBaselineBehavior* reactive() const noexcept {
    return reactive_ ? &*reactive_ : nullptr;
  }
  [[nodiscard]] const SclcBaselineBehavior* sclc() const noexcept {
    return sclc_ ? &*sclc_ : nullptr;
  }
  [[nodiscard]] const LawnmowerSurveyBehavior* lawnmower() const noexcept {
    return lawnmower_ ? &*lawnmower_ : nullptr;
  }
  [[nodiscard]] const MissionTimerBehavior& missionTimer() const noexcept { return timer_; }
  [[nodiscard]] const MinAltitudeBehavior& minAltitude() const noexcept { return min_altitude_; }
  [[nodiscard]] const OperatingRegionBehavior& operatingRegion() const noexcept { return region_; }
  [[nodiscard]] const Arbiter& arbiter() const noexcept { return arbiter_; }
  /// The depth envelope: depthLimit_m(), limiting(), limitedTicks().
  [[nodiscard]] const DepthEnvelope& depthEnvelope() const noexcept { return envelope_; }
  [[nodiscard]] const SensorProcessor& sensors() const noexcept { return sensors_; }
  /// The dead-reckoning drift estimator (idle when drift.enabled is false).
  [[nodiscard]] const DriftEstimator& drift() const noexcept { return drift_; }
  [[nodiscard]] bool driftEnabled() const noexcept { return drift_enabled_; }
  /// The correction in force: the behaviors' position = the navigation's + this [m].
  [[nodiscard]] const Point2& positionCorrection_m() const noexcept { return correction_m_; }
  /// The map's history (drift.map_history_records; empty without drift estimation).
  [[nodiscard]] const MapHistory& mapHistory() const noexcept { return history_; }
  /// Times the adaptive behavior's maps were rebuilt under a new drift estimate.
  [[nodiscard]] std::uint64_t mapRebuilds() const noexcept { return map_rebuilds_; }

  /// Checkpoints (core/checkpoint.h): the whole mutable state of the stack (the sensor
  /// filters and gates, every behavior's maps, candidates, state machine and pattern
  /// progress, the arbiter and the depth envelope). `config_tag` is the caller's hash of
  /// the configuration (0 on restore: any); a checkpoint restores only into a stack built
  /// from the same configuration. Not real-time in cost (O(cells)), but allocation-free.
  /// checkpointBytes(): the exact size of this stack's checkpoint (fixed at construction).
  [[nodiscard]] std::size_t checkpointBytes() const noexcept;
  /// Writes the checkpoint into `data`; returns its size, 0 when `capacity` is too small.
  std::size_t saveCheckpoint(std::uint64_t config_tag, std::uint8_t* data,
                             std::size_t capacity) const noexcept;
  /// Restores the state saved by saveCheckpoint(); the stack is unchanged unless kOk.
  /// `info` (optional) receives the header (its time is the checkpoint's last tick).
  CheckpointStatus restoreCheckpoint(std::uint64_t config_tag, const std::uint8_t* data,
                                     std::size_t size, CheckpointInfo* info = nullptr) noexcept;
  /// The members, in checkpoint order (CheckpointArchive).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  /// Drift estimation: the maps rebuilt under a new estimate (once the correction has
  /// reached it), then this tick's points added to the history.
  void updateMapHistory() noexcept;

  SensorProcessor sensors_;
  BehaviorKind kind_;
  TrenchFinderBehavior trench_finder_;
  TrenchFinderAdapter trench_finder_adapter_;
  std::optional<ReactiveBaselineBehavior> reactive_;
  std::optional<SclcBaselineBehavior> sclc_;
  std::optional<LawnmowerSurveyBehavior> lawnmower_;
  AdaptiveBehavior* adaptive_ = nullptr;
  MinAltitudeBehavior min_altitude_;
  OperatingRegionBehavior region_;
  MissionTimerBehavior timer_;
  Arbiter arbiter_;
  DepthEnvelope envelope_;
  DriftEstimator drift_;
  bool drift_enabled_ = false;
  bool nav_started_ = false;      ///< a navigation sample was accepted (the epoch started)
  Time last_nav_stamp_;           ///< of the last accepted navigation sample
  std::uint64_t fixes_seen_ = 0;  ///< navigation fixes already handed to the estimator
  Point2 correction_m_{0.0, 0.0};
  MapHistory history_;
  /// The drift rate (DriftEstimator::offsetAt_m per second of tau) the maps were last built
  /// under (zero: as the records were first mapped, before any correction).
  Point2 maps_rate_mps_{0.0, 0.0};
  std::uint64_t map_rebuilds_ = 0;
  double rebuild_shift_m_ = 0.0;  ///< a rebuild when the rate would move a record this far
  Blackboard board_;
  bool ticked_ = false;
  Time last_tick_;
  bool end_when_exhausted_ = false;  ///< safety.on_zone_exhausted == kEnd
};

}  // namespace trench_finder::core
