// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/mission_runner.h"

#include <chrono>

#include "trench_finder/mission/mission_plant.h"
#include "trench_finder/mission/mission_recorder.h"
#include "trench_finder/mission/setup_check.h"
#include "trench_finder/sim/charles_basin.h"
#include "trench_finder/sim/procedural_world.h"

namespace trench_finder::mission {

bool loadWorld(const WorldConfig& world, sim::Bathymetry* out, std::string* error) {
  sim::BathymetryLoadOptions options;
  options.origin = world.lower_left_origin ? sim::BathymetryLoadOptions::Origin::kLowerLeft
                                           : sim::BathymetryLoadOptions::Origin::kNative;
  switch (world.type) {
    case WorldConfig::Type::kCharlesBasin:
      *out = sim::makeCharlesBasin();
      return true;
    case WorldConfig::Type::kGrid:
      return sim::Bathymetry::loadSidecar(world.path, options, out, error);
    case WorldConfig::Type::kAsc:
      return sim::Bathymetry::loadAsc(world.path, options, world.elevation, out, error);
    case WorldConfig::Type::kRaster:
      options.values = world.elevation ? sim::BathymetryLoadOptions::Values::kElevation
                                       : sim::BathymetryLoadOptions::Values::kDepth;
      options.subdataset = world.variable;
      return sim::Bathymetry::loadRaster(world.path, options, out, error);
    case WorldConfig::Type::kProcedural: {
      const std::string problem = sim::checkProceduralWorldParams(world.procedural);
      if (!problem.empty()) {
        *error = "procedural world: " + problem;
        return false;
      }
      *out = sim::makeProceduralWorld(world.procedural, world.seed).bathymetry;
      return true;
    }
  }
  *error = "unknown world type";
  return false;
}

MissionRunner::MissionRunner(const MissionSpec& config, const sim::Bathymetry& world)
    : config_(config), world_(world) {
  // The mission duration is the battery budget: it sets the mission timer.
  config_.behavior.safety.mission_time_limit_s = config_.duration_s;
  stack_ = std::make_unique<core::BehaviorStack>(config_.behavior);
}

MissionResult MissionRunner::run(const std::function<void(double)>& progress,
                                 const std::atomic<bool>* stop, const std::string& stream_dir) {
  const auto wall_start = std::chrono::steady_clock::now();
  // The whole-setup checks (setup_check.h): the batch reports them as the run's error.
  if (std::string problem = setupError(config_, world_); !problem.empty()) {
    MissionResult failed;
    failed.ok = false;
    failed.error = "mission setup: " + problem;
    return failed;
  }
  MissionPlant plant(config_, world_);
  MissionRecorder recorder(config_, world_, stack_->adaptive().adaptiveMaps().geometry());
  if (std::string error; !stream_dir.empty() && !recorder.streamTo(stream_dir, &error)) {
    MissionResult failed;
    failed.ok = false;
    failed.error = error;
    return failed;
  }
  const std::int64_t ticks = plant.tickCount();
  const std::int64_t progress_step = std::max<std::int64_t>(1, ticks / 100);
  std::int64_t next_progress = 0;

  core::Command command = plant.initialCommand();
  BehaviorTick report;
  sim::FaultInjector& faults = plant.faults();
  // A late tick's samples (faults.tick_late_probability), delivered at the next tick.
  bool has_late = false;
  core::NavigationSample late_nav;
  bool late_has_altimeter = false;
  core::AltimeterSample late_altimeter;
  for (std::int64_t k = 1; k <= ticks; ++k) {
    const PlantStep& step = plant.step(command);
    if (has_late) {
      (void)stack_->addNavigation(late_nav);
      if (late_has_altimeter) (void)stack_->addAltimeter(late_altimeter);
      has_late = false;
    }
    if (faults.lateTick()) {
      has_late = true;
      late_nav = behaviorView(step.nav);
      late_has_altimeter = step.has_altimeter;
      late_altimeter = step.altimeter;
    } else {
      (void)stack_->addNavigation(behaviorView(step.nav));
      if (step.has_altimeter) (void)stack_->addAltimeter(step.altimeter);
    }
    if (faults.missTick()) {
      // The behavior did not run: its last command holds and nothing new is reported.
      report.transitions.clear();
      report.detection_count = 0;
      report.sensed_count = 0;
    } else {
      const core::ArbiterResult r = stack_->tick(step.now);
      if (r.has_command) command = r.command;
      fillBehaviorTick(*stack_, r, &report);
    }
    const bool stopped = stop != nullptr && stop->load(std::memory_order_relaxed) && k < ticks;
    if (recorder.record(step, report, k == ticks || stopped)) {
      if (stopped) recorder.markInterrupted(step);
      break;
    }
    if (progress && k >= next_progress) {
      progress(static_cast<double>(k) / static_cast<double>(ticks));
      next_progress += progress_step;
    }
  }
  if (progress) progress(1.0);

  const core::FeatureMaps& maps = stack_->adaptive().adaptiveMaps();
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  MissionResult result = recorder.finish(maps.featureCount(), maps.visitedCount(), wall_s);
  result.faults = faults.counters();
  return result;
}

}  // namespace trench_finder::mission
