// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/sim/current_field.h"

#include <cmath>

namespace trench_finder::sim {

core::Point2 CurrentField::velocity(const core::Point2& position_m) const noexcept {
  core::Point2 v = p_.constant_mps;
  if (p_.shear_east_per_north_per_s != 0.0) {
    v.x() += p_.shear_east_per_north_per_s * (position_m.y() - p_.shear_reference_north_m);
  }
  if (p_.gyre_radius_m > 0.0 && p_.gyre_peak_speed_mps != 0.0) {
    const core::Point2 d = position_m - p_.gyre_centre_m;
    const double r2 = d.squaredNorm();
    const double radius2 = p_.gyre_radius_m * p_.gyre_radius_m;
    // Tangential speed / r: solid body (peak * r / R) inside, peak * R / r outside.
    const double omega = r2 <= radius2 ? p_.gyre_peak_speed_mps / p_.gyre_radius_m
                                       : p_.gyre_peak_speed_mps * p_.gyre_radius_m / r2;
    v += omega * core::Point2{-d.y(), d.x()};  // counter-clockwise for a positive peak
  }
  return v;
}

}  // namespace trench_finder::sim
