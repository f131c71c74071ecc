// Copyright 2026 trench_finder developers. Apache-2.0.
//
// One instance of every search pattern, owned by value (no heap), handed
// out by search mode or by survey pattern. The survey uses the spiral or
// the lawnmower object itself (a survey and a search never run at once);
// the caller scales PatternParams::interval_m by SurveyConfig::interval_factor.
// The constructor is setup; get() and survey() are real-time safe.
#pragma once

#include <cstdint>

#include "trench_finder/core/box_pattern.h"
#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/config.h"
#include "trench_finder/core/lawnmower_pattern.h"
#include "trench_finder/core/reactive_pattern.h"
#include "trench_finder/core/search_pattern.h"
#include "trench_finder/core/spiral_pattern.h"
#include "trench_finder/core/wagon_wheel_pattern.h"

namespace trench_finder::core {

class PatternSet {
 public:
  /// `reactive_seed`: SearchConfig::random_seed.
  explicit PatternSet(std::uint64_t reactive_seed = 1) noexcept;

  /// The pattern of a search mode (an out-of-range value: the spiral, the default).
  SearchPattern& get(SearchMode mode) noexcept;
  /// The survey pattern: the spiral or the lawnmower (kNone or out of range: the spiral).
  SearchPattern& survey(SurveyPattern pattern) noexcept;

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;
  /// Every pattern of the set (the targets a PatternDriver may hold).
  [[nodiscard]] std::array<SearchPattern*, 5> all() noexcept {
    return {&spiral_, &lawnmower_, &box_, &wagon_wheel_, &reactive_};
  }

 private:
  SpiralPattern spiral_;
  LawnmowerPattern lawnmower_;
  BoxPattern box_;
  WagonWheelPattern wagon_wheel_;
  ReactivePattern reactive_;
};

}  // namespace trench_finder::core
