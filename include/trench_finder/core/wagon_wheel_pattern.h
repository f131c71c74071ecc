// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Wagon wheel search (paper Sec. V and Appendix: "multiple legs radiating
// out from a central starting point", e.g. a hole in the ice): `spokes`
// legs, leg i out from the centre to radius R at angle
// phase + i 2 pi / spokes and back to the centre. phase = the vehicle's
// heading at start (the first spoke goes ahead). R = max_radius_m, or, when
// max_radius_m <= 0, the distance from the centre to the nearest edge of
// the bounds (at least interval_m). Followed with followCarrot()
// (path_carrot.h): the tip and the centre are gates, so the vehicle reaches
// R (within the acceptance radius) on every spoke; parts outside the bounds
// are skipped (the vehicle turns back at the edge). Real-time safe.
#pragma once

#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/path_carrot.h"
#include "trench_finder/core/search_pattern.h"

namespace trench_finder::core {

/// The wagon wheel in closed form, parametrised by arc length s [m] (a Path
/// of path_carrot.h). Piece 2i is spoke i outwards, piece 2i+1 back.
struct WagonWheelPath {
  Point2 centre_m{0.0, 0.0};
  double radius_m = 0.0;  ///< [m] R
  double phase_rad = 0.0;
  int spokes = 0;

  /// [rad] Direction of spoke i from the centre.
  [[nodiscard]] double spokeAngle(int i) const noexcept;
  [[nodiscard]] double begin() const noexcept { return 0.0; }
  [[nodiscard]] double end() const noexcept { return 2.0 * spokes * radius_m; }
  [[nodiscard]] Point2 point(double s) const noexcept;
  [[nodiscard]] double advance(double s, double ds_m) const noexcept { return s + ds_m; }
  [[nodiscard]] int segment(double s) const noexcept;
  [[nodiscard]] double segmentStart(int k) const noexcept { return k * radius_m; }
};

/// `spokes` legs out to max_radius and back to the centre, evenly spaced in angle.
class WagonWheelPattern final : public SearchPattern {
 public:
  void start(const PatternParams& params, const Pose2& pose) noexcept override;
  PatternGoal update(const Pose2& pose) noexcept override;
  [[nodiscard]] double progress() const noexcept override;
  void skipAhead(double distance_m) noexcept override { skipCarrot(path_, distance_m, carrot_); }
  [[nodiscard]] const WagonWheelPath& path() const noexcept { return path_; }

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  PatternParams p_{};
  WagonWheelPath path_{};
  CarrotState carrot_{};  // carrot_.u: arc length along the path [m]
};

}  // namespace trench_finder::core
