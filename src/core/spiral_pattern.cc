// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/spiral_pattern.h"

#include <algorithm>
#include <cmath>

#include "checkpoint_fields.h"

namespace trench_finder::core {

Point2 SpiralPath::point(double theta) const noexcept {
  const double r = a_m * theta;
  const double angle = theta + phase_rad;
  return {centre_m.x() + r * std::cos(angle), centre_m.y() + r * std::sin(angle)};
}

double SpiralPath::arcLength(double theta) const noexcept {
  return 0.5 * a_m * (theta * std::sqrt(1.0 + theta * theta) + std::asinh(theta));
}

double SpiralPath::advance(double theta, double ds_m) const noexcept {
  // Newton on arcLength(), which is increasing and convex: from the right
  // of the root it converges monotonically; the first-order start
  // ds = sqrt(r^2 + a^2) dtheta lies right of it (or one step takes it there).
  const double target = arcLength(theta) + ds_m;
  double t = theta + ds_m / (a_m * std::sqrt(1.0 + theta * theta));
  for (int i = 0; i < 50; ++i) {
    const double f = arcLength(t) - target;
    t -= f / (a_m * std::sqrt(1.0 + t * t));
    if (std::fabs(f) <= 1e-9 * (1.0 + target)) break;
  }
  return std::max(t, theta);
}

void SpiralPattern::start(const PatternParams& params, const Pose2& pose) noexcept {
  p_ = params;
  carrot_ = CarrotState{};  // done
  if (!isValidPathParams(params)) return;
  const Box2& b = params.bounds;
  double radius_m = params.max_radius_m;
  if (radius_m <= 0.0) {  // until the farthest corner of the bounds
    const double dx = std::max(std::fabs(b.west_m - params.centre_m.x()),
                               std::fabs(b.east_m - params.centre_m.x()));
    const double dy = std::max(std::fabs(b.south_m - params.centre_m.y()),
                               std::fabs(b.north_m - params.centre_m.y()));
    radius_m = std::hypot(dx, dy);
  }
  const double a = params.interval_m;
  path_.centre_m = params.centre_m;
  path_.a_m = a;
  path_.theta_end = radius_m / a;
  path_.theta_begin = std::min(kSpiralStartRadiusM / a, path_.theta_end);
  const double theta_ahead = std::clamp(params.lookahead_m / a, path_.theta_begin, path_.theta_end);
  const double heading = std::isfinite(pose.heading_rad) ? pose.heading_rad : 0.0;
  path_.phase_rad = wrapAngle(heading - theta_ahead);
  resetCarrot(carrot_, path_.theta_begin, 0, b, pose.position_m);
}

PatternGoal SpiralPattern::update(const Pose2& pose) noexcept {
  return followCarrot(path_, p_.bounds, p_.lookahead_m, pose, carrot_);
}

double SpiralPattern::progress() const noexcept {
  if (carrot_.done) return 1.0;
  const double l0 = path_.arcLength(path_.theta_begin);
  const double total = path_.arcLength(path_.theta_end) - l0;
  if (!(total > 0.0)) return 0.0;
  return std::clamp((path_.arcLength(carrot_.u) - l0) / total, 0.0, 1.0);
}

void SpiralPattern::checkpoint(CheckpointArchive& a) noexcept {
  a.field(p_);
  a.field(path_);
  a.field(carrot_);
}

}  // namespace trench_finder::core
