// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/sim/sim_checkpoint.h"

namespace trench_finder::sim {

void checkpointFields(core::CheckpointArchive& a, VehicleState& s) noexcept {
  a.field(s.pose);
  a.field(s.speed_mps);
  a.field(s.yaw_rate_radps);
  a.field(s.depth_m);
  a.field(s.velocity_over_ground_mps);
}

void checkpointSample(core::CheckpointArchive& a, core::NavigationSample& s) noexcept {
  a.field(s.stamp);
  a.field(s.pose);
  a.field(s.vehicle_depth_m);
  a.field(s.speed_mps);
}

void checkpointSample(core::CheckpointArchive& a, core::AltimeterSample& s) noexcept {
  a.field(s.stamp);
  a.field(s.altitude_m);
  a.field(s.valid);
}

}  // namespace trench_finder::sim
