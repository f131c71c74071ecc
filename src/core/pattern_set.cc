// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/pattern_set.h"

namespace trench_finder::core {

PatternSet::PatternSet(std::uint64_t reactive_seed) noexcept : reactive_(reactive_seed) {}

SearchPattern& PatternSet::get(SearchMode mode) noexcept {
  switch (mode) {
    case SearchMode::kSpiral:
      return spiral_;
    case SearchMode::kLawnmower:
      return lawnmower_;
    case SearchMode::kBox:
      return box_;
    case SearchMode::kWagonWheel:
      return wagon_wheel_;
    case SearchMode::kReactive:
      return reactive_;
  }
  return spiral_;
}

SearchPattern& PatternSet::survey(SurveyPattern pattern) noexcept {
  return pattern == SurveyPattern::kLawnmower ? static_cast<SearchPattern&>(lawnmower_)
                                              : static_cast<SearchPattern&>(spiral_);
}

void PatternSet::checkpoint(CheckpointArchive& a) noexcept {
  spiral_.checkpoint(a);
  lawnmower_.checkpoint(a);
  box_.checkpoint(a);
  wagon_wheel_.checkpoint(a);
  reactive_.checkpoint(a);
}

}  // namespace trench_finder::core
