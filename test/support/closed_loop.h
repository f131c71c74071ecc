// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Test support only: runs the core BehaviorStack against the kinematic
// vehicle over an analytic bathymetry with a seeded altimeter noise. Perfect
// navigation. The mission runner of src/sim is the full-fidelity version.
#pragma once

#include <cstdint>
#include <random>

#include "support/kinematic_vehicle.h"
#include "trench_finder/core/behavior_stack.h"

namespace trench_finder::test {

template <typename Bathymetry>
class ClosedLoop {
 public:
  ClosedLoop(const core::TrenchFinderConfig& config, const Bathymetry& bottom,
             const core::Pose2& start, std::uint64_t seed, double noise_m = 0.03)
      : stack(config),
        bottom_(bottom),
        rng_(seed),
        noise_(0.0, noise_m),
        depth_m_(config.mission.vehicle_depth_m) {
    vehicle.pose = start;
    dt_s_ = stack.period().seconds();
  }

  /// One period: sensors -> stack -> vehicle. Returns the arbiter's result.
  core::ArbiterResult step() {
    tick_ += 1;
    const core::Time now = core::Time::fromNanoseconds(stack.period().nanoseconds() * tick_);
    core::NavigationSample nav;
    nav.stamp = now;
    nav.pose = vehicle.pose;
    nav.vehicle_depth_m = depth_m_;
    nav.speed_mps = vehicle.speed_mps;
    stack.addNavigation(nav);
    core::AltimeterSample alt;
    alt.stamp = now;
    alt.altitude_m = bottom_.depth(vehicle.pose.position_m) - depth_m_ + noise_(rng_);
    stack.addAltimeter(alt);
    const core::ArbiterResult r = stack.tick(now);
    if (r.has_command) vehicle.step(r.command, dt_s_);
    return r;
  }

  core::BehaviorStack stack;
  KinematicVehicle vehicle;

 private:
  const Bathymetry& bottom_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_;
  double depth_m_;
  double dt_s_ = 0.1;
  std::int64_t tick_ = 0;
};

}  // namespace trench_finder::test
