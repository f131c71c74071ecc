// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/pattern_driver.h"

#include <gtest/gtest.h>

#include "trench_finder/core/lawnmower_pattern.h"
#include "trench_finder/core/trench_finder_behavior.h"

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

}  // namespace
}  // namespace trench_finder::core
