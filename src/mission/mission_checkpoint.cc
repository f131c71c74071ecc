// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/mission_checkpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>

#include "trench_finder/config/input_file.h"
#include "trench_finder/mission/provenance.h"

namespace trench_finder::mission {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kParts = 4;
constexpr const char* kPartNames[kParts] = {"the run's record", "the behavior stack",
                                            "the simulator", "the recorder"};

std::string errnoText(int e) { return e != 0 ? std::strerror(e) : "unknown error"; }

// Writes all of `n` bytes; false on an error (errno set).
bool writeAll(int fd, const std::uint8_t* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

// The fingerprint's lines by their key ("build", "seed", "input ROLE", "set").
struct FingerprintLines {
  std::map<std::string, std::string> single;  // build, seed, input ROLE -> rest
  std::vector<std::string> sets;
};

FingerprintLines splitFingerprint(const std::string& text) {
  FingerprintLines f;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("set ", 0) == 0) {
      f.sets.push_back(line.substr(4));
    } else if (line.rfind("input ", 0) == 0) {
      const auto tab = line.find('\t');
      f.single[line.substr(0, tab)] = tab == std::string::npos ? "" : line.substr(tab + 1);
    } else {
      const auto sp = line.find(' ');
      f.single[line.substr(0, sp)] = sp == std::string::npos ? "" : line.substr(sp + 1);
    }
  }
  return f;
}

std::string joined(const std::vector<std::string>& v) {
  if (v.empty()) return "none";
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "--set " : " --set ") + x;
  return s;
}

// "PATH\tSHA" -> a description of the change of one input.
std::string inputChange(const std::string& role, const std::string& then, const std::string& now) {
  const auto split = [](const std::string& v) {
    const auto tab = v.find('\t');
    return std::make_pair(v.substr(0, tab), tab == std::string::npos ? "" : v.substr(tab + 1));
  };
  const auto [then_path, then_sha] = split(then);
  const auto [now_path, now_sha] = split(now);
  if (then.empty()) return "a " + role + " file " + now_path + " is read now, none then";
  if (now.empty()) return "the " + role + " file " + then_path + " is not read now";
  if (then_path != now_path) {
    return "the " + role + " file is " + now_path + " now, " + then_path + " then";
  }
  return "the " + role + " file " + now_path + " changed (sha256 " +
         (then_sha.empty() ? "unreadable" : then_sha.substr(0, 12)) + "... then, " +
         (now_sha.empty() ? "unreadable" : now_sha.substr(0, 12)) + "... now)";
}

}  // namespace

std::string checkpointPathFor(const std::string& out_dir) {
  std::string d = out_dir;
  while (d.size() > 1 && d.back() == '/') d.pop_back();
  return d + ".checkpoint";
}

std::string runFingerprint(const MissionSpec& config,
                           const std::vector<std::pair<std::string, std::string>>& overrides) {
  std::string f = std::string("build ") + buildVersion() + "\n";
  f += "seed " + std::to_string(config.seed) + "\n";
  for (const InputFile& in : config.inputs) {
    f += "input " + in.role + "\t" + in.path + "\t" + in.sha256 + "\n";
  }
  for (const auto& [key, value] : overrides) f += "set " + key + "=" + value + "\n";
  return f;
}

std::string fingerprintChange(const std::string& saved, const std::string& now) {
  if (saved == now) return "";
  const FingerprintLines a = splitFingerprint(saved);
  const FingerprintLines b = splitFingerprint(now);
  std::vector<std::string> changes;
  std::map<std::string, std::string> keys = a.single;
  keys.insert(b.single.begin(), b.single.end());
  for (const auto& entry : keys) {
    const std::string& key = entry.first;
    const auto ia = a.single.find(key);
    const auto ib = b.single.find(key);
    const std::string then = ia == a.single.end() ? "" : ia->second;
    const std::string now_value = ib == b.single.end() ? "" : ib->second;
    if (then == now_value) continue;
    if (key.rfind("input ", 0) == 0) {
      changes.push_back(inputChange(key.substr(6), then, now_value));
    } else {
      changes.push_back("the " + key + " changed (" + then + " then, " + now_value + " now)");
    }
  }
  if (a.sets != b.sets) {
    changes.push_back("the overrides changed (" + joined(a.sets) + " then, " + joined(b.sets) +
                      " now)");
  }
  if (changes.empty()) return "the inputs changed";
  std::string s;
  for (const std::string& c : changes) s += (s.empty() ? "" : "; ") + c;
  return s;
}

