// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/eval/output_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <utility>

namespace trench_finder::eval {
namespace {

// The pid the holder wrote into the lock file ("" when none yet).
std::string holderPid(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof(buf) - 1, 0);
  std::string pid(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid;
}

}  // namespace

OutputLock::~OutputLock() { release(); }

OutputLock::OutputLock(OutputLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

OutputLock& OutputLock::operator=(OutputLock&& other) noexcept {
  if (this != &other) {
    release();
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

void OutputLock::release() {
  if (fd_ >= 0) ::close(fd_);  // closing the descriptor releases the flock
  fd_ = -1;
}

bool OutputLock::acquire(const std::string& stem, OutputLock* lock, std::string* error) {
  lock->release();
  const std::string path = stem + ".lock";
  const std::string folder = std::filesystem::path(stem).parent_path().string();
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-vararg, hicpp-vararg): POSIX open
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    *error = "cannot create the lock file " + path + ": " + std::strerror(errno);
    return false;
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    std::string pid = holderPid(fd);
    ::close(fd);
    if (err == EWOULDBLOCK) {
      *error = "output folder " + (folder.empty() ? std::string(".") : folder) +
               " is in use: another trench_finder_batch (pid " +
               (pid.empty() ? std::string("unknown") : pid) + ") is writing " +
               std::filesystem::path(stem).filename().string() + ".* there (lock " + path +
               "); wait for it to end or give another --out";
    } else {
      *error = "cannot lock " + path + ": " + std::strerror(err);
    }
    return false;
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) < 0) {
    // The lock holds all the same; only the message of a second batch lacks the pid.
  }
  lock->fd_ = fd;
  return true;
}

}  // namespace trench_finder::eval
