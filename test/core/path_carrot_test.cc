// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/path_carrot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace trench_finder::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A polyline through up to 4 vertices, parametrised by arc length.
struct Polyline {
  Point2 v[4];
  int n = 2;

  [[nodiscard]] double length(int k) const { return (v[k + 1] - v[k]).norm(); }
  [[nodiscard]] double begin() const noexcept { return 0.0; }
  [[nodiscard]] double end() const noexcept { return segmentStart(n - 1); }
  [[nodiscard]] double segmentStart(int k) const noexcept {
    double s = 0.0;
    for (int i = 0; i < k && i < n - 1; ++i) s += length(i);
    return s;
  }
  [[nodiscard]] int segment(double s) const noexcept {
    int k = 0;
    while (k < n - 2 && s >= segmentStart(k + 1)) ++k;
    return k;
  }
  [[nodiscard]] Point2 point(double s) const noexcept {
    s = std::clamp(s, 0.0, end());
    const int k = segment(s);
    const double t = (s - segmentStart(k)) / length(k);
    return v[k] + std::min(t, 1.0) * (v[k + 1] - v[k]);
  }
  [[nodiscard]] double advance(double s, double ds) const noexcept { return s + ds; }
};

Polyline lPath() {  // 100 m East, then 100 m North
  Polyline p;
  p.v[0] = {0.0, 0.0};
  p.v[1] = {100.0, 0.0};
  p.v[2] = {100.0, 100.0};
  p.n = 3;
  return p;
}

Polyline uPath() {  // 100 m East, 50 m North, 100 m West
  Polyline p;
  p.v[0] = {0.0, 0.0};
  p.v[1] = {100.0, 0.0};
  p.v[2] = {100.0, 50.0};
  p.v[3] = {0.0, 50.0};
  p.n = 4;
  return p;
}

const Box2 kWide{-1000.0, -1000.0, 1000.0, 1000.0};

Pose2 at(double x, double y) {
  Pose2 p;
  p.position_m = {x, y};
  return p;
}

CarrotState started(const Box2& bounds, const Point2& vehicle) {
  CarrotState s;
  resetCarrot(s, 0.0, 0, bounds, vehicle);
  return s;
}

/// Moves the vehicle from `from` to `to` in 0.5 m steps, updating the carrot
/// at each; returns the last goal (the carrot only moves on while the
/// vehicle is near it, so a vehicle cannot just jump ahead).
template <class Path>
PatternGoal walk(const Path& path, const Box2& bounds, CarrotState& state, const Point2& from,
                 const Point2& to) {
  const int n = static_cast<int>(std::ceil((to - from).norm() / 0.5));
  PatternGoal g;
  for (int i = 0; i <= n; ++i) {
    const double t = n > 0 ? static_cast<double>(i) / n : 1.0;
    g = followCarrot(path, bounds, 15.0,
                     at(from.x() + t * (to.x() - from.x()), from.y() + t * (to.y() - from.y())),
                     state);
    if (g.kind == PatternGoal::Kind::kDone) break;
  }
  return g;
}

TEST(PathCarrot, GivenDefaultStateWhenFollowedThenDone) {
  CarrotState state;
  EXPECT_EQ(followCarrot(lPath(), kWide, 15.0, at(0, 0), state).kind, PatternGoal::Kind::kDone);
}

TEST(PathCarrot, GivenVehicleAtPathStartWhenUpdatedThenCarrotIsLookaheadAhead) {
  CarrotState state = started(kWide, {0, 0});
  const PatternGoal g = followCarrot(lPath(), kWide, 15.0, at(0, 0), state);
  ASSERT_EQ(g.kind, PatternGoal::Kind::kPoint);
  EXPECT_NEAR(g.point_m.x(), 15.0, 1e-9);
  EXPECT_NEAR(g.point_m.y(), 0.0, 1e-9);
}

TEST(PathCarrot, GivenVehicleFarFromPathWhenUpdatedThenCarrotWaitsAtStart) {
  CarrotState state = started(kWide, {-200, 300});
  const PatternGoal g = followCarrot(lPath(), kWide, 15.0, at(-200, 300), state);
  ASSERT_EQ(g.kind, PatternGoal::Kind::kPoint);
  EXPECT_NEAR(g.point_m.norm(), 0.0, 1e-9);
}

