// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Water currents: a constant vector plus optional spatially varying parts
// (a linear shear and a circular gyre), steady in time. They move the
// vehicle but no sensor sees them.
#pragma once

#include "trench_finder/core/geometry.h"

namespace trench_finder::sim {

struct CurrentParams {
  core::Point2 constant_mps{0.0, 0.0};  ///< x = East, y = North [m/s]
  /// Shear: adds d(u_east)/d(north) * (y - y_ref) to the East component.
  double shear_east_per_north_per_s = 0.0;
  double shear_reference_north_m = 0.0;
  /// Gyre: solid-body rotation inside `gyre_radius_m` of `gyre_centre_m`,
  /// peak tangential speed at its edge, decaying as 1/r outside;
  /// positive = counter-clockwise.
  core::Point2 gyre_centre_m{0.0, 0.0};
  double gyre_radius_m = 0.0;  ///< 0 = no gyre
  double gyre_peak_speed_mps = 0.0;
};

class CurrentField {
 public:
  explicit CurrentField(const CurrentParams& params = {}) noexcept : p_(params) {}
  [[nodiscard]] core::Point2 velocity(const core::Point2& position_m) const noexcept;

 private:
  CurrentParams p_;
};

}  // namespace trench_finder::sim
