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
//
// Checkpoints (mission_checkpoint.h): with a CheckpointWriter, run() writes the whole state
// of the mission every `interval_s` of mission time, after that step was recorded; restore()
// before run() takes a killed run's checkpoint back, and run() then goes on from the step
// after it, appending to the killed run's streamed files, to the same outputs as a run
// never killed.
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

struct MissionCheckpointFile;

/// What run() needs to write checkpoints, and what it reports of them.
struct CheckpointWriter {
  double interval_s = 0.0;  ///< mission time between two checkpoints; <= 0: none
  std::string path;         ///< the checkpoint file (checkpointPathFor(output folder))
  std::string fingerprint;  ///< runFingerprint() of this run
  std::string out_dir;      ///< the output folder the staging folder belongs to
  // Filled by run():
  int written = 0;           ///< checkpoints written
  std::size_t bytes = 0;     ///< size of the last one
  double write_s_max = 0.0;  ///< wall time of the slowest write (sync, save, file)
  double write_s_total = 0.0;
  std::string error;  ///< the first failure ("": none); the mission goes on regardless
};

class MissionRunner {
 public:
  MissionRunner(const MissionSpec& config, const sim::Bathymetry& world);
  ~MissionRunner();
  MissionRunner(const MissionRunner&) = delete;
  MissionRunner& operator=(const MissionRunner&) = delete;
  /// Takes the state of a killed run back from its checkpoint (readCheckpointFile()) before
  /// run(): the fingerprint must equal `fingerprint` (else `*error` names what changed), then
  /// the behavior stack, the simulator and the recorder are restored (else `*error` names the
  /// part and core::toString() of its status). run() then needs the killed run's staging
  /// folder as its `stream_dir`.
  bool restore(const MissionCheckpointFile& checkpoint, const std::string& fingerprint,
               std::string* error);
  /// `progress(fraction)` is called about every 1% of the mission (may be empty). When `stop`
  /// becomes true (e.g. from a signal handler; checked every step) the mission ends after the
  /// current step, recorded as interrupted (MissionResult::interrupted): the outputs then hold
  /// everything up to that step.
  /// `stream_dir` (e.g. OutputFolder::staging()): track.csv and events.csv are streamed there
  /// as the mission runs (MissionRecorder::streamTo(): memory bounded in the mission's
  /// length); empty: the whole record is kept in memory.
  /// `checkpoints`: writes checkpoints as the mission runs (needs `stream_dir`), and reports
  /// them there.
  MissionResult run(const std::function<void(double)>& progress = {},
                    const std::atomic<bool>* stop = nullptr, const std::string& stream_dir = "",
                    CheckpointWriter* checkpoints = nullptr);
  [[nodiscard]] const core::BehaviorStack& stack() const { return *stack_; }

  /// The mission loop's own state between two steps (mission_runner.cc).
  struct Loop;

 private:
  void build();
  void writeCheckpoint(CheckpointWriter* w, const std::string& staging);

  MissionSpec config_;
  const sim::Bathymetry& world_;
  std::unique_ptr<core::BehaviorStack> stack_;
  // Built by run(), or by restore() before it.
  std::unique_ptr<MissionPlant> plant_;
  std::unique_ptr<MissionRecorder> recorder_;
  std::unique_ptr<Loop> loop_;
  // restore(): the checkpoint's streamed-file sizes, path and time.
  bool resumed_ = false;
  std::uint64_t resume_track_bytes_ = 0;
  std::uint64_t resume_events_bytes_ = 0;
  std::string resumed_from_;
  double resumed_from_s_ = -1.0;
  // Reused checkpoint buffers (one per part).
  std::vector<std::uint8_t> run_bytes_;
  std::vector<std::uint8_t> stack_bytes_;
  std::vector<std::uint8_t> sim_bytes_;
  std::vector<std::uint8_t> recorder_bytes_;
};

}  // namespace trench_finder::mission
