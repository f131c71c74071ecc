// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Layered-control arbiter (paper Sec. III-B): behaviors with fixed
// priorities run independently on every tick at a fixed rate; the output of
// the highest-priority active behavior wins. The result says which behavior
// won, with its priority, and which behaviors were active.
//
// Setup: the constructor and add() (at most kMaxBehaviors, unique
// priorities, before the first tick). Real-time: tick() allocates nothing,
// takes no lock and throws nothing.
//
// Time: the caller ticks once per period() with the blackboard's `now` at
// the tick time. A tick whose time is not after the previous tick's is
// rejected: no behavior runs, the previous result is returned with
// `rejected` set, and rejectedTicks() counts it.
#pragma once

#include <array>
#include <cstdint>

#include "trench_finder/core/behavior.h"
#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/config.h"
#include "trench_finder/core/time.h"

namespace trench_finder::core {

constexpr int kMaxBehaviors = 16;

struct ArbiterResult {
  bool has_command = false;  ///< false: no behavior was active
  Command command{};
  int winner = -1;               ///< index in registration order, -1 if none
  const char* winner_name = "";  ///< static string of the winner, "" if none
  int winner_priority = 0;
  std::uint32_t active_mask = 0;  ///< bit i set: behavior i (registration order) was active
  std::uint64_t tick = 0;         ///< accepted ticks so far, this one included
  Time time;                      ///< the tick's time
  bool rejected = false;          ///< this tick's time did not advance: nothing ran
};

class Arbiter {
 public:
  explicit Arbiter(const ArbiterConfig& config) noexcept;

  /// Setup. Registers `behavior` (not owned; must outlive the arbiter) with a
  /// fixed priority; higher wins. False when full, the priority is taken, or
  /// ticking has started.
  [[nodiscard]] bool add(Behavior& behavior, int priority) noexcept;

  /// The fixed tick period, 1 / tick_rate_hz.
  [[nodiscard]] Duration period() const noexcept { return period_; }
  [[nodiscard]] int size() const noexcept { return count_; }
  [[nodiscard]] const Behavior& behavior(int index) const noexcept {
    return *entries_[index].behavior;
  }
  [[nodiscard]] int priority(int index) const noexcept { return entries_[index].priority; }

  /// One control cycle: ticks every behavior, highest priority first, and
  /// returns the winning command.
  ArbiterResult tick(const Blackboard& board) noexcept;

  [[nodiscard]] std::uint64_t rejectedTicks() const noexcept { return rejected_ticks_; }
  /// Ticks won per behavior (registration order), for mission statistics.
  [[nodiscard]] std::uint64_t wins(int index) const noexcept { return wins_[index]; }

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  struct Entry {
    Behavior* behavior = nullptr;
    int priority = 0;
  };
  Duration period_;
  std::array<Entry, kMaxBehaviors> entries_{};
  std::array<int, kMaxBehaviors> order_{};  // indices sorted by descending priority
  std::array<std::uint64_t, kMaxBehaviors> wins_{};
  int count_ = 0;
  bool started_ = false;
  Time last_time_;
  ArbiterResult last_{};
  std::uint64_t ticks_ = 0;
  std::uint64_t rejected_ticks_ = 0;
};

/// Turns a clock that advances in arbitrary steps into fixed-rate tick times:
/// poll() returns true once per elapsed period, with that tick's time.
/// Real-time safe.
class FixedRateTimer {
 public:
  FixedRateTimer(Time start, Duration period) noexcept : next_(start), period_(period) {}
  /// True when a tick is due at or before `now`; then `*tick_time` is its
  /// time and the timer moves on by one period. Call in a loop to catch up.
  bool poll(Time now, Time* tick_time) noexcept {
    if (now < next_) return false;
    *tick_time = next_;
    next_ = next_ + period_;
    return true;
  }
  [[nodiscard]] Time next() const noexcept { return next_; }

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  Time next_;
  Duration period_;
};

}  // namespace trench_finder::core
