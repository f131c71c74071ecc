// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Breadcrumbs: a fixed-size ring of the positions the vehicle recently passed,
// each with the bottom depth measured there (the blackboard's filtered
// altitude + vehicle depth). A crumb is dropped when the vehicle is at least
// `spacing_m` from the newest one, so the ring holds about capacity x spacing
// metres of track whatever the speed; once full, the oldest crumb is
// overwritten. Every crumb carries a sequence number (0 for the first ever
// recorded, then +1): a number stays valid while contains() says so, so a
// reader can walk the track backwards from a remembered crumb even while new
// crumbs are dropped.
//
// The minimum-altitude reflex (min_altitude_behavior.h, safety.escape:
// retrace) steers back along them to the most recent crumb whose bottom was
// safely deep: the vehicle came from there, so that water is known.
//
// Setup: the constructor (allocates the ring). Real-time: everything else (no
// allocation, no lock, no exception).
#pragma once

#include <cstdint>
#include <vector>

#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/geometry.h"

namespace trench_finder::core {

/// Largest ring safety.breadcrumb_count may ask for (2.4 MB; 500 km at the 5 m default spacing).
constexpr int kMaxBreadcrumbs = 100000;

struct Breadcrumb {
  Point2 position_m{0.0, 0.0};  ///< [m] estimated position (ENU)
  double bottom_depth_m = 0.0;  ///< [m] measured bottom depth there
};

class Breadcrumbs {
 public:
  /// A ring of max(capacity, 1) crumbs dropped every spacing_m metres (a
  /// non-positive or non-finite spacing drops one on every record()).
  Breadcrumbs(int capacity, double spacing_m);

  /// Drops a crumb at `position_m` when the ring is empty or the newest crumb
  /// is at least spacing_m away; true when it did. Non-finite input: ignored.
  bool record(const Point2& position_m, double bottom_depth_m) noexcept;
  void clear() noexcept;

  [[nodiscard]] bool empty() const noexcept { return count_ == 0; }
  [[nodiscard]] int size() const noexcept { return count_; }
  [[nodiscard]] int capacity() const noexcept { return static_cast<int>(ring_.size()); }
  [[nodiscard]] double spacing_m() const noexcept { return spacing_m_; }
  /// Sequence numbers held: [oldestSeq(), newestSeq()] (meaningless when empty()).
  [[nodiscard]] std::uint64_t newestSeq() const noexcept { return next_seq_ - 1; }
  [[nodiscard]] std::uint64_t oldestSeq() const noexcept {
    return next_seq_ - static_cast<std::uint64_t>(count_);
  }
  [[nodiscard]] bool contains(std::uint64_t seq) const noexcept {
    return count_ > 0 && seq >= oldestSeq() && seq < next_seq_;
  }
  /// The crumb `seq`; precondition: contains(seq).
  [[nodiscard]] const Breadcrumb& at(std::uint64_t seq) const noexcept {
    return ring_[static_cast<std::size_t>(seq % ring_.size())];
  }
  /// The most recent crumb at or before `from_seq` whose bottom is at least
  /// min_bottom_depth_m deep: true and its number in *seq, or false.
  bool findDeep(std::uint64_t from_seq, double min_bottom_depth_m,
                std::uint64_t* seq) const noexcept;
  /// The deepest crumb at or before `from_seq` (the most recent of equals); precondition: !empty().
  [[nodiscard]] std::uint64_t deepest(std::uint64_t from_seq) const noexcept;

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  std::vector<Breadcrumb> ring_;
  double spacing_m_;
  int count_ = 0;
  std::uint64_t next_seq_ = 0;
};

}  // namespace trench_finder::core
