// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Reactive search (paper Appendix: "the vehicle chooses a random heading and
// maintains it until a feature is found or a search area boundary is
// reached, then it turns back into the search area on a new arbitrary
// heading"). start() draws a heading uniformly in (-pi, pi]. update() holds
// it until the vehicle is near an edge of the bounds with the held heading
// pointing out through that edge: within margin = min(lookahead_m,
// min(width, height) / 4) of the edge, or beyond it (outside the bounds).
// Then it draws a new heading within +/-60 deg of the bearing to the centre
// of the bounds, redrawn (at most kReactiveRedraws times, then exactly the
// bearing to the centre) until it points inwards through every edge the
// vehicle is near or beyond: so one bounce ends the approach to a corner.
// Returns kHeading goals; never done; progress() is 0.
//
// Random numbers: splitmix64 (Steele, Lea & Flood 2014) turned into a double
// in [0, 1) from its top 53 bits: the same sequence on every compiler and
// platform (no std distributions). The seed is set at construction only:
// start() continues the stream (a restarted search takes new headings), so
// the same seed and the same inputs give the same headings.
// Invalid bounds (non-finite or empty): the held heading, no bounces.
// Real-time safe.
#pragma once

#include <cstdint>

#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/search_pattern.h"

namespace trench_finder::core {

/// Attempts to draw an inward heading before falling back to the bearing to the centre.
constexpr int kReactiveRedraws = 16;
/// [rad] New headings lie within this of the bearing to the centre of the bounds.
constexpr double kReactiveConeRad = kPi / 3.0;

/// Reactive search (Appendix): hold a random heading until the zone edge is
/// reached, then turn back into the zone on a new random heading. Seeded:
/// the same seed gives the same headings. Never done by itself.
class ReactivePattern final : public SearchPattern {
 public:
  explicit ReactivePattern(std::uint64_t seed = 1) noexcept;
  void start(const PatternParams& params, const Pose2& pose) noexcept override;
  PatternGoal update(const Pose2& pose) noexcept override;
  [[nodiscard]] double progress() const noexcept override { return 0.0; }
  /// Draws a new random heading.
  void skipAhead(double /*distance_m*/) noexcept override;
  /// Number of bounces (new headings drawn at an edge) since start().
  [[nodiscard]] int bounces() const noexcept { return bounces_; }

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  double nextUniform() noexcept;  // [0, 1), splitmix64-based, portable
  PatternParams p_{};
  std::uint64_t state_ = 1;
  double heading_rad_ = 0.0;
  int bounces_ = 0;
};

}  // namespace trench_finder::core
