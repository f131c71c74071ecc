// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Moving-window average (the paper's data filtering, Appendix) over a
// fixed-capacity ring buffer. Real-time safe; no allocation at all.
//
// A running sum gives O(1) updates; every time the ring wraps (once per
// `window` samples) the sum is recomputed exactly from the buffer, so
// rounding error cannot accumulate over a long mission (10 h at 10 Hz is
// 3.6e5 samples) and a single huge outlier leaves no residue once it has
// left the window.
#pragma once

#include <array>

#include "trench_finder/core/checkpoint.h"

namespace trench_finder::core {

constexpr int kMaxFilterWindow = 64;

class MovingAverage {
 public:
  /// `window` is clamped to [1, kMaxFilterWindow] (validate.h rejects other values).
  explicit MovingAverage(int window = 5) noexcept;
  void reset() noexcept;
  /// Adds a sample and returns the mean of the last min(n, window) samples.
  /// A non-finite value is ignored (the filter is unchanged; returns mean()).
  double add(double value) noexcept;
  /// True once `window` samples have been added since construction or reset().
  [[nodiscard]] bool full() const noexcept { return count_ >= window_; }
  /// Samples currently in the window: min(n, window).
  [[nodiscard]] int count() const noexcept { return count_; }
  [[nodiscard]] int window() const noexcept { return window_; }
  /// Mean of the samples in the window; 0 when empty.
  [[nodiscard]] double mean() const noexcept;

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  std::array<double, kMaxFilterWindow> buffer_{};
  int window_ = 5;
  int count_ = 0;
  int head_ = 0;
  double sum_ = 0.0;
};

}  // namespace trench_finder::core
