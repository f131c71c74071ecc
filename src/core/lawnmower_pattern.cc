// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/lawnmower_pattern.h"

#include <algorithm>
#include <cmath>

#include "checkpoint_fields.h"

namespace trench_finder::core {

double LawnmowerPath::laneOffset(int k) const noexcept {
  return k < regular_lanes ? k * interval_m : extra_offset_m;
}

double LawnmowerPath::laneStart(int k) const noexcept {
  // Every lane before k plus the steps between the lanes.
  return k * lane_m + laneOffset(k);
}

int LawnmowerPath::laneAt(double s) const noexcept {
  if (extra_lane && s >= laneStart(regular_lanes)) return regular_lanes;
  const int k = static_cast<int>(std::floor(s / (lane_m + interval_m)));
  return std::clamp(k, 0, regular_lanes - 1);
}

double LawnmowerPath::end() const noexcept {
  const int last = lanes() - 1;
  return laneStart(last) + lane_m;
}

Point2 LawnmowerPath::point(double s) const noexcept {
  s = std::clamp(s, 0.0, end());
  const int k = laneAt(s);
  const double along = s - laneStart(k);
  const double sign = (k % 2 == 0) ? dir_x : -dir_x;
  const double x_begin = (k % 2 == 0) ? x0_m : x0_m + dir_x * lane_m;
  if (along <= lane_m) return {x_begin + sign * along, y0_m + dir_y * laneOffset(k)};
  // On the step to lane k + 1.
  const double step = std::min(along - lane_m, laneOffset(k + 1) - laneOffset(k));
  return {x_begin + sign * lane_m, y0_m + dir_y * (laneOffset(k) + step)};
}

int LawnmowerPath::segment(double s) const noexcept {
  const int k = laneAt(s);
  return s - laneStart(k) <= lane_m ? 2 * k : 2 * k + 1;
}

double LawnmowerPath::segmentStart(int k) const noexcept {
  const int lane = std::clamp(k / 2, 0, lanes() - 1);
  return laneStart(lane) + (k % 2 == 0 ? 0.0 : lane_m);
}

void LawnmowerPattern::start(const PatternParams& params, const Pose2& pose) noexcept {
  p_ = params;
  carrot_ = CarrotState{};  // done
  area_ = Box2{};
  if (!isValidPathParams(params)) return;
  area_ = params.bounds;
  if (params.max_radius_m > 0.0) {
    const Point2& c = params.centre_m;
    const double r = params.max_radius_m;
    area_.west_m = std::max(area_.west_m, c.x() - r);
    area_.east_m = std::min(area_.east_m, c.x() + r);
    area_.south_m = std::max(area_.south_m, c.y() - r);
    area_.north_m = std::min(area_.north_m, c.y() + r);
    if (!isValidBox(area_)) return;  // the square misses the bounds
  }
  const double i = params.interval_m;
  const double inset_x = std::min(0.5 * i, 0.5 * area_.width_m());
  const double inset_y = std::min(0.5 * i, 0.5 * area_.height_m());
  const double x_lo = area_.west_m + inset_x;
  const double x_hi = area_.east_m - inset_x;
  const double y_lo = area_.south_m + inset_y;
  const double y_hi = area_.north_m - inset_y;
  const Point2 v = isFinite(pose.position_m) ? pose.position_m : area_.centre();
  const bool from_west = v.x() - area_.west_m <= area_.east_m - v.x();
  const bool from_south = v.y() - area_.south_m <= area_.north_m - v.y();

  path_ = LawnmowerPath{};
  path_.interval_m = i;
  path_.lane_m = x_hi - x_lo;
  path_.x0_m = from_west ? x_lo : x_hi;
  path_.dir_x = from_west ? 1.0 : -1.0;
  path_.y0_m = from_south ? y_lo : y_hi;
  path_.dir_y = from_south ? 1.0 : -1.0;
  const double span = y_hi - y_lo;
  path_.regular_lanes = static_cast<int>(std::floor(std::min(span / i, 1e7) + 1e-9)) + 1;
  const double left_over = span - (path_.regular_lanes - 1) * i;
  path_.extra_lane = left_over > 0.25 * i;
  path_.extra_offset_m = span;
  resetCarrot(carrot_, 0.0, 0, params.bounds, pose.position_m);
}

PatternGoal LawnmowerPattern::update(const Pose2& pose) noexcept {
  return followCarrot(path_, p_.bounds, p_.lookahead_m, pose, carrot_);
}

double LawnmowerPattern::progress() const noexcept {
  if (carrot_.done) return 1.0;
  const double total = path_.end();
  return total > 0.0 ? std::clamp(carrot_.u / total, 0.0, 1.0) : 0.0;
}

void LawnmowerPattern::checkpoint(CheckpointArchive& a) noexcept {
  a.field(p_);
  a.field(area_);
  a.field(path_);
  a.field(carrot_);
}

}  // namespace trench_finder::core
