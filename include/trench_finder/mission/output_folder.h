// Copyright 2026 trench_finder developers. Apache-2.0.
//
// A mission's output folder, written atomically: the outputs go into a hidden sibling staging
// folder (`.NAME.writing-PID` beside `NAME`), each file is flushed to disk (fsync), and only
// when every output was written is the staging folder renamed into place, replacing the
// previous run's folder. The folder `NAME` therefore always holds one complete run (the
// previous or the new one) or nothing: a crash, a kill or a full disk during the writes never
// leaves a truncated track.csv beside an older run's metrics.json.
//
// When some output could not be written (disk full, a figure that failed), the staging folder
// is kept as `NAME.incomplete` (replacing an older one) so that what was written is not lost,
// and the previous `NAME` stays untouched; the error says so.
//
// A folder is only ever replaced when it is absent, empty, or holds nothing but a mission's
// outputs (missionOutputFiles()) and sub-folders: a user's `--out .` or `--out ~/data` with
// files in it is refused, not deleted (checkReplaceable(), which the runners call before the
// mission runs). Sub-folders (the ROS behavior node's `behavior/` in the layout of
// scripts/run_ros_mission.sh) move into the new folder before the swap.
//
// A run killed during the writes (SIGKILL, power loss) leaves its `.NAME.writing-PID` (and,
// killed inside the swap, `.NAME.old-PID`) behind; the next begin() on `NAME` settles them
// for every PID no longer running: a staging folder whose swap had begun (its `.old-PID`
// exists and `NAME` is gone) was complete and is moved into place; otherwise `NAME` is put
// back from `.old-PID` if it is missing, and the leftovers are removed.
//
// POSIX (rename, fsync, kill(pid, 0)); setup-time code, no exceptions escape.
#pragma once

#include <string>
#include <vector>

namespace trench_finder::mission {

/// The file names a mission writes (mission_outputs.h).
[[nodiscard]] const std::vector<std::string>& missionOutputFiles();

/// True when `dir` is absent, an empty folder, or a folder holding only mission outputs;
/// else false with `*error` naming the first other entry.
[[nodiscard]] bool checkReplaceable(const std::string& dir, std::string* error);

class OutputFolder {
 public:
  /// Creates the staging folder beside `dir` (and `dir`'s parent folders). False with
  /// `*error` when `dir` is not replaceable or the staging folder cannot be made.
  bool begin(const std::string& dir, std::string* error);
  /// begin() for a run resumed from a checkpoint (mission_checkpoint.h): the killed run's
  /// staging folder `killed_staging` (a `.NAME.writing-PID` beside `dir` whose process is
  /// gone) becomes this run's, renamed to this process's staging name before the leftovers
  /// of killed runs are settled (which would remove it). False with `*error` when it is gone,
  /// is not a staging folder of `dir`, its process still runs, or `dir` is not replaceable.
  bool adopt(const std::string& dir, const std::string& killed_staging, std::string* error);
  /// Where the outputs are written until commit(): "<parent>/.<name>.writing-<pid>".
  [[nodiscard]] const std::string& staging() const { return staging_; }
  /// The output folder (absolute, normal), "" before begin().
  [[nodiscard]] const std::string& dir() const { return dir_; }
  /// Every output written: flushes the files to disk and renames the staging folder to the
  /// output folder (the previous one removed). False with `*error` (the staging folder is
  /// then kept as "<dir>.incomplete").
  bool commit(std::string* error);
  /// Some output failed: keeps the staging folder as "<dir>.incomplete" (replacing an older
  /// one); the output folder is left as it was. Returns that path.
  std::string abandon();
  /// Nothing to keep (the mission did not run): removes the staging folder.
  void discard();

 private:
  std::string dir_;
  std::string staging_;
};

}  // namespace trench_finder::mission
