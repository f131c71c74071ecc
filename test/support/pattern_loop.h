// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Test helper for the search pattern tests: a tiny kinematic vehicle
// (1 m/s, yaw rate limited to a 5 m turning radius, dt 0.1 s) that steers to
// a pattern's goal (towards a kPoint, or to a kHeading), and a closed loop
// that runs a pattern until it is done.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "trench_finder/core/search_pattern.h"

namespace trench_finder::core::pattern_test {

struct TestVehicle {
  static constexpr double kSpeedMps = 1.0;
  static constexpr double kTurnRadiusM = 5.0;
  static constexpr double kMaxYawRate = kSpeedMps / kTurnRadiusM;  // [rad/s]
  static constexpr double kDtS = 0.1;
  static constexpr double kGain = 2.0;  // [1/s] yaw rate per rad of heading error

  Pose2 pose;

  void step(const PatternGoal& goal) {
    double wanted = pose.heading_rad;
    if (goal.kind == PatternGoal::Kind::kPoint) {
      wanted = bearing(pose.position_m, goal.point_m);
    } else if (goal.kind == PatternGoal::Kind::kHeading) {
      wanted = goal.heading_rad;
    }
    const double yaw_rate =
        std::clamp(kGain * wrapAngle(wanted - pose.heading_rad), -kMaxYawRate, kMaxYawRate);
    pose.heading_rad = wrapAngle(pose.heading_rad + yaw_rate * kDtS);
    pose.position_m +=
        kSpeedMps * kDtS * Point2(std::cos(pose.heading_rad), std::sin(pose.heading_rad));
  }
};

/// What a closed-loop run saw, one entry per update.
struct LoopRun {
  std::vector<Point2> track;       ///< vehicle positions (before each update)
  std::vector<PatternGoal> goals;  ///< goals returned
  std::vector<double> progress;    ///< progress() after each update
  bool done = false;               ///< kDone was returned
  Pose2 final_pose;                ///< the pose when kDone came (or at the end)
};

/// Starts `pattern` and runs it in closed loop for at most `max_steps` updates or until kDone.
inline LoopRun runClosedLoop(SearchPattern& pattern, const PatternParams& params,
                             const Pose2& start, int max_steps) {
  LoopRun run;
  TestVehicle vehicle{start};
  pattern.start(params, vehicle.pose);
  run.track.reserve(static_cast<size_t>(max_steps));
  run.goals.reserve(static_cast<size_t>(max_steps));
  run.progress.reserve(static_cast<size_t>(max_steps));
  for (int i = 0; i < max_steps; ++i) {
    run.track.push_back(vehicle.pose.position_m);
    const PatternGoal goal = pattern.update(vehicle.pose);
    run.goals.push_back(goal);
    run.progress.push_back(pattern.progress());
    if (goal.kind == PatternGoal::Kind::kDone) {
      run.done = true;
      break;
    }
    vehicle.step(goal);
  }
  run.final_pose = vehicle.pose;
  return run;
}

/// Fraction of the cells (size `cell_m`) of `area` whose centre lies within
/// `radius_m` of some track point.
inline double coveredFraction(const std::vector<Point2>& track, const Box2& area, double cell_m,
                              double radius_m) {
  const int nx = static_cast<int>(std::floor(area.width_m() / cell_m));
  const int ny = static_cast<int>(std::floor(area.height_m() / cell_m));
  std::vector<char> covered(static_cast<size_t>(nx * ny), 0);
  const double r2 = radius_m * radius_m;
  for (const Point2& p : track) {
    const int ix0 =
        std::max(0, static_cast<int>(std::floor((p.x() - area.west_m - radius_m) / cell_m)));
    const int ix1 =
        std::min(nx - 1, static_cast<int>(std::floor((p.x() - area.west_m + radius_m) / cell_m)));
    const int iy0 =
        std::max(0, static_cast<int>(std::floor((p.y() - area.south_m - radius_m) / cell_m)));
    const int iy1 =
        std::min(ny - 1, static_cast<int>(std::floor((p.y() - area.south_m + radius_m) / cell_m)));
    for (int iy = iy0; iy <= iy1; ++iy) {
      for (int ix = ix0; ix <= ix1; ++ix) {
        const Point2 c(area.west_m + (ix + 0.5) * cell_m, area.south_m + (iy + 0.5) * cell_m);
        if ((c - p).squaredNorm() <= r2) covered[static_cast<size_t>(iy * nx + ix)] = 1;
      }
    }
  }
  int n = 0;
  for (const char c : covered) n += c;
  return nx * ny > 0 ? static_cast<double>(n) / (nx * ny) : 0.0;
}

}  // namespace trench_finder::core::pattern_test
