// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Safety behavior: mission time limit (battery; the paper's missions are
// 5 h). Once mission_time_limit_s has passed since the first tick it wins
// with an end-of-mission command: hold heading, speed 0, depth 0 (surface).
// expired() tells the mission runner to stop. Real-time safe.
#pragma once

#include "trench_finder/core/behavior.h"
#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/config.h"

namespace trench_finder::core {

class MissionTimerBehavior final : public Behavior {
 public:
  explicit MissionTimerBehavior(const SafetyConfig& safety) noexcept
      : limit_(Duration::fromSeconds(safety.mission_time_limit_s)) {}

  [[nodiscard]] const char* name() const noexcept override { return "mission_timer"; }
  std::optional<Command> tick(const Blackboard& board) noexcept override;

  [[nodiscard]] bool expired() const noexcept { return expired_; }
  /// Ends the mission before the limit (safety.on_zone_exhausted: end): from the next tick on
  /// the timer wins as if the limit had passed.
  void endNow() noexcept { expired_ = true; }
  [[nodiscard]] Duration elapsed() const noexcept { return elapsed_; }

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  Duration limit_;
  bool started_ = false;
  Time start_;
  Duration elapsed_;
  bool expired_ = false;
};

}  // namespace trench_finder::core
