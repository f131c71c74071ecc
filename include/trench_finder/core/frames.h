// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The one documented place where the paper's [North, East] notation and
// compass headings meet the core's ENU frame (see geometry.h).
#pragma once

#include "trench_finder/core/geometry.h"

namespace trench_finder::core {

/// The paper's [north_m N, east_m E] as a core point (x = East, y = North).
inline Point2 fromNorthEast(double north_m, double east_m) noexcept { return {east_m, north_m}; }

/// A core point as the paper's [North, East] pair: returns {north_m, east_m}.
inline Eigen::Vector2d toNorthEast(const Point2& p) noexcept { return {p.y(), p.x()}; }

/// Compass heading [rad, clockwise from North] to ENU yaw [rad, CCW from East].
inline double yawFromCompass(double compass_rad) noexcept {
  return wrapAngle(kPi / 2.0 - compass_rad);
}

/// ENU yaw [rad] to compass heading [rad, clockwise from North, in [0, 2 pi)].
inline double compassFromYaw(double yaw_rad) noexcept {
  double c = wrapAngle(kPi / 2.0 - yaw_rad);
  return c < 0.0 ? c + kTwoPi : c;
}

}  // namespace trench_finder::core
