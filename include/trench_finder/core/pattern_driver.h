// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Runs one search pattern (search_pattern.h) for an adaptive behavior:
// trench_finder's searches and coarse survey and the baselines' patterns, one
// code. Three escapes keep a pattern going where the vehicle cannot follow it:
//
// - Stall: when the pattern makes no progress for kPatternStallS (typically a
//   safety behavior keeps turning the vehicle away from shallow water the
//   path runs over), it skips max(kPatternSkipLookaheads * lookahead,
//   kPatternSkipMinM) ahead along its path. A pattern that steers a heading
//   (the reactive search: no progress to measure) never stalls.
// - Shallow water: at the onset of shallow water (the filtered altitude falls
//   below safety.min_altitude_m, where the minimum-altitude reflex turns the
//   vehicle away; trench_finder also counts the reflex's anticipation) the
//   pattern skips the same distance ahead. Without these two a survey whose
//   lane runs over a bank would wait for the vehicle at the bank for ever.
// - Learned shallow layer (clipTo(), safety.learned_shallow): laps clipped to
//   the water learned reachable. A goal in shallow water, or one whose
//   straight leg from the vehicle crosses it (ShallowMap::blocked()), is
//   skipped kShallowSkipM along the path, at most kMaxShallowSkipsPerTick
//   times a tick and kMaxShallowSkipPathM per blocked stretch: from a cove in
//   the layer every leg may look blocked, and skipping the whole pattern would
//   count its disc as searched; past the budget the path is followed (the
//   reflex turns the vehicle away) until a leg is clear again.
//
// skips() counts the stall and shallow-water skips, shallowSkips() the
// learned layer's. The pattern object and the layer are not owned (they live
// in the behavior). Real-time safe.
#pragma once

#include <cstdint>

#include "trench_finder/core/blackboard.h"
#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/search_pattern.h"
#include "trench_finder/core/shallow_map.h"
#include "trench_finder/core/time.h"

namespace trench_finder::core {

constexpr double kPatternStallS = 90.0;         ///< [s] no pattern progress for this long: skip
constexpr double kPatternSkipLookaheads = 4.0;  ///< skip length in lookahead distances
constexpr double kPatternSkipMinM = 50.0;       ///< [m] shortest skip
/// Learned shallow layer: the skip per blocked leg test, the most skips in one tick (the rest
/// on the next ticks: the tick makes at most this many leg tests), and the most path skipped
/// per blocked stretch.
constexpr double kShallowSkipM = 10.0;
constexpr int kMaxShallowSkipsPerTick = 16;
constexpr double kMaxShallowSkipPathM = 300.0;  ///< [m]

class PatternDriver {
 public:
  /// `lookahead_m`: SearchConfig::lookahead_m; `min_altitude_m`: SafetyConfig::min_altitude_m.
  void init(double lookahead_m, double min_altitude_m) noexcept {
    lookahead_m_ = lookahead_m;
    min_altitude_m_ = min_altitude_m;
  }
  /// Clips the patterns' legs to the water `shallow` has not learned shallow (nullptr: no
  /// clipping, the default). A leg is tested again when the vehicle or the goal moved half a
  /// cell of `shallow`'s grid, or the layer grew.
  void clipTo(const ShallowMap* shallow) noexcept { shallow_map_ = shallow; }
  /// Starts `pattern` with `params` from the board's pose.
  void start(SearchPattern& pattern, const PatternParams& params, const Blackboard& board) noexcept;
  /// The pattern's goal for this tick (kDone when finished or never started), the onset of
  /// shallow water taken from the board's filtered altitude.
  PatternGoal update(const Blackboard& board) noexcept;
  /// The same with the caller's onset of shallow water this tick.
  PatternGoal update(const Blackboard& board, bool shallow_onset) noexcept;

  [[nodiscard]] bool started() const noexcept { return pattern_ != nullptr; }
  [[nodiscard]] double progress() const noexcept;
  /// Skips made since init (stalls and shallow water).
  [[nodiscard]] std::uint64_t skips() const noexcept { return skips_; }
  /// Skips made since init because a leg crossed the learned shallow layer.
  [[nodiscard]] std::uint64_t shallowSkips() const noexcept { return shallow_skips_; }

  /// The mutable state, for checkpoints (core/checkpoint.h); the pattern driven is saved
  /// as its index in `patterns` (the ones it may be driving), -1 for none.
  void checkpoint(CheckpointArchive& a, SearchPattern* const* patterns, int count) noexcept;

 private:
  void skip() noexcept;
  /// ShallowMap::blocked() for the leg, remembered while neither end moved half a cell and
  /// the layer did not grow.
  bool legBlocked(const Point2& from, const Point2& to) noexcept;

  SearchPattern* pattern_ = nullptr;
  const ShallowMap* shallow_map_ = nullptr;
  double lookahead_m_ = 15.0;
  double min_altitude_m_ = 1.0;
  double best_progress_ = 0.0;
  Time progress_time_;
  bool shallow_ = false;
  std::uint64_t skips_ = 0;
  std::uint64_t shallow_skips_ = 0;
  double shallow_skipped_m_ = 0.0;  ///< [m] path skipped in the current blocked stretch
  Point2 leg_from_m_{0.0, 0.0};
  Point2 leg_to_m_{0.0, 0.0};
  int leg_shallow_count_ = -1;
  bool leg_blocked_ = false;
};

}  // namespace trench_finder::core
