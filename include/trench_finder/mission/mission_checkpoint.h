// Copyright 2026 trench_finder developers. Apache-2.0.
//
// A headless mission's checkpoint file (`trench_finder_mission_runner --checkpoint-every`,
// `--resume-from`): what a run killed mid-way needs to go on exactly as if it had not been
// killed. Four checkpoints of core/checkpoint.h (each its header, with the payload's hash, and
// its payload), one after another:
//
//   1. the run (kCheckpointWhatMissionRun): the inputs' fingerprint, the output folder, the
//      staging folder the outputs were streaming into and the PID that wrote it, the byte
//      sizes of track.csv and events.csv at that moment (flushed and fsynced first), and the
//      mission loop's own state (the held command, the last behavior report, a late tick's
//      samples);
//   2. the behavior stack (core::kCheckpointWhatBehaviorStack, BehaviorStack::saveCheckpoint);
//   3. the simulator (core::kCheckpointWhatSimulator): the mission plant (vehicle, navigation,
//      altimeter and fault streams, the step counter);
//   4. the recorder (kCheckpointWhatMissionRecorder): the metrics' accumulators, the depth
//      grid, the bounded path, the recent events and detections, coverage at times, flags.
//
// Every part carries the same config tag, FNV-1a 64 of the fingerprint. The fingerprint is
// what the run was made from (provenance.h): the build, the seed, every input file with its
// SHA-256, and the --seed / --set overrides in order; a resume with anything else is refused,
// naming what changed.
//
// The file is written atomically (a temporary sibling, fsync, rename, fsync of the folder), so
// a kill during a write leaves the previous checkpoint. Parts 1 and 4 hold variable-length
// state (strings, the path, the event tail): their checkpoint() functions size, save and
// load (a load resizes; not real-time, it allocates) and do not verify in place: their
// header's hash is checked before they are loaded. Setup-time code; nothing here runs per
// tick.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "trench_finder/core/checkpoint.h"
#include "trench_finder/mission/mission_config.h"

