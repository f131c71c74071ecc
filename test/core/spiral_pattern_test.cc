// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/spiral_pattern.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "support/pattern_loop.h"

namespace trench_finder::core {
namespace {

using pattern_test::coveredFraction;
using pattern_test::LoopRun;
using pattern_test::runClosedLoop;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kA = 15.75;  // Table I

PatternParams openWater(double max_radius_m) {
  PatternParams p;
  p.centre_m = {0.0, 0.0};
  p.interval_m = kA;
  p.max_radius_m = max_radius_m;
  p.bounds = {-2000.0, -2000.0, 2000.0, 2000.0};
  p.lookahead_m = 15.0;
  return p;
}

Pose2 pose(double x, double y, double heading) {
  Pose2 p;
  p.position_m = {x, y};
  p.heading_rad = heading;
  return p;
}

/// Radii at which the track crosses the ray from `centre` at angle `ray`, outwards of `min_r`.
std::vector<double> rayCrossings(const std::vector<Point2>& track, const Point2& centre, double ray,
                                 double min_r) {
  const Point2 d(std::cos(ray), std::sin(ray));
  std::vector<double> radii;
  for (size_t i = 1; i < track.size(); ++i) {
    const Point2 a = track[i - 1] - centre;
    const Point2 b = track[i] - centre;
    const double ca = d.x() * a.y() - d.y() * a.x();
    const double cb = d.x() * b.y() - d.y() * b.x();
    if (ca < 0.0 && cb >= 0.0 && d.dot(b) > min_r) {
      const double t = ca / (ca - cb);
      radii.push_back(d.dot(a + t * (b - a)));
    }
  }
  return radii;
}

TEST(SpiralPattern, GivenPathWhenOneLapApartThenRadiiDifferByTwoPiA) {
  SpiralPattern s;
  s.start(openWater(500.0), pose(0, 0, 0.3));
  const SpiralPath& path = s.path();
  for (int i = 0; i < 15; ++i) {
    const double theta = 1.0 + 1.7 * i;
    const double r0 = path.point(theta).norm();
    const double r1 = path.point(theta + kTwoPi).norm();
    EXPECT_NEAR(r1 - r0, kTwoPi * kA, 1e-9);
    // Same direction from the centre one lap later.
    EXPECT_NEAR(headingChange(bearing(path.centre_m, path.point(theta)),
                              bearing(path.centre_m, path.point(theta + kTwoPi))),
                0.0, 1e-9);
  }
  EXPECT_NEAR(path.point(path.begin()).norm(), kSpiralStartRadiusM, 1e-9);
  EXPECT_NEAR(path.point(path.end()).norm(), 500.0, 1e-9);
}

TEST(SpiralPattern, GivenArcLengthStepWhenAdvancedThenArcLengthGrowsByTheStep) {
  SpiralPath path;
  path.a_m = kA;
  path.theta_end = 100.0;
  for (double theta : {0.0, 0.2, 3.0, 40.0}) {
    for (double ds : {0.5, 3.75, 200.0}) {
      const double t = path.advance(theta, ds);
      EXPECT_NEAR(path.arcLength(t) - path.arcLength(theta), ds, 1e-6 * ds);
    }
  }
  // Numerical check of arcLength() itself on a short piece.
  double chord_sum = 0.0;
  for (int i = 0; i < 10000; ++i) {
    chord_sum += (path.point(5.0 + (i + 1) * 1e-4) - path.point(5.0 + i * 1e-4)).norm();
  }
  EXPECT_NEAR(chord_sum, path.arcLength(6.0) - path.arcLength(5.0), 1e-6);
}

TEST(SpiralPattern, GivenVehicleAtCentreWhenStartedThenFirstGoalIsDeadAhead) {
  for (const double heading : {0.0, 0.7, 2.5, -1.9, kPi}) {
    SpiralPattern s;
    s.start(openWater(300.0), pose(10, 20, heading));
    PatternParams p = openWater(300.0);
    p.centre_m = {10.0, 20.0};
    s.start(p, pose(10, 20, heading));
    const PatternGoal g = s.update(pose(10, 20, heading));
    ASSERT_EQ(g.kind, PatternGoal::Kind::kPoint);
    EXPECT_LT(headingChange(heading, bearing({10, 20}, g.point_m)), 0.2) << heading;
    EXPECT_NEAR((g.point_m - Point2(10, 20)).norm(), 15.0, 3.75 + 1e-9);
  }
}

TEST(SpiralPattern, GivenClosedLoopWhenFollowedThenLapsAreTwoPiAApartAlongARay) {
  SpiralPattern s;
  const LoopRun run = runClosedLoop(s, openWater(450.0), pose(0, 0, 0.7), 200000);
  ASSERT_TRUE(run.done);
  for (const double ray : {0.0, 1.3, 2.9, -2.0}) {
    const std::vector<double> radii = rayCrossings(run.track, {0, 0}, ray, 30.0);
    ASSERT_GE(radii.size(), 4U) << ray;
    for (size_t i = 1; i < radii.size(); ++i) {
      EXPECT_NEAR(radii[i] - radii[i - 1], kTwoPi * kA, 0.05 * kTwoPi * kA) << ray << " lap " << i;
    }
  }
}

TEST(SpiralPattern, GivenClosedLoopWhenStartedThenTrackGoesAheadThenTurnsLeft) {
  for (const double heading : {0.7, -2.4}) {
    SpiralPattern s;
    const LoopRun run = runClosedLoop(s, openWater(200.0), pose(0, 0, heading), 100);
    const Point2 d(std::cos(heading), std::sin(heading));
    const Point2& x = run.final_pose.position_m;
    // After 10 s at 1 m/s the vehicle is ~9 m ahead (the spiral curls in
    // front of it; a first leg 90 deg off would leave it ~6 m ahead) ...
    EXPECT_GT(d.dot(x), 8.5) << heading;
    // ... turning counter-clockwise, i.e. to the left.
    EXPECT_GT(d.x() * x.y() - d.y() * x.x(), 0.5) << heading;
    EXPECT_GT(wrapAngle(run.final_pose.heading_rad - heading), 0.3) << heading;
  }
}

TEST(SpiralPattern, GivenClosedLoopWhenDoneThenVehicleIsAtMaxRadius) {
  SpiralPattern s;
  const LoopRun run = runClosedLoop(s, openWater(250.0), pose(0, 0, 1.0), 200000);
  ASSERT_TRUE(run.done);
  EXPECT_NEAR(run.final_pose.position_m.norm(), 250.0, carrotAcceptRadius(15.0) + 0.5);
  EXPECT_DOUBLE_EQ(s.progress(), 1.0);
  EXPECT_EQ(s.update(run.final_pose).kind, PatternGoal::Kind::kDone);  // stays done
}

TEST(SpiralPattern, GivenClosedLoopWhenRunningThenProgressRisesAndNotDoneBeforeTheEnd) {
  SpiralPattern s;
  const LoopRun run = runClosedLoop(s, openWater(200.0), pose(0, 0, 1.0), 200000);
  ASSERT_TRUE(run.done);
  const size_t n = run.progress.size();
  EXPECT_LT(run.progress.front(), 0.02);
  for (size_t i = 1; i + 1 < n; ++i) {
    ASSERT_GE(run.progress[i], run.progress[i - 1]);
    ASSERT_NE(run.goals[i].kind, PatternGoal::Kind::kDone);
  }
  EXPECT_DOUBLE_EQ(run.progress[n - 2], 1.0);  // the carrot was at the end ...
  // ... and the vehicle had flown most of the path: ~ a theta^2 / 2 at 1 m/s.
  const double length = s.path().arcLength(s.path().end()) - s.path().arcLength(s.path().begin());
  EXPECT_GT(0.1 * static_cast<double>(n), 0.95 * length);
}

TEST(SpiralPattern, GivenNoMaxRadiusWhenStartedThenEndsAtFarthestCornerOfBounds) {
  PatternParams p = openWater(0.0);
  p.centre_m = {100.0, 50.0};
  p.bounds = {0.0, 0.0, 400.0, 300.0};
  SpiralPattern s;
  s.start(p, pose(100, 50, 0.0));
  EXPECT_NEAR(s.path().end() * kA, std::hypot(300.0, 250.0), 1e-9);
}

TEST(SpiralPattern, GivenCentreNearCornerWhenFollowedThenGoalsStayInBoundsAndZoneIsCovered) {
  PatternParams p = openWater(0.0);
  p.bounds = {0.0, 0.0, 400.0, 300.0};
  p.centre_m = {20.0, 15.0};
  SpiralPattern s;
  const LoopRun run = runClosedLoop(s, p, pose(20, 15, 0.4), 200000);
  ASSERT_TRUE(run.done);
  for (const PatternGoal& g : run.goals) {
    if (g.kind == PatternGoal::Kind::kPoint) {
      ASSERT_TRUE(p.bounds.contains(g.point_m));
    }
  }
  for (const Point2& x : run.track) ASSERT_TRUE(p.bounds.inflated(6.0).contains(x));
  // Laps 2 pi a apart: cells within half a lap (plus half a cell) of the
  // track, except strips along the far edges where the lap beyond runs
  // just outside the bounds (skipped, not followed along the edge).
  EXPECT_GT(coveredFraction(run.track, p.bounds, 10.0, kPi * kA + 5.0), 0.95);
}

TEST(SpiralPattern, GivenCentreOutsideBoundsWhenStartedThenFirstGoalIsInsideBounds) {
  PatternParams p = openWater(0.0);
  p.bounds = {0.0, 0.0, 400.0, 300.0};
  p.centre_m = {-50.0, 150.0};
  SpiralPattern s;
  s.start(p, pose(5, 150, 0.0));
  const PatternGoal g = s.update(pose(5, 150, 0.0));
  ASSERT_EQ(g.kind, PatternGoal::Kind::kPoint);
  EXPECT_TRUE(p.bounds.contains(g.point_m));
}

TEST(SpiralPattern, GivenInvalidParamsWhenStartedThenDoneAtOnce) {
  std::vector<PatternParams> bad(5, openWater(100.0));
  bad[0].interval_m = 0.0;
  bad[1].interval_m = kNaN;
  bad[2].lookahead_m = -1.0;
  bad[3].bounds = Box2{};
  bad[4].centre_m = {kNaN, 0.0};
  for (const PatternParams& p : bad) {
    SpiralPattern s;
    s.start(p, pose(0, 0, 0));
    EXPECT_EQ(s.update(pose(0, 0, 0)).kind, PatternGoal::Kind::kDone);
    EXPECT_DOUBLE_EQ(s.progress(), 1.0);
  }
}

TEST(SpiralPattern, GivenNotStartedWhenUpdatedThenDone) {
  SpiralPattern s;
  EXPECT_EQ(s.update(pose(0, 0, 0)).kind, PatternGoal::Kind::kDone);
}

TEST(SpiralPattern, GivenRunningPatternWhenStartedAgainThenProgressResets) {
  SpiralPattern s;
  (void)runClosedLoop(s, openWater(300.0), pose(0, 0, 0.0), 3000);
  EXPECT_GT(s.progress(), 0.05);
  s.start(openWater(300.0), pose(0, 0, 0.0));
  EXPECT_DOUBLE_EQ(s.progress(), 0.0);
  const PatternGoal g = s.update(pose(0, 0, 0.0));
  EXPECT_LT(g.point_m.norm(), 15.0 + 3.75 + 1e-9);
}

TEST(SpiralPattern, GivenNaNPoseWhenUpdatedThenPreviousGoal) {
  SpiralPattern s;
  s.start(openWater(300.0), pose(0, 0, 0.0));
  const PatternGoal g = s.update(pose(0, 0, 0.0));
  const PatternGoal h = s.update(pose(kNaN, kNaN, kNaN));
  EXPECT_EQ(h.kind, PatternGoal::Kind::kPoint);
  EXPECT_EQ(h.point_m, g.point_m);
}

TEST(SpiralPattern, GivenSurveyIntervalWhenStartedThenLapsScaleWithInterval) {
  PatternParams p = openWater(0.0);
  p.interval_m = 20.0 * kA;  // SurveyConfig::interval_factor 20
  p.bounds = {200.0, 200.0, 2000.0, 1600.0};
  p.centre_m = {700.0, 800.0};
  SpiralPattern s;
  s.start(p, pose(700, 800, 0.0));
  const SpiralPath& path = s.path();
  EXPECT_NEAR(
      (path.point(5.0 + kTwoPi) - path.centre_m).norm() - (path.point(5.0) - path.centre_m).norm(),
      kTwoPi * 20.0 * kA, 1e-6);
}

}  // namespace
}  // namespace trench_finder::core
