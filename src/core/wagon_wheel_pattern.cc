// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/wagon_wheel_pattern.h"

#include <algorithm>
#include <cmath>

#include "checkpoint_fields.h"

namespace trench_finder::core {

double WagonWheelPath::spokeAngle(int i) const noexcept {
  return wrapAngle(phase_rad + kTwoPi * i / spokes);
}

int WagonWheelPath::segment(double s) const noexcept {
  if (spokes <= 0 || !(radius_m > 0.0)) return 0;
  const int k = static_cast<int>(std::floor(std::max(s, 0.0) / radius_m));
  return std::clamp(k, 0, 2 * spokes - 1);
}

Point2 WagonWheelPath::point(double s) const noexcept {
  if (spokes <= 0) return centre_m;
  s = std::clamp(s, 0.0, end());
  const int k = segment(s);
  const double along = std::clamp(s - k * radius_m, 0.0, radius_m);
  const double r = (k % 2 == 0) ? along : radius_m - along;
  const double angle = spokeAngle(k / 2);
  return {centre_m.x() + r * std::cos(angle), centre_m.y() + r * std::sin(angle)};
}

void WagonWheelPattern::start(const PatternParams& params, const Pose2& pose) noexcept {
  p_ = params;
  carrot_ = CarrotState{};  // done
  path_ = WagonWheelPath{};
  if (!isValidPathParams(params) || params.spokes < 1) return;
  double radius_m = params.max_radius_m;
  if (radius_m <= 0.0) {  // to the nearest edge of the bounds
    const Box2& b = params.bounds;
    const Point2& c = params.centre_m;
    radius_m = std::min({c.x() - b.west_m, b.east_m - c.x(), c.y() - b.south_m, b.north_m - c.y()});
    radius_m = std::max(radius_m, params.interval_m);
  }
  path_.centre_m = params.centre_m;
  path_.radius_m = radius_m;
  path_.phase_rad = std::isfinite(pose.heading_rad) ? wrapAngle(pose.heading_rad) : 0.0;
  path_.spokes = params.spokes;
  resetCarrot(carrot_, 0.0, 0, params.bounds, pose.position_m);
}

PatternGoal WagonWheelPattern::update(const Pose2& pose) noexcept {
  return followCarrot(path_, p_.bounds, p_.lookahead_m, pose, carrot_);
}

double WagonWheelPattern::progress() const noexcept {
  if (carrot_.done) return 1.0;
  const double total = path_.end();
  return total > 0.0 ? std::clamp(carrot_.u / total, 0.0, 1.0) : 0.0;
}

void WagonWheelPattern::checkpoint(CheckpointArchive& a) noexcept {
  a.field(p_);
  a.field(path_);
  a.field(carrot_);
}

}  // namespace trench_finder::core
