// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Test support only: a minimal unicycle that follows a Command with a yaw
// rate limit (turning radius = speed / max yaw rate), and an analytic
// bathymetry. The project's simulator (src/sim) is the real plant; this one
// keeps the core's closed-loop tests free of it.
#pragma once

#include <algorithm>
#include <cmath>

#include "trench_finder/core/command.h"
#include "trench_finder/core/geometry.h"

namespace trench_finder::test {

struct KinematicVehicle {
  core::Pose2 pose;
  double speed_mps = 0.0;
  double max_yaw_rate_radps = 0.2;  // 1 m/s / 0.2 rad/s = 5 m turning radius

  void step(const core::Command& c, double dt_s) {
    const double err = core::wrapAngle(c.heading_rad - pose.heading_rad);
    const double max_turn = max_yaw_rate_radps * dt_s;
    pose.heading_rad = core::wrapAngle(pose.heading_rad + std::clamp(err, -max_turn, max_turn));
    speed_mps = c.speed_mps;
    pose.position_m.x() += speed_mps * std::cos(pose.heading_rad) * dt_s;
    pose.position_m.y() += speed_mps * std::sin(pose.heading_rad) * dt_s;
  }
};

/// A straight North-South trench: depth 3 m far from its axis x = axis_x_m,
/// 11 m on the axis, Gaussian cross-section of width sigma_m. The 7 m
/// contour is two straight lines at x = axis +/- sigma * sqrt(2 ln 2).
struct StraightTrench {
  double axis_x_m = 300.0;
  double sigma_m = 60.0;
  double shallow_m = 3.0;
  double deep_m = 11.0;
  [[nodiscard]] double depth(const core::Point2& p) const {
    const double d = (p.x() - axis_x_m) / sigma_m;
    return shallow_m + (deep_m - shallow_m) * std::exp(-0.5 * d * d);
  }
  /// Distance from the axis of the 7 m contour lines.
  [[nodiscard]] double contourOffset(double level_m = 7.0) const {
    return sigma_m * std::sqrt(2.0 * std::log((deep_m - shallow_m) / (level_m - shallow_m)));
  }
};

}  // namespace trench_finder::test
