// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/box_pattern.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "support/pattern_loop.h"

namespace trench_finder::core {
namespace {

using pattern_test::LoopRun;
using pattern_test::runClosedLoop;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInterval = 20.0;

PatternParams openWater(double max_radius_m) {
  PatternParams p;
  p.centre_m = {0.0, 0.0};
  p.interval_m = kInterval;
  p.max_radius_m = max_radius_m;
  p.bounds = {-1000.0, -1000.0, 1000.0, 1000.0};
  p.lookahead_m = 15.0;
  return p;
}

Pose2 pose(double x, double y, double heading) {
  Pose2 p;
  p.position_m = {x, y};
  p.heading_rad = heading;
  return p;
}

TEST(BoxPattern, GivenPathWhenLegsMeasuredThenLengthsGrowByIntervalEveryTwoLegs) {
  BoxPattern b;
  b.start(openWater(100.0), pose(0, 0, 0.1));
  const BoxPath& path = b.path();
  ASSERT_EQ(path.legs, 20);  // 5 squares of half-size 20 .. 100 m
  EXPECT_NEAR(path.vertex(0).norm(), 0.0, 1e-9);
  for (int k = 0; k < path.legs; ++k) {
    const Point2 d = path.vertex(k + 1) - path.vertex(k);
    const int pair = k / 2;
    EXPECT_NEAR(d.norm(), kInterval * (pair + 1), 1e-9) << k;
    EXPECT_NEAR(std::min(std::fabs(d.x()), std::fabs(d.y())), 0.0, 1e-9) << k;  // along an axis
    EXPECT_NEAR(path.segmentStart(k + 1) - path.segmentStart(k), d.norm(), 1e-9) << k;
    // Counter-clockwise: each leg turns 90 deg left of the one before.
    if (k > 0) {
      const Point2 e = path.vertex(k) - path.vertex(k - 1);
      EXPECT_GT(e.x() * d.y() - e.y() * d.x(), 0.0) << k;
    }
  }
  // Ends at a corner of the last square, half-size 100 m = max_radius.
  EXPECT_NEAR((path.vertex(path.legs) - Point2(-100.0, -100.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(path.end(), path.segmentStart(20), 1e-9);
}

TEST(BoxPattern, GivenPathWhenParallelLegsComparedThenTheyAreIntervalApart) {
  BoxPattern b;
  b.start(openWater(200.0), pose(0, 0, 0.0));
  const BoxPath& path = b.path();
  // East-going legs 4q lie at y = -q interval; North-going legs 4q+1 at x = (q+1) interval.
  for (int q = 1; 4 * q + 1 < path.legs; ++q) {
    EXPECT_NEAR(path.vertex(4 * q).y() - path.vertex(4 * q - 4).y(), -kInterval, 1e-9);
    EXPECT_NEAR(path.vertex(4 * q + 1).x() - path.vertex(4 * q - 3).x(), kInterval, 1e-9);
    EXPECT_NEAR(path.vertex(4 * q + 2).y() - path.vertex(4 * q - 2).y(), kInterval, 1e-9);
    EXPECT_NEAR(path.vertex(4 * q + 3).x() - path.vertex(4 * q - 1).x(), -kInterval, 1e-9);
  }
}

TEST(BoxPattern, GivenHeadingWhenStartedThenFirstLegAlongNearestAxis) {
  struct Case {
    double heading;
    Point2 dir;
  };
  for (const Case& c : {Case{0.2, {1, 0}}, Case{1.7, {0, 1}}, Case{-2.9, {-1, 0}},
                        Case{3.1, {-1, 0}}, Case{-1.4, {0, -1}}, Case{0.78, {1, 0}}}) {
    BoxPattern b;
    b.start(openWater(100.0), pose(0, 0, c.heading));
    const Point2 d = b.path().vertex(1) / kInterval;
    EXPECT_NEAR((d - c.dir).norm(), 0.0, 1e-9) << c.heading;
    EXPECT_NEAR(
        (b.path().vertex(2) - b.path().vertex(1)).normalized().dot(Point2(-c.dir.y(), c.dir.x())),
        1.0, 1e-9);  // then left
  }
}

TEST(BoxPattern, GivenLargeArcLengthWhenSegmentThenInvertsSegmentStartExactly) {
  BoxPath path;
  path.interval_m = 15.75;
  path.legs = 4000;
  for (int k = 0; k < path.legs; k += 7) {
    const double s = path.segmentStart(k);
    EXPECT_EQ(path.segment(s + 1e-6), k);
    if (k > 0) {
      EXPECT_EQ(path.segment(s - 1e-6), k - 1);
    }
  }
  EXPECT_EQ(path.segment(1e12), path.legs - 1);
  EXPECT_EQ(path.segment(-5.0), 0);
}

TEST(BoxPattern, GivenNoMaxRadiusWhenStartedThenLastSquareCoversBounds) {
  PatternParams p = openWater(0.0);
  p.bounds = {0.0, 0.0, 400.0, 300.0};
  p.centre_m = {100.0, 100.0};
  BoxPattern b;
  b.start(p, pose(100, 100, 0.0));
  const int q = b.path().legs / 4;
  EXPECT_EQ(q, 15);  // 300 m to the east edge / 20 m
}

TEST(BoxPattern, GivenSmallMaxRadiusWhenStartedThenOneSquare) {
  BoxPattern b;
  b.start(openWater(5.0), pose(0, 0, 0.0));
  EXPECT_EQ(b.path().legs, 4);
}

TEST(BoxPattern, GivenClosedLoopWhenFollowedThenVehiclePassesEveryCornerAndTracksTheLegs) {
  BoxPattern b;
  const PatternParams p = openWater(120.0);
  const LoopRun run = runClosedLoop(b, p, pose(0, 0, 0.0), 100000);
  ASSERT_TRUE(run.done);
  const BoxPath& path = b.path();
  for (int k = 1; k <= path.legs; ++k) {
    double nearest = 1e9;
    for (const Point2& x : run.track) nearest = std::min(nearest, (x - path.vertex(k)).norm());
    EXPECT_LT(nearest, carrotAcceptRadius(p.lookahead_m) + 0.2) << k;
  }
  // Mid-leg the track lies on the leg (within 1 m) for the legs of 60 m and more.
  for (int k = 4; k < path.legs; ++k) {
    const Point2 mid = 0.5 * (path.vertex(k) + path.vertex(k + 1));
    double nearest = 1e9;
    for (const Point2& x : run.track) nearest = std::min(nearest, (x - mid).norm());
    EXPECT_LT(nearest, 1.0) << k;
  }
  const size_t n = run.goals.size();
  for (size_t i = 0; i + 1 < n; ++i) ASSERT_NE(run.goals[i].kind, PatternGoal::Kind::kDone);
  EXPECT_GT(0.1 * static_cast<double>(n), 0.95 * path.end());
  EXPECT_LT((run.final_pose.position_m - path.vertex(path.legs)).norm(),
            carrotAcceptRadius(p.lookahead_m) + 0.2);
}

TEST(BoxPattern, GivenCentreNearEdgeWhenFollowedThenGoalsStayInBounds) {
  PatternParams p = openWater(150.0);
  p.bounds = {0.0, 0.0, 400.0, 300.0};
  p.centre_m = {30.0, 250.0};
  BoxPattern b;
  const LoopRun run = runClosedLoop(b, p, pose(30, 250, 1.0), 200000);
  ASSERT_TRUE(run.done);
  int points = 0;
  for (const PatternGoal& g : run.goals) {
    if (g.kind == PatternGoal::Kind::kPoint) {
      ++points;
      ASSERT_TRUE(p.bounds.contains(g.point_m));
    }
  }
  EXPECT_GT(points, 1000);
  for (const Point2& x : run.track) ASSERT_TRUE(p.bounds.inflated(6.0).contains(x));
}

TEST(BoxPattern, GivenInvalidParamsWhenStartedThenDoneAtOnce) {
  std::vector<PatternParams> bad(3, openWater(100.0));
  bad[0].interval_m = kNaN;
  bad[1].bounds = Box2{};
  bad[2].lookahead_m = -15.0;
  for (const PatternParams& p : bad) {
    BoxPattern b;
    b.start(p, pose(0, 0, 0));
    EXPECT_EQ(b.update(pose(0, 0, 0)).kind, PatternGoal::Kind::kDone);
    EXPECT_DOUBLE_EQ(b.progress(), 1.0);
  }
}

TEST(BoxPattern, GivenRunningPatternWhenProgressReadThenFractionOfPathLength) {
  BoxPattern b;
  const LoopRun run = runClosedLoop(b, openWater(100.0), pose(0, 0, 0.0), 1000);
  ASSERT_FALSE(run.done);
  // ~100 m flown (a little more of the path: corners are cut by up to the
  // acceptance radius), the carrot up to lookahead + a step ahead, or held at a corner.
  const double along_m = b.progress() * b.path().end();
  EXPECT_GT(along_m, 100.0);
  EXPECT_LT(along_m, 140.0);
}

}  // namespace
}  // namespace trench_finder::core
