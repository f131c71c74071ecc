// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/lawnmower_pattern.h"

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
constexpr double kInterval = 15.75;
const Box2 kBox{0.0, 0.0, 400.0, 300.0};

PatternParams boxParams() {
  PatternParams p;
  p.centre_m = kBox.centre();
  p.interval_m = kInterval;
  p.max_radius_m = 0.0;
  p.bounds = kBox;
  p.lookahead_m = 15.0;
  return p;
}

Pose2 pose(double x, double y, double heading) {
  Pose2 p;
  p.position_m = {x, y};
  p.heading_rad = heading;
  return p;
}

TEST(LawnmowerPattern, GivenBoxWhenFollowedInClosedLoopThenCellsAreCovered) {
  LawnmowerPattern m;
  const LoopRun run = runClosedLoop(m, boxParams(), pose(5, 5, 0.0), 400000);
  ASSERT_TRUE(run.done);
  EXPECT_GE(coveredFraction(run.track, kBox, 10.0, 0.5 * kInterval), 0.95);
  for (const Point2& x : run.track) ASSERT_TRUE(kBox.contains(x));  // turns stay inside
}

TEST(LawnmowerPattern, GivenBoxWhenFollowedInClosedLoopThenLanesAreIntervalApart) {
  LawnmowerPattern m;
  const LoopRun run = runClosedLoop(m, boxParams(), pose(5, 5, 0.0), 400000);
  ASSERT_TRUE(run.done);
  // The track's y where it crosses x = 200 (mid-lane), in order.
  std::vector<double> ys;
  for (size_t i = 1; i < run.track.size(); ++i) {
    const Point2& a = run.track[i - 1];
    const Point2& b = run.track[i];
    if ((a.x() - 200.0) * (b.x() - 200.0) <= 0.0 && a.x() != b.x()) {
      ys.push_back(a.y() + (200.0 - a.x()) / (b.x() - a.x()) * (b.y() - a.y()));
    }
  }
  ASSERT_EQ(ys.size(), 19U);  // 300 m: lanes at 7.875 + k 15.75, k = 0..18
  EXPECT_NEAR(ys.front(), 0.5 * kInterval, 0.2);
  for (size_t i = 1; i < ys.size(); ++i) EXPECT_NEAR(ys[i] - ys[i - 1], kInterval, 0.2) << i;
}

TEST(LawnmowerPattern, GivenVehicleNearACornerWhenStartedThenPathStartsThereAndGoesAway) {
  struct Case {
    Point2 vehicle;
    Point2 start;
    double dir_x;
    double dir_y;
  };
  const double h = 0.5 * kInterval;
  for (const Case& c :
       {Case{{10, 10}, {h, h}, 1, 1}, Case{{390, 290}, {400 - h, 300 - h}, -1, -1},
        Case{{350, 20}, {400 - h, h}, -1, 1}, Case{{30, 250}, {h, 300 - h}, 1, -1}}) {
    LawnmowerPattern m;
    m.start(boxParams(), pose(c.vehicle.x(), c.vehicle.y(), 0.0));
    const LawnmowerPath& path = m.path();
    EXPECT_NEAR((path.point(0.0) - c.start).norm(), 0.0, 1e-9);
    const Point2 along = path.point(10.0) - path.point(0.0);
    EXPECT_NEAR(along.x(), 10.0 * c.dir_x, 1e-9);  // first lane runs away from the corner
    const Point2 second = path.point(path.segmentStart(2));
    EXPECT_NEAR(second.y() - c.start.y(), kInterval * c.dir_y, 1e-9);  // lanes step away
  }
}

TEST(LawnmowerPattern, GivenPathWhenSampledThenContinuousAndPiecesMatchSegments) {
  PatternParams p = boxParams();
  p.bounds = {0.0, 0.0, 100.0, 40.0};  // 2 regular lanes + an extra lane
  LawnmowerPattern m;
  m.start(p, pose(1, 1, 0.0));
  const LawnmowerPath& path = m.path();
  ASSERT_EQ(path.lanes(), 3);
  EXPECT_TRUE(path.extra_lane);
  EXPECT_NEAR(path.end(), 3 * (100.0 - kInterval) + (40.0 - kInterval), 1e-9);
  for (double s = 0.0; s + 0.5 <= path.end(); s += 0.5) {
    // 0.5 m apart, or a chord across a corner.
    const double d = (path.point(s + 0.5) - path.point(s)).norm();
    ASSERT_LE(d, 0.5 + 1e-9) << s;
    ASSERT_GE(d, 0.5 / std::sqrt(2.0) - 1e-9) << s;
  }
  for (int k = 0; k < 2 * path.lanes() - 1; ++k) {
    EXPECT_EQ(path.segment(path.segmentStart(k) + 1e-6), k);
    // Lanes are East-West, steps North-South.
    const Point2 d = path.point(path.segmentStart(k) + 1.0) - path.point(path.segmentStart(k));
    EXPECT_NEAR(k % 2 == 0 ? d.y() : d.x(), 0.0, 1e-9) << k;
  }
  EXPECT_NEAR(path.point(path.end()).y(), 40.0 - 0.5 * kInterval, 1e-9);  // the extra lane
}

