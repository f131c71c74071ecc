// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/record_stream.h"

#include <sys/stat.h>
#include <unistd.h>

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

bool RecordStream::reopen(const std::string& dir, std::uint64_t track_bytes,
                          std::uint64_t events_bytes, std::string* error) {
  std::string ignored;
  (void)close(&ignored);
  error_.clear();
  track_path_ = dir + "/track.csv";
  events_path_ = dir + "/events.csv";
  for (auto [file, path, bytes] : {std::make_tuple(&track_, &track_path_, track_bytes),
                                   std::make_tuple(&events_, &events_path_, events_bytes)}) {
    errno = 0;
    *file = std::fopen(path->c_str(), "r+b");
    struct stat st {};
    if (*file == nullptr || ::fstat(::fileno(*file), &st) != 0) {
      *error = "cannot reopen '" + *path + "': " + std::strerror(errno != 0 ? errno : EIO);
      (void)close(&ignored);
      return false;
    }
    if (static_cast<std::uint64_t>(st.st_size) < bytes) {
      *error = "'" + *path + "' holds " + std::to_string(st.st_size) +
               " bytes, fewer than the checkpoint's " + std::to_string(bytes);
      (void)close(&ignored);
      return false;
    }
    if (::ftruncate(::fileno(*file), static_cast<off_t>(bytes)) != 0 ||
        std::fseek(*file, 0, SEEK_END) != 0) {
      *error = "cannot cut '" + *path + "' back to " + std::to_string(bytes) +
               " bytes: " + std::strerror(errno);
      (void)close(&ignored);
      return false;
    }
    (void)std::setvbuf(*file, nullptr, _IOFBF, kStreamBufferBytes);
  }
  return true;
}

bool RecordStream::sync(std::uint64_t* track_bytes, std::uint64_t* events_bytes,
                        std::string* error) {
  for (auto [file, path, bytes] : {std::make_tuple(track_, &track_path_, track_bytes),
                                   std::make_tuple(events_, &events_path_, events_bytes)}) {
    if (file == nullptr || !error_.empty()) break;
    errno = 0;
    const long at = std::fflush(file) == 0 ? std::ftell(file) : -1L;
    if (at < 0 || ::fsync(::fileno(file)) != 0) {
      error_ = failure(*path, errno);
      break;
    }
    *bytes = static_cast<std::uint64_t>(at);
  }
  if (error_.empty() && track_ != nullptr) return true;
  *error = error_.empty() ? std::string("the track and events files are not open") : error_;
  return false;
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
