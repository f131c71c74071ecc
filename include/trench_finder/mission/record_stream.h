// Copyright 2026 trench_finder developers. Apache-2.0.
//
// track.csv and events.csv written row by row while the mission runs (into the output
// folder's staging folder, output_folder.h), so that a mission's memory does not grow with
// its length: the recorder keeps only a bounded sample of the track for the figures
// (mission_recorder.h). Rows go through a buffered stdio stream; the first write error (a
// full disk) is kept, stops further writes and is reported by close().
//
// Rows as output_writers.h writes them (appendTrackRow, appendEventRow): a streamed file is
// byte for byte the one writeTrackCsv() / writeEventsCsv() write from the whole record.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

#include "trench_finder/mission/mission_record.h"

namespace trench_finder::mission {

class RecordStream {
 public:
  RecordStream() = default;
  RecordStream(const RecordStream&) = delete;
  RecordStream& operator=(const RecordStream&) = delete;
  ~RecordStream();

  /// Creates `dir`/track.csv and `dir`/events.csv with their headers. False with `*error`
  /// naming the file.
  bool open(const std::string& dir, std::string* error);
  [[nodiscard]] bool isOpen() const { return track_ != nullptr; }
  /// Resumes the files of a killed run in `dir` (mission_checkpoint.h): each cut back to the
  /// size it had at the checkpoint (`track_bytes`, `events_bytes`), then appended to. False
  /// with `*error` naming the file when one is missing or shorter than that.
  bool reopen(const std::string& dir, std::uint64_t track_bytes, std::uint64_t events_bytes,
              std::string* error);
  /// Flushes both files to disk (fflush, fsync) and gives their sizes: the rows so far, for a
  /// checkpoint. False with `*error` after a write error (then or earlier).
  bool sync(std::uint64_t* track_bytes, std::uint64_t* events_bytes, std::string* error);

  void track(const TrackSample& sample);
  void event(const MissionEvent& event);

  /// Flushes and closes both files. False with `*error` (the first failure: "cannot write
  /// 'PATH': REASON") when some row could not be written.
  bool close(std::string* error);

 private:
  void write(std::FILE* f, const std::string& path);

  std::FILE* track_ = nullptr;
  std::FILE* events_ = nullptr;
  std::string track_path_;
  std::string events_path_;
  std::string row_;    ///< reused: no allocation per row once grown
  std::string error_;  ///< the first failure
};

}  // namespace trench_finder::mission
