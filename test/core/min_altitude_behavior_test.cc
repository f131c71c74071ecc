// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/min_altitude_behavior.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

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
  s.escape = EscapeMode::kReciprocal;  // the tests below up to the retrace section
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

// ---- safety.escape: retrace (the default) ----------------------------------------------------

// The paper's constant depth (1 m), min 1.0 / release 1.5 m: the reflex triggers over a bottom
// shallower than 2.0 m, and a crumb is safely deep where the bottom is at least 2.5 m.
SafetyConfig retraceSafety() {
  SafetyConfig s = safety();
  s.escape = EscapeMode::kRetrace;
  s.escape_speed_fraction = 0.5;
  s.critical_altitude_fraction = 0.5;
  s.breadcrumb_spacing_m = 5.0;
  s.breadcrumb_count = 64;
  s.min_vehicle_depth_m = 0.5;
  // The synthetic tracks below step the bottom from one tick to the next; the shoaling
  // anticipation has its own tests (MinAltitudeShoaling).
  s.shoaling_lookahead_s = 0.0;
  return s;
}

MissionConfig retraceMission() {
  MissionConfig m;
  m.vehicle_depth_m = 1.0;
  m.cruise_speed_mps = 1.0;
  return m;
}

// The vehicle at `p`, heading `heading_rad`, 1 m deep over a bottom at `bottom_m`.
Blackboard at(double t_s, Point2 p, double heading_rad, double bottom_m, double depth_m = 1.0) {
  Blackboard b = overBottom(t_s, bottom_m, depth_m, heading_rad);
  b.pose.position_m = p;
  return b;
}

TEST(MinAltitudeBehaviorRetrace, GivenDefaultConfigThenReciprocalIsTheEscape) {
  // Retrace steers at breadcrumbs in the navigation frame; under drift it grounds (CONFIG.md).
  EXPECT_EQ(SafetyConfig{}.escape, EscapeMode::kReciprocal);
}

TEST(MinAltitudeBehaviorRetrace, GivenAnLShapedTrackThenSteersBackAlongItNotStraightAtTheTarget) {
  MinAltitudeBehavior b(retraceSafety(), retraceMission());
  double t = 0.0;
  // North along x = 0 over deep water (4 m) to (0, 100) ...
  for (double y = 0.0; y <= 100.0; y += 1.0) {
    ASSERT_FALSE(b.tick(at(t += 1.0, Point2(0.0, y), 0.5 * kPi, 4.0)).has_value());
  }
  // ... then East over 2.2 m: not low enough to trigger, not safely deep either ...
  for (double x = 1.0; x <= 40.0; x += 1.0) {
    ASSERT_FALSE(b.tick(at(t += 1.0, Point2(x, 100.0), 0.0, 2.2)).has_value());
  }
  // ... until a 1.9 m bottom at (41, 100) triggers.
  const auto cmd = b.tick(at(t += 1.0, Point2(41.0, 100.0), 0.0, 1.9));
  ASSERT_TRUE(cmd.has_value());
  EXPECT_TRUE(b.retracing());
  // The target is the last crumb of the deep north leg, (0, 100); the heading is along the
  // east leg (West, to a crumb >= 10 m back), not the bearing to the target nor simply the
  // reciprocal of a heading that was, say, a little off East.
  const Breadcrumb& target = b.breadcrumbs().at(b.targetSeq());
  EXPECT_NEAR(target.position_m.x(), 0.0, 1e-9);
  EXPECT_NEAR(target.position_m.y(), 100.0, 1e-9);
  EXPECT_NEAR(cmd->heading_rad, kPi, 1e-9);
  EXPECT_NEAR(cmd->speed_mps, 0.5, 1e-12) << "slowed while below the release altitude";
  EXPECT_NEAR(cmd->depth_m, 1.0, 1e-12);
  // Back near the corner the heading turns South, down the north leg.
  const auto corner = b.tick(at(t += 30.0, Point2(3.0, 100.0), kPi, 2.2));
  ASSERT_TRUE(corner.has_value());
  EXPECT_LT(corner->heading_rad, -0.25 * kPi);
  EXPECT_GT(corner->heading_rad, -0.75 * kPi);
  // Safely deep again and held long enough: released.
  EXPECT_FALSE(b.tick(at(t += 5.0, Point2(0.0, 95.0), -0.5 * kPi, 4.0)).has_value());
  EXPECT_EQ(b.triggerCount(), 1u);
}

