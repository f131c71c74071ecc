// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Carrot following of a closed-form path, shared by the path patterns
// (spiral, lawnmower, box, wagon wheel).
//
// A Path is any type with these const noexcept members (u is the path
// parameter: arc length [m] for the polylines, theta [rad] for the spiral):
//   double begin(), end()                 parameter range, begin <= end
//   Point2 point(double u)                the path point at u
//   double advance(double u, double ds)   the parameter ~ds [m] of arc length past u
//   int    segment(double u)              index of the straight piece holding u
//                                         (non-decreasing in u; 0 for a curve)
//   double segmentStart(int k)            parameter of the vertex that starts piece k
//
// followCarrot() keeps a progress u that only moves forward. On each call:
//  1. Bounds: if point(u) is outside `bounds`, u skips ahead in steps of
//     max(distance from point(u) to bounds, lookahead/4) (a path cannot come
//     back sooner than that), then the re-entry is refined by bisection. The
//     re-entry point is a gate (below). No re-entry before end(): done.
//  2. Carrot: while point(u) is within lookahead_m of the vehicle, u moves on
//     in steps of lookahead/4.
//  3. Gates: the carrot does not pass a vertex (the start of the next piece)
//     or a re-entry point until the vehicle is within the acceptance radius
//     (carrotAcceptRadius(), lookahead/4, at least 1 m) of it. Without this
//     the carrot would cut every corner by about lookahead_m (and a wagon
//     wheel spoke, out and back on one line, would turn lookahead_m short).
//  4. Done: u == end() and the vehicle within the acceptance radius of the
//     end point.
// At most kCarrotMaxSteps steps per call (a long skip resumes on the next
// call). The returned point is always inside `bounds`: while a skip is under
// way the previous goal is returned. Real-time safe (no allocation).
//
// For the carrot to be reachable the lookahead should exceed about two
// turning radii of the vehicle (Table I: 15 m, Odyssey II about 5 m).
#pragma once

#include <algorithm>
#include <cmath>

#include "trench_finder/core/search_pattern.h"

