// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/reactive_pattern.h"

#include <algorithm>
#include <cmath>

#include "checkpoint_fields.h"

namespace trench_finder::core {
namespace {

bool validBounds(const Box2& b) noexcept {
  return std::isfinite(b.west_m) && std::isfinite(b.east_m) && std::isfinite(b.south_m) &&
         std::isfinite(b.north_m) && b.west_m < b.east_m && b.south_m < b.north_m;
}

/// Edges the vehicle is within `margin` of, or beyond.
struct NearEdges {
  bool west = false;
  bool east = false;
  bool south = false;
  bool north = false;
};

NearEdges nearEdges(const Box2& b, const Point2& p, double margin) noexcept {
  return {p.x() < b.west_m + margin, p.x() > b.east_m - margin, p.y() < b.south_m + margin,
          p.y() > b.north_m - margin};
}

/// True when `heading` points out through one of the edges in `near`.
bool pointsOut(const NearEdges& near, double heading) noexcept {
  const double c = std::cos(heading);
  const double s = std::sin(heading);
  return (near.west && c < 0.0) || (near.east && c > 0.0) || (near.south && s < 0.0) ||
         (near.north && s > 0.0);
}

/// True when `heading` points in through every edge in `near`.
bool pointsIn(const NearEdges& near, double heading) noexcept {
  const double c = std::cos(heading);
  const double s = std::sin(heading);
  return (!near.west || c > 0.0) && (!near.east || c < 0.0) && (!near.south || s > 0.0) &&
         (!near.north || s < 0.0);
}

}  // namespace

ReactivePattern::ReactivePattern(std::uint64_t seed) noexcept : state_(seed) {}

double ReactivePattern::nextUniform() noexcept {
  state_ += 0x9E3779B97F4A7C15ULL;
  std::uint64_t z = state_;
  z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
  z ^= z >> 31U;
  return static_cast<double>(z >> 11U) * 0x1.0p-53;
}

void ReactivePattern::start(const PatternParams& params, const Pose2& /*pose*/) noexcept {
  p_ = params;
  bounces_ = 0;
  heading_rad_ = wrapAngle(kTwoPi * nextUniform() - kPi);
}

void ReactivePattern::skipAhead(double /*distance_m*/) noexcept {
  heading_rad_ = wrapAngle(kTwoPi * nextUniform() - kPi);
  ++bounces_;
}

PatternGoal ReactivePattern::update(const Pose2& pose) noexcept {
  PatternGoal goal;
  goal.kind = PatternGoal::Kind::kHeading;
  const Box2& b = p_.bounds;
  const Point2& v = pose.position_m;
  if (validBounds(b) && std::isfinite(v.x()) && std::isfinite(v.y())) {
    const double lookahead =
        std::isfinite(p_.lookahead_m) && p_.lookahead_m > 0.0 ? p_.lookahead_m : 0.0;
    const double margin = std::min(lookahead, 0.25 * std::min(b.width_m(), b.height_m()));
    const NearEdges near = nearEdges(b, v, margin);
    if (pointsOut(near, heading_rad_)) {
      const double to_centre = bearing(v, b.centre());
      double heading = to_centre;
      for (int i = 0; i < kReactiveRedraws; ++i) {
        const double h = wrapAngle(to_centre + (2.0 * nextUniform() - 1.0) * kReactiveConeRad);
        if (pointsIn(near, h)) {
          heading = h;
          break;
        }
      }
      heading_rad_ = heading;
      ++bounces_;
    }
  }
  goal.heading_rad = heading_rad_;
  return goal;
}

void ReactivePattern::checkpoint(CheckpointArchive& a) noexcept {
  a.field(p_);
  a.field(state_);
  a.field(heading_rad_);
  a.field(bounces_);
}

}  // namespace trench_finder::core
