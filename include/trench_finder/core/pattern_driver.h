// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Runs one search pattern (search_pattern.h) for a baseline behavior, with
// the same two escapes trench_finder uses (trench_finder_behavior.h,
// "Stalls"): when the pattern makes no progress for kPatternStallS, or when
// the vehicle first meets shallow water (filtered altitude below
// safety.min_altitude_m, where the minimum-altitude reflex turns it away),
// the pattern skips max(kPatternSkipLookaheads * lookahead, kPatternSkipMinM)
// ahead along its path. Without this a survey whose lane runs over a bank
// would wait for the vehicle at the bank for ever.
//
// The pattern object is not owned (it lives in the behavior). Real-time safe.
#pragma once

#include <cstdint>

#include "trench_finder/core/blackboard.h"
#include "trench_finder/core/search_pattern.h"
#include "trench_finder/core/time.h"

namespace trench_finder::core {

class PatternDriver {
 public:
  /// `lookahead_m`: SearchConfig::lookahead_m; `min_altitude_m`: SafetyConfig::min_altitude_m.
  void init(double lookahead_m, double min_altitude_m) noexcept {
    lookahead_m_ = lookahead_m;
    min_altitude_m_ = min_altitude_m;
  }
  /// Starts `pattern` with `params` from the board's pose.
  void start(SearchPattern& pattern, const PatternParams& params, const Blackboard& board) noexcept;
  /// The pattern's goal for this tick (kDone when finished or never started).
  PatternGoal update(const Blackboard& board) noexcept;

  [[nodiscard]] bool started() const noexcept { return pattern_ != nullptr; }
  [[nodiscard]] double progress() const noexcept;
  /// Skips made since init (stalls and shallow water).
  [[nodiscard]] std::uint64_t skips() const noexcept { return skips_; }

 private:
  void skip() noexcept;

  SearchPattern* pattern_ = nullptr;
  double lookahead_m_ = 15.0;
  double min_altitude_m_ = 1.0;
  double best_progress_ = 0.0;
  Time progress_time_;
  bool shallow_ = false;
  std::uint64_t skips_ = 0;
};

}  // namespace trench_finder::core
