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
//          trench_finder    100  (the adaptive behavior)
//     -> Arbiter -> Command (heading, speed, depth)
//
// The minimum-altitude reflex outranks the operating region because the
// bottom is the nearer danger; the timer outranks both because a vehicle
// whose battery is spent must surface wherever it is.
//
// Setup: the constructor (allocates the maps; the config must have passed
// validate()). Real-time: addNavigation(), addAltimeter(), tick().
#pragma once

#include "trench_finder/core/arbiter.h"
#include "trench_finder/core/min_altitude_behavior.h"
#include "trench_finder/core/mission_timer_behavior.h"
#include "trench_finder/core/operating_region_behavior.h"
#include "trench_finder/core/sensor_processor.h"
#include "trench_finder/core/trench_finder_behavior.h"

namespace trench_finder::core {

constexpr int kPriorityMissionTimer = 400;
constexpr int kPriorityMinAltitude = 300;
constexpr int kPriorityOperatingRegion = 200;
constexpr int kPriorityTrenchFinder = 100;

class BehaviorStack {
 public:
  explicit BehaviorStack(const TrenchFinderConfig& config);
  BehaviorStack(const BehaviorStack&) = delete;
  BehaviorStack& operator=(const BehaviorStack&) = delete;

  /// Sensor input; false when the sample was rejected (and counted).
  bool addNavigation(const NavigationSample& s) noexcept { return sensors_.addNavigation(s); }
  bool addAltimeter(const AltimeterSample& s) noexcept { return sensors_.addAltimeter(s); }

  /// One control cycle at `now` (call once per period()).
  ArbiterResult tick(Time now) noexcept;

  [[nodiscard]] Duration period() const noexcept { return arbiter_.period(); }
  [[nodiscard]] const Blackboard& blackboard() const noexcept { return board_; }
  [[nodiscard]] const TrenchFinderBehavior& trenchFinder() const noexcept { return trench_finder_; }
  [[nodiscard]] TrenchFinderBehavior& trenchFinder() noexcept { return trench_finder_; }
  [[nodiscard]] const MissionTimerBehavior& missionTimer() const noexcept { return timer_; }
  [[nodiscard]] const MinAltitudeBehavior& minAltitude() const noexcept { return min_altitude_; }
  [[nodiscard]] const OperatingRegionBehavior& operatingRegion() const noexcept { return region_; }
  [[nodiscard]] const Arbiter& arbiter() const noexcept { return arbiter_; }
  [[nodiscard]] const SensorProcessor& sensors() const noexcept { return sensors_; }

 private:
  SensorProcessor sensors_;
  TrenchFinderBehavior trench_finder_;
  MinAltitudeBehavior min_altitude_;
  OperatingRegionBehavior region_;
  MissionTimerBehavior timer_;
  Arbiter arbiter_;
  Blackboard board_;
  bool ticked_ = false;
  Time last_tick_;
};

}  // namespace trench_finder::core
