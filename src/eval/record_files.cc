// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/eval/record_files.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "trench_finder/eval/batch_runner.h"
#include "trench_finder/mission/output_writers.h"

namespace trench_finder::eval {
namespace {

namespace fs = std::filesystem;

std::string pairsText(const std::vector<std::pair<std::string, std::string>>& pairs) {
  std::string s = "{";
  for (const auto& [k, v] : pairs) s += (s.size() > 1 ? ", " : "") + k + ": " + v;
  return s + "}";
}

// The pairs as a JSON object reads them back: a repeated key keeps its first place and takes
// its last value.
std::vector<std::pair<std::string, std::string>> asRead(
    const std::vector<std::pair<std::string, std::string>>& pairs) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [k, v] : pairs) {
    const auto at =
        std::find_if(out.begin(), out.end(), [&k = k](const auto& e) { return e.first == k; });
    if (at == out.end()) {
      out.emplace_back(k, v);
    } else {
      at->second = v;
    }
  }
  return out;
}

// write(2) until all of `text` is written. False with errno set.
bool writeAll(int fd, const std::string& text) {
  std::size_t at = 0;
  while (at < text.size()) {
    const ssize_t n = ::write(fd, text.data() + at, text.size() - at);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    at += static_cast<std::size_t>(n);
  }
  return true;
}

std::string errnoText(const std::string& what, const std::string& path) {
  return "cannot " + what + " " + path + ": " + std::strerror(errno);
}

}  // namespace

std::string recordMismatch(const SweepConfig& sweep, const SweepRun& run, const RunRecord& record) {
  RunOutcome outcome;
  outcome.run = run;
  const RunRecord want = runRecord(sweep, outcome);
  auto differs = [](const std::string& key, const std::string& have, const std::string& expected) {
    return key + " is " + have + ", this sweep's run has " + expected;
  };
  if (record.run_id != want.run_id) {
    return "run_index " + std::to_string(record.run_index) + " is run '" + want.run_id +
           "' in this sweep, not '" + record.run_id + "'";
  }
  if (record.sweep != want.sweep) return differs("sweep", record.sweep, want.sweep);
  if (record.world != want.world) return differs("world", record.world, want.world);
  if (record.mission_file != want.mission_file) {
    return differs("mission_file", record.mission_file, want.mission_file);
  }
  if (record.axes != want.axes) {
    return differs("axes", pairsText(record.axes), pairsText(want.axes));
  }
  if (asRead(record.overrides) != asRead(want.overrides)) {
    return differs("overrides", pairsText(asRead(record.overrides)),
                   pairsText(asRead(want.overrides)));
  }
  if (record.seed != want.seed) {
    return differs("seed", std::to_string(record.seed), std::to_string(want.seed));
  }
  if (record.start_index != want.start_index) {
    return differs("start_index", std::to_string(record.start_index),
                   std::to_string(want.start_index));
  }
  if (mission::jsonNumber(record.duration_s) != mission::jsonNumber(want.duration_s)) {
    return differs("duration_s", mission::jsonNumber(record.duration_s),
                   mission::jsonNumber(want.duration_s));
  }
  return "";
}

RecordScan scanRecords(const SweepConfig& sweep, const std::vector<SweepRun>& runs,
                       const std::string& text) {
  RecordScan scan;
  scan.records.resize(runs.size());
  scan.lines.resize(runs.size());
  std::unordered_map<std::int64_t, std::size_t> position;
  for (std::size_t i = 0; i < runs.size(); ++i) position[runs[i].run_index] = i;
  std::vector<std::size_t> kept_at_line(runs.size(), 0);
  std::size_t start = 0;
  std::size_t line_no = 0;
  while (start < text.size()) {
    ++line_no;
    std::size_t end = text.find('\n', start);
    const bool whole = end != std::string::npos;
    if (!whole) end = text.size();
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    auto drop = [&](const std::string& why) {
      ++scan.dropped;
      scan.clean = false;
      scan.drops.push_back("line " + std::to_string(line_no) + ": " + why);
    };
    mission::Json json;
    std::string why;
    if (line.empty()) {
      drop("empty");
      continue;
    }
    if (!mission::parseJson(line, &json, &why)) {
      drop(std::string(whole ? "not JSON (" : "cut short by a kill (") + why + ")");
      continue;
    }
    RunRecord record;
    if (!strictRunFromJson(json, &record, &why)) {
      drop("not a run record as the batch writes it: " + why);
      continue;
    }
    const auto at = position.find(record.run_index);
    if (at == position.end()) {
      drop("run_index " + std::to_string(record.run_index) + " is not a run of this " +
           (runs.size() == 0 ? std::string("sweep") : "sweep and shard"));
      continue;
    }
    const std::size_t p = at->second;
    if (std::string m = recordMismatch(sweep, runs[p], record); !m.empty()) {
      drop(m);
      continue;
    }
    if (scan.records[p]) {
      drop("a second record of run '" + record.run_id + "' (line " +
           std::to_string(kept_at_line[p]) + " kept)");
      continue;
    }
    if (p != static_cast<std::size_t>(scan.kept) || !whole) scan.clean = false;
    scan.records[p] = std::move(record);
    scan.lines[p] = line;
    kept_at_line[p] = line_no;
    ++scan.kept;
    scan.kept_end = std::max(scan.kept_end, p + 1);
  }
  while (scan.prefix < runs.size() && scan.records[scan.prefix]) ++scan.prefix;
  return scan;
}

bool readWholeFile(const std::string& path, std::string* out, bool* exists) {
  out->clear();
  std::error_code ec;
  *exists = fs::exists(path, ec);
  if (!*exists) return !ec;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  *out = s.str();
  return !in.bad();
}

bool replaceFile(const std::string& path, const std::string& content, std::string* error) {
  const std::string tmp = path + ".tmp";
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-vararg, hicpp-vararg): POSIX open
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    *error = errnoText("create", tmp);
    return false;
  }
  const bool written = writeAll(fd, content) && ::fsync(fd) == 0;
  if (!written) *error = errnoText("write", tmp);
  if (::close(fd) != 0 && written) {
    *error = errnoText("write", tmp);
    ::unlink(tmp.c_str());
    return false;
  }
  if (!written) {
    ::unlink(tmp.c_str());
    return false;
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    *error = errnoText("rename " + tmp + " to", path);
    ::unlink(tmp.c_str());
    return false;
  }
  std::string folder = fs::path(path).parent_path().string();
  if (folder.empty()) folder = ".";
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-vararg, hicpp-vararg): POSIX open
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);  // the rename on disk; a folder that cannot be synced keeps the file all the same
    ::close(dir);
  }
  return true;
}

AppendFile::~AppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

bool AppendFile::open(const std::string& path, std::string* error) {
  if (fd_ >= 0) ::close(fd_);
  path_ = path;
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-vararg, hicpp-vararg): POSIX open
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) {
    *error = errnoText("open", path);
    return false;
  }
  return true;
}

bool AppendFile::appendWhole(const std::string& lines, std::string* error) {
  if (fd_ < 0) {
    *error = "cannot write " + path_ + ": not open";
    return false;
  }
  if (lines.empty()) return true;
  if (!writeAll(fd_, lines) || ::fdatasync(fd_) != 0) {
    *error = errnoText("write", path_);
    return false;
  }
  return true;
}

}  // namespace trench_finder::eval
