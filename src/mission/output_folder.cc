// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/output_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <system_error>

namespace trench_finder::mission {
namespace {

namespace fs = std::filesystem;

// Flushes `path` (a file or a folder) to disk; false when it cannot be opened or flushed.
bool syncPath(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  return ::close(fd) == 0 && ok;
}

fs::path parentOf(const fs::path& dir) {
  const fs::path parent = dir.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

// `dir` absolute, without "." and ".." and trailing separators ("out/m/" -> "/cwd/out/m").
fs::path normalized(const std::string& dir) {
  std::error_code ec;
  fs::path p = fs::absolute(fs::path(dir), ec).lexically_normal();
  if (ec) p = fs::path(dir).lexically_normal();
  while (p.has_parent_path() && p.filename().empty() && p != p.root_path()) p = p.parent_path();
  return p;
}

// True when no process `pid` runs (kill(pid, 0) fails with ESRCH).
bool processGone(long pid) {
  return pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

// The PID of a sibling `.NAME.<kind>-PID` of `name`, or -1.
long siblingPid(const std::string& entry, const std::string& name, const std::string& kind) {
  const std::string prefix = "." + name + "." + kind + "-";
  if (entry.rfind(prefix, 0) != 0) return -1;
  const std::string digits = entry.substr(prefix.size());
  if (digits.empty() || digits.size() > 18 ||
      digits.find_first_not_of("0123456789") != std::string::npos) {
    return -1;
  }
  return std::stol(digits);
}

// Settles what runs killed during their writes left beside `path` (output_folder.h).
void settleKilledRuns(const fs::path& path) {
  const fs::path parent = parentOf(path);
  const std::string name = path.filename().string();
  std::vector<long> pids;
  std::error_code ec;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string entry = it->path().filename().string();
    for (const char* kind : {"writing", "old"}) {
      const long pid = siblingPid(entry, name, kind);
      if (pid > 0 && processGone(pid) && std::find(pids.begin(), pids.end(), pid) == pids.end()) {
        pids.push_back(pid);
      }
    }
  }
  for (const long pid : pids) {
    const fs::path staging = parent / ("." + name + ".writing-" + std::to_string(pid));
    const fs::path old = parent / ("." + name + ".old-" + std::to_string(pid));
    std::error_code e;
    const bool has_old = fs::exists(old, e);
    if (!fs::exists(path, e)) {
      // Killed inside the swap: the staging folder was complete (commit() runs last).
      if (has_old && fs::exists(staging, e)) {
        fs::rename(staging, path, e);
      } else if (has_old) {
        fs::rename(old, path, e);
      }
    }
    e.clear();
    fs::remove_all(staging, e);
    e.clear();
    fs::remove_all(old, e);
  }
}

}  // namespace

const std::vector<std::string>& missionOutputFiles() {
  static const std::vector<std::string> names = {
      "track.csv",          "events.csv",       "feature_map.csv",
      "visitation_map.csv", "coverage_map.csv", "estimated_contour.geojson",
      "track.png",          "feature_map.png",  "visitation_map.png",
      "overlay_map.png",    "coverage_map.png", "estimated_contour.png",
      "metrics.json",       "report.md"};
  return names;
}

bool checkReplaceable(const std::string& dir, std::string* error) {
  std::error_code ec;
  const fs::path path = normalized(dir);
  const fs::file_status st = fs::symlink_status(path, ec);
  if (ec || !fs::exists(st)) return true;  // absent (or not visible: creating it will tell)
  if (!fs::is_directory(st)) {
    *error = "output folder " + dir + " exists and is not a folder";
    return false;
  }
  const std::vector<std::string>& ours = missionOutputFiles();
  for (fs::directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const fs::file_status entry = it->symlink_status(ec);
    const bool output = std::find(ours.begin(), ours.end(), name) != ours.end();
    if (fs::is_directory(entry) && !output) continue;  // carried over (e.g. behavior/)
    if (!output || !fs::is_regular_file(entry)) {
      *error = "output folder " + dir + " holds '" + name +
               "', which is not a mission output: a run's folder is replaced as a whole "
               "(its sub-folders carried over), so it must be new, empty or an earlier run's "
               "(choose another output folder)";
      return false;
    }
  }
  if (ec) {
    *error = "cannot list output folder " + dir + ": " + ec.message();
    return false;
  }
  return true;
}

bool OutputFolder::begin(const std::string& dir, std::string* error) {
  const fs::path path = normalized(dir);
  settleKilledRuns(path);
  if (!checkReplaceable(dir, error)) return false;
  dir_ = path.string();
  const fs::path staging =
      parentOf(path) / ("." + path.filename().string() + ".writing-" + std::to_string(::getpid()));
  staging_ = staging.string();
  std::error_code ec;
  fs::remove_all(staging, ec);  // a staging folder of a killed run with this pid
  fs::create_directories(staging, ec);
  if (ec) {
    *error = "cannot create output folder " + staging_ + ": " + ec.message();
    return false;
  }
  return true;
}

bool OutputFolder::adopt(const std::string& dir, const std::string& killed_staging,
                         std::string* error) {
  const fs::path path = normalized(dir);
  const fs::path killed = normalized(killed_staging);
  const std::string name = path.filename().string();
  const long pid = siblingPid(killed.filename().string(), name, "writing");
  if (pid <= 0 || killed.parent_path() != parentOf(path)) {
    *error = killed_staging + " is not a staging folder of the output folder " + dir;
    return false;
  }
  const long self = static_cast<long>(::getpid());
  if (pid != self && !processGone(pid)) {
    *error = "the run that writes " + killed_staging + " (PID " + std::to_string(pid) +
             ") is still running";
    return false;
  }
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(killed, ec))) {
    *error = "the killed run's staging folder " + killed_staging +
             " is gone: the files it streamed are needed to resume (run the mission anew)";
    return false;
  }
  const fs::path staging = parentOf(path) / ("." + name + ".writing-" + std::to_string(self));
  if (staging != killed) {
    fs::remove_all(staging, ec);  // a staging folder of a killed run with this pid
    ec.clear();
    fs::rename(killed, staging, ec);
    if (ec) {
      *error = "cannot rename " + killed_staging + " to " + staging.string() + ": " + ec.message();
      return false;
    }
  }
  settleKilledRuns(path);
  if (!checkReplaceable(dir, error)) return false;
  dir_ = path.string();
  staging_ = staging.string();
  return true;
}

