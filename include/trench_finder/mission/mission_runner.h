// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The headless mission: the simulator (world, vehicle, currents, navigation,
// altimeter) closed around the core BehaviorStack at the arbiter's fixed
// rate, recording what the outputs need and computing the metrics
// (docs/METRICS.md). Deterministic: the same mission and seed give the same
// record, bit for bit (wall time aside).
//
// The loop, each period dt (the arbiter's, 0.1 s by default):
//   step <- plant.step(command)            (mission_plant.h: truth, navigation, altimeter)
//   stack.addNavigation(behaviorView(step.nav)); stack.addAltimeter(...) when due
//   command <- stack.tick(t)
//   recorder.record(step, what the stack reported)   (mission_recorder.h)
//   stop at the mission time, when the timer fires, or when grounded.
// The ROS simulator node runs the same plant and recorder, with the behavior
// node in between, and gives the same result in lockstep mode.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "trench_finder/core/behavior_stack.h"
#include "trench_finder/mission/metrics.h"
#include "trench_finder/mission/mission_config.h"
#include "trench_finder/mission/mission_record.h"
#include "trench_finder/mission/mission_recorder.h"
#include "trench_finder/sim/bathymetry.h"
#include "trench_finder/sim/contour.h"

namespace trench_finder::mission {

/// Loads the world a mission names. False with `*error` on failure.
[[nodiscard]] bool loadWorld(const WorldConfig& world, sim::Bathymetry* out, std::string* error);

class MissionRunner {
 public:
  MissionRunner(const MissionSpec& config, const sim::Bathymetry& world);
  /// `progress(fraction)` is called about every 1% of the mission (may be empty). When `stop`
  /// becomes true (e.g. from a signal handler; checked every step) the mission ends after the
  /// current step, recorded as interrupted (MissionResult::interrupted): the outputs then hold
  /// everything up to that step.
  /// `stream_dir` (e.g. OutputFolder::staging()): track.csv and events.csv are streamed there
  /// as the mission runs (MissionRecorder::streamTo(): memory bounded in the mission's
  /// length); empty: the whole record is kept in memory.
  MissionResult run(const std::function<void(double)>& progress = {},
                    const std::atomic<bool>* stop = nullptr, const std::string& stream_dir = "");
  [[nodiscard]] const core::BehaviorStack& stack() const { return *stack_; }

 private:
  MissionSpec config_;
  const sim::Bathymetry& world_;
  std::unique_ptr<core::BehaviorStack> stack_;
};

}  // namespace trench_finder::mission
