// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The simulated half of a mission: the world, the vehicle, currents,
// navigation and the altimeter, advanced one control period per step() with
// the behavior's latest command. The headless runner closes it around a
// core::BehaviorStack in-process; the ROS simulator node closes it around
// the behavior node over topics. Both step it the same way, so that a
// lockstep ROS run reproduces a headless run exactly.
//
// step(command), from the state after step k-1 (k = 1 .. tickCount()):
//   t_k = k * period
//   truth <- propagate(truth, command, current(truth), period)
//   navigation estimate at t_k (dead reckoning / fixes)
//   altimeter sample at t_k when due (sample_rate_hz)
//   grounding check: the true bottom at or above the vehicle, or land.
// Random streams: navigation and altimeter each draw from their own stream of
// the mission seed, so changing one model's settings leaves the other's noise.
#pragma once

#include <cstdint>

#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/command.h"
#include "trench_finder/core/samples.h"
#include "trench_finder/core/time.h"
#include "trench_finder/mission/mission_config.h"
#include "trench_finder/sim/altimeter_model.h"
#include "trench_finder/sim/bathymetry.h"
#include "trench_finder/sim/current_field.h"
#include "trench_finder/sim/fault_injector.h"
#include "trench_finder/sim/navigation_model.h"
#include "trench_finder/sim/vehicle_model.h"

namespace trench_finder::mission {

/// What one step produced: the truth, and what the behavior gets to see.
struct PlantStep {
  std::int64_t index = 0;  ///< k, 1-based; 0 before the first step
  core::Time now;          ///< t_k
  double t_s = 0.0;
  double dt_s = 0.0;  ///< the period
  sim::VehicleState truth;
  /// The navigation estimate as the navigation system produced it. Feed the
  /// behavior behaviorView(nav): the heading it sees went through a quaternion.
  core::NavigationSample nav;
  bool has_altimeter = false;  ///< an altimeter sample was due at t_k
  core::AltimeterSample altimeter;
  double bottom_depth_m = 0.0;   ///< true bottom depth below the vehicle (NaN over land)
  double true_altitude_m = 0.0;  ///< bottom - vehicle depth (NaN over land)
  bool grounded = false;         ///< over land, or the bottom at or above the vehicle
};

/// The navigation sample as a behavior receives it through nav_msgs/Odometry: the heading
/// recovered from its orientation quaternion (core::yawThroughQuaternion).
[[nodiscard]] core::NavigationSample behaviorView(const core::NavigationSample& nav) noexcept;

/// The behavior's control period for a mission: 1 / behavior.arbiter.tick_rate_hz, as the
/// core's Arbiter computes it.
[[nodiscard]] core::Duration controlPeriod(const MissionSpec& config) noexcept;

/// [m] The vehicle's depth at the start over a bottom `bottom_depth_m` deep: the mission's
/// vehicle depth; with safety.depth_envelope, no deeper than the envelope would command there
/// (bottom - min_altitude_m - kDepthEnvelopeMarginM, not above min_vehicle_depth_m), so a
/// start over shallow water is not aground at the operating depth.
[[nodiscard]] double startDepth_m(const MissionSpec& config, double bottom_depth_m);

class MissionPlant {
 public:
  /// `world` must outlive the plant. The mission must have loaded without errors.
  MissionPlant(const MissionSpec& config, const sim::Bathymetry& world);

  /// The command the vehicle holds before the behavior's first command: the start
  /// heading, zero speed, the start depth (startDepth_m).
  [[nodiscard]] core::Command initialCommand() const;

  /// Advances one period with `command` and returns what happened.
  const PlantStep& step(const core::Command& command);

  [[nodiscard]] const PlantStep& last() const { return last_; }
  /// Number of steps in the mission duration: floor(duration / period).
  [[nodiscard]] std::int64_t tickCount() const { return ticks_; }
  /// The injected faults (sim/fault_injector.h): the plant applies those of the samples, the
  /// loop around it those of the ticks (missTick(), lateTick()).
  [[nodiscard]] sim::FaultInjector& faults() { return faults_; }
  [[nodiscard]] const sim::FaultInjector& faults() const { return faults_; }
  [[nodiscard]] bool finished() const { return last_.index >= ticks_; }
  [[nodiscard]] core::Duration period() const { return period_; }
  [[nodiscard]] const sim::Bathymetry& world() const { return world_; }
  [[nodiscard]] const sim::NavigationModel& navigation() const { return nav_; }
  [[nodiscard]] const sim::AltimeterModel& altimeter() const { return altimeter_; }
  /// The simulator's mutable state (mission_checkpoint.h: part 3): the true vehicle state,
  /// the navigation, altimeter and fault models (their random streams), the last step (its
  /// index is the step counter). A plant restored into one built from the same mission and
  /// world steps on exactly as the saved one would. Allocation-free.
  void checkpoint(core::CheckpointArchive& a) noexcept;

 private:
  MissionSpec config_;
  const sim::Bathymetry& world_;
  core::Duration period_;
  double dt_s_ = 0.1;
  std::int64_t ticks_ = 0;
  sim::VehicleState truth_;
  sim::NavigationModel nav_;
  sim::AltimeterModel altimeter_;
  sim::FaultInjector faults_;  ///< navigation and altimeter faults (the mission's faults:)
  sim::CurrentField current_;
  PlantStep last_;
};

}  // namespace trench_finder::mission
