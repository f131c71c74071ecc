// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/wagon_wheel_pattern.h"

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

PatternParams wheel(double radius_m, int spokes) {
  PatternParams p;
  p.centre_m = {50.0, -20.0};
  p.interval_m = 15.75;
  p.max_radius_m = radius_m;
  p.bounds = {-1000.0, -1000.0, 1000.0, 1000.0};
  p.lookahead_m = 15.0;
  p.spokes = spokes;
  return p;
}

Pose2 pose(double x, double y, double heading) {
  Pose2 p;
  p.position_m = {x, y};
  p.heading_rad = heading;
  return p;
}

/// Farthest distance from `centre` of the track points within `half_width` of the spoke's ray.
double reachAlong(const std::vector<Point2>& track, const Point2& centre, double angle,
                  double half_width) {
  const Point2 d(std::cos(angle), std::sin(angle));
  double reach = 0.0;
  for (const Point2& x : track) {
    const Point2 r = x - centre;
    if (std::fabs(d.x() * r.y() - d.y() * r.x()) <= half_width) reach = std::max(reach, d.dot(r));
  }
  return reach;
}

TEST(WagonWheelPattern, GivenHeadingWhenStartedThenSpokesStartAheadEvenlySpaced) {
  WagonWheelPattern w;
  w.start(wheel(100.0, 6), pose(50, -20, 0.4));
  const WagonWheelPath& path = w.path();
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(headingChange(path.spokeAngle(i), 0.4 + i * kTwoPi / 6.0), 0.0, 1e-12);
    const Point2 tip = path.point((2 * i + 1) * 100.0);
    EXPECT_NEAR((tip - path.centre_m).norm(), 100.0, 1e-9);
    EXPECT_NEAR(headingChange(bearing(path.centre_m, tip), path.spokeAngle(i)), 0.0, 1e-9);
    EXPECT_NEAR((path.point((2 * i + 2) * 100.0) - path.centre_m).norm(), 0.0, 1e-9);  // back
  }
  EXPECT_DOUBLE_EQ(path.end(), 1200.0);
}

TEST(WagonWheelPattern, GivenClosedLoopWhenFollowedThenEverySpokeReachesTheRadius) {
  WagonWheelPattern w;
  const PatternParams p = wheel(100.0, 8);
  const LoopRun run = runClosedLoop(w, p, pose(50, -20, -0.3), 100000);
  ASSERT_TRUE(run.done);
  for (int i = 0; i < 8; ++i) {
    const double reach = reachAlong(run.track, p.centre_m, w.path().spokeAngle(i), 2.0);
    EXPECT_GT(reach, 100.0 - carrotAcceptRadius(p.lookahead_m)) << i;
    EXPECT_LT(reach, 100.0 + 6.0) << i;  // turning back overshoots a little
  }
  // Back at the centre when done, and not before the last spoke was flown.
  EXPECT_LT((run.final_pose.position_m - p.centre_m).norm(),
            carrotAcceptRadius(p.lookahead_m) + 0.2);
  const size_t n = run.goals.size();
  for (size_t i = 0; i + 1 < n; ++i) ASSERT_NE(run.goals[i].kind, PatternGoal::Kind::kDone);
  EXPECT_GT(0.1 * static_cast<double>(n), 0.9 * w.path().end());
}

TEST(WagonWheelPattern, GivenNoMaxRadiusWhenStartedThenRadiusIsDistanceToNearestEdge) {
  PatternParams p = wheel(0.0, 8);
  p.bounds = {0.0, 0.0, 400.0, 300.0};
  p.centre_m = {100.0, 220.0};
  WagonWheelPattern w;
  w.start(p, pose(100, 220, 0.0));
  EXPECT_DOUBLE_EQ(w.path().radius_m, 80.0);  // the north edge
  p.centre_m = {5.0, 150.0};                  // 5 m from the west edge: at least one interval
  w.start(p, pose(5, 150, 0.0));
  EXPECT_DOUBLE_EQ(w.path().radius_m, 15.75);
}

TEST(WagonWheelPattern, GivenSpokeCrossingTheEdgeWhenFollowedThenTurnsBackAtTheEdge) {
  PatternParams p = wheel(100.0, 4);
  p.bounds = {0.0, 0.0, 400.0, 300.0};
  p.centre_m = {200.0, 240.0};  // the North spoke leaves the bounds at 60 m
  WagonWheelPattern w;
  const LoopRun run = runClosedLoop(w, p, pose(200, 240, 0.5 * kPi), 100000);
  ASSERT_TRUE(run.done);
  for (const PatternGoal& g : run.goals) {
    if (g.kind == PatternGoal::Kind::kPoint) {
      ASSERT_TRUE(p.bounds.contains(g.point_m));
    }
  }
  const double north = reachAlong(run.track, p.centre_m, 0.5 * kPi, 2.0);
  EXPECT_GT(north, 60.0 - carrotAcceptRadius(p.lookahead_m));
  EXPECT_LT(north, 60.0 + 6.0);
  EXPECT_GT(reachAlong(run.track, p.centre_m, -0.5 * kPi, 2.0), 100.0 - 3.75);
}

TEST(WagonWheelPattern, GivenBadSpokesOrParamsWhenStartedThenDoneAtOnce) {
  std::vector<PatternParams> bad(4, wheel(100.0, 8));
  bad[0].spokes = 0;
  bad[1].spokes = -3;
  bad[2].interval_m = kNaN;
  bad[3].bounds = {0.0, 5.0, 10.0, 5.0};
  for (const PatternParams& p : bad) {
    WagonWheelPattern w;
    w.start(p, pose(50, -20, 0));
    EXPECT_EQ(w.update(pose(50, -20, 0)).kind, PatternGoal::Kind::kDone);
  }
}

TEST(WagonWheelPattern, GivenOneSpokeWhenFollowedThenOutAndBackThenDone) {
  WagonWheelPattern w;
  const PatternParams p = wheel(40.0, 1);
  const LoopRun run = runClosedLoop(w, p, pose(50, -20, 0.0), 10000);
  ASSERT_TRUE(run.done);
  EXPECT_GT(reachAlong(run.track, p.centre_m, 0.0, 2.0), 40.0 - 3.75);
  EXPECT_DOUBLE_EQ(w.progress(), 1.0);
}

}  // namespace
}  // namespace trench_finder::core
