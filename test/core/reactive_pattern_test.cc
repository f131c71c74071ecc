// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/reactive_pattern.h"

#include <gtest/gtest.h>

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
const Box2 kZone{0.0, 0.0, 400.0, 300.0};

PatternParams zoneParams() {
  PatternParams p;
  p.centre_m = kZone.centre();
  p.bounds = kZone;
  p.lookahead_m = 15.0;
  return p;
}

Pose2 pose(double x, double y, double heading) {
  Pose2 p;
  p.position_m = {x, y};
  p.heading_rad = heading;
  return p;
}

std::vector<double> headings(const LoopRun& run) {
  std::vector<double> h;
  h.reserve(run.goals.size());
  for (const PatternGoal& g : run.goals) h.push_back(g.heading_rad);
  return h;
}

TEST(ReactivePattern, GivenSameSeedWhenRunThenIdenticalHeadingSequence) {
  ReactivePattern a(42);
  ReactivePattern b(42);
  const LoopRun ra = runClosedLoop(a, zoneParams(), pose(200, 150, 0.0), 20000);
  const LoopRun rb = runClosedLoop(b, zoneParams(), pose(200, 150, 0.0), 20000);
  EXPECT_EQ(headings(ra), headings(rb));
  EXPECT_GT(a.bounces(), 3);
}

TEST(ReactivePattern, GivenDifferentSeedWhenRunThenDifferentHeadings) {
  ReactivePattern a(42);
  ReactivePattern b(43);
  const LoopRun ra = runClosedLoop(a, zoneParams(), pose(200, 150, 0.0), 20000);
  const LoopRun rb = runClosedLoop(b, zoneParams(), pose(200, 150, 0.0), 20000);
  EXPECT_NE(ra.goals.front().heading_rad, rb.goals.front().heading_rad);
  EXPECT_NE(headings(ra), headings(rb));
}

TEST(ReactivePattern, GivenLongClosedLoopWhenRunThenStaysInsideZoneAndNeverDone) {
  ReactivePattern r(7);
  const LoopRun run = runClosedLoop(r, zoneParams(), pose(200, 150, 0.0), 200000);  // 20000 s
  EXPECT_FALSE(run.done);
  ASSERT_EQ(run.goals.size(), 200000U);
  for (const Point2& x : run.track) ASSERT_TRUE(kZone.inflated(1.0).contains(x));
  for (const PatternGoal& g : run.goals) ASSERT_EQ(g.kind, PatternGoal::Kind::kHeading);
  EXPECT_DOUBLE_EQ(r.progress(), 0.0);
  EXPECT_GT(r.bounces(), 40);
  // Random headings wander over the zone.
  EXPECT_GT(coveredFraction(run.track, kZone, 10.0, 20.0), 0.8);
}

TEST(ReactivePattern, GivenBounceWhenNewHeadingDrawnThenItPointsIntoTheZone) {
  ReactivePattern r(11);
  const LoopRun run = runClosedLoop(r, zoneParams(), pose(200, 150, 0.0), 100000);
  int changes = 0;
  for (size_t i = 1; i < run.goals.size(); ++i) {
    if (run.goals[i].heading_rad == run.goals[i - 1].heading_rad) continue;
    ++changes;
    const Point2& x = run.track[i];
    const double h = run.goals[i].heading_rad;
    EXPECT_LE(headingChange(bearing(x, kZone.centre()), h), kReactiveConeRad + 1e-12);
    // Inwards through the edges the vehicle is near.
    const double c = std::cos(h);
    const double s = std::sin(h);
    if (x.x() < 15.0) {
      EXPECT_GT(c, 0.0);
    }
    if (x.x() > 385.0) {
      EXPECT_LT(c, 0.0);
    }
    if (x.y() < 15.0) {
      EXPECT_GT(s, 0.0);
    }
    if (x.y() > 285.0) {
      EXPECT_LT(s, 0.0);
    }
    // A bounce happens near an edge only.
    EXPECT_FALSE(kZone.inflated(-15.0).contains(x));
  }
  EXPECT_EQ(changes, r.bounces());
  EXPECT_GT(changes, 10);
}