namespace trench_finder::mission {

constexpr std::uint32_t kCheckpointWhatMissionRun = 0x4D52554E;       // "MRUN"
constexpr std::uint32_t kCheckpointWhatMissionRecorder = 0x4D524543;  // "MREC"

/// The checkpoint file of an output folder: "<dir>.checkpoint" beside it.
[[nodiscard]] std::string checkpointPathFor(const std::string& out_dir);

/// What a run is made of, one item a line: "build V", "seed N", "input ROLE\tPATH\tSHA256",
/// "set K=V" (the command line's --seed and --set, in order).
[[nodiscard]] std::string runFingerprint(
    const MissionSpec& config, const std::vector<std::pair<std::string, std::string>>& overrides);
/// "" when equal, else what changed from `saved` to `now`, e.g. "the mission file PATH changed
/// (sha256 ab12... then, cd34... now)"; several changes are joined with "; ".
[[nodiscard]] std::string fingerprintChange(const std::string& saved, const std::string& now);
/// The config tag of every part: FNV-1a 64 of the fingerprint.
[[nodiscard]] std::uint64_t fingerprintTag(const std::string& fingerprint);

// Variable-length members (size, save, load; a verify pass fails: see the file comment).
void checkpointString(core::CheckpointArchive& a, std::string& s);
/// A count, then each element through `each(a, element)`; a load resizes `v` first.
template <class Seq, class Each>
void checkpointSequence(core::CheckpointArchive& a, Seq& v, Each each) {
  constexpr std::uint64_t kMaxElements = std::uint64_t{1} << 26;
  using Mode = core::CheckpointArchive::Mode;
  if (a.mode() == Mode::kVerify) {
    a.fail();
    return;
  }
  std::uint64_t n = v.size();
  a.raw(&n, sizeof n);
  if (!a.ok()) return;
  if (a.loading()) {
    if (n > kMaxElements) {
      a.fail();
      return;
    }
    v.resize(static_cast<std::size_t>(n));
  }
  for (auto& x : v) {
    each(a, x);
    if (!a.ok()) return;
  }
}
/// A sequence of plain values (or types the archive's field() takes).
template <class Seq>
void checkpointSequence(core::CheckpointArchive& a, Seq& v) {
  checkpointSequence(a, v, [](core::CheckpointArchive& ar, auto& x) { ar.field(x); });
}

/// Part 1 of a checkpoint file, the run's own record.
struct RunCheckpoint {
  std::string fingerprint;
  std::string out_dir;             ///< the output folder (absolute, normal)
  std::string staging;             ///< the staging folder track.csv and events.csv streamed into
  std::int64_t pid = 0;            ///< the process that wrote it
  std::uint64_t track_bytes = 0;   ///< track.csv's size at the checkpoint
  std::uint64_t events_bytes = 0;  ///< events.csv's size at the checkpoint
  double time_s = 0.0;             ///< the mission time of the checkpoint
  /// The mission loop's state (mission_runner.cc), saved and loaded by the runner.
  std::vector<std::uint8_t> loop;
  void checkpoint(core::CheckpointArchive& a);
};

/// A checkpoint file split into its parts (each a whole core checkpoint: header + payload).
struct MissionCheckpointFile {
  std::string path;
  RunCheckpoint run;
  std::vector<std::uint8_t> stack;
  std::vector<std::uint8_t> simulator;
  std::vector<std::uint8_t> recorder;
};

/// One core checkpoint of an object whose payload may vary in length (parts 1 and 4): the
/// header and `object.checkpoint()` saved into `*out` (resized).
template <class T>
void saveVariableCheckpoint(T& object, std::uint32_t what, std::uint64_t tag, core::Time time,
                            std::vector<std::uint8_t>* out) {
  core::CheckpointArchive sizer = core::CheckpointArchive::sizer();
  object.checkpoint(sizer);
  out->resize(core::kCheckpointHeaderBytes + sizer.bytes());
  core::CheckpointArchive saver = core::CheckpointArchive::saver(
      out->data() + core::kCheckpointHeaderBytes, out->size() - core::kCheckpointHeaderBytes);
  object.checkpoint(saver);
  core::checkpointWriteHeader(out->data(), what, tag, saver.bytes(), time);
}
/// Loads such a checkpoint into `object`: the header checked (magic, version, hash, `what`,
/// `tag`; 0: any), then loaded; the whole payload must be read. kOk or why not.
template <class T>
core::CheckpointStatus loadVariableCheckpoint(T& object, std::uint32_t what, std::uint64_t tag,
                                              const std::vector<std::uint8_t>& bytes) {
  core::CheckpointInfo info;
  const core::CheckpointStatus s = core::checkpointInfo(bytes.data(), bytes.size(), &info);
  if (s != core::CheckpointStatus::kOk) return s;
  if (info.what != what) return core::CheckpointStatus::kOtherObject;
  if (tag != 0 && info.config_tag != tag) return core::CheckpointStatus::kOtherConfig;
  core::CheckpointArchive load = core::CheckpointArchive::reader(
      core::CheckpointArchive::Mode::kLoad, bytes.data() + core::kCheckpointHeaderBytes,
      static_cast<std::size_t>(info.payload_bytes));
  object.checkpoint(load);
  return load.ok() && load.bytes() == info.payload_bytes ? core::CheckpointStatus::kOk
                                                         : core::CheckpointStatus::kCorrupt;
}

/// Writes `parts` one after another into `path` atomically (output_folder.h's way: a
/// temporary sibling, fsync, rename, fsync of the folder). False with `*error`.
bool writeCheckpointFile(const std::string& path,
                         const std::vector<const std::vector<std::uint8_t>*>& parts,
                         std::string* error);
/// Reads and splits a checkpoint file; part 1 is checked (header, hash) and loaded, parts 2
/// to 4 are split by their headers only (their owners check them). False with `*error`
/// naming the file and what is wrong (missing, not a checkpoint, truncated, corrupt).
bool readCheckpointFile(const std::string& path, MissionCheckpointFile* out, std::string* error);

}  // namespace trench_finder::mission
