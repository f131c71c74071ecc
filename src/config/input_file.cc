// Copyright 2026 trench_finder developers. Apache-2.0.
//
// POSIX open(O_NONBLOCK) + fstat: the type is that of the file opened (no race between a
// check and the open), and opening a FIFO does not wait for a writer.

#include "trench_finder/config/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <exception>
#include <string>

namespace trench_finder::config {
namespace {

// An open file descriptor, closed on destruction.
class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) (void)::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  [[nodiscard]] int get() const { return fd_; }

 private:
  int fd_;
};

std::string reason(int err) { return std::strerror(err); }

const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a file";
}

// Opens `path` for reading: the descriptor, or -1 with `*error` set.
int openRegular(const std::string& path, std::string* error, off_t* size, bool* missing) {
  if (missing != nullptr) *missing = false;
  if (path.empty()) {
    *error = "(empty path): cannot open file";
    if (missing != nullptr) *missing = true;
    return -1;
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    const int err = errno;
    if (missing != nullptr) *missing = err == ENOENT || err == ENOTDIR;
    *error = path + ": cannot open file" + (err == ENOENT ? "" : " (" + reason(err) + ")");
    return -1;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    (void)::close(fd);
    *error = path + ": cannot open file (" + reason(err) + ")";
    return -1;
  }
  if (!S_ISREG(st.st_mode)) {
    (void)::close(fd);
    *error = path + ": cannot open file: " + kindOf(st.st_mode) + ", not a regular file";
    return -1;
  }
  *size = st.st_size;
  return fd;
}

}  // namespace

std::string inputFileProblem(const std::string& path, bool* missing) {
  try {
    std::string error;
    off_t size = 0;
    const Fd fd(openRegular(path, &error, &size, missing));
    return fd.get() >= 0 ? std::string() : error;
  } catch (const std::exception& e) {  // std::bad_alloc
    return path + ": cannot open file (" + e.what() + ")";
  }
}

bool readInputFile(const std::string& path, std::string* text, std::string* error,
                   std::size_t max_bytes) {
  try {
    off_t size = 0;
    const Fd fd(openRegular(path, error, &size, nullptr));
    if (fd.get() < 0) return false;
    if (size < 0 || static_cast<unsigned long long>(size) > max_bytes) {
      *error = path + ": too large (" + std::to_string(static_cast<long long>(size)) +
               " bytes, at most " + std::to_string(max_bytes) + ")";
      return false;
    }
    std::string out;
    out.reserve(static_cast<std::size_t>(size));
    char buf[65536];
    for (;;) {
      const ssize_t n = ::read(fd.get(), buf, sizeof buf);
      if (n < 0) {
        if (errno == EINTR) continue;
        *error = path + ": cannot read file (" + reason(errno) + ")";
        return false;
      }
      if (n == 0) break;
      if (out.size() + static_cast<std::size_t>(n) > max_bytes) {
        *error = path + ": too large (more than " + std::to_string(max_bytes) + " bytes)";
        return false;
      }
      out.append(buf, static_cast<std::size_t>(n));
    }
    *text = std::move(out);
    return true;
  } catch (const std::exception& e) {  // std::bad_alloc
    *error = path + ": cannot read file (" + e.what() + ")";
    return false;
  }
}

}  // namespace trench_finder::config
