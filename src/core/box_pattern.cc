// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/box_pattern.h"

#include <algorithm>
#include <cmath>

#include "checkpoint_fields.h"

namespace trench_finder::core {
namespace {

/// Unit direction of leg k in the local frame (x along the first leg), CCW.
void legDirection(int k, double& dx, double& dy) noexcept {
  switch (k % 4) {
    case 0:
      dx = 1.0;
      dy = 0.0;
      break;
    case 1:
      dx = 0.0;
      dy = 1.0;
      break;
    case 2:
      dx = -1.0;
      dy = 0.0;
      break;
    default:
      dx = 0.0;
      dy = -1.0;
      break;
  }
}

}  // namespace

double BoxPath::legLength(int k) const noexcept {
  const int pair = k / 2;  // legs 2m and 2m+1 have length (m+1) interval
  return interval_m * (pair + 1.0);
}

double BoxPath::segmentStart(int k) const noexcept {
  const int pair = k / 2;
  const double m = pair;
  return k % 2 == 0 ? interval_m * m * (m + 1.0) : interval_m * (m + 1.0) * (m + 1.0);
}

Point2 BoxPath::toWorld(double x_local, double y_local) const noexcept {
  // Rotate the local frame by first_axis quarter turns, scale by the interval.
  double ex = 1.0;
  double ey = 0.0;
  legDirection(first_axis, ex, ey);
  return {centre_m.x() + interval_m * (ex * x_local - ey * y_local),
          centre_m.y() + interval_m * (ey * x_local + ex * y_local)};
}

Point2 BoxPath::vertex(int k) const noexcept {
  // In units of the interval: P(4q) = (-q, -q), P(4q+1) = (q+1, -q),
  // P(4q+2) = (q+1, q+1), P(4q+3) = (-(q+1), q+1).
  const int square = k / 4;  // the square the vertex belongs to
  const double q = square;
  switch (k % 4) {
    case 0:
      return toWorld(-q, -q);
    case 1:
      return toWorld(q + 1.0, -q);
    case 2:
      return toWorld(q + 1.0, q + 1.0);
    default:
      return toWorld(-(q + 1.0), q + 1.0);
  }
}

int BoxPath::segment(double s) const noexcept {
  if (legs <= 0) return 0;
  // Invert segmentStart(): m(m+1) <= t, then correct the rounding.
  const double t = std::max(s, 0.0) / interval_m;
  int m = static_cast<int>(std::floor(0.5 * (std::sqrt(1.0 + 4.0 * t) - 1.0)));
  m = std::clamp(m, 0, legs / 2);
  while (m > 0 && segmentStart(2 * m) > s) --m;
  while (m < legs / 2 && segmentStart(2 * m + 2) <= s) ++m;
  const int k = segmentStart(2 * m + 1) <= s ? 2 * m + 1 : 2 * m;
  return std::min(k, legs - 1);
}

Point2 BoxPath::point(double s) const noexcept {
  if (legs <= 0) return centre_m;
  s = std::clamp(s, 0.0, end());
  const int k = segment(s);
  const double along = std::min(s - segmentStart(k), legLength(k)) / interval_m;
  const Point2 from = vertex(k);
  double dx = 0.0;
  double dy = 0.0;
  legDirection(k + first_axis, dx, dy);
  return {from.x() + interval_m * along * dx, from.y() + interval_m * along * dy};
}

void BoxPattern::start(const PatternParams& params, const Pose2& pose) noexcept {
  p_ = params;
  carrot_ = CarrotState{};  // done
  path_ = BoxPath{};
  if (!isValidPathParams(params)) return;
  const double i = params.interval_m;
  double squares = 0.0;
  if (params.max_radius_m > 0.0) {
    squares = std::floor(params.max_radius_m / i + 1e-9);
  } else {  // the square of half-size q i covers the bounds (Chebyshev distance)
    const Box2& b = params.bounds;
    const Point2& c = params.centre_m;
    const double half = std::max({std::fabs(b.west_m - c.x()), std::fabs(b.east_m - c.x()),
                                  std::fabs(b.south_m - c.y()), std::fabs(b.north_m - c.y())});
    squares = std::ceil(half / i - 1e-9);
  }
  squares = std::clamp(squares, 1.0, 1e6);
  const double heading = std::isfinite(pose.heading_rad) ? pose.heading_rad : 0.0;
  const int quarter = static_cast<int>(std::lround(wrapAngle(heading) / (0.5 * kPi)));  // -2..2
  path_.centre_m = params.centre_m;
  path_.interval_m = i;
  path_.first_axis = ((quarter % 4) + 4) % 4;
  path_.legs = 4 * static_cast<int>(squares);
  resetCarrot(carrot_, 0.0, 0, params.bounds, pose.position_m);
}

PatternGoal BoxPattern::update(const Pose2& pose) noexcept {
  return followCarrot(path_, p_.bounds, p_.lookahead_m, pose, carrot_);
}

double BoxPattern::progress() const noexcept {
  if (carrot_.done) return 1.0;
  const double total = path_.end();
  return total > 0.0 ? std::clamp(carrot_.u / total, 0.0, 1.0) : 0.0;
}

void BoxPattern::checkpoint(CheckpointArchive& a) noexcept {
  a.field(p_);
  a.field(path_);
  a.field(carrot_);
}

}  // namespace trench_finder::core
