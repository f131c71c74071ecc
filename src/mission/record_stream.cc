// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/record_stream.h"

#include <cerrno>
#include <cstring>
#include <tuple>
#include <utility>

#include "trench_finder/mission/output_writers.h"

namespace trench_finder::mission {
namespace {

constexpr std::size_t kStreamBufferBytes = 1 << 16;

std::string failure(const std::string& path, int e) {
  return "cannot write '" + path +
         "': " + (e != 0 ? std::string(std::strerror(e)) : std::string("write failed"));
}

}  // namespace

RecordStream::~RecordStream() {
  std::string ignored;
  (void)close(&ignored);
}

bool RecordStream::open(const std::string& dir, std::string* error) {
  std::string ignored;
  (void)close(&ignored);
  error_.clear();
  track_path_ = dir + "/track.csv";
  events_path_ = dir + "/events.csv";
  for (auto [file, path, header] : {std::make_tuple(&track_, &track_path_, kTrackCsvHeader),
                                    std::make_tuple(&events_, &events_path_, kEventsCsvHeader)}) {
    errno = 0;
    *file = std::fopen(path->c_str(), "wb");
    if (*file == nullptr) {
      *error = failure(*path, errno);
      (void)close(&ignored);
      return false;
    }
    (void)std::setvbuf(*file, nullptr, _IOFBF, kStreamBufferBytes);
    row_ = header;
    write(*file, *path);
  }
  if (!error_.empty()) {
    *error = error_;
    (void)close(&ignored);
    return false;
  }
  return true;
}

void RecordStream::write(std::FILE* f, const std::string& path) {
  if (f == nullptr || !error_.empty()) return;
  errno = 0;
  if (std::fwrite(row_.data(), 1, row_.size(), f) != row_.size()) error_ = failure(path, errno);
}

void RecordStream::track(const TrackSample& sample) {
  row_.clear();
  appendTrackRow(sample, &row_);
  write(track_, track_path_);
}

void RecordStream::event(const MissionEvent& event) {
  row_.clear();
  appendEventRow(event, &row_);
  write(events_, events_path_);
}

bool RecordStream::close(std::string* error) {
  for (auto [file, path] :
       {std::make_pair(&track_, &track_path_), std::make_pair(&events_, &events_path_)}) {
    if (*file == nullptr) continue;
    errno = 0;
    const bool flushed = std::fflush(*file) == 0 && std::ferror(*file) == 0;
    const int e = errno;
    const bool closed = std::fclose(*file) == 0;
    *file = nullptr;
    if ((!flushed || !closed) && error_.empty()) error_ = failure(*path, e != 0 ? e : errno);
  }
  if (error_.empty()) return true;
  *error = error_;
  return false;
}

}  // namespace trench_finder::mission
