// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Turns a waypoint into heading and speed (the paper's "waypoint
// controller", Sec. IV): steer along the bearing to the point at cruise
// speed. Real-time safe.
#pragma once

#include "trench_finder/core/command.h"
#include "trench_finder/core/geometry.h"

namespace trench_finder::core {

struct WaypointFollower {
  double speed_mps = 1.0;
  double depth_m = 2.0;
  double arrival_radius_m = 5.0;

  [[nodiscard]] Command steer(const Pose2& pose, const Point2& target_m) const noexcept {
    Command c;
    c.heading_rad = bearing(pose.position_m, target_m);
    c.speed_mps = speed_mps;
    c.depth_m = depth_m;
    return c;
  }
  [[nodiscard]] Command hold(double heading_rad) const noexcept {
    return Command{wrapAngle(heading_rad), speed_mps, depth_m};
  }
  [[nodiscard]] bool arrived(const Pose2& pose, const Point2& target_m) const noexcept {
    return (target_m - pose.position_m).norm() <= arrival_radius_m;
  }
};

}  // namespace trench_finder::core