TEST(ReactivePattern, GivenVehicleOutsideZoneWhenUpdatedThenTurnsBackInAndReturns) {
  ReactivePattern r(5);
  PatternParams p = zoneParams();
  const Pose2 start = pose(600, 150, 0.0);  // 200 m east of the zone, heading further East
  r.start(p, start);
  const PatternGoal g = r.update(start);
  ASSERT_EQ(g.kind, PatternGoal::Kind::kHeading);
  EXPECT_LE(headingChange(bearing(start.position_m, kZone.centre()), g.heading_rad),
            kReactiveConeRad + 1e-12);
  EXPECT_LT(std::cos(g.heading_rad), 0.0);
  ReactivePattern fresh(5);
  const LoopRun run = runClosedLoop(fresh, p, start, 20000);
  size_t entered = run.track.size();
  for (size_t i = 0; i < run.track.size() && entered == run.track.size(); ++i) {
    if (kZone.contains(run.track[i])) entered = i;
  }
  EXPECT_LT(entered, 6000U);  // 200 m off, at most 60 deg off the bearing to the centre
  for (size_t i = entered; i < run.track.size(); ++i) {
    ASSERT_TRUE(kZone.inflated(1.0).contains(run.track[i]));  // and stays in
  }
}

TEST(ReactivePattern, GivenManyStartsWhenHeadingsDrawnThenUniformOverTheCircle) {
  ReactivePattern r(123);
  std::vector<int> bins(8, 0);
  const int n = 8000;
  for (int i = 0; i < n; ++i) {
    r.start(zoneParams(), pose(200, 150, 0.0));
    const double h = r.update(pose(200, 150, 0.0)).heading_rad;  // centre: no bounce
    ASSERT_GT(h, -kPi - 1e-12);
    ASSERT_LE(h, kPi);
    ++bins[static_cast<size_t>(std::min(7.0, std::floor((h + kPi) / (kTwoPi / 8.0))))];
  }
  for (const int b : bins) {
    EXPECT_GT(b, n / 8 - 150);  // ~4 sigma
    EXPECT_LT(b, n / 8 + 150);
  }
}

TEST(ReactivePattern, GivenInvalidBoundsOrNaNPoseWhenUpdatedThenHoldsHeading) {
  ReactivePattern r(9);
  PatternParams p = zoneParams();
  p.bounds = Box2{};
  r.start(p, pose(0, 0, 0));
  const double h = r.update(pose(5000, 5000, 0)).heading_rad;
  EXPECT_EQ(r.update(pose(-5000, 0, 0)).heading_rad, h);
  EXPECT_EQ(r.bounces(), 0);
  r.start(zoneParams(), pose(0, 0, 0));
  const PatternGoal g = r.update(pose(kNaN, kNaN, 0));
  EXPECT_EQ(g.kind, PatternGoal::Kind::kHeading);
  EXPECT_TRUE(std::isfinite(g.heading_rad));
  EXPECT_EQ(r.bounces(), 0);
}

TEST(ReactivePattern, GivenRestartWhenStartedAgainThenStreamContinues) {
  ReactivePattern r(3);
  r.start(zoneParams(), pose(200, 150, 0));
  const double first = r.update(pose(200, 150, 0)).heading_rad;
  r.start(zoneParams(), pose(200, 150, 0));
  EXPECT_NE(r.update(pose(200, 150, 0)).heading_rad, first);
  ReactivePattern fresh(3);
  fresh.start(zoneParams(), pose(200, 150, 0));
  EXPECT_EQ(fresh.update(pose(200, 150, 0)).heading_rad, first);
}

TEST(ReactivePattern, GivenZoneNarrowerThanTwoLookaheadsWhenRunThenStillBouncesInside) {
  ReactivePattern r(17);
  PatternParams p = zoneParams();
  p.bounds = {0.0, 0.0, 400.0, 20.0};  // margin = 20 / 4 = 5 m
  const LoopRun run = runClosedLoop(r, p, pose(200, 10, 0.0), 20000);
  for (const Point2& x : run.track) ASSERT_TRUE(p.bounds.inflated(12.0).contains(x));
  EXPECT_GT(r.bounces(), 5);
}

}  // namespace
}  // namespace trench_finder::core
