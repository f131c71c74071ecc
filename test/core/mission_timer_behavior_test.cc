// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/mission_timer_behavior.h"

#include <gtest/gtest.h>

namespace trench_finder::core {
namespace {

Blackboard at(double t_s) {
  Blackboard b;
  b.now = Time::fromSeconds(t_s);
  b.pose.heading_rad = 0.4;
  return b;
}

TEST(MissionTimerBehavior, GivenTimeLimitThenInactiveBeforeAndSurfacesAfter) {
  SafetyConfig s;
  s.mission_time_limit_s = 100.0;
  MissionTimerBehavior b(s);
  EXPECT_FALSE(b.tick(at(1000.0)).has_value());  // the first tick starts the clock
  EXPECT_FALSE(b.tick(at(1099.9)).has_value());
  EXPECT_FALSE(b.expired());
  const auto cmd = b.tick(at(1100.0));
  ASSERT_TRUE(cmd.has_value());
  EXPECT_TRUE(b.expired());
  EXPECT_DOUBLE_EQ(cmd->speed_mps, 0.0);
  EXPECT_DOUBLE_EQ(cmd->depth_m, 0.0);
  EXPECT_DOUBLE_EQ(cmd->heading_rad, 0.4);
  EXPECT_NEAR(b.elapsed().seconds(), 100.0, 1e-9);
  EXPECT_TRUE(b.tick(at(1200.0)).has_value()) << "stays expired";
}

TEST(MissionTimerBehavior, GivenEndNowBeforeTheLimitThenItSurfacesFromTheNextTick) {
  SafetyConfig s;
  s.mission_time_limit_s = 100.0;
  MissionTimerBehavior b(s);
  EXPECT_FALSE(b.tick(at(0.0)).has_value());
  b.endNow();
  EXPECT_TRUE(b.expired());
  const auto cmd = b.tick(at(10.0));
  ASSERT_TRUE(cmd.has_value());
  EXPECT_DOUBLE_EQ(cmd->speed_mps, 0.0);
  EXPECT_DOUBLE_EQ(cmd->depth_m, 0.0);
}

}  // namespace
}  // namespace trench_finder::core
