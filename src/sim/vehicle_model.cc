// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/sim/vehicle_model.h"

#include <algorithm>
#include <cmath>

namespace trench_finder::sim {
namespace {

// 1 - exp(-dt / tau): the fraction of the way a first-order lag moves toward
// a constant target in dt (exact discretisation). tau <= 0: no lag.
double lagFraction(double dt_s, double tau_s) noexcept {
  if (!(tau_s > 0.0)) return 1.0;
  return -std::expm1(-dt_s / tau_s);
}

// Integral over [0, dt] of a first-order lag x(t) from x0 toward `target`.
double lagIntegral(double x0, double target, double dt_s, double tau_s) noexcept {
  if (!(tau_s > 0.0)) return target * dt_s;
  return target * dt_s + (x0 - target) * tau_s * lagFraction(dt_s, tau_s);
}

// sin(x) / x, stable near 0.
double sinc(double x) noexcept {
  if (std::fabs(x) < 1e-4) return 1.0 - x * x / 6.0;
  return std::sin(x) / x;
}

double finiteOr(double value, double fallback) noexcept {
  return std::isfinite(value) ? value : fallback;
}

}  // namespace

VehicleState propagate(const VehicleState& state, const core::Command& command,
                       const core::Point2& current_mps, const VehicleParams& params,
                       double dt_s) noexcept {
  VehicleState next = state;
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) return next;

  const double psi = state.pose.heading_rad;
  const double lo = std::min(params.min_speed_mps, params.max_speed_mps);
  const double hi = std::max(params.min_speed_mps, params.max_speed_mps);
  // Non-finite commands: stop (speed), hold heading, hold depth.
  const double speed_cmd = std::clamp(finiteOr(command.speed_mps, lo), lo, hi);
  const double r_max = std::fabs(finiteOr(params.maxYawRate_radps(), 0.0));
  const double heading_error =
      std::isfinite(command.heading_rad) ? core::wrapAngle(command.heading_rad - psi) : 0.0;
  const double yaw_cmd = std::clamp(params.heading_gain_per_s * heading_error, -r_max, r_max);

  // First-order lags, exact for a command held over the step.
  const double tau_u = params.speed_time_constant_s;
  const double tau_r = params.yaw_time_constant_s;
  next.speed_mps = state.speed_mps + (speed_cmd - state.speed_mps) * lagFraction(dt_s, tau_u);
  next.yaw_rate_radps =
      state.yaw_rate_radps + (yaw_cmd - state.yaw_rate_radps) * lagFraction(dt_s, tau_r);

  // Heading: the exact integral of the yaw rate over the step.
  const double dpsi = lagIntegral(state.yaw_rate_radps, yaw_cmd, dt_s, tau_r);
  next.pose.heading_rad = core::wrapAngle(psi + dpsi);

  // Position: the mean speed over the step along the arc of turn dpsi (exact
  // for a constant speed and yaw rate), plus the current.
  const double distance = lagIntegral(state.speed_mps, speed_cmd, dt_s, tau_u);
  const double chord = distance * sinc(0.5 * dpsi);
  const double mid = psi + 0.5 * dpsi;
  const core::Point2 water_velocity_end{next.speed_mps * std::cos(next.pose.heading_rad),
                                        next.speed_mps * std::sin(next.pose.heading_rad)};
  const core::Point2 current{finiteOr(current_mps.x(), 0.0), finiteOr(current_mps.y(), 0.0)};
  next.pose.position_m = state.pose.position_m +
                         core::Point2{chord * std::cos(mid), chord * std::sin(mid)} +
                         current * dt_s;
  next.velocity_over_ground_mps = water_velocity_end + current;

  // Depth: toward the command at a limited rate.
  const double depth_cmd = finiteOr(command.depth_m, state.depth_m);
  const double max_step = std::fabs(params.depth_rate_mps) * dt_s;
  next.depth_m = state.depth_m + std::clamp(depth_cmd - state.depth_m, -max_step, max_step);
  return next;
}

}  // namespace trench_finder::sim