namespace trench_finder::core {

/// Upper bound on path steps (carrot, skip and gate steps) per followCarrot() call.
constexpr int kCarrotMaxSteps = 4000;
/// Bisection steps refining a re-entry into the bounds.
constexpr int kCarrotBisections = 40;

/// The progress of a carrot along a path. Default: done (nothing started).
struct CarrotState {
  double u = 0.0;                ///< path parameter of the carrot; only moves forward
  int gate_segment = 0;          ///< the carrot may not enter a piece beyond this unaccepted
  bool hold = false;             ///< waiting at a re-entry point for the vehicle
  bool done = true;              ///< the path is complete (or was never started)
  Point2 last_goal_m{0.0, 0.0};  ///< the last point returned (always inside bounds)
};

/// [m] A gate (vertex, re-entry point, path end) is passed within this of the vehicle.
inline double carrotAcceptRadius(double lookahead_m) noexcept {
  return std::max(0.25 * lookahead_m, 1.0);
}

inline bool isFinite(const Point2& p) noexcept {
  return std::isfinite(p.x()) && std::isfinite(p.y());
}

/// True when all edges are finite and west < east, south < north.
inline bool isValidBox(const Box2& b) noexcept {
  return std::isfinite(b.west_m) && std::isfinite(b.east_m) && std::isfinite(b.south_m) &&
         std::isfinite(b.north_m) && b.west_m < b.east_m && b.south_m < b.north_m;
}

/// [m] Euclidean distance from p to the rectangle (0 inside or on the edge).
inline double distanceToBox(const Box2& b, const Point2& p) noexcept {
  const double dx = std::max({b.west_m - p.x(), 0.0, p.x() - b.east_m});
  const double dy = std::max({b.south_m - p.y(), 0.0, p.y() - b.north_m});
  return std::hypot(dx, dy);
}

/// The point of the rectangle nearest to p.
inline Point2 clampToBox(const Box2& b, const Point2& p) noexcept {
  return {std::clamp(p.x(), b.west_m, b.east_m), std::clamp(p.y(), b.south_m, b.north_m)};
}

/// The checks every path pattern makes in start(): finite values, interval_m
/// and lookahead_m > 0, a valid bounds box, a finite (any sign) max_radius_m.
inline bool isValidPathParams(const PatternParams& p) noexcept {
  return isFinite(p.centre_m) && std::isfinite(p.interval_m) && p.interval_m > 0.0 &&
         std::isfinite(p.lookahead_m) && p.lookahead_m > 0.0 && std::isfinite(p.max_radius_m) &&
         isValidBox(p.bounds);
}

/// Starts a carrot at parameter u0 of a path; the first fallback goal is the
/// vehicle's position clamped into the bounds.
inline void resetCarrot(CarrotState& state, double u0, int segment0, const Box2& bounds,
                        const Point2& vehicle_m) noexcept {
  state.u = u0;
  state.gate_segment = segment0;
  state.hold = false;
  state.done = false;
  state.last_goal_m = isFinite(vehicle_m) ? clampToBox(bounds, vehicle_m) : bounds.centre();
}

/// One carrot update (see the file comment). A non-finite pose changes
/// nothing and returns the previous goal.
/// Moves the carrot `distance_m` along the path, past any gate or hold
/// (SearchPattern::skipAhead). Real-time safe.
template <class Path>
void skipCarrot(const Path& path, double distance_m, CarrotState& state) noexcept {
  if (state.done) return;
  state.u = std::min(path.advance(state.u, distance_m), path.end());
  state.hold = false;
  state.gate_segment = path.segment(state.u);
  if (state.u >= path.end()) state.done = true;
}

template <class Path>
PatternGoal followCarrot(const Path& path, const Box2& bounds, double lookahead_m,
                         const Pose2& pose, CarrotState& state) noexcept {
  PatternGoal goal;  // kDone
  if (state.done) return goal;
  goal.kind = PatternGoal::Kind::kPoint;
  goal.point_m = state.last_goal_m;
  const Point2& vehicle = pose.position_m;
  if (!isFinite(vehicle)) return goal;

  const double step = 0.25 * lookahead_m;
  const double accept = carrotAcceptRadius(lookahead_m);
  const double end = path.end();
  int budget = kCarrotMaxSteps;
  bool blocked = false;  // the carrot waits at a vertex
  double u = std::min(state.u, end);
  Point2 carrot = path.point(u);
  while (budget > 0) {
    if (!bounds.contains(carrot)) {  // 1. skip the part outside the bounds
      double outside = u;
      while (budget > 0 && !bounds.contains(carrot) && u < end) {
        --budget;
        outside = u;
        u = std::min(path.advance(u, std::max(distanceToBox(bounds, carrot), step)), end);
        carrot = path.point(u);
      }
      if (!bounds.contains(carrot)) {
        state.u = u;
        if (u >= end) {
          state.done = true;
          return PatternGoal{};
        }
        return goal;  // out of steps: resume the skip on the next call
      }
      double lo = outside;
      double hi = u;
      for (int i = 0; i < kCarrotBisections; ++i) {
        const double mid = 0.5 * (lo + hi);
        (bounds.contains(path.point(mid)) ? hi : lo) = mid;
      }
      u = hi;
      carrot = path.point(u);
      state.gate_segment = path.segment(u);
      state.hold = true;
      blocked = false;
    }
    if (state.hold) {  // 3. a re-entry point is a gate
      if ((carrot - vehicle).norm() > accept) break;
      state.hold = false;
    }
    if (blocked || u >= end || (carrot - vehicle).norm() >= lookahead_m) break;
    --budget;  // 2. move the carrot on
    double next = std::min(path.advance(u, step), end);
    while (path.segment(next) > state.gate_segment) {  // 3. vertices are gates
      const double vertex = path.segmentStart(state.gate_segment + 1);
      if (budget <= 0 || (path.point(vertex) - vehicle).norm() > accept) {
        next = vertex;
        blocked = true;
        break;
      }
      --budget;
      ++state.gate_segment;
    }
    u = next;
    carrot = path.point(u);
  }
  state.u = u;
  if (!bounds.contains(carrot)) return goal;              // out of steps just past the bounds
  if (u >= end && (carrot - vehicle).norm() <= accept) {  // 4. done
    state.done = true;
    return PatternGoal{};
  }
  state.last_goal_m = carrot;
  goal.point_m = carrot;
  return goal;
}

}  // namespace trench_finder::core
