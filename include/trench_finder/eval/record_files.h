// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The batch's record files on disk: reading a run record file back for --resume (each line
// parsed in full and checked against the record schema and the run it claims to be), and
// writing the files so that a kill leaves at most one partial last line (appendWhole: one
// write(2) and fdatasync a batch of whole lines; replaceFile: a temporary file, fsync,
// rename, fsync of the folder).
//
// Not real-time code: everything here allocates and does I/O.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "trench_finder/eval/run_table.h"
#include "trench_finder/eval/sweep_config.h"

namespace trench_finder::eval {

/// What --resume found in a run record file, by position in the shard's run list.
struct RecordScan {
  std::vector<std::optional<RunRecord>> records;  ///< the kept record of each position
  std::vector<std::string> lines;                 ///< its line as written (no newline)
  int kept = 0;
  int dropped = 0;
  std::vector<std::string> drops;  ///< "line 3: why", one per dropped line
  std::size_t prefix = 0;          ///< positions [0, prefix) are all kept
  std::size_t kept_end = 0;        ///< 1 + the last kept position (0: none kept)
  bool clean = true;               ///< the file is exactly the kept records, in order, whole
};

/// Empty when `record` is the run `run` of `sweep` (run id, sweep, world, mission file, axes,
/// overrides, seed, start index, duration), else what differs.
[[nodiscard]] std::string recordMismatch(const SweepConfig& sweep, const SweepRun& run,
                                         const RunRecord& record);

/// Reads `text` (a run record file) against `runs` (the shard's run list). A line is kept when
/// it parses in full (strictRunFromJson) and is, by recordMismatch, the run of the shard
/// with its run_index, and no earlier line was; every other line is dropped with the reason.
[[nodiscard]] RecordScan scanRecords(const SweepConfig& sweep, const std::vector<SweepRun>& runs,
                                     const std::string& text);

/// The whole file. False when it cannot be read; `*exists` false when it is not there.
[[nodiscard]] bool readWholeFile(const std::string& path, std::string* out, bool* exists);

/// Replaces `path` by a file holding `content`, atomically: <path>.tmp written, fsynced and
/// renamed over it, then the folder fsynced. False with `*error` (nothing replaced).
[[nodiscard]] bool replaceFile(const std::string& path, const std::string& content,
                               std::string* error);

/// A file opened for appending whole lines.
class AppendFile {
 public:
  AppendFile() = default;
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;

  /// Opens an existing file for appending. False with `*error`.
  [[nodiscard]] bool open(const std::string& path, std::string* error);
  /// Appends `lines` (whole lines, each ending in '\n') with one write(2) (repeated only
  /// when the kernel writes part of it), then fdatasync. False with `*error` (e.g. disk full).
  [[nodiscard]] bool appendWhole(const std::string& lines, std::string* error);
  [[nodiscard]] bool isOpen() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
  std::string path_;
};

}  // namespace trench_finder::eval