TEST(MinAltitudeBehaviorRetrace, GivenRecoveredButNotHeldThenCruiseSpeedOnTheSameCourse) {
  MinAltitudeBehavior b(retraceSafety(), retraceMission());
  double t = 0.0;
  for (double x = 0.0; x <= 50.0; x += 1.0) {
    ASSERT_FALSE(b.tick(at(t += 1.0, Point2(x, 0.0), 0.0, 4.0)).has_value());
  }
  ASSERT_TRUE(b.tick(at(t += 1.0, Point2(51.0, 0.0), 0.0, 1.9)).has_value());
  const auto cmd = b.tick(at(t += 5.0, Point2(49.0, 0.0), kPi, 3.0));
  ASSERT_TRUE(cmd.has_value()) << "hold time not over";
  EXPECT_NEAR(cmd->speed_mps, 1.0, 1e-12);
  EXPECT_NEAR(std::fabs(cmd->heading_rad), kPi, 1e-9);
}

TEST(MinAltitudeBehaviorRetrace, GivenCriticalAltitudeThenStopsAndRisesUntilReleased) {
  MinAltitudeBehavior b(retraceSafety(), retraceMission());
  double t = 0.0;
  for (double x = 0.0; x <= 50.0; x += 1.0) {
    ASSERT_FALSE(b.tick(at(t += 1.0, Point2(x, 0.0), 0.0, 4.0)).has_value());
  }
  ASSERT_TRUE(b.tick(at(t += 1.0, Point2(51.0, 0.0), 0.0, 1.9)).has_value());
  // 0.4 m of altitude (< 0.5 x 1.0 m): stop, rise to the shallowest depth (0.5 m).
  auto cmd = b.tick(at(t += 1.0, Point2(52.0, 0.0), 0.0, 1.4));
  ASSERT_TRUE(cmd.has_value());
  EXPECT_TRUE(b.critical());
  EXPECT_EQ(cmd->speed_mps, 0.0);
  EXPECT_NEAR(cmd->depth_m, 0.5, 1e-12);
  EXPECT_EQ(b.criticalCount(), 1u);
  // Risen to 0.5 m (0.9 m of altitude): still stopped until kCriticalStopS is over ...
  cmd = b.tick(at(t += 2.0, Point2(52.0, 0.0), kPi, 1.4, /*depth_m=*/0.5));
  ASSERT_TRUE(cmd.has_value());
  EXPECT_TRUE(b.critical());
  EXPECT_EQ(cmd->speed_mps, 0.0);
  // ... then on along the crumbs, slowly, still shallow.
  cmd = b.tick(at(t += kCriticalStopS, Point2(52.0, 0.0), kPi, 1.4, /*depth_m=*/0.5));
  ASSERT_TRUE(cmd.has_value());
  EXPECT_FALSE(b.critical());
  EXPECT_NEAR(cmd->speed_mps, 0.5, 1e-12);
  EXPECT_NEAR(cmd->depth_m, 0.5, 1e-12);
  // The rise does not fake a recovery: 2.2 m of bottom is 1.2 m at the operating depth.
  EXPECT_TRUE(b.tick(at(t += 60.0, Point2(45.0, 0.0), kPi, 2.2, 0.5)).has_value());
  EXPECT_FALSE(b.tick(at(t += 1.0, Point2(40.0, 0.0), kPi, 2.6, 0.5)).has_value());
  // Next trigger: the operating depth again.
  for (double x = 40.0; x >= 0.0; x -= 1.0) (void)b.tick(at(t += 1.0, Point2(x, 0.0), kPi, 4.0));
  cmd = b.tick(at(t += 1.0, Point2(-1.0, 0.0), kPi, 1.9));
  ASSERT_TRUE(cmd.has_value());
  EXPECT_NEAR(cmd->depth_m, 1.0, 1e-12);
}

