// Copyright 2026 trench_finder developers. Apache-2.0.
//
// A lock on one batch's output files: flock(2) on <stem>.lock in the output folder (stem:
// outputStem()), held for the batch's life and released by the kernel when the process
// ends, however it ends. The holder writes its pid into the file, so a second batch on the
// same files fails at once naming the folder and that pid. Other sweeps and other shards of
// a sweep have other stems and may run into one folder at once (dask_sweep.py runs the
// shards so). Linux NFS clients emulate flock with NFS byte-range locks.
//
// Not real-time code: it opens files and may fail.
#pragma once

#include <string>

namespace trench_finder::eval {

class OutputLock {
 public:
  OutputLock() = default;
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  OutputLock(OutputLock&& other) noexcept;
  OutputLock& operator=(OutputLock&& other) noexcept;

  /// Takes the lock <stem>.lock without waiting. False with `*error` when another process
  /// (or another OutputLock) holds it ("... is in use by another trench_finder_batch (pid
  /// 1234) ...") or the file cannot be created.
  [[nodiscard]] static bool acquire(const std::string& stem, OutputLock* lock, std::string* error);

  [[nodiscard]] bool held() const { return fd_ >= 0; }
  /// Releases the lock (also done by the destructor).
  void release();

 private:
  int fd_ = -1;
};

}  // namespace trench_finder::eval
