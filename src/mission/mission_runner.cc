// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/mission_runner.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "trench_finder/mission/mission_checkpoint.h"
#include "trench_finder/mission/mission_plant.h"
#include "trench_finder/mission/mission_recorder.h"
#include "trench_finder/mission/setup_check.h"
#include "trench_finder/sim/charles_basin.h"
#include "trench_finder/sim/procedural_world.h"
#include "trench_finder/sim/sim_checkpoint.h"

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

struct MissionRunner::Loop {
  core::Command command;
  BehaviorTick report;
  // A late tick's samples (faults.tick_late_probability), delivered at the next tick.
  bool has_late = false;
  core::NavigationSample late_nav;
  bool late_has_altimeter = false;
  core::AltimeterSample late_altimeter;

  // What carries from one step to the next (the report's transitions, detections and sensed
  // points are refilled or cleared before every use).
  void checkpoint(core::CheckpointArchive& a) {
    a.field(command);
    checkpointString(a, report.state);
    a.field(report.has_waypoint);
    a.field(report.waypoint_m);
    checkpointString(a, report.winner);
    checkpointString(a, report.adaptive);
    a.field(report.filter_ready);
    a.field(report.bottom_depth_m);
    a.field(report.mission_complete);
    a.field(report.zone_exhausted);
    a.field(has_late);
    sim::checkpointSample(a, late_nav);
    a.field(late_has_altimeter);
    sim::checkpointSample(a, late_altimeter);
  }
};

MissionRunner::MissionRunner(const MissionSpec& config, const sim::Bathymetry& world)
    : config_(config), world_(world) {
  // The mission duration is the battery budget: it sets the mission timer.
  config_.behavior.safety.mission_time_limit_s = config_.duration_s;
  stack_ = std::make_unique<core::BehaviorStack>(config_.behavior);
}

MissionRunner::~MissionRunner() = default;

void MissionRunner::build() {
  plant_ = std::make_unique<MissionPlant>(config_, world_);
  recorder_ = std::make_unique<MissionRecorder>(config_, world_,
                                                stack_->adaptive().adaptiveMaps().geometry());
  loop_ = std::make_unique<Loop>();
  loop_->command = plant_->initialCommand();
}

bool MissionRunner::restore(const MissionCheckpointFile& checkpoint, const std::string& fingerprint,
                            std::string* error) {
  const RunCheckpoint& run = checkpoint.run;
  const auto fail = [&](const std::string& what) {
    *error = "checkpoint " + checkpoint.path + ": " + what;
    return false;
  };
  if (const std::string change = fingerprintChange(run.fingerprint, fingerprint); !change.empty()) {
    return fail("written by a run of other inputs: " + change +
                " (resume with the same build, mission, seed and --set as the killed run)");
  }
  const std::uint64_t tag = fingerprintTag(fingerprint);
  build();
  core::CheckpointInfo info;
  core::CheckpointStatus s =
      stack_->restoreCheckpoint(tag, checkpoint.stack.data(), checkpoint.stack.size(), &info);
  if (s != core::CheckpointStatus::kOk) {
    return fail(std::string("the behavior stack: ") + core::toString(s));
  }
  s = core::checkpointRestore(*plant_, core::kCheckpointWhatSimulator, tag,
                              checkpoint.simulator.data(), checkpoint.simulator.size());
  if (s != core::CheckpointStatus::kOk) {
    return fail(std::string("the simulator: ") + core::toString(s));
  }
  s = loadVariableCheckpoint(*recorder_, kCheckpointWhatMissionRecorder, tag, checkpoint.recorder);
  if (s != core::CheckpointStatus::kOk) {
    return fail(std::string("the recorder: ") + core::toString(s));
  }
  core::CheckpointArchive loop = core::CheckpointArchive::reader(
      core::CheckpointArchive::Mode::kLoad, run.loop.data(), run.loop.size());
  loop_->checkpoint(loop);
  if (!loop.ok() || loop.bytes() != run.loop.size()) {
    return fail(std::string("the mission loop: ") +
                core::toString(core::CheckpointStatus::kCorrupt));
  }
  resumed_ = true;
  resume_track_bytes_ = run.track_bytes;
  resume_events_bytes_ = run.events_bytes;
  resumed_from_ = checkpoint.path;
  resumed_from_s_ = run.time_s;
  return true;
}

