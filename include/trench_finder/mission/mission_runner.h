// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The headless mission: the simulator (world, vehicle, currents, navigation,
// altimeter) closed around the core BehaviorStack at the arbiter's fixed
// rate, recording what the outputs need and computing the metrics
// (docs/METRICS.md). Deterministic: the same mission and seed give the same
// record, bit for bit (wall time aside).
//
// The loop, each period dt (the arbiter's, 0.1 s by default):
//   truth <- propagate(truth, command, current(truth), dt)
//   navigation sample (dead reckoning / fixes) -> stack
//   altimeter sample when due -> stack
//   command <- stack.tick(t)
//   record, check grounding, stop at the mission time or when the timer fires.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "trench_finder/core/behavior_stack.h"
#include "trench_finder/mission/metrics.h"
#include "trench_finder/mission/mission_config.h"
#include "trench_finder/mission/mission_record.h"
#include "trench_finder/sim/bathymetry.h"
#include "trench_finder/sim/contour.h"

namespace trench_finder::mission {

/// Loads the world a mission names. False with `*error` on failure.
[[nodiscard]] bool loadWorld(const WorldConfig& world, sim::Bathymetry* out, std::string* error);

struct MissionResult {
  MissionRecord record;
  Metrics metrics;
  std::vector<std::uint8_t> true_contour_cells;  ///< over the behavior's map grid
  std::vector<std::uint8_t> true_feature_cells;  ///< detections placed at the true positions
  std::vector<sim::Polyline> target_contour;     ///< the true contour judged (output.target_near)
  double zone_coverage = 0.0;                    ///< coverage of every contour in the zone
  double zone_contour_length_m = 0.0;
  std::vector<CoverageAt> zone_coverage_over_time;
  bool ok = false;
  std::string error;
};

class MissionRunner {
 public:
  /// `progress(fraction)` is called about every 1% of the mission (may be empty).
  MissionRunner(const MissionConfig& config, const sim::Bathymetry& world);
  MissionResult run(const std::function<void(double)>& progress = {});
  [[nodiscard]] const core::BehaviorStack& stack() const { return *stack_; }

 private:
  MissionConfig config_;
  const sim::Bathymetry& world_;
  std::unique_ptr<core::BehaviorStack> stack_;
};

}  // namespace trench_finder::mission
