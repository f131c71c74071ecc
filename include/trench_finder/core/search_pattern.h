// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The search pattern interface of the search and survey states (paper
// Sec. V and Appendix). The patterns, one header each:
//   spiral_pattern.h       Archimedean spiral (the default)
//   lawnmower_pattern.h    parallel East-West lanes
//   box_pattern.h          expanding square
//   wagon_wheel_pattern.h  legs radiating from the centre and back
//   reactive_pattern.h     random headings, turning back at the zone edge
// pattern_set.h owns one of each; path_carrot.h is how the path patterns
// follow their path. Every pattern is clipped to `bounds` (the search zone):
// parts of a path outside it are skipped.
//
// Path patterns are followed with a carrot: update() returns the point
// `lookahead_m` ahead of the vehicle's progress along the path; the pattern
// is done when that progress reaches the end of the path (and the vehicle
// the end point). Paths are computed in closed form (no vertex storage):
// start() and update() are real-time safe (no allocation, no exceptions).
#pragma once

#include <cstdint>

#include "trench_finder/core/config.h"

namespace trench_finder::core {

struct PatternGoal {
  enum class Kind { kPoint, kHeading, kDone };
  Kind kind = Kind::kDone;
  Point2 point_m{0.0, 0.0};  ///< kPoint: steer towards this
  double heading_rad = 0.0;  ///< kHeading: hold this heading
};

/// Inputs of SearchPattern::start(). A path pattern given an invalid value
/// (non-finite, interval_m or lookahead_m <= 0, bounds not west < east and
/// south < north, spokes < 1 for the wagon wheel) is done at once.
struct PatternParams {
  Point2 centre_m{0.0, 0.0};  ///< spiral/box/wheel centre; lawnmower: centre of its rectangle
  double interval_m = 15.75;  ///< see SearchConfig::interval_m (spiral: a of r = a*theta)
  /// [m] extent: spiral/box/wheel radius; lawnmower half-width of the square
  /// it sweeps (clipped to bounds); <= 0: until `bounds` is covered.
  double max_radius_m = 0.0;
  Box2 bounds{};              ///< the search zone
  double lookahead_m = 15.0;  ///< [m] carrot distance
  int spokes = 8;             ///< wagon wheel legs
};

class SearchPattern {
 public:
  virtual ~SearchPattern() = default;
  /// Starts the pattern from the vehicle's current pose. Real-time safe.
  virtual void start(const PatternParams& params, const Pose2& pose) noexcept = 0;
  /// The current goal. kDone once the pattern has covered its extent. Real-time safe.
  virtual PatternGoal update(const Pose2& pose) noexcept = 0;
  /// Fraction of the pattern's path completed, 0..1 (1 once done).
  [[nodiscard]] virtual double progress() const noexcept = 0;
  /// Gives up on the current stretch of path: moves the carrot `distance_m`
  /// further along it (path patterns) or draws a new heading (reactive).
  /// Used when the vehicle makes no progress, e.g. because a safety behavior
  /// keeps turning it away from shallow water where the path runs.
  virtual void skipAhead(double distance_m) noexcept = 0;
};

}  // namespace trench_finder::core
