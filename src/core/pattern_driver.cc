// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/pattern_driver.h"

#include <algorithm>

#include "trench_finder/core/trench_finder_behavior.h"  // kPatternStallS, kPatternSkip*

namespace trench_finder::core {

void PatternDriver::start(SearchPattern& pattern, const PatternParams& params,
                          const Blackboard& board) noexcept {
  pattern_ = &pattern;
  pattern_->start(params, board.pose);
  best_progress_ = pattern_->progress();
  progress_time_ = board.now;
}

double PatternDriver::progress() const noexcept {
  return pattern_ != nullptr ? pattern_->progress() : 0.0;
}

void PatternDriver::skip() noexcept {
  pattern_->skipAhead(std::max(kPatternSkipLookaheads * lookahead_m_, kPatternSkipMinM));
  ++skips_;
}

PatternGoal PatternDriver::update(const Blackboard& board) noexcept {
  const bool shallow = board.altitude_valid && board.filtered_altitude_m < min_altitude_m_;
  const bool onset = shallow && !shallow_;
  shallow_ = shallow;
  if (pattern_ == nullptr) return PatternGoal{};
  if (onset) skip();
  PatternGoal goal = pattern_->update(board.pose);
  const double progress = pattern_->progress();
  if (progress > best_progress_ + 1e-12) {
    best_progress_ = progress;
    progress_time_ = board.now;
  } else if (goal.kind == PatternGoal::Kind::kPoint &&
             (board.now - progress_time_).seconds() > kPatternStallS) {
    skip();
    best_progress_ = pattern_->progress();
    progress_time_ = board.now;
    goal = pattern_->update(board.pose);
  }
  return goal;
}

}  // namespace trench_finder::core
