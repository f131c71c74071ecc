// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The behavior node's checkpoint file (~checkpoint_path; README.md, "ROS nodes"):
// the BehaviorStack's checkpoint (core/checkpoint.h) on disk, so that a
// behavior node that died (and was respawned) resumes the mission with its
// maps instead of starting it again.
//
//  - writeCheckpointFile(): atomic: the bytes go to PATH.tmp-PID, which is
//    fsync'ed and renamed onto PATH, and the folder is fsync'ed; a reader sees
//    the old file or the new one, never a part of one.
//  - readCheckpointFile(): a regular file only, at most a given size.
//  - CheckpointFile: the node's use of both. At start, open() reads PATH into
//    the one buffer (allocated once, the stack's checkpointBytes()) and checks
//    its header: a file of another configuration (config tag), object, build
//    or map size, or not a checkpoint at all, is set aside as PATH.rejected
//    (never silently overwritten) and the node starts fresh; the temporary
//    files of writers that died mid-write are removed. At the first
//    tick, takePending() gives the checked checkpoint when that tick is not
//    earlier than the checkpoint's time (else the file is from another, later
//    run: set aside too). Then due()/write() every interval of tick time.
//
// ROS-free (the core, the config layer and POSIX), so test/ros/checkpoint_file_test.cc
// tests it without a master. Setup allocates; write() does not (its paths are built at
// construction; only a failure's message allocates).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/config.h"
#include "trench_finder/core/time.h"

namespace trench_finder::ros1 {

/// The effective behavior configuration as canonical text: one "dotted.key: value" line per
/// key of the configuration schema (config::behaviorConfigSchema(), the values of `config`,
/// numbers written so that they read back exactly), in schema order. The same for the same
/// configuration whichever way it was given (a config file, a mission file and overrides,
/// ROS parameters).
[[nodiscard]] std::string behaviorConfigText(const core::TrenchFinderConfig& config);

/// The checkpoints' config tag: core::checkpointHash() of behaviorConfigText() (never 0,
/// which restoreCheckpoint() reads as "any configuration").
[[nodiscard]] std::uint64_t behaviorConfigTag(const core::TrenchFinderConfig& config);

enum class FileRead { kRead, kMissing, kFailed };

/// Reads the regular file `path` into `data` (at most `capacity` bytes); `*size` = its size.
/// kMissing when nothing is at `path`; kFailed with `*error` ("<path>: is a folder, not a
/// file", "<path>: 5000 bytes, more than the 4096 expected", "<path>: cannot read: ...")
/// otherwise.
[[nodiscard]] FileRead readCheckpointFile(const std::string& path, std::uint8_t* data,
                                          std::size_t capacity, std::size_t* size,
                                          std::string* error);

/// Writes `size` bytes to `tmp_path`, fsyncs it, renames it onto `path` and fsyncs the
/// folder of `path`. False with `*error` naming the path and the system's reason (the
/// temporary file is then removed; `path` is unchanged).
[[nodiscard]] bool writeCheckpointFile(const std::string& path, const std::string& tmp_path,
                                       const std::uint8_t* data, std::size_t size,
                                       std::string* error);

/// The node's checkpoint file; see the file comment.
class CheckpointFile {
 public:
  /// What open() found at the path.
  enum class Found {
    kNothing,   ///< no file: a fresh start
    kPending,   ///< a checkpoint of this configuration, restored at the first tick
    kRejected,  ///< not usable (message()): set aside as PATH.rejected, a fresh start
    kFailed,    ///< cannot be read or set aside (message()): a fresh start
  };

  /// `bytes`: the stack's checkpointBytes(); `config_tag`: behaviorConfigTag(). The buffer
  /// is allocated here, once.
  CheckpointFile(std::string path, double interval_s, std::uint64_t config_tag, std::size_t bytes);

  /// At start: reads and checks the file at path(). message() says what was found.
  Found open();

  /// At the first tick (`now`): the checkpoint found by open() (kPending), or null. Null
  /// also when `now` is earlier than the checkpoint's time: the file is then set aside
  /// (message(), a warning). Either way the pending checkpoint is gone afterwards.
  [[nodiscard]] const std::uint8_t* takePending(core::Time now, std::size_t* size);
  /// A checkpoint waits for the first tick (open() found kPending, takePending() not yet called).
  [[nodiscard]] bool hasPending() const noexcept { return pending_; }
  /// The restore of the pending checkpoint failed (`reason`): the file is set aside.
  void rejectPending(const std::string& reason);

  /// The header of the checkpoint open() found (valid after kPending).
  [[nodiscard]] const core::CheckpointInfo& info() const noexcept { return info_; }
  /// The last thing worth a log line (what open() found, why a file was set aside).
  [[nodiscard]] const std::string& message() const noexcept { return message_; }

  /// Starts the interval (the first tick, or the time a checkpoint was restored from).
  void startInterval(core::Time t) noexcept;
  /// True when a checkpoint is due at tick time `now` (an interval since the last one).
  [[nodiscard]] bool due(core::Time now) const noexcept;
  /// The buffer to save into (capacity()) before write().
  [[nodiscard]] std::uint8_t* buffer() noexcept { return buffer_.data(); }
  [[nodiscard]] std::size_t capacity() const noexcept { return buffer_.size(); }
  /// Writes the first `size` bytes of buffer() (atomically) as the checkpoint of tick time
  /// `t`; a failure is counted and described in `*error`, the interval restarts either way.
  bool write(std::size_t size, core::Time t, std::string* error);

  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  [[nodiscard]] const std::string& rejectedPath() const noexcept { return rejected_path_; }
  [[nodiscard]] std::uint64_t written() const noexcept { return written_; }
  [[nodiscard]] std::uint64_t failures() const noexcept { return failures_; }
  /// The temporary files of dead writers (PATH.tmp-PID, PID not running) open() removed.
  [[nodiscard]] int staleTemporaries() const noexcept { return stale_temporaries_; }

 private:
  void setAside(const std::string& why);
  int removeStaleTemporaries();

  std::string path_;
  std::string tmp_path_;
  std::string rejected_path_;
  std::string folder_;
  core::Duration interval_;
  std::uint64_t config_tag_;
  std::vector<std::uint8_t> buffer_;
  bool pending_ = false;
  std::size_t pending_size_ = 0;
  core::CheckpointInfo info_;
  std::string message_;
  bool has_last_ = false;
  core::Time last_;
  std::uint64_t written_ = 0;
  std::uint64_t failures_ = 0;
  int stale_temporaries_ = 0;
};

}  // namespace trench_finder::ros1
