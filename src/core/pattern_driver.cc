// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/pattern_driver.h"

#include <algorithm>

namespace trench_finder::core {

void PatternDriver::start(SearchPattern& pattern, const PatternParams& params,
                          const Blackboard& board) noexcept {
  pattern_ = &pattern;
  pattern_->start(params, board.pose);
  best_progress_ = pattern_->progress();
  progress_time_ = board.now;
  shallow_skipped_m_ = 0.0;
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
  return update(board, onset);
}

PatternGoal PatternDriver::update(const Blackboard& board, bool shallow_onset) noexcept {
  if (pattern_ == nullptr) return PatternGoal{};
  if (shallow_onset) skip();  // the path runs over shallow water here: move on along it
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
  if (shallow_map_ == nullptr) return goal;
  for (int i = 0; i < kMaxShallowSkipsPerTick && goal.kind == PatternGoal::Kind::kPoint; ++i) {
    if (!legBlocked(board.pose.position_m, goal.point_m)) {
      shallow_skipped_m_ = 0.0;
      break;
    }
    if (shallow_skipped_m_ >= kMaxShallowSkipPathM) break;
    pattern_->skipAhead(kShallowSkipM);
    shallow_skipped_m_ += kShallowSkipM;
    ++shallow_skips_;
    goal = pattern_->update(board.pose);
    best_progress_ = pattern_->progress();
    progress_time_ = board.now;
  }
  return goal;
}

bool PatternDriver::legBlocked(const Point2& from, const Point2& to) noexcept {
  const double half_cell_m = 0.5 * shallow_map_->geometry().cellSize_m();
  if (leg_shallow_count_ != shallow_map_->count() || (from - leg_from_m_).norm() > half_cell_m ||
      (to - leg_to_m_).norm() > half_cell_m) {
    leg_from_m_ = from;
    leg_to_m_ = to;
    leg_shallow_count_ = shallow_map_->count();
    leg_blocked_ = shallow_map_->blocked(from, to);
  }
  return leg_blocked_;
}

void PatternDriver::checkpoint(CheckpointArchive& a, SearchPattern* const* patterns,
                               int count) noexcept {
  int index = -1;
  for (int i = 0; i < count; ++i) {
    if (patterns[i] == pattern_) index = i;
  }
  a.bounded(index, -1, count - 1);
  if (a.loading() && a.ok()) pattern_ = index < 0 ? nullptr : patterns[index];
  a.field(best_progress_);
  a.field(progress_time_);
  a.field(shallow_);
  a.field(skips_);
  a.field(shallow_skips_);
  a.field(shallow_skipped_m_);
  a.field(leg_from_m_);
  a.field(leg_to_m_);
  a.field(leg_shallow_count_);
  a.field(leg_blocked_);
}

}  // namespace trench_finder::core
