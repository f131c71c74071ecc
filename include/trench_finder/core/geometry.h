// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Geometry types of the core.
//
// FRAME CONVENTION (the one place it is defined):
//   The core works in a local, metric, right-handed horizontal frame whose
//   x axis points East and y axis points North (REP 103 ENU, z up, unused
//   here). This is also the paper's [X, Y] of Table I and eq. (1).
//   Headings are ENU yaw: radians counter-clockwise from East, wrapped to
//   (-pi, pi]. The paper writes positions as [North, East]; convert them
//   with fromNorthEast() / toNorthEast() in frames.h and nowhere else.
// Real-time safe: all functions are allocation-free and noexcept.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace trench_finder::core {

/// A horizontal position [m]: x = East, y = North.
using Point2 = Eigen::Vector2d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

/// Wraps an angle [rad] to (-pi, pi].
inline double wrapAngle(double angle_rad) noexcept {
  double a = std::fmod(angle_rad + kPi, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  return a - kPi == -kPi ? kPi : a - kPi;
}

/// Absolute heading change [rad] from `from_rad` to `to_rad`, folded to [0, pi].
inline double headingChange(double from_rad, double to_rad) noexcept {
  return std::fabs(wrapAngle(to_rad - from_rad));
}

/// Bearing [rad, ENU yaw] from `from` to `to`.
inline double bearing(const Point2& from, const Point2& to) noexcept {
  return std::atan2(to.y() - from.y(), to.x() - from.x());
}

/// Vehicle pose in the horizontal plane.
struct Pose2 {
  Point2 position_m{0.0, 0.0};  ///< [m] x = East, y = North.
  double heading_rad = 0.0;     ///< [rad] ENU yaw, CCW from East.
};

/// An axis-aligned rectangle [m] in the core frame. Valid when west < east and south < north.
struct Box2 {
  double west_m = 0.0;
  double south_m = 0.0;
  double east_m = 0.0;
  double north_m = 0.0;

  [[nodiscard]] bool contains(const Point2& p) const noexcept {
    return p.x() >= west_m && p.x() <= east_m && p.y() >= south_m && p.y() <= north_m;
  }
  [[nodiscard]] Point2 centre() const noexcept {
    return {0.5 * (west_m + east_m), 0.5 * (south_m + north_m)};
  }
  [[nodiscard]] double width_m() const noexcept { return east_m - west_m; }
  [[nodiscard]] double height_m() const noexcept { return north_m - south_m; }
  [[nodiscard]] Box2 inflated(double margin_m) const noexcept {
    return {west_m - margin_m, south_m - margin_m, east_m + margin_m, north_m + margin_m};
  }
};

}  // namespace trench_finder::core
