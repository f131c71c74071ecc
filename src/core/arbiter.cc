// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/arbiter.h"

#include "checkpoint_fields.h"

namespace trench_finder::core {

Arbiter::Arbiter(const ArbiterConfig& config) noexcept
    : period_(Duration::fromSeconds(config.tick_rate_hz > 0.0 ? 1.0 / config.tick_rate_hz : 0.1)) {}

bool Arbiter::add(Behavior& behavior, int priority) noexcept {
  if (started_ || count_ >= kMaxBehaviors) return false;
  for (int i = 0; i < count_; ++i) {
    if (entries_[i].priority == priority || entries_[i].behavior == &behavior) return false;
  }
  entries_[count_] = Entry{&behavior, priority};
  ++count_;
  // Insertion sort of the evaluation order by descending priority (setup only).
  for (int i = 0; i < count_; ++i) order_[i] = i;
  for (int i = 1; i < count_; ++i) {
    const int key = order_[i];
    int j = i - 1;
    while (j >= 0 && entries_[order_[j]].priority < entries_[key].priority) {
      order_[j + 1] = order_[j];
      --j;
    }
    order_[j + 1] = key;
  }
  return true;
}

ArbiterResult Arbiter::tick(const Blackboard& board) noexcept {
  if (started_ && board.now <= last_time_) {
    ++rejected_ticks_;
    ArbiterResult r = last_;
    r.rejected = true;
    return r;
  }
  started_ = true;
  last_time_ = board.now;
  ++ticks_;

  ArbiterResult result;
  result.tick = ticks_;
  result.time = board.now;
  for (int k = 0; k < count_; ++k) {
    const int i = order_[k];
    const std::optional<Command> out = entries_[i].behavior->tick(board);
    if (!out) continue;
    result.active_mask |= (1u << static_cast<unsigned>(i));
    if (!result.has_command) {
      result.has_command = true;
      result.command = *out;
      result.winner = i;
      result.winner_name = entries_[i].behavior->name();
      result.winner_priority = entries_[i].priority;
    }
  }
  if (result.winner >= 0) ++wins_[result.winner];
  last_ = result;
  return result;
}

void Arbiter::checkpoint(CheckpointArchive& a) noexcept {
  // The entries and their order are the stack's wiring, made at construction.
  a.field(wins_);
  a.field(started_);
  a.field(last_time_);
  a.field(last_);
  a.field(ticks_);
  a.field(rejected_ticks_);
  if (a.loading()) {
    last_.winner_name = last_.winner >= 0 && last_.winner < count_ &&
                                entries_[static_cast<std::size_t>(last_.winner)].behavior != nullptr
                            ? entries_[static_cast<std::size_t>(last_.winner)].behavior->name()
                            : "";
  }
}

void FixedRateTimer::checkpoint(CheckpointArchive& a) noexcept { a.field(next_); }

}  // namespace trench_finder::core
