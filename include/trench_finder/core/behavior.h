// Copyright 2026 trench_finder developers. Apache-2.0.
//
// A behavior of layered control (paper Sec. III-B): it reads the read-only
// blackboard and returns a command, or nothing when it is inactive. Every
// behavior is ticked on every cycle, whether or not it wins, so that its
// internal state (timers, maps) stays current; the Arbiter picks the
// highest-priority active output.
//
// tick() is the real-time path: implementations must not allocate, lock or
// throw. Construction is setup and may allocate.
#pragma once

#include <optional>

#include "trench_finder/core/blackboard.h"
#include "trench_finder/core/command.h"

namespace trench_finder::core {

class Behavior {
 public:
  virtual ~Behavior() = default;
  Behavior() = default;
  Behavior(const Behavior&) = delete;
  Behavior& operator=(const Behavior&) = delete;

  /// A short, static name ("trench_finder", "min_altitude", ...).
  [[nodiscard]] virtual const char* name() const noexcept = 0;
  /// One control cycle. `board.now` is the tick time (strictly increasing).
  /// Returns the command the behavior wants, or std::nullopt when inactive.
  virtual std::optional<Command> tick(const Blackboard& board) noexcept = 0;
};

}  // namespace trench_finder::core
