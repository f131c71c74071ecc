// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Archimedean spiral search (paper Sec. V, the default search and one of the
// two survey patterns): r = a * theta about the centre, a = interval_m, so
// successive laps are 2 pi a apart (Table I: a = 15.75 m, laps ~99 m apart).
// Counter-clockwise, starting kSpiralStartRadiusM from the centre. The phase
// is chosen so that the first carrot of a vehicle starting at the centre
// (the path point at radius lookahead_m) lies dead ahead: the first leg
// goes the way the vehicle is heading. Ends at max_radius_m, or, when
// max_radius_m <= 0, at the distance from the centre to the farthest corner
// of the bounds. Followed with followCarrot() (path_carrot.h); parts outside
// the bounds are skipped. Real-time safe.
#pragma once

#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/path_carrot.h"
#include "trench_finder/core/search_pattern.h"

namespace trench_finder::core {

/// [m] The spiral starts this far from its centre (r = 0 has no direction).
constexpr double kSpiralStartRadiusM = 3.0;

/// The spiral path in closed form, parametrised by theta [rad] (a Path of path_carrot.h).
struct SpiralPath {
  Point2 centre_m{0.0, 0.0};
  double a_m = 1.0;          ///< [m/rad] r = a * theta
  double phase_rad = 0.0;    ///< the point at theta lies at angle theta + phase from the centre
  double theta_begin = 0.0;  ///< [rad]
  double theta_end = 0.0;    ///< [rad]

  [[nodiscard]] double begin() const noexcept { return theta_begin; }
  [[nodiscard]] double end() const noexcept { return theta_end; }
  [[nodiscard]] Point2 point(double theta) const noexcept;
  /// The theta ds_m [m] of arc length past theta (exact: Newton on arcLength()).
  [[nodiscard]] double advance(double theta, double ds_m) const noexcept;
  [[nodiscard]] int segment(double /*theta*/) const noexcept { return 0; }
  [[nodiscard]] double segmentStart(int /*k*/) const noexcept { return theta_begin; }
  /// [m] Arc length from theta = 0 to theta: a/2 (theta sqrt(1 + theta^2) + asinh(theta)).
  [[nodiscard]] double arcLength(double theta) const noexcept;
};

/// r = a * theta about the centre, a = interval_m; laps 2*pi*a apart.
class SpiralPattern final : public SearchPattern {
 public:
  void start(const PatternParams& params, const Pose2& pose) noexcept override;
  PatternGoal update(const Pose2& pose) noexcept override;
  /// Fraction of the arc length done.
  [[nodiscard]] double progress() const noexcept override;
  void skipAhead(double distance_m) noexcept override { skipCarrot(path_, distance_m, carrot_); }
  [[nodiscard]] const SpiralPath& path() const noexcept { return path_; }

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  PatternParams p_{};
  SpiralPath path_{};
  CarrotState carrot_{};  // carrot_.u: theta of the carrot
};

}  // namespace trench_finder::core