TEST(MinAltitudeBehaviorRetrace, GivenStillBelowTheCriticalAltitudeAfterTheStopThenCreepsBack) {
  // A flat shoal: even at the shallowest depth the altitude stays critical. Waiting for it
  // would hold the vehicle there for ever; it creeps back along its crumbs instead.
  MinAltitudeBehavior b(retraceSafety(), retraceMission());
  double t = 0.0;
  for (double x = 0.0; x <= 50.0; x += 1.0) {
    ASSERT_FALSE(b.tick(at(t += 1.0, Point2(x, 0.0), 0.0, 4.0)).has_value());
  }
  ASSERT_TRUE(b.tick(at(t += 0.1, Point2(50.5, 0.0), 0.0, 1.4)).has_value());
  EXPECT_TRUE(b.critical());
  auto cmd = b.tick(at(t += kCriticalStopS - 1.0, Point2(50.5, 0.0), kPi, 0.9, 0.5));
  EXPECT_EQ(cmd->speed_mps, 0.0);
  cmd = b.tick(at(t += 1.0, Point2(50.5, 0.0), kPi, 0.9, 0.5));
  EXPECT_FALSE(b.critical());
  EXPECT_NEAR(cmd->speed_mps, 0.5, 1e-12);
  EXPECT_NEAR(std::fabs(cmd->heading_rad), kPi, 1e-9);
  EXPECT_NEAR(cmd->depth_m, 0.5, 1e-12);
  EXPECT_EQ(b.criticalCount(), 1u);
  // Below the critical altitude again after having been above it: a new stop.
  (void)b.tick(at(t += 1.0, Point2(49.5, 0.0), kPi, 1.5, 0.5));
  cmd = b.tick(at(t += 1.0, Point2(48.5, 0.0), kPi, 0.9, 0.5));
  EXPECT_TRUE(b.critical());
  EXPECT_EQ(cmd->speed_mps, 0.0);
  EXPECT_EQ(b.criticalCount(), 2u);
}

TEST(MinAltitudeBehaviorRetrace, GivenNoiseAboutTheCriticalAltitudeThenNoFurtherStops) {
  // A shoal 1.25 m deep at the 0.5 m shallowest depth: the filtered altitude wanders about the
  // 0.75 m critical altitude (here 1.5 x 0.5). Re-stopping on each crossing would hold the
  // vehicle there for ever.
  SafetyConfig s = retraceSafety();
  s.min_altitude_m = 1.5;
  s.min_altitude_release_m = 2.0;
  MinAltitudeBehavior b(s, retraceMission());
  double t = 0.0;
  for (double x = 0.0; x <= 50.0; x += 1.0) {
    ASSERT_FALSE(b.tick(at(t += 1.0, Point2(x, 0.0), 0.0, 4.0)).has_value());
  }
  ASSERT_TRUE(b.tick(at(t += 0.1, Point2(50.5, 0.0), 0.0, 1.7)).has_value());  // 0.7 m: stop
  EXPECT_EQ(b.criticalCount(), 1u);
  for (int i = 0; i < 600; ++i) {
    const double noise_m = (i % 2 == 0 ? 0.04 : -0.04);
    (void)b.tick(at(t += 0.1, Point2(50.5 - 0.05 * i, 0.0), kPi, 1.25 + noise_m, 0.5));
  }
  EXPECT_EQ(b.criticalCount(), 1u);
  EXPECT_FALSE(b.critical());
  const auto cmd = b.tick(at(t += 0.1, Point2(20.0, 0.0), kPi, 1.25, 0.5));
  ASSERT_TRUE(cmd.has_value());
  EXPECT_NEAR(cmd->speed_mps, 0.5, 1e-12);
}

TEST(MinAltitudeBehaviorRetrace, GivenNoValidAltitudeWhileEngagedThenStops) {
  MinAltitudeBehavior b(retraceSafety(), retraceMission());
  ASSERT_TRUE(b.tick(at(0.0, Point2(0.0, 0.0), 0.0, 1.9)).has_value());
  Blackboard lost = at(1.0, Point2(1.0, 0.0), 0.0, 1.9);
  lost.altitude_valid = false;
  const auto cmd = b.tick(lost);
  ASSERT_TRUE(cmd.has_value());
  EXPECT_EQ(cmd->speed_mps, 0.0);
  EXPECT_TRUE(b.critical());
}

TEST(MinAltitudeBehaviorRetrace, GivenNoBreadcrumbThenTheReciprocalIsHeld) {
  MinAltitudeBehavior b(retraceSafety(), retraceMission());
  Blackboard first = at(0.0, Point2(0.0, 0.0), 0.3, 1.9);
  first.navigation_valid = false;  // nothing recorded
  const auto cmd = b.tick(first);
  ASSERT_TRUE(cmd.has_value());
  EXPECT_FALSE(b.retracing());
  EXPECT_NEAR(cmd->heading_rad, wrapAngle(0.3 + kPi), 1e-12);
}

TEST(MinAltitudeBehaviorRetrace, GivenVehicleVeryCloseToTheBottomThenTriggersEvenIfItCouldRise) {
  // With the envelope the judged altitude is at the 0.5 m minimum depth (here 4.5 m), but the
  // vehicle itself, still 5 m deep, is 0.3 m off a wall: the last resort acts.
  SafetyConfig s = retraceSafety();
  s.depth_envelope = true;
  MissionConfig m = retraceMission();
  m.vehicle_depth_m = 5.0;
  MinAltitudeBehavior b(s, m);
  const auto cmd = b.tick(at(0.0, Point2(0.0, 0.0), 0.0, 5.3, 5.0));
  ASSERT_TRUE(cmd.has_value());
  EXPECT_TRUE(b.critical());
  EXPECT_EQ(cmd->speed_mps, 0.0);
  EXPECT_NEAR(cmd->depth_m, 0.5, 1e-12);
}