TEST(LawnmowerPattern, GivenLeftoverStripNarrowerThanQuarterIntervalWhenStartedThenNoExtraLane) {
  LawnmowerPattern m;
  m.start(boxParams(), pose(1, 1, 0.0));  // 300 m: 0.75 m left over
  EXPECT_EQ(m.path().lanes(), 19);
  EXPECT_FALSE(m.path().extra_lane);
}

TEST(LawnmowerPattern, GivenMaxRadiusWhenStartedThenSweepsBoundsClippedToTheSquare) {
  PatternParams p = boxParams();
  p.centre_m = {30.0, 100.0};
  p.max_radius_m = 50.0;
  LawnmowerPattern m;
  const LoopRun run = runClosedLoop(m, p, pose(30, 100, 0.0), 100000);
  ASSERT_TRUE(run.done);
  const Box2& a = m.area();
  EXPECT_DOUBLE_EQ(a.west_m, 0.0);
  EXPECT_DOUBLE_EQ(a.east_m, 80.0);
  EXPECT_DOUBLE_EQ(a.south_m, 50.0);
  EXPECT_DOUBLE_EQ(a.north_m, 150.0);
  for (const PatternGoal& g : run.goals) {
    if (g.kind == PatternGoal::Kind::kPoint) {
      ASSERT_TRUE(a.contains(g.point_m));
    }
  }
  EXPECT_GE(coveredFraction(run.track, a, 10.0, 0.5 * kInterval), 0.95);
}

TEST(LawnmowerPattern, GivenSquareMissingTheBoundsWhenStartedThenDone) {
  PatternParams p = boxParams();
  p.centre_m = {-200.0, 100.0};
  p.max_radius_m = 50.0;
  LawnmowerPattern m;
  m.start(p, pose(10, 10, 0.0));
  EXPECT_EQ(m.update(pose(10, 10, 0.0)).kind, PatternGoal::Kind::kDone);
}

TEST(LawnmowerPattern, GivenRectangleNarrowerThanIntervalWhenStartedThenOneLaneOnCentreLine) {
  PatternParams p = boxParams();
  p.bounds = {0.0, 0.0, 200.0, 10.0};
  LawnmowerPattern m;
  m.start(p, pose(1, 1, 0.0));
  ASSERT_EQ(m.path().lanes(), 1);
  EXPECT_NEAR(m.path().point(50.0).y(), 5.0, 1e-9);
  EXPECT_NEAR(m.path().end(), 200.0 - kInterval, 1e-9);
}

TEST(LawnmowerPattern, GivenClosedLoopWhenRunningThenNotDoneBeforeTheLastLaneIsFlown) {
  PatternParams p = boxParams();
  p.bounds = {0.0, 0.0, 120.0, 80.0};
  LawnmowerPattern m;
  const LoopRun run = runClosedLoop(m, p, pose(5, 5, 0.0), 100000);
  ASSERT_TRUE(run.done);
  const size_t n = run.goals.size();
  for (size_t i = 0; i + 1 < n; ++i) {
    ASSERT_NE(run.goals[i].kind, PatternGoal::Kind::kDone);
    if (i > 0) {
      ASSERT_GE(run.progress[i], run.progress[i - 1]);
    }
  }
  EXPECT_LT((run.final_pose.position_m - m.path().point(m.path().end())).norm(),
            carrotAcceptRadius(p.lookahead_m) + 0.2);
  EXPECT_GT(0.1 * static_cast<double>(n), 0.95 * m.path().end());
  EXPECT_DOUBLE_EQ(m.progress(), 1.0);
}

TEST(LawnmowerPattern, GivenInvalidParamsWhenStartedThenDoneAtOnce) {
  std::vector<PatternParams> bad(4, boxParams());
  bad[0].interval_m = -3.0;
  bad[1].lookahead_m = 0.0;
  bad[2].bounds = {10.0, 0.0, 0.0, 10.0};
  bad[3].max_radius_m = kNaN;
  for (const PatternParams& p : bad) {
    LawnmowerPattern m;
    m.start(p, pose(1, 1, 0));
    EXPECT_EQ(m.update(pose(1, 1, 0)).kind, PatternGoal::Kind::kDone);
  }
}

TEST(LawnmowerPattern, GivenNaNPoseWhenStartedThenStartsFromTheSouthWestAndKeepsGoal) {
  LawnmowerPattern m;
  m.start(boxParams(), pose(kNaN, kNaN, kNaN));
  EXPECT_NEAR((m.path().point(0.0) - Point2(0.5 * kInterval, 0.5 * kInterval)).norm(), 0.0, 1e-9);
  const PatternGoal g = m.update(pose(8, 8, 0));
  const PatternGoal h = m.update(pose(kNaN, 8, 0));
  EXPECT_EQ(h.kind, PatternGoal::Kind::kPoint);
  EXPECT_EQ(h.point_m, g.point_m);
}

}  // namespace
}  // namespace trench_finder::core
