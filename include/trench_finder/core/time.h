// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The core's own time types. Integer nanoseconds so that a fixed-rate tick
// never drifts, with explicit conversion to and from seconds.
// Real-time safe: everything here is constexpr arithmetic.
#pragma once

#include <cstdint>

namespace trench_finder::core {

/// A span of time [ns]. May be negative.
class Duration {
 public:
  constexpr Duration() = default;
  static constexpr Duration fromNanoseconds(std::int64_t ns) { return Duration(ns); }
  static constexpr Duration fromSeconds(double s) {
    return Duration(static_cast<std::int64_t>(s * 1e9 + (s >= 0.0 ? 0.5 : -0.5)));
  }
  [[nodiscard]] constexpr std::int64_t nanoseconds() const { return ns_; }
  [[nodiscard]] constexpr double seconds() const { return static_cast<double>(ns_) * 1e-9; }

  constexpr Duration operator+(Duration o) const { return Duration(ns_ + o.ns_); }
  constexpr Duration operator-(Duration o) const { return Duration(ns_ - o.ns_); }
  constexpr Duration operator*(std::int64_t k) const { return Duration(ns_ * k); }
  constexpr bool operator<(Duration o) const { return ns_ < o.ns_; }
  constexpr bool operator<=(Duration o) const { return ns_ <= o.ns_; }
  constexpr bool operator>(Duration o) const { return ns_ > o.ns_; }
  constexpr bool operator>=(Duration o) const { return ns_ >= o.ns_; }
  constexpr bool operator==(Duration o) const { return ns_ == o.ns_; }
  constexpr bool operator!=(Duration o) const { return ns_ != o.ns_; }

 private:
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

  constexpr Time operator+(Duration d) const { return Time(ns_ + d.nanoseconds()); }
  constexpr Time operator-(Duration d) const { return Time(ns_ - d.nanoseconds()); }
  constexpr Duration operator-(Time o) const { return Duration::fromNanoseconds(ns_ - o.ns_); }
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