TEST(PathCarrot, GivenVehicleMovesBackWhenUpdatedThenCarrotNeverMovesBack) {
  CarrotState state = started(kWide, {0, 0});
  const PatternGoal ahead = walk(lPath(), kWide, state, {0, 0}, {40, 0});
  EXPECT_GE(ahead.point_m.x(), 55.0);  // lookahead .. lookahead + one step (3.75 m) ahead
  EXPECT_LT(ahead.point_m.x(), 58.75 + 1e-9);
  const PatternGoal g = followCarrot(lPath(), kWide, 15.0, at(0, 0), state);
  EXPECT_EQ(g.point_m, ahead.point_m);
}

TEST(PathCarrot, GivenCornerWithinLookaheadWhenVehicleNotAtCornerThenCarrotHoldsAtCorner) {
  CarrotState state = started(kWide, {0, 0});
  const PatternGoal g = walk(lPath(), kWide, state, {0, 0}, {90, 0});
  EXPECT_NEAR((g.point_m - Point2(100, 0)).norm(), 0.0, 1e-9);  // not cut towards (100, 15)
}

TEST(PathCarrot, GivenVehicleWithinAcceptanceOfCornerWhenUpdatedThenCarrotTurnsTheCorner) {
  CarrotState state = started(kWide, {0, 0});
  (void)walk(lPath(), kWide, state, {0, 0}, {90, 0});
  const PatternGoal g = followCarrot(lPath(), kWide, 15.0, at(97, 0), state);
  EXPECT_NEAR(g.point_m.x(), 100.0, 1e-9);
  EXPECT_GT(g.point_m.y(), 10.0);
  EXPECT_LT((g.point_m - Point2(97, 0)).norm(), 15.0 + 3.75 + 1e-9);
}

TEST(PathCarrot, GivenPathLeavingAndReenteringBoundsWhenCarrotReachesEdgeThenGoalIsTheReentry) {
  const Box2 bounds{-10.0, -10.0, 60.0, 60.0};
  CarrotState state = started(bounds, {0, 0});
  const PatternGoal g = walk(uPath(), bounds, state, {0, 0}, {50, 0});
  ASSERT_EQ(g.kind, PatternGoal::Kind::kPoint);
  EXPECT_NEAR(g.point_m.x(), 60.0, 1e-6);  // (60, 50): where the west-bound leg re-enters
  EXPECT_NEAR(g.point_m.y(), 50.0, 1e-9);
  EXPECT_TRUE(bounds.contains(g.point_m));
}

TEST(PathCarrot, GivenReentryPointWhenVehicleNotThereYetThenCarrotWaitsThere) {
  const Box2 bounds{-10.0, -10.0, 60.0, 60.0};
  CarrotState state = started(bounds, {0, 0});
  (void)walk(uPath(), bounds, state, {0, 0}, {50, 0});
  const PatternGoal g = followCarrot(uPath(), bounds, 15.0, at(55, 45), state);  // 7 m away
  EXPECT_NEAR((g.point_m - Point2(60, 50)).norm(), 0.0, 1e-6);
  const PatternGoal h = followCarrot(uPath(), bounds, 15.0, at(59, 49), state);
  EXPECT_LT(h.point_m.x(), 50.0);  // released: the carrot runs on West
}

TEST(PathCarrot, GivenPathThatNeverComesBackWhenCarrotLeavesBoundsThenDone) {
  const Box2 bounds{-10.0, -10.0, 60.0, 60.0};
  CarrotState state = started(bounds, {0, 0});
  EXPECT_EQ(walk(lPath(), bounds, state, {0, 0}, {50, 0}).kind, PatternGoal::Kind::kDone);
  EXPECT_TRUE(state.done);
}

TEST(PathCarrot, GivenCarrotAtPathEndWhenVehicleNotThereThenNotDoneUntilItArrives) {
  CarrotState state = started(kWide, {0, 0});
  (void)walk(lPath(), kWide, state, {0, 0}, {97, 0});  // past the corner
  PatternGoal g = walk(lPath(), kWide, state, {100, 0}, {100, 90});
  ASSERT_EQ(g.kind, PatternGoal::Kind::kPoint);
  EXPECT_NEAR((g.point_m - Point2(100, 100)).norm(), 0.0, 1e-9);
  g = followCarrot(lPath(), kWide, 15.0, at(100, 95), state);
  EXPECT_EQ(g.kind, PatternGoal::Kind::kPoint);  // 5 m > 3.75 m acceptance
  g = followCarrot(lPath(), kWide, 15.0, at(100, 97), state);
  EXPECT_EQ(g.kind, PatternGoal::Kind::kDone);
  EXPECT_EQ(followCarrot(lPath(), kWide, 15.0, at(0, 0), state).kind, PatternGoal::Kind::kDone);
}

