// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The core's own time types. Integer nanoseconds so that a fixed-rate tick
// never drifts, with explicit conversion to and from seconds.
// Real-time safe: everything here is constexpr arithmetic. Conversions and sums saturate at
// about +/-292 years instead of overflowing (an absurd input never becomes undefined behaviour).
#pragma once

#include <cstdint>

namespace trench_finder::core {

/// A span of time [ns]. May be negative.
class Duration {
 public:
  constexpr Duration() = default;
  static constexpr Duration fromNanoseconds(std::int64_t ns) { return Duration(ns); }
  /// Rounded to the nanosecond; saturated at about +/-292 years (an infinite span is the
  /// largest one, NaN is 0): never the undefined conversion of an out-of-range double.
  static constexpr Duration fromSeconds(double s) {
    if (!(s == s)) return Duration(0);  // NaN
    const double ns = s * 1e9 + (s >= 0.0 ? 0.5 : -0.5);
    if (ns >= kMaxNs) return Duration(INT64_MAX);
    if (ns <= -kMaxNs) return Duration(-INT64_MAX);
    return Duration(static_cast<std::int64_t>(ns));
  }
  [[nodiscard]] constexpr std::int64_t nanoseconds() const { return ns_; }
  [[nodiscard]] constexpr double seconds() const { return static_cast<double>(ns_) * 1e-9; }

  /// a + b and a - b [ns], saturated at +/-INT64_MAX instead of overflowing (undefined).
  static constexpr std::int64_t saturatingAdd(std::int64_t a, std::int64_t b) {
    std::int64_t r = 0;
    if (__builtin_add_overflow(a, b, &r)) return b > 0 ? INT64_MAX : -INT64_MAX;
    return r;
  }
  static constexpr std::int64_t saturatingSub(std::int64_t a, std::int64_t b) {
    std::int64_t r = 0;
    if (__builtin_sub_overflow(a, b, &r)) return b < 0 ? INT64_MAX : -INT64_MAX;
    return r;
  }

  constexpr Duration operator+(Duration o) const { return Duration(saturatingAdd(ns_, o.ns_)); }
  constexpr Duration operator-(Duration o) const { return Duration(saturatingSub(ns_, o.ns_)); }
  constexpr Duration operator*(std::int64_t k) const { return Duration(ns_ * k); }
  constexpr bool operator<(Duration o) const { return ns_ < o.ns_; }
  constexpr bool operator<=(Duration o) const { return ns_ <= o.ns_; }
  constexpr bool operator>(Duration o) const { return ns_ > o.ns_; }
  constexpr bool operator>=(Duration o) const { return ns_ >= o.ns_; }
  constexpr bool operator==(Duration o) const { return ns_ == o.ns_; }
  constexpr bool operator!=(Duration o) const { return ns_ != o.ns_; }

 private:
  static constexpr double kMaxNs = 9.2e18;  ///< below INT64_MAX (9.22e18) as a double
  constexpr explicit Duration(std::int64_t ns) : ns_(ns) {}
  std::int64_t ns_ = 0;
};

/// A point in mission time [ns since the mission clock's epoch].
class Time {
 public:
  constexpr Time() = default;
  static constexpr Time fromNanoseconds(std::int64_t ns) { return Time(ns); }
  static constexpr Time fromSeconds(double s) {
    return Time(Duration::fromSeconds(s).nanoseconds());
  }
  [[nodiscard]] constexpr std::int64_t nanoseconds() const { return ns_; }
  [[nodiscard]] constexpr double seconds() const { return static_cast<double>(ns_) * 1e-9; }

  constexpr Time operator+(Duration d) const {
    return Time(Duration::saturatingAdd(ns_, d.nanoseconds()));
  }
  constexpr Time operator-(Duration d) const {
    return Time(Duration::saturatingSub(ns_, d.nanoseconds()));
  }
  constexpr Duration operator-(Time o) const {
    return Duration::fromNanoseconds(Duration::saturatingSub(ns_, o.ns_));
  }
  constexpr bool operator<(Time o) const { return ns_ < o.ns_; }
  constexpr bool operator<=(Time o) const { return ns_ <= o.ns_; }
  constexpr bool operator>(Time o) const { return ns_ > o.ns_; }
  constexpr bool operator>=(Time o) const { return ns_ >= o.ns_; }
  constexpr bool operator==(Time o) const { return ns_ == o.ns_; }
  constexpr bool operator!=(Time o) const { return ns_ != o.ns_; }

 private:
  constexpr explicit Time(std::int64_t ns) : ns_(ns) {}
  std::int64_t ns_ = 0;
};

}  // namespace trench_finder::core