void MissionRunner::writeCheckpoint(CheckpointWriter* w, const std::string& staging) {
  const auto wall_start = std::chrono::steady_clock::now();
  std::string error;
  RunCheckpoint run;
  run.fingerprint = w->fingerprint;
  run.out_dir = w->out_dir;
  run.staging = staging;
  run.pid = static_cast<std::int64_t>(::getpid());
  run.time_s = plant_->last().t_s;
  const core::Time time = plant_->last().now;
  const std::uint64_t tag = fingerprintTag(w->fingerprint);
  bool ok = recorder_->syncStream(&run.track_bytes, &run.events_bytes, &error);
  if (ok) {
    core::CheckpointArchive sizer = core::CheckpointArchive::sizer();
    loop_->checkpoint(sizer);
    run.loop.resize(sizer.bytes());
    core::CheckpointArchive saver =
        core::CheckpointArchive::saver(run.loop.data(), run.loop.size());
    loop_->checkpoint(saver);
    saveVariableCheckpoint(run, kCheckpointWhatMissionRun, tag, time, &run_bytes_);
    stack_bytes_.resize(stack_->checkpointBytes());
    sim_bytes_.resize(core::checkpointBytes(*plant_));
    ok = stack_->saveCheckpoint(tag, stack_bytes_.data(), stack_bytes_.size()) ==
             stack_bytes_.size() &&
         core::checkpointSave(*plant_, core::kCheckpointWhatSimulator, tag, time, sim_bytes_.data(),
                              sim_bytes_.size()) == sim_bytes_.size();
    if (!ok) error = "cannot save the checkpoint's state (a size changed)";
  }
  if (ok) {
    saveVariableCheckpoint(*recorder_, kCheckpointWhatMissionRecorder, tag, time, &recorder_bytes_);
    ok = writeCheckpointFile(w->path, {&run_bytes_, &stack_bytes_, &sim_bytes_, &recorder_bytes_},
                             &error);
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (!ok) {
    if (w->error.empty()) w->error = error;
    return;
  }
  ++w->written;
  w->bytes = run_bytes_.size() + stack_bytes_.size() + sim_bytes_.size() + recorder_bytes_.size();
  w->write_s_max = std::max(w->write_s_max, wall_s);
  w->write_s_total += wall_s;
}

MissionResult MissionRunner::run(const std::function<void(double)>& progress,
                                 const std::atomic<bool>* stop, const std::string& stream_dir,
                                 CheckpointWriter* checkpoints) {
  const auto wall_start = std::chrono::steady_clock::now();
  // The whole-setup checks (setup_check.h): the batch reports them as the run's error.
  if (std::string problem = setupError(config_, world_); !problem.empty()) {
    MissionResult failed;
    failed.ok = false;
    failed.error = "mission setup: " + problem;
    return failed;
  }
  if (!plant_) build();
  MissionPlant& plant = *plant_;
  MissionRecorder& recorder = *recorder_;
  std::string stream_error;
  const bool streaming = resumed_
                             ? recorder.resumeStream(stream_dir, resume_track_bytes_,
                                                     resume_events_bytes_, &stream_error)
                             : stream_dir.empty() || recorder.streamTo(stream_dir, &stream_error);
  if (!streaming || (resumed_ && stream_dir.empty())) {
    MissionResult failed;
    failed.ok = false;
    failed.error = stream_dir.empty() ? "a resumed mission needs its staging folder" : stream_error;
    return failed;
  }
  const std::int64_t ticks = plant.tickCount();
  const std::int64_t progress_step = std::max<std::int64_t>(1, ticks / 100);
  const std::int64_t first = plant.last().index + 1;
  std::int64_t next_progress = first - 1;
  const bool checkpointing =
      checkpoints != nullptr && checkpoints->interval_s > 0.0 && !stream_dir.empty();
  const double interval_s = checkpointing ? checkpoints->interval_s : 0.0;
  double next_checkpoint_s =
      checkpointing ? interval_s * (std::floor((plant.last().t_s + 1e-9) / interval_s) + 1.0) : 0.0;

  core::Command& command = loop_->command;
  BehaviorTick& report = loop_->report;
  sim::FaultInjector& faults = plant.faults();
  bool& has_late = loop_->has_late;
  core::NavigationSample& late_nav = loop_->late_nav;
  bool& late_has_altimeter = loop_->late_has_altimeter;
  core::AltimeterSample& late_altimeter = loop_->late_altimeter;
  for (std::int64_t k = first; k <= ticks; ++k) {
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
    if (checkpointing && step.t_s + 1e-9 >= next_checkpoint_s) {
      writeCheckpoint(checkpoints, stream_dir);
      next_checkpoint_s += interval_s;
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
  MissionResult result = recorder.finish(maps, wall_s);
  result.faults = faults.counters();
  result.resumed_from = resumed_from_;
  result.resumed_from_s = resumed_from_s_;
  // The mission is over: a later run() begins a new one (the stack as it was left).
  plant_.reset();
  recorder_.reset();
  loop_.reset();
  resumed_ = false;
  return result;
}

}  // namespace trench_finder::mission
