// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Test support only: drives one behavior directly with hand-made blackboards
// (perfect navigation, no sensor processing), so that a test decides exactly
// when detections happen. The kinematic vehicle follows the behavior's
// command; without a command it keeps its heading.
#pragma once

#include <optional>

#include "support/kinematic_vehicle.h"
#include "trench_finder/core/behavior.h"

namespace trench_finder::test {

struct BoardLoop {
  explicit BoardLoop(const core::Pose2& start, double dt_s = 0.1) : dt_s_(dt_s) {
    vehicle.pose = start;
    vehicle.speed_mps = 1.0;
  }

  /// One tick; `detection` (if any) is placed on the board at the vehicle.
  std::optional<core::Command> step(core::Behavior& b, bool detection = false) {
    ++tick_;
    board.now = core::Time::fromNanoseconds(static_cast<std::int64_t>(dt_s_ * 1e9) * tick_);
    board.navigation_valid = true;
    board.pose = vehicle.pose;
    board.speed_mps = vehicle.speed_mps;
    board.altitude_valid = true;
    board.filtered_altitude_m = 5.0;
    board.sensed_count = 1;
    board.sensed[0].stamp = board.now;
    board.sensed[0].position_m = vehicle.pose.position_m;
    board.detection_count = detection ? 1 : 0;
    board.detections[0].stamp = board.now;
    board.detections[0].position_m = vehicle.pose.position_m;
    const std::optional<core::Command> c = b.tick(board);
    if (c) {
      vehicle.step(*c, dt_s_);
    } else {
      core::Command keep{vehicle.pose.heading_rad, vehicle.speed_mps, 0.0};
      vehicle.step(keep, dt_s_);
    }
    return c;
  }
  /// Ticks for `seconds` without detections.
  void run(core::Behavior& b, double seconds) {
    const int n = static_cast<int>(seconds / dt_s_ + 0.5);
    for (int i = 0; i < n; ++i) (void)step(b);
  }

  KinematicVehicle vehicle;
  core::Blackboard board;

 private:
  double dt_s_;
  std::int64_t tick_ = 0;
};

}  // namespace trench_finder::test
