// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Lawnmower search (paper Sec. V; also a survey pattern): East-West lanes
// interval_m apart over a rectangle, the bounds intersected with the square
// of half-width max_radius_m about the centre (the whole bounds when
// max_radius_m <= 0). Lanes and their ends are inset interval_m / 2 from
// the rectangle's edges (so every point is within interval_m / 2 of the
// path, and turns stay inside). The path starts at the corner nearest the
// vehicle and goes lane by lane away from it. If the lanes do not fit
// evenly, one extra lane at the far inset line is added when the strip left
// over is wider than interval_m / 4 (that lane is closer than interval_m).
// A rectangle narrower than interval_m has one lane (or lanes of length 0)
// on its centre line. Followed with followCarrot() (path_carrot.h).
// Real-time safe.
#pragma once

#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/path_carrot.h"
#include "trench_finder/core/search_pattern.h"

namespace trench_finder::core {

/// The lawnmower path in closed form, parametrised by arc length s [m] (a
/// Path of path_carrot.h). Piece 2k is lane k, piece 2k+1 the step from
/// lane k to lane k+1.
struct LawnmowerPath {
  double x0_m = 0.0;        ///< lane 0 starts at this x ...
  double y0_m = 0.0;        ///< ... and lies at this y
  double dir_x = 1.0;       ///< +1: lane 0 runs East; -1: West (lanes alternate)
  double dir_y = 1.0;       ///< +1: lanes step North; -1: South
  double lane_m = 0.0;      ///< [m] lane length
  double interval_m = 1.0;  ///< [m] lane spacing
  int regular_lanes = 1;    ///< lanes k < regular_lanes lie k * interval_m from lane 0
  bool extra_lane = false;  ///< one more lane, extra_offset_m from lane 0
  double extra_offset_m = 0.0;

  [[nodiscard]] int lanes() const noexcept { return regular_lanes + (extra_lane ? 1 : 0); }
  /// [m] Distance of lane k from lane 0 (across the lanes).
  [[nodiscard]] double laneOffset(int k) const noexcept;
  [[nodiscard]] double begin() const noexcept { return 0.0; }
  [[nodiscard]] double end() const noexcept;
  [[nodiscard]] Point2 point(double s) const noexcept;
  [[nodiscard]] double advance(double s, double ds_m) const noexcept { return s + ds_m; }
  [[nodiscard]] int segment(double s) const noexcept;
  [[nodiscard]] double segmentStart(int k) const noexcept;

 private:
  [[nodiscard]] int laneAt(double s) const noexcept;
  [[nodiscard]] double laneStart(int k) const noexcept;  // [m] s at the start of lane k
};

/// Parallel lanes interval_m apart (East-West lanes, stepping North or South).
class LawnmowerPattern final : public SearchPattern {
 public:
  void start(const PatternParams& params, const Pose2& pose) noexcept override;
  PatternGoal update(const Pose2& pose) noexcept override;
  [[nodiscard]] double progress() const noexcept override;
  void skipAhead(double distance_m) noexcept override { skipCarrot(path_, distance_m, carrot_); }
  [[nodiscard]] const LawnmowerPath& path() const noexcept { return path_; }
  /// The rectangle swept (bounds clipped to the max_radius_m square).
  [[nodiscard]] const Box2& area() const noexcept { return area_; }

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  PatternParams p_{};
  Box2 area_{};
  LawnmowerPath path_{};
  CarrotState carrot_{};  // carrot_.u: arc length along the path [m]
};

}  // namespace trench_finder::core
