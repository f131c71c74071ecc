// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/min_altitude_behavior.h"

#include <gtest/gtest.h>

namespace trench_finder::core {
namespace {

Blackboard board(double t_s, double altitude_m, double heading_rad, bool valid = true) {
  Blackboard b;
  b.now = Time::fromSeconds(t_s);
  b.altitude_valid = valid;
  b.filtered_altitude_m = altitude_m;
  b.pose.heading_rad = heading_rad;
  b.navigation_valid = true;
  return b;
}

SafetyConfig safety() {
  SafetyConfig s;
  s.min_altitude_m = 1.0;
  s.min_altitude_release_m = 1.5;
  s.turn_away_hold_s = 30.0;
  return s;
}

TEST(MinAltitudeBehavior, GivenAltitudeAboveMinimumThenInactive) {
  MinAltitudeBehavior b(safety(), MissionConfig{});
  EXPECT_FALSE(b.tick(board(0.0, 3.0, 0.0)).has_value());
  EXPECT_FALSE(b.tick(board(0.1, 1.01, 0.0)).has_value());
}

TEST(MinAltitudeBehavior, GivenShallowWaterThenTurnsToReciprocalHeading) {
  MinAltitudeBehavior b(safety(), MissionConfig{});
  const auto cmd = b.tick(board(0.0, 0.8, 0.3));
  ASSERT_TRUE(cmd.has_value());
  EXPECT_NEAR(cmd->heading_rad, wrapAngle(0.3 + kPi), 1e-12);
  EXPECT_GT(cmd->speed_mps, 0.0);
  EXPECT_EQ(b.triggerCount(), 1u);
}

TEST(MinAltitudeBehavior, GivenTriggeredThenHeadingIsLatchedWhileTurning) {
  MinAltitudeBehavior b(safety(), MissionConfig{});
  ASSERT_TRUE(b.tick(board(0.0, 0.8, 0.0)).has_value());
  // The vehicle turns; the commanded heading must not follow it.
  const auto cmd = b.tick(board(1.0, 0.9, 1.5));
  ASSERT_TRUE(cmd.has_value());
  EXPECT_NEAR(cmd->heading_rad, kPi, 1e-12);
}

TEST(MinAltitudeBehavior, GivenRecoveredAltitudeThenReleasedOnlyAfterHoldTime) {
  MinAltitudeBehavior b(safety(), MissionConfig{});
  ASSERT_TRUE(b.tick(board(0.0, 0.8, 0.0)).has_value());
  EXPECT_TRUE(b.tick(board(10.0, 2.0, kPi)).has_value()) << "hold time not over";
  EXPECT_TRUE(b.tick(board(40.0, 1.2, kPi)).has_value()) << "inside hysteresis band";
  EXPECT_FALSE(b.tick(board(41.0, 1.6, kPi)).has_value());
  EXPECT_FALSE(b.engaged());
}

TEST(MinAltitudeBehavior, GivenBottomStillShoalingAfterTheTurnThenHeadingTurnsAQuarterMore) {
  MinAltitudeBehavior b(safety(), MissionConfig{});
  ASSERT_TRUE(b.tick(board(0.0, 0.8, 0.0)).has_value());  // latched: pi at 0.8 m
  EXPECT_NEAR(b.tick(board(10.0, 0.6, kPi))->heading_rad, kPi, 1e-12) << "turn not settled";
  EXPECT_NEAR(b.tick(board(20.0, 0.6, kPi))->heading_rad, wrapAngle(1.5 * kPi), 1e-12);
  EXPECT_EQ(b.escalationCount(), 1u);
  // Deeper along the new heading: kept.
  EXPECT_NEAR(b.tick(board(45.0, 0.9, kPi))->heading_rad, wrapAngle(1.5 * kPi), 1e-12);
  EXPECT_EQ(b.escalationCount(), 1u);
}

TEST(MinAltitudeBehavior, GivenBottomShoaledDuringTheTurnButDeepeningAgainThenHeadingKept) {
  // The turn carried the vehicle further in (0.9 -> 0.64 m), but the latched
  // heading now leads deeper (0.75 m and rising): turning on would head back in.
  MinAltitudeBehavior b(safety(), MissionConfig{});
  ASSERT_TRUE(b.tick(board(0.0, 0.9, 0.0)).has_value());  // latched: pi at 0.9 m
  EXPECT_NEAR(b.tick(board(12.0, 0.64, kPi))->heading_rad, kPi, 1e-12);
  EXPECT_NEAR(b.tick(board(20.0, 0.75, kPi))->heading_rad, kPi, 1e-12);
  EXPECT_NEAR(b.tick(board(25.0, 0.80, kPi))->heading_rad, kPi, 1e-12);
  EXPECT_EQ(b.escalationCount(), 0u);
}

TEST(MinAltitudeBehavior,
     GivenBottomDeepensThenShoalsAgainOnTheLatchedHeadingThenTurnsAQuarterMore) {
  // Never back above the release altitude: the latched heading led deeper
  // (to 1.4 m), then into a bank again; waiting would ground the vehicle.
  MinAltitudeBehavior b(safety(), MissionConfig{});
  ASSERT_TRUE(b.tick(board(0.0, 0.9, 0.0)).has_value());
  EXPECT_NEAR(b.tick(board(20.0, 1.2, kPi))->heading_rad, kPi, 1e-12);
  EXPECT_NEAR(b.tick(board(40.0, 1.4, kPi))->heading_rad, kPi, 1e-12);
  EXPECT_NEAR(b.tick(board(50.0, 1.35, kPi))->heading_rad, kPi, 1e-12) << "within the margin";
  EXPECT_NEAR(b.tick(board(60.0, 1.25, kPi))->heading_rad, wrapAngle(1.5 * kPi), 1e-12);
  EXPECT_EQ(b.escalationCount(), 1u);
}

TEST(MinAltitudeBehavior, GivenNoValidReturnWhileEngagedThenHeadingTurnsAQuarterMore) {
  MinAltitudeBehavior b(safety(), MissionConfig{});
  ASSERT_TRUE(b.tick(board(0.0, 0.8, 0.0)).has_value());
  const auto cmd = b.tick(board(21.0, 0.0, kPi, /*valid=*/false));
  ASSERT_TRUE(cmd.has_value());
  EXPECT_NEAR(cmd->heading_rad, wrapAngle(1.5 * kPi), 1e-12);
}

TEST(MinAltitudeBehavior, GivenInvalidAltitudeThenNeverTriggers) {
  MinAltitudeBehavior b(safety(), MissionConfig{});
  EXPECT_FALSE(b.tick(board(0.0, 0.2, 0.0, /*valid=*/false)).has_value());
}

}  // namespace
}  // namespace trench_finder::core