// A closed loop into a shoaling bay: a channel 12 m wide running North whose floor shoals
// from 4 m (y = 0) to 0.5 m (y = 70), between banks that rise 0.6 m per metre from |x| = 6 m
// up to the surface. The vehicle (1 m deep, 1 m/s, 5 m turning radius at 1 m/s, 0.2 rad/s)
// drives North up its axis; the reflex (min 1.0, release 1.5 m) takes over at y ~ 40. The
// reciprocal's 180-degree turn at 5 m radius carries it ~10 m sideways, into the bank; the
// retrace turns at half speed (2.5 m) back down its own track.
struct Bay {
  [[nodiscard]] double depth(const Point2& p) const {
    const double floor_m = std::clamp(4.0 - 0.05 * p.y(), 0.5, 4.0);
    const double bank_m = std::max(0.0, std::fabs(p.x()) - 6.0) * 0.6;
    return std::max(floor_m - bank_m, -1.0);
  }
};

struct BayRun {
  double min_altitude_m = 1e9;
  bool grounded = false;
  std::uint64_t triggers = 0;
};

BayRun runBay(EscapeMode escape, double start_x_m) {
  SafetyConfig s = retraceSafety();
  s.escape = escape;
  const MissionConfig m = retraceMission();
  MinAltitudeBehavior reflex(s, m);
  const Bay bay;
  Pose2 pose{Point2(start_x_m, 0.0), 0.5 * kPi};
  double depth_m = 1.0;
  double speed_mps = 1.0;
  const double dt = 0.1;
  BayRun r;
  for (int i = 0; i < 3000; ++i) {  // 300 s
    Blackboard b;
    b.now = Time::fromSeconds(i * dt);
    b.navigation_valid = true;
    b.pose = pose;
    b.vehicle_depth_m = depth_m;
    b.speed_mps = speed_mps;
    const double altitude = bay.depth(pose.position_m) - depth_m;
    r.min_altitude_m = std::min(r.min_altitude_m, altitude);
    if (altitude <= 0.0) {
      r.grounded = true;
      break;
    }
    b.altitude_valid = altitude >= 0.1;
    b.filter_ready = true;
    b.filtered_altitude_m = altitude;
    b.bottom_depth_m = altitude + depth_m;
    const std::optional<Command> reflex_cmd = reflex.tick(b);
    // Below the reflex: the survey drives North.
    const Command c = reflex_cmd ? *reflex_cmd : Command{0.5 * kPi, 1.0, 1.0};
    const double err = wrapAngle(c.heading_rad - pose.heading_rad);
    pose.heading_rad = wrapAngle(pose.heading_rad + std::clamp(err, -0.2 * dt, 0.2 * dt));
    speed_mps = c.speed_mps;
    depth_m += std::clamp(c.depth_m - depth_m, -0.3 * dt, 0.3 * dt);
    pose.position_m +=
        speed_mps * dt * Point2(std::cos(pose.heading_rad), std::sin(pose.heading_rad));
  }
  r.triggers = reflex.triggerCount();
  return r;
}

TEST(MinAltitudeBehaviorRetrace, GivenAShoalingBayThenTheReciprocalGroundsAndTheRetraceDoesNot) {
  for (const double x0 : {0.0, -1.0, 1.0}) {
    const BayRun reciprocal = runBay(EscapeMode::kReciprocal, x0);
    const BayRun retrace = runBay(EscapeMode::kRetrace, x0);
    EXPECT_LT(reciprocal.min_altitude_m, 0.2) << "start x " << x0;
    EXPECT_FALSE(retrace.grounded) << "start x " << x0;
    EXPECT_GE(retrace.min_altitude_m, 0.4) << "start x " << x0;
    std::printf("bay, start x %+.0f m: lowest altitude reciprocal %.3f m%s, retrace %.3f m\n", x0,
                reciprocal.min_altitude_m, reciprocal.grounded ? " (grounded)" : "",
                retrace.min_altitude_m);
    EXPECT_GE(retrace.triggers, 1u);
  }
}

