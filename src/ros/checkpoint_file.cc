// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/ros/checkpoint_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <utility>

#include "trench_finder/config/config_yaml.h"

namespace trench_finder::ros1 {
namespace {

namespace schema = config::schema;

std::string exactNumber(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// The values of the schema's custom keys (read by their own readers, so the schema has no
// text of their current value).
std::string customValue(const std::string& dotted, const core::TrenchFinderConfig& c) {
  if (dotted == "mission.search_origin") {
    if (!c.mission.has_search_origin) return "auto";
    return "{x: " + exactNumber(c.mission.search_origin_m.x()) +
           ", y: " + exactNumber(c.mission.search_origin_m.y()) + "}";
  }
  if (dotted == "planner.lookup.ranks") {
    std::string s = "[";
    for (std::size_t i = 0; i < c.planner.lookup.ranks.size(); ++i) {
      if (i > 0) s += ", ";
      s += std::to_string(c.planner.lookup.ranks[i]);
    }
    return s + "]";
  }
  return "<unhandled custom key>";  // checkpoint_file_test fails on it
}

void appendKeys(const schema::Key& section, const std::string& prefix,
                const core::TrenchFinderConfig& c, std::string* out) {
  for (const schema::Key& k : section.children()) {
    const std::string dotted = prefix.empty() ? k.name() : prefix + "." + k.name();
    switch (k.kind()) {
      case schema::Kind::kMap:
        appendKeys(k, dotted, c, out);
        break;
      case schema::Kind::kCustom:
        *out += dotted + ": " + customValue(dotted, c) + "\n";
        break;
      default:
        *out += dotted + ": " + k.defaultText() + "\n";
        break;
    }
  }
}

std::string systemError(int err) {
  char buf[256];
  // GNU strerror_r: returns the message (in buf or a static string).
  return strerror_r(err, buf, sizeof buf);
}

std::string folderOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

bool writeAll(int fd, const std::uint8_t* data, std::size_t size) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

bool writeAtomic(const std::string& path, const std::string& tmp_path, const std::string& folder,
                 const std::uint8_t* data, std::size_t size, std::string* error) {
  const int fd = ::open(tmp_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    *error = tmp_path + ": cannot create: " + systemError(errno);
    return false;
  }
  const char* step = nullptr;
  int err = 0;
  if (!writeAll(fd, data, size)) {
    step = "cannot write";
    err = errno;
  } else if (::fsync(fd) != 0) {
    step = "cannot fsync";
    err = errno;
  }
  if (::close(fd) != 0 && step == nullptr) {
    step = "cannot close";
    err = errno;
  }
  if (step != nullptr) {
    *error = tmp_path + ": " + step + ": " + systemError(err);
    ::unlink(tmp_path.c_str());
    return false;
  }
  if (::rename(tmp_path.c_str(), path.c_str()) != 0) {
    *error = path + ": cannot rename " + tmp_path + " onto it: " + systemError(errno);
    ::unlink(tmp_path.c_str());
    return false;
  }
  // The rename is durable once the folder's entry is on disk.
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir < 0) {
    *error = folder + ": cannot open the folder to fsync it: " + systemError(errno);
    return false;
  }
  const bool synced = ::fsync(dir) == 0;
  const int dir_err = errno;
  ::close(dir);
  if (!synced) {
    *error = folder + ": cannot fsync the folder: " + systemError(dir_err);
    return false;
  }
  return true;
}

}  // namespace

std::string behaviorConfigText(const core::TrenchFinderConfig& config) {
  core::TrenchFinderConfig copy = config;  // the schema binds (and would write) its values
  const schema::Key keys = config::behaviorConfigSchema(&copy);
  std::string text;
  appendKeys(keys, "", config, &text);
  return text;
}

std::uint64_t behaviorConfigTag(const core::TrenchFinderConfig& config) {
  const std::string text = behaviorConfigText(config);
  const std::uint64_t h =
      core::checkpointHash(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  return h != 0 ? h : 1;
}

FileRead readCheckpointFile(const std::string& path, std::uint8_t* data, std::size_t capacity,
                            std::size_t* size, std::string* error) {
  *size = 0;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return FileRead::kMissing;
    *error = path + ": cannot read: " + systemError(errno);
    return FileRead::kFailed;
  }
  if (S_ISDIR(st.st_mode)) {
    *error = path + ": is a folder, not a file";
    return FileRead::kFailed;
  }
  if (!S_ISREG(st.st_mode)) {
    *error = path + ": not a regular file";
    return FileRead::kFailed;
  }
  // O_NONBLOCK: should the path have become a FIFO since stat(), open() does not wait.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    *error = path + ": cannot open: " + systemError(errno);
    return FileRead::kFailed;
  }
  FileRead result = FileRead::kRead;
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    *error = path + ": not a regular file";
    result = FileRead::kFailed;
  } else if (static_cast<std::uint64_t>(st.st_size) > capacity) {
    *error = path + ": " + std::to_string(st.st_size) + " bytes, more than the " +
             std::to_string(capacity) +
             " of a checkpoint of this configuration (another map size or build?)";
    result = FileRead::kFailed;
  } else {
    std::size_t done = 0;
    while (done < capacity) {
      const ssize_t n = ::read(fd, data + done, capacity - done);
      if (n < 0) {
        if (errno == EINTR) continue;
        *error = path + ": cannot read: " + systemError(errno);
        result = FileRead::kFailed;
        break;
      }
      if (n == 0) break;
      done += static_cast<std::size_t>(n);
    }
    *size = done;
  }
  ::close(fd);
  return result;
}