bool OutputFolder::commit(std::string* error) {
  std::error_code ec;
  bool synced = true;
  for (fs::directory_iterator it(staging_, ec), end; !ec && it != end; it.increment(ec)) {
    synced = syncPath(it->path()) && synced;
  }
  synced = !ec && syncPath(staging_) && synced;
  if (!synced) {
    *error = "cannot flush the outputs in " + staging_ + " to disk; kept as " + abandon();
    return false;
  }
  std::string why;
  if (!checkReplaceable(dir_, &why)) {  // something else appeared there meanwhile
    *error = why + "; the outputs are kept in " + abandon();
    return false;
  }
  const fs::path path(dir_);
  const fs::path old =
      parentOf(path) / ("." + path.filename().string() + ".old-" + std::to_string(::getpid()));
  fs::remove_all(old, ec);
  ec.clear();
  const bool had_old = fs::exists(path, ec);
  if (had_old) {
    // Sub-folders (not outputs of a mission: e.g. the ROS behavior node's behavior/) move into
    // the new folder first, so that the swap keeps them.
    std::vector<fs::path> carried;
    for (fs::directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec)) {
      std::error_code kind;
      if (it->symlink_status(kind).type() == fs::file_type::directory) {
        carried.push_back(it->path());
      }
    }
    for (const fs::path& sub : carried) {
      if (!ec) fs::rename(sub, fs::path(staging_) / sub.filename(), ec);
    }
    if (!ec) fs::rename(path, old, ec);
  }
  if (!ec) fs::rename(staging_, path, ec);
  if (ec) {
    if (had_old && !fs::exists(path)) {
      std::error_code back;
      fs::rename(old, path, back);  // put the previous run back
    }
    *error =
        "cannot move the outputs into " + dir_ + ": " + ec.message() + "; kept as " + abandon();
    return false;
  }
  (void)syncPath(parentOf(path));
  fs::remove_all(old, ec);
  return true;
}

void OutputFolder::discard() {
  if (staging_.empty()) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
  staging_.clear();
}

std::string OutputFolder::abandon() {
  const std::string kept = dir_ + ".incomplete";
  std::error_code ec;
  fs::remove_all(kept, ec);
  ec.clear();
  fs::rename(staging_, kept, ec);
  return ec ? staging_ : kept;
}

}  // namespace trench_finder::mission