// Shoaling anticipation (safety.shoaling_lookahead_s): at 1 m/s up a bank of `slope` (m/m),
// one constant depth of 1 m, from a 4 m bottom; returns the bottom depth at the trigger.
struct TriggerAt {
  double bottom_m = -1.0;  ///< bottom depth at the trigger (-1: none in 1500 s)
  std::uint64_t anticipated = 0;
  double rate_mps = 0.0;
};
TriggerAt bottomAtTrigger(double lookahead_s, double slope) {
  SafetyConfig s = safety();
  s.shoaling_lookahead_s = lookahead_s;
  MinAltitudeBehavior b(s, MissionConfig{});
  for (double t = 0.0; t < 1500.0; t += 0.1) {
    const double bottom_m = std::max(0.0, 4.0 - slope * t);
    if (b.tick(overBottom(t, bottom_m, 1.0, 0.0)).has_value()) {
      return {bottom_m, b.anticipatedCount(), b.shoalingRate_mps()};
    }
  }
  return {};
}

TEST(MinAltitudeShoaling, GivenASteepBankThenTheReflexActsALookaheadEarlier) {
  // 0.05 m/m at 1 m/s: the bottom shoals 0.05 m/s; 10 s ahead is 0.5 m of altitude.
  const TriggerAt paper = bottomAtTrigger(0.0, 0.05);
  const TriggerAt early = bottomAtTrigger(10.0, 0.05);
  EXPECT_NEAR(paper.bottom_m, 2.0, 0.01);  // altitude 1 m (the vehicle 1 m deep)
  EXPECT_EQ(paper.anticipated, 0u);
  EXPECT_NEAR(early.bottom_m, 2.5, 0.06);
  EXPECT_EQ(early.anticipated, 1u);
  EXPECT_NEAR(early.rate_mps, 0.05, 1e-6);
}

TEST(MinAltitudeShoaling, GivenAGentleBankOrAFlatThenNearlyThePapersTrigger) {
  // 0.002 m/m: 0.02 m of anticipation; a flat bottom at 1.05 m of altitude never triggers.
  EXPECT_NEAR(bottomAtTrigger(10.0, 0.002).bottom_m, 2.0, 0.03);
  SafetyConfig s = safety();
  MinAltitudeBehavior b(s, MissionConfig{});
  for (double t = 0.0; t < 120.0; t += 0.1) {
    EXPECT_FALSE(b.tick(overBottom(t, 2.05, 1.0, 0.0)).has_value()) << t;
  }
  EXPECT_EQ(b.shoalingRate_mps(), 0.0);
}

TEST(MinAltitudeShoaling, GivenADeepeningBottomOrAGapThenNoAnticipation) {
  SafetyConfig s = safety();
  MinAltitudeBehavior b(s, MissionConfig{});
  // Deepening from 2.1 m: no trigger, rate 0.
  for (double t = 0.0; t < 30.0; t += 0.1) {
    ASSERT_FALSE(b.tick(overBottom(t, 2.1 + 0.05 * t, 1.0, 0.0)).has_value()) << t;
  }
  EXPECT_EQ(b.shoalingRate_mps(), 0.0);
  // A steep drop then a gap (no valid return): the window starts again, so the first 10 s
  // after the gap judge the altitude itself.
  for (double t = 30.0; t < 42.0; t += 0.1) {
    ASSERT_FALSE(b.tick(overBottom(t, 3.6 - 0.05 * (t - 30.0), 1.0, 0.0)).has_value()) << t;
  }
  ASSERT_GT(b.shoalingRate_mps(), 0.04);
  Blackboard gap = overBottom(42.0, 2.4, 1.0, 0.0);
  gap.altitude_valid = false;
  EXPECT_FALSE(b.tick(gap).has_value());
  EXPECT_EQ(b.shoalingRate_mps(), 0.0);
  // 1.3 m of altitude, 0.3 m above the minimum: with the rate before the gap (0.05 m/s x 10 s)
  // it would act; without, it does not.
  EXPECT_FALSE(b.tick(overBottom(42.1, 2.3, 1.0, 0.0)).has_value());
}

TEST(MinAltitudeShoaling, GivenTimeGoingBackwardsThenTheWindowStartsAgain) {
  MinAltitudeBehavior b(safety(), MissionConfig{});
  for (double t = 100.0; t < 112.0; t += 0.1) {
    (void)b.tick(overBottom(t, 4.0 - 0.05 * (t - 100.0), 1.0, 0.0));
  }
  ASSERT_GT(b.shoalingRate_mps(), 0.04);
  (void)b.tick(overBottom(50.0, 3.4, 1.0, 0.0));  // the clock jumped back
  EXPECT_EQ(b.shoalingRate_mps(), 0.0);
}

}  // namespace
}  // namespace trench_finder::core