std::uint64_t fingerprintTag(const std::string& fingerprint) {
  const std::uint64_t h = core::checkpointHash(
      reinterpret_cast<const std::uint8_t*>(fingerprint.data()), fingerprint.size());
  return h == 0 ? 1 : h;  // 0 means "any" to the core
}

void checkpointString(core::CheckpointArchive& a, std::string& s) {
  checkpointSequence(a, s, [](core::CheckpointArchive& ar, char& c) { ar.raw(&c, 1); });
}

void RunCheckpoint::checkpoint(core::CheckpointArchive& a) {
  checkpointString(a, fingerprint);
  checkpointString(a, out_dir);
  checkpointString(a, staging);
  a.field(pid);
  a.field(track_bytes);
  a.field(events_bytes);
  a.field(time_s);
  checkpointSequence(a, loop);
}

bool writeCheckpointFile(const std::string& path,
                         const std::vector<const std::vector<std::uint8_t>*>& parts,
                         std::string* error) {
  const fs::path target(path);
  const fs::path temp = target.parent_path() /
                        ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()));
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    *error = "cannot write checkpoint " + temp.string() + ": " + errnoText(errno);
    return false;
  }
  bool ok = true;
  for (const std::vector<std::uint8_t>* p : parts) ok = ok && writeAll(fd, p->data(), p->size());
  ok = ok && ::fsync(fd) == 0;
  const int e = errno;
  ok = ::close(fd) == 0 && ok;
  if (!ok) {
    *error = "cannot write checkpoint " + temp.string() + ": " + errnoText(e);
    (void)::unlink(temp.c_str());
    return false;
  }
  if (::rename(temp.c_str(), target.c_str()) != 0) {
    *error = "cannot rename checkpoint " + temp.string() + " to " + path + ": " + errnoText(errno);
    (void)::unlink(temp.c_str());
    return false;
  }
  const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  const int dir = ::open(parent.c_str(), O_RDONLY | O_CLOEXEC);
  if (dir >= 0) {
    (void)::fsync(dir);
    (void)::close(dir);
  }
  return true;
}

bool readCheckpointFile(const std::string& path, MissionCheckpointFile* out, std::string* error) {
  std::string text;
  std::string read_error;
  const auto fail = [&](const std::string& what) {
    *error = "checkpoint " + path + ": " + what;
    return false;
  };
  if (!config::readInputFile(path, &text, &read_error, std::size_t{1} << 31)) {
    return fail(read_error);
  }
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(text.data());
  std::vector<std::uint8_t>* targets[kParts] = {nullptr, &out->stack, &out->simulator,
                                                &out->recorder};
  std::vector<std::uint8_t> run_bytes;
  targets[0] = &run_bytes;
  std::size_t at = 0;
  for (std::size_t i = 0; i < kParts; ++i) {
    const std::size_t left = text.size() - at;
    core::CheckpointInfo info;
    const core::CheckpointStatus s = core::checkpointInfo(bytes + at, left, &info);
    // The part's own size comes from its header; a header that does not fit is the file's.
    if (s == core::CheckpointStatus::kNotACheckpoint ||
        s == core::CheckpointStatus::kOtherVersion) {
      return fail(std::string(kPartNames[i]) + ": " + core::toString(s));
    }
    if (left < core::kCheckpointHeaderBytes ||
        info.payload_bytes > left - core::kCheckpointHeaderBytes) {
      return fail(std::string(kPartNames[i]) + ": " +
                  core::toString(core::CheckpointStatus::kTooSmall));
    }
    const std::size_t n =
        core::kCheckpointHeaderBytes + static_cast<std::size_t>(info.payload_bytes);
    targets[i]->assign(bytes + at, bytes + at + n);
    at += n;
  }
  if (at != text.size()) {
    return fail(std::to_string(text.size() - at) +
                " bytes after its four parts: " + core::toString(core::CheckpointStatus::kCorrupt));
  }
  const core::CheckpointStatus s =
      loadVariableCheckpoint(out->run, kCheckpointWhatMissionRun, 0, run_bytes);
  if (s != core::CheckpointStatus::kOk) {
    return fail(std::string(kPartNames[0]) + ": " + core::toString(s));
  }
  out->path = path;
  return true;
}

}  // namespace trench_finder::mission
