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

// The reflex at one constant depth (safety.depth_envelope false, the paper's).
SafetyConfig safety() {
  SafetyConfig s;
  s.min_altitude_m = 1.0;
  s.min_altitude_release_m = 1.5;
  s.turn_away_hold_s = 30.0;
  s.depth_envelope = false;
  return s;
}

// With the depth envelope (the default): minimum depth 0.5 m, so the reflex acts where the
// bottom is shallower than 0.5 + 1.0 = 1.5 m and releases where it is deeper than 2.0 m.
SafetyConfig envelopeSafety() {
  SafetyConfig s = safety();
  s.depth_envelope = true;
  s.min_vehicle_depth_m = 0.5;
  return s;
}

// The vehicle at `vehicle_depth_m` over a bottom at `bottom_depth_m`.
Blackboard overBottom(double t_s, double bottom_depth_m, double vehicle_depth_m,
                      double heading_rad) {
  Blackboard b = board(t_s, bottom_depth_m - vehicle_depth_m, heading_rad);
  b.vehicle_depth_m = vehicle_depth_m;
  b.bottom_depth_m = bottom_depth_m;
  return b;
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

TEST(MinAltitudeBehavior, GivenEnvelopeWhenTheVehicleCanStillRiseThenNoTrigger) {
  MinAltitudeBehavior b(envelopeSafety(), MissionConfig{});
  // 2 m deep over a 2.8 m bottom: 0.8 m of altitude, but 2.3 m at the 0.5 m minimum depth.
  EXPECT_FALSE(b.tick(overBottom(0.0, 2.8, 2.0, 0.0)).has_value());
  // Risen to 1.0 m over a 1.6 m bottom: 0.6 m now, 1.1 m at the minimum depth.
  EXPECT_FALSE(b.tick(overBottom(1.0, 1.6, 1.0, 0.0)).has_value());
  EXPECT_EQ(b.triggerCount(), 0u);
  EXPECT_NEAR(b.judgedAltitude_m(overBottom(2.0, 1.6, 1.0, 0.0)), 1.1, 1e-12);
}

TEST(MinAltitudeBehavior, GivenEnvelopeWhenEvenTheMinimumDepthIsTooDeepThenTurnsAway) {
  MinAltitudeBehavior b(envelopeSafety(), MissionConfig{});
  // 1.4 m bottom: 0.9 m below the minimum depth, whatever depth the vehicle is at.
  const auto cmd = b.tick(overBottom(0.0, 1.4, 0.5, 0.3));
  ASSERT_TRUE(cmd.has_value());
  EXPECT_NEAR(cmd->heading_rad, wrapAngle(0.3 + kPi), 1e-12);
  EXPECT_EQ(b.triggerCount(), 1u);
  MinAltitudeBehavior lagging(envelopeSafety(), MissionConfig{});
  EXPECT_TRUE(lagging.tick(overBottom(0.0, 1.4, 0.9, 0.3)).has_value()) << "still rising";
}

TEST(MinAltitudeBehavior, GivenEnvelopeThenReleaseNeedsTheReleaseAltitudeAtTheMinimumDepth) {
  MinAltitudeBehavior b(envelopeSafety(), MissionConfig{});
  ASSERT_TRUE(b.tick(overBottom(0.0, 1.4, 0.5, 0.0)).has_value());
  // 1.9 m bottom: 1.4 m of altitude at 0.5 m, inside the 1.0-1.5 m band: held.
  EXPECT_TRUE(b.tick(overBottom(40.0, 1.9, 0.5, kPi)).has_value());
  // 2.1 m bottom: 1.6 m at the minimum depth (the vehicle itself is deeper, at 0.6 m).
  EXPECT_FALSE(b.tick(overBottom(41.0, 2.1, 0.6, kPi)).has_value());
  EXPECT_FALSE(b.engaged());
}

TEST(MinAltitudeBehavior, GivenEnvelopeThenTheTurnIsJudgedOnTheBottomNotOnTheVehiclesDepth) {
  // After the latch the bottom shoals 1.3 -> 1.15 m while the vehicle rises 0.9 -> 0.5 m: its
  // own altitude grows (0.4 -> 0.65 m) but the heading leads shallower, so it escalates ...
  MinAltitudeBehavior b(envelopeSafety(), MissionConfig{});
  ASSERT_TRUE(b.tick(overBottom(0.0, 1.3, 0.9, 0.0)).has_value());
  EXPECT_NEAR(b.tick(overBottom(10.0, 1.25, 0.6, kPi))->heading_rad, kPi, 1e-12);
  EXPECT_NEAR(b.tick(overBottom(20.0, 1.15, 0.5, kPi))->heading_rad, wrapAngle(1.5 * kPi), 1e-12);
  EXPECT_EQ(b.escalationCount(), 1u);
  // ... and a bottom deepening on the new heading keeps it, whatever the vehicle's depth.
  EXPECT_NEAR(b.tick(overBottom(45.0, 1.35, 0.5, kPi))->heading_rad, wrapAngle(1.5 * kPi), 1e-12);
  EXPECT_EQ(b.escalationCount(), 1u);
}

TEST(MinAltitudeBehavior, GivenEnvelopeOffThenTheFilteredAltitudeIsJudged) {
  MinAltitudeBehavior b(safety(), MissionConfig{});
  // 0.8 m of altitude at 2 m depth: the paper's reflex turns away although it could rise.
  EXPECT_TRUE(b.tick(overBottom(0.0, 2.8, 2.0, 0.0)).has_value());
  EXPECT_NEAR(b.judgedAltitude_m(overBottom(1.0, 2.8, 2.0, 0.0)), 0.8, 1e-12);
}

TEST(MinAltitudeBehavior, GivenInvalidAltitudeThenNeverTriggers) {
  MinAltitudeBehavior b(safety(), MissionConfig{});
  EXPECT_FALSE(b.tick(board(0.0, 0.2, 0.0, /*valid=*/false)).has_value());
}

}  // namespace
}  // namespace trench_finder::core
