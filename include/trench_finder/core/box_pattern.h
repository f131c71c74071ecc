// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Box search (paper Sec. V: "a simple rectangular box pattern"): an
// expanding square about the centre. Legs run along the axes, turning
// counter-clockwise, with lengths interval, interval, 2 interval,
// 2 interval, 3 interval, ... so parallel legs are interval_m apart (except
// the two North-South legs nearest the centre, 2 interval_m apart, as in
// every expanding square). The first leg runs along the axis nearest the
// vehicle's heading. The path is made of whole squares: after 4q legs the
// vehicle is back at a corner of the square of half-size q interval_m; q is
// the largest with q interval_m <= max_radius_m (at least 1), or, when
// max_radius_m <= 0, the smallest whose square covers the bounds. Followed
// with followCarrot() (path_carrot.h); legs outside the bounds are skipped.
// Real-time safe.
#pragma once

#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/path_carrot.h"
#include "trench_finder/core/search_pattern.h"

namespace trench_finder::core {

/// The expanding square in closed form, parametrised by arc length s [m] (a
/// Path of path_carrot.h). Piece k is leg k.
struct BoxPath {
  Point2 centre_m{0.0, 0.0};
  double interval_m = 1.0;  ///< [m] leg length increment
  int first_axis = 0;       ///< first leg: 0 East, 1 North, 2 West, 3 South
  int legs = 0;             ///< a multiple of 4

  /// [m] Length of leg k: interval_m * (k / 2 + 1).
  [[nodiscard]] double legLength(int k) const noexcept;
  /// The vertex that starts leg k (k == legs: the end point).
  [[nodiscard]] Point2 vertex(int k) const noexcept;
  [[nodiscard]] double begin() const noexcept { return 0.0; }
  [[nodiscard]] double end() const noexcept { return segmentStart(legs); }
  [[nodiscard]] Point2 point(double s) const noexcept;
  [[nodiscard]] double advance(double s, double ds_m) const noexcept { return s + ds_m; }
  [[nodiscard]] int segment(double s) const noexcept;
  /// [m] s at the start of leg k: interval m(m+1) for k = 2m, interval (m+1)^2 for k = 2m+1.
  [[nodiscard]] double segmentStart(int k) const noexcept;

 private:
  [[nodiscard]] Point2 toWorld(double x_local, double y_local) const noexcept;
};

/// Expanding square: legs of length interval, interval, 2*interval, 2*interval, 3*interval, ...
class BoxPattern final : public SearchPattern {
 public:
  void start(const PatternParams& params, const Pose2& pose) noexcept override;
  PatternGoal update(const Pose2& pose) noexcept override;
  [[nodiscard]] double progress() const noexcept override;
  void skipAhead(double distance_m) noexcept override { skipCarrot(path_, distance_m, carrot_); }
  [[nodiscard]] const BoxPath& path() const noexcept { return path_; }

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  PatternParams p_{};
  BoxPath path_{};
  CarrotState carrot_{};  // carrot_.u: arc length along the path [m]
};

}  // namespace trench_finder::core
