// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/moving_average.h"

#include <algorithm>
#include <cmath>

namespace trench_finder::core {

MovingAverage::MovingAverage(int window) noexcept
    : window_(std::clamp(window, 1, kMaxFilterWindow)) {}

void MovingAverage::reset() noexcept {
  buffer_.fill(0.0);
  count_ = 0;
  head_ = 0;
  sum_ = 0.0;
}

double MovingAverage::add(double value) noexcept {
  if (!std::isfinite(value)) return mean();
  if (count_ < window_) {
    sum_ += value;
    ++count_;
  } else {
    sum_ += value - buffer_[static_cast<std::size_t>(head_)];
  }
  buffer_[static_cast<std::size_t>(head_)] = value;
  ++head_;
  if (head_ == window_) {
    head_ = 0;
    // The ring wrapped: replace the running sum by an exact recomputation so
    // that rounding error cannot accumulate over a long mission.
    double exact = 0.0;
    for (int i = 0; i < count_; ++i) exact += buffer_[static_cast<std::size_t>(i)];
    sum_ = exact;
  }
  return mean();
}

double MovingAverage::mean() const noexcept {
  return count_ > 0 ? sum_ / static_cast<double>(count_) : 0.0;
}

void MovingAverage::checkpoint(CheckpointArchive& a) noexcept {
  a.field(buffer_);
  a.bounded(window_, 1, kMaxFilterWindow);
  a.bounded(count_, 0, kMaxFilterWindow);
  a.bounded(head_, 0, kMaxFilterWindow - 1);
  a.field(sum_);
}

}  // namespace trench_finder::core
