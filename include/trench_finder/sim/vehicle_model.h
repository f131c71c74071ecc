// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Survey-class AUV in the horizontal plane at constant depth (paper Sec. IV):
// state (x, y, psi), first-order response of speed and yaw rate to their
// commands, limits u_min <= u <= u_max and |r| <= r_max, and a heading /
// speed autopilot that turns a core::Command into those commands. The water
// current moves the vehicle over the ground but is not sensed. Depth follows
// its command at a limited rate (surfacing at the end of a mission).
// propagate() is a pure function of (state, command, current, dt).
//
// Per step (command held over dt):
//   u_c = clamp(command.speed, min, max); r_c = clamp(K * wrap(command.heading - psi), +-r_max)
//   u, r: first-order lags, exact: x += (target - x) * (1 - exp(-dt / tau)) (tau <= 0: no lag)
//   psi += the exact integral of r over the step; position += the exact mean
//   speed over the step along the arc of that turn, + current * dt
//   velocity_over_ground_mps = u * (cos, sin)(psi) + current at the end of the step
//   depth moves toward command.depth at most depth_rate * dt.
// With the defaults (K = 1 /s, tau_r = 1 s, r_max = 0.2 rad/s) a heading step
// overshoots by at most ~3.8 deg (90 deg step) and the full-rudder turning
// radius at 1 m/s is 5 m. Non-finite commands: speed -> min_speed, heading and
// depth held; a non-finite current counts as 0; dt <= 0 or non-finite: no change.
// Real-time safe: allocation-free, noexcept.
#pragma once

#include "trench_finder/core/command.h"
#include "trench_finder/core/geometry.h"

namespace trench_finder::sim {

struct VehicleParams {
  double min_speed_mps = 0.0;
  double max_speed_mps = 1.5;
  double turning_radius_m = 5.0;       ///< at cruise speed: r_max = cruise / radius
  double cruise_speed_mps = 1.0;       ///< used to derive r_max
  double speed_time_constant_s = 3.0;  ///< first-order speed response
  double yaw_time_constant_s = 1.0;    ///< first-order yaw-rate response
  double heading_gain_per_s = 1.0;     ///< autopilot: yaw-rate command per rad of heading error
  double depth_rate_mps = 0.3;         ///< max vertical speed
  [[nodiscard]] double maxYawRate_radps() const noexcept {
    return cruise_speed_mps / turning_radius_m;
  }
};

struct VehicleState {
  core::Pose2 pose;        ///< TRUE pose (ground truth)
  double speed_mps = 0.0;  ///< speed through the water
  double yaw_rate_radps = 0.0;
  double depth_m = 0.0;  ///< vehicle depth, positive down
  core::Point2 velocity_over_ground_mps{0.0, 0.0};
};

/// Advances `state` by `dt_s` under `command` and the water `current_mps`.
[[nodiscard]] VehicleState propagate(const VehicleState& state, const core::Command& command,
                                     const core::Point2& current_mps, const VehicleParams& params,
                                     double dt_s) noexcept;

}  // namespace trench_finder::sim
