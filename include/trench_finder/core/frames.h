// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The one documented place where the paper's [North, East] notation and
// compass headings meet the core's ENU frame (see geometry.h).
#pragma once

#include <cmath>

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

/// A heading about the vertical axis as a unit quaternion (w, z); x = y = 0.
/// The ROS edge writes orientations this way (geometry_msgs/Quaternion, REP 103).
struct YawQuaternion {
  double w = 1.0;
  double z = 0.0;
};

/// ENU yaw [rad] as a quaternion about +z: (cos(yaw/2), sin(yaw/2)).
inline YawQuaternion quaternionFromYaw(double yaw_rad) noexcept {
  return {std::cos(0.5 * yaw_rad), std::sin(0.5 * yaw_rad)};
}

/// The ENU yaw [rad, (-pi, pi]] of a rotation given as a full quaternion (x, y, z, w): the
/// heading of the body x axis projected on the horizontal plane (roll and pitch ignored).
inline double yawFromQuaternion(double x, double y, double z, double w) noexcept {
  return wrapAngle(std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z)));
}

/// A yaw as the navigation system reports it, through its quaternion: what a behavior fed
/// from nav_msgs/Odometry sees. The headless simulator applies it too, so that a ROS run and
/// a headless run give the behavior bit-identical headings.
inline double yawThroughQuaternion(double yaw_rad) noexcept {
  const YawQuaternion q = quaternionFromYaw(yaw_rad);
  return yawFromQuaternion(0.0, 0.0, q.z, q.w);
}

}  // namespace trench_finder::core