TEST(PathCarrot, GivenNaNPoseWhenUpdatedThenPreviousGoalAndStateUnchanged) {
  CarrotState state = started(kWide, {0, 0});
  const PatternGoal g = walk(lPath(), kWide, state, {0, 0}, {30, 0});
  const double u = state.u;
  const PatternGoal h = followCarrot(lPath(), kWide, 15.0, at(kNaN, 0), state);
  EXPECT_EQ(h.kind, PatternGoal::Kind::kPoint);
  EXPECT_EQ(h.point_m, g.point_m);
  EXPECT_EQ(state.u, u);
}

/// 50 km just outside the bounds (1 m south of them), then back in.
struct LongDetour {
  [[nodiscard]] double begin() const noexcept { return 0.0; }
  [[nodiscard]] double end() const noexcept { return 50010.0; }
  [[nodiscard]] Point2 point(double s) const noexcept {
    return s < 50000.0 ? Point2(s, -1.0) : Point2(50000.0, -1.0 + (s - 50000.0));
  }
  [[nodiscard]] double advance(double s, double ds) const noexcept { return s + ds; }
  [[nodiscard]] int segment(double s) const noexcept { return s < 50000.0 ? 0 : 1; }
  [[nodiscard]] double segmentStart(int k) const noexcept { return k == 0 ? 0.0 : 50000.0; }
};

TEST(PathCarrot, GivenSkipLongerThanStepBudgetWhenUpdatedThenInsideGoalsUntilTheSkipEnds) {
  const Box2 bounds{-10.0, 0.0, 60000.0, 100.0};
  CarrotState state = started(bounds, {0, 5});
  int calls = 0;
  PatternGoal g;
  do {
    g = followCarrot(LongDetour{}, bounds, 15.0, at(0, 5), state);
    ++calls;
    ASSERT_EQ(g.kind, PatternGoal::Kind::kPoint);
    ASSERT_TRUE(bounds.contains(g.point_m));
  } while (calls < 20 && g.point_m.x() < 1.0);
  EXPECT_GT(calls, 2);   // 50 km in 3.75 m steps does not fit one call
  EXPECT_LT(calls, 10);  // but progresses kCarrotMaxSteps per call
  EXPECT_NEAR(g.point_m.x(), 50000.0, 1e-6);
  EXPECT_NEAR(g.point_m.y(), 0.0, 1e-6);
}

TEST(PathCarrot, GivenSmallLookaheadWhenAcceptRadiusThenAtLeastOneMetre) {
  EXPECT_DOUBLE_EQ(carrotAcceptRadius(15.0), 3.75);
  EXPECT_DOUBLE_EQ(carrotAcceptRadius(2.0), 1.0);
}

TEST(PathCarrot, GivenPointsAroundBoxWhenDistanceThenEuclideanToNearestEdge) {
  const Box2 b{0.0, 0.0, 10.0, 5.0};
  EXPECT_DOUBLE_EQ(distanceToBox(b, {5, 2}), 0.0);
  EXPECT_DOUBLE_EQ(distanceToBox(b, {10, 5}), 0.0);
  EXPECT_DOUBLE_EQ(distanceToBox(b, {13, 2}), 3.0);
  EXPECT_DOUBLE_EQ(distanceToBox(b, {13, 9}), 5.0);
  EXPECT_DOUBLE_EQ(distanceToBox(b, {-3, -4}), 5.0);
  EXPECT_EQ(clampToBox(b, {13, -9}), Point2(10, 0));
}

TEST(PathCarrot, GivenBadBoxesAndParamsWhenValidatedThenRejected) {
  EXPECT_TRUE(isValidBox({0, 0, 1, 1}));
  EXPECT_FALSE(isValidBox({0, 0, 0, 1}));
  EXPECT_FALSE(isValidBox({1, 0, 0, 1}));
  EXPECT_FALSE(isValidBox({0, kNaN, 1, 1}));
  EXPECT_FALSE(isValidBox(Box2{}));
  PatternParams p;
  p.bounds = {0, 0, 100, 100};
  EXPECT_TRUE(isValidPathParams(p));
  PatternParams q = p;
  q.interval_m = 0.0;
  EXPECT_FALSE(isValidPathParams(q));
  q = p;
  q.lookahead_m = kNaN;
  EXPECT_FALSE(isValidPathParams(q));
  q = p;
  q.max_radius_m = kNaN;
  EXPECT_FALSE(isValidPathParams(q));
  q = p;
  q.centre_m.x() = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(isValidPathParams(q));
}

}  // namespace
}  // namespace trench_finder::core