bool writeCheckpointFile(const std::string& path, const std::string& tmp_path,
                         const std::uint8_t* data, std::size_t size, std::string* error) {
  return writeAtomic(path, tmp_path, folderOf(path), data, size, error);
}

CheckpointFile::CheckpointFile(std::string path, double interval_s, std::uint64_t config_tag,
                               std::size_t bytes)
    : path_(std::move(path)),
      tmp_path_(path_ + ".tmp-" + std::to_string(::getpid())),
      rejected_path_(path_ + ".rejected"),
      folder_(folderOf(path_)),
      interval_(core::Duration::fromSeconds(interval_s)),
      config_tag_(config_tag),
      buffer_(bytes) {}

int CheckpointFile::removeStaleTemporaries() {
  // PATH.tmp-PID of a process that is gone: a writer killed between its write and rename.
  const std::string prefix = std::filesystem::path(tmp_path_).filename().string();
  const std::string stem = prefix.substr(0, prefix.rfind('-') + 1);  // "NAME.tmp-"
  int removed = 0;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(folder_, ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() <= stem.size() || name.compare(0, stem.size(), stem) != 0) continue;
    const std::string digits = name.substr(stem.size());
    if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) continue;
    const long pid = std::stol(digits);
    if (pid <= 0 || (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)) {
      std::error_code rm;
      if (std::filesystem::remove(e.path(), rm)) ++removed;
    }
  }
  return removed;
}

CheckpointFile::Found CheckpointFile::open() {
  pending_ = false;
  std::size_t size = 0;
  std::string error;
  std::error_code ec;
  if (!std::filesystem::is_directory(folder_, ec)) {
    std::filesystem::create_directories(folder_, ec);
    if (ec) {
      message_ = folder_ + ": cannot create the checkpoint folder: " + ec.message() +
                 " (a fresh start; checkpoints to it will fail)";
      return Found::kFailed;
    }
  }
  stale_temporaries_ = removeStaleTemporaries();
  const FileRead r = readCheckpointFile(path_, buffer_.data(), buffer_.size(), &size, &error);
  if (r == FileRead::kMissing) {
    message_ = path_ + ": no checkpoint yet (a fresh start)";
    return Found::kNothing;
  }
  if (r == FileRead::kFailed) {
    struct stat st {};
    if (::stat(path_.c_str(), &st) == 0 && S_ISREG(st.st_mode)) {
      setAside(error);  // too large: not a checkpoint of this configuration
      return Found::kRejected;
    }
    message_ = error + " (a fresh start; checkpoints to it will fail)";
    return Found::kFailed;
  }
  const std::size_t payload = buffer_.size() - core::kCheckpointHeaderBytes;
  const core::CheckpointStatus s = core::checkpointCheck(
      buffer_.data(), size, core::kCheckpointWhatBehaviorStack, config_tag_, payload, &info_);
  if (s != core::CheckpointStatus::kOk) {
    std::string why = core::toString(s);
    if (s == core::CheckpointStatus::kOtherConfig) {
      char tags[80];
      std::snprintf(tags, sizeof tags, " (its config tag %016llx, this node's %016llx)",
                    static_cast<unsigned long long>(info_.config_tag),
                    static_cast<unsigned long long>(config_tag_));
      why += tags;
    }
    setAside(why);
    return Found::kRejected;
  }
  pending_ = true;
  pending_size_ = size;
  char text[160];
  std::snprintf(text, sizeof text,
                ": a checkpoint of t = %.3f s (%zu bytes), restored at the "
                "first tick",
                info_.time.seconds(), size);
  message_ = path_ + text;
  return Found::kPending;
}

const std::uint8_t* CheckpointFile::takePending(core::Time now, std::size_t* size) {
  *size = 0;
  if (!pending_) return nullptr;
  pending_ = false;
  if (now < info_.time) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "its time (t = %.3f s) is later than this run's first tick (t = %.3f s): "
                  "a checkpoint of another run",
                  info_.time.seconds(), now.seconds());
    setAside(text);
    return nullptr;
  }
  *size = pending_size_;
  return buffer_.data();
}

void CheckpointFile::rejectPending(const std::string& reason) { setAside(reason); }

void CheckpointFile::setAside(const std::string& why) {
  pending_ = false;
  if (::rename(path_.c_str(), rejected_path_.c_str()) == 0) {
    message_ = path_ + ": not resumed: " + why + "; the file is kept as " + rejected_path_ +
               " and the mission starts fresh";
  } else {
    message_ = path_ + ": not resumed: " + why + "; it could not be moved to " + rejected_path_ +
               " (" + systemError(errno) + ") and will be overwritten by this run's checkpoints";
  }
}

void CheckpointFile::startInterval(core::Time t) noexcept {
  has_last_ = true;
  last_ = t;
}

bool CheckpointFile::due(core::Time now) const noexcept {
  return has_last_ && now - last_ >= interval_;
}

bool CheckpointFile::write(std::size_t size, core::Time t, std::string* error) {
  startInterval(t);
  if (size == 0 || size > buffer_.size()) {
    *error = path_ + ": the stack's checkpoint did not fit its buffer (" +
             std::to_string(buffer_.size()) + " bytes)";
    ++failures_;
    return false;
  }
  if (!writeAtomic(path_, tmp_path_, folder_, buffer_.data(), size, error)) {
    ++failures_;
    return false;
  }
  ++written_;
  return true;
}

}  // namespace trench_finder::ros1
