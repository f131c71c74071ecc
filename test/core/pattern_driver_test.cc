// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/pattern_driver.h"

#include <gtest/gtest.h>

#include "trench_finder/core/lawnmower_pattern.h"
#include "trench_finder/core/shallow_map.h"

namespace trench_finder::core {
namespace {

PatternParams lanes() {
  PatternParams p;
  p.centre_m = Point2(500.0, 250.0);
  p.interval_m = 15.75;
  p.bounds = Box2{0.0, 0.0, 1000.0, 500.0};
  p.lookahead_m = 15.0;
  return p;
}

Blackboard at(double t_s, const Point2& p, double altitude_m = 5.0) {
  Blackboard b;
  b.now = Time::fromSeconds(t_s);
  b.pose = Pose2{p, 0.0};
  b.altitude_valid = true;
  b.filtered_altitude_m = altitude_m;
  return b;
}

TEST(PatternDriver, GivenNotStartedThenDone) {
  PatternDriver d;
  d.init(15.0, 1.0);
  EXPECT_FALSE(d.started());
  EXPECT_EQ(d.update(at(0.0, Point2(0.0, 0.0))).kind, PatternGoal::Kind::kDone);
  EXPECT_DOUBLE_EQ(d.progress(), 0.0);
}

TEST(PatternDriver, GivenVehicleThatNeverMovesWhenStallTimeoutThenSkipsAheadOnce) {
  LawnmowerPattern lm;
  PatternDriver d;
  d.init(15.0, 1.0);
  const Point2 stuck(100.0, 100.0);  // far from the path start: no progress
  d.start(lm, lanes(), at(0.0, stuck));
  const double p0 = d.progress();
  for (double t = 0.1; t <= kPatternStallS - 1.0; t += 1.0) (void)d.update(at(t, stuck));
  EXPECT_EQ(d.skips(), 0u);
  (void)d.update(at(kPatternStallS + 0.5, stuck));
  EXPECT_EQ(d.skips(), 1u);
  EXPECT_GT(d.progress(), p0);
}

TEST(PatternDriver, GivenShallowWaterThenOneSkipPerOnsetNotPerTick) {
  LawnmowerPattern lm;
  PatternDriver d;
  d.init(15.0, 1.0);
  d.start(lm, lanes(), at(0.0, Point2(8.0, 8.0)));
  (void)d.update(at(0.1, Point2(8.0, 8.0), 0.5));
  (void)d.update(at(0.2, Point2(8.0, 8.0), 0.5));
  EXPECT_EQ(d.skips(), 1u);
  (void)d.update(at(0.3, Point2(8.0, 8.0), 5.0));
  (void)d.update(at(0.4, Point2(8.0, 8.0), 0.5));
  EXPECT_EQ(d.skips(), 2u);
}

// The learned shallow layer: a leg into it is skipped along the path (counted apart from the
// stall and onset skips); without clipTo() the same legs are followed.
TEST(PatternDriver, GivenClipToShallowLayerWhenLegCrossesItThenGoalSkippedPastIt) {
  const GridGeometry grid(Box2{0.0, 0.0, 1000.0, 500.0}, 10.0);
  ShallowMap shallow(grid);
  LawnmowerPattern clipped;
  LawnmowerPattern plain;
  PatternDriver d;
  PatternDriver free;
  d.init(15.0, 1.0);
  free.init(15.0, 1.0);
  d.clipTo(&shallow);
  const Blackboard b0 = at(0.0, Point2(8.0, 8.0));
  d.start(clipped, lanes(), b0);
  free.start(plain, lanes(), b0);
  const PatternGoal g0 = d.update(at(0.1, Point2(8.0, 8.0)));
  ASSERT_EQ(g0.kind, PatternGoal::Kind::kPoint);
  // Mark the goal's cell and its neighbours shallow: the leg to it is blocked.
  ASSERT_GT(shallow.mark(g0.point_m, 1), 0);
  const PatternGoal g1 = d.update(at(0.2, Point2(8.0, 8.0)));
  const PatternGoal g_free = free.update(at(0.2, Point2(8.0, 8.0)));
  ASSERT_EQ(g1.kind, PatternGoal::Kind::kPoint);
  EXPECT_GT(d.shallowSkips(), 0u);
  EXPECT_LE(d.shallowSkips(), static_cast<std::uint64_t>(kMaxShallowSkipsPerTick));
  EXPECT_EQ(d.skips(), 0u);
  EXPECT_GT(d.progress(), free.progress());
  EXPECT_EQ(free.shallowSkips(), 0u);
  EXPECT_EQ(g_free.kind, PatternGoal::Kind::kPoint);
}

// From a cove where every leg looks blocked, kMaxShallowSkipPathM of path is skipped per
// blocked stretch (kMaxShallowSkipsPerTick a tick); then the path is followed.
TEST(PatternDriver, GivenEveryLegBlockedThenSkipsStopAtThePathBudget) {
  const GridGeometry grid(Box2{0.0, 0.0, 1000.0, 500.0}, 10.0);
  ShallowMap shallow(grid);
  for (double x = 5.0; x < 1000.0; x += 10.0) {  // all but the vehicle's cell
    for (double y = 5.0; y < 500.0; y += 10.0) {
      if (x > 10.0 || y > 10.0) (void)shallow.mark(Point2(x, y), 0);
    }
  }
  LawnmowerPattern lm;
  PatternDriver d;
  d.init(15.0, 1.0);
  d.clipTo(&shallow);
  d.start(lm, lanes(), at(0.0, Point2(8.0, 8.0)));
  for (int i = 1; i < 200; ++i) (void)d.update(at(0.1 * i, Point2(8.0, 8.0)));
  const auto budget = static_cast<std::uint64_t>(kMaxShallowSkipPathM / kShallowSkipM);
  EXPECT_EQ(d.shallowSkips(), budget);
}

}  // namespace
}  // namespace trench_finder::core
