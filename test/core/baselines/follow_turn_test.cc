// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/baselines/follow_turn.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/kinematic_vehicle.h"

namespace trench_finder::core {
namespace {

struct Rig {
  Rig() {
    MissionConfig m;  // pass distance 10 m, 1 m/s
    ft.init(m, 120.0);
    vehicle.pose = Pose2{Point2(0.0, 0.0), 0.0};  // heading East
    vehicle.speed_mps = 1.0;
  }
  FollowTurn::Event step() {
    ++tick;
    board.now = Time::fromNanoseconds(100'000'000LL * tick);
    board.pose = vehicle.pose;
    Command c{vehicle.pose.heading_rad, 1.0, 0.0};
    const FollowTurn::Event e = ft.update(board, &c);
    vehicle.step(c, 0.1);
    return e;
  }
  /// Steps until `event` (at most max_steps); returns whether it came.
  bool until(FollowTurn::Event event, int max_steps = 3000) {
    for (int i = 0; i < max_steps; ++i) {
      if (step() == event) return true;
    }
    return false;
  }
  FollowTurn ft;
  test::KinematicVehicle vehicle;
  Blackboard board;
  std::int64_t tick = 0;
};

TEST(FollowTurn, GivenIdleThenNoCommandAndNotSeeking) {
  Rig r;
  Command c{1.23, 0.5, 0.0};
  EXPECT_EQ(r.ft.update(r.board, &c), FollowTurn::Event::kNone);
  EXPECT_EQ(r.ft.phase(), FollowTurn::Phase::kIdle);
  EXPECT_DOUBLE_EQ(c.heading_rad, 1.23);  // untouched
  EXPECT_FALSE(r.ft.seeking());
}

TEST(FollowTurn, GivenDetectionWhenPassDistanceRunThenTurnStartsAfterTenMetres) {
  Rig r;
  r.board.pose = r.vehicle.pose;
  r.ft.engage(r.board, Point2(0.0, 0.0));
  ASSERT_TRUE(r.until(FollowTurn::Event::kTurnStarted));
  EXPECT_NEAR(r.board.pose.position_m.x(), 10.0, 0.15);
  EXPECT_NEAR(r.board.pose.position_m.y(), 0.0, 1e-9);  // course held while following
  EXPECT_EQ(r.ft.turns(), 1u);
}

TEST(FollowTurn, GivenTwoTurnsThenFirstLeftThenRightAndBothStepTheSameWay) {
  Rig r;
  r.board.pose = r.vehicle.pose;
  r.ft.engage(r.board, Point2(0.0, 0.0));
  EXPECT_EQ(r.ft.nextSide(), 1);
  ASSERT_TRUE(r.until(FollowTurn::Event::kTurnStarted));
  EXPECT_EQ(r.ft.nextSide(), -1);
  (void)r.step();
  EXPECT_GT(r.vehicle.pose.heading_rad, 0.0) << "first turn is to the left (CCW)";
  ASSERT_TRUE(r.until(FollowTurn::Event::kTurnEnded));
  EXPECT_NEAR(std::abs(r.ft.heldHeading()), kPi, 1e-9) << "course reversed: West";
  EXPECT_TRUE(r.ft.seeking());
  const double y_after_first = r.vehicle.pose.position_m.y();
  EXPECT_NEAR(y_after_first, 10.0, 1.5) << "a left turn from East steps one turn diameter North";
  // Cross the feature again on the way back, then pass it.
  for (int i = 0; i < 50; ++i) (void)r.step();
  r.ft.onDetection(r.vehicle.pose.position_m);
  EXPECT_FALSE(r.ft.seeking());
  ASSERT_TRUE(r.until(FollowTurn::Event::kTurnStarted));
  EXPECT_EQ(r.ft.nextSide(), 1);
  (void)r.step();
  // Heading West (pi), a right (CW) turn goes through North: heading in (0, pi).
  for (int i = 0; i < 40; ++i) (void)r.step();
  EXPECT_GT(r.vehicle.pose.heading_rad, 0.0);
  EXPECT_LT(r.vehicle.pose.heading_rad, kPi - 0.3);
  ASSERT_TRUE(r.until(FollowTurn::Event::kTurnEnded));
  EXPECT_NEAR(r.ft.heldHeading(), 0.0, 1e-9) << "reversed again: East";
  EXPECT_NEAR(r.vehicle.pose.position_m.y() - y_after_first, 10.0, 1.5)
      << "alternating turns both step North: the zigzag advances";
  EXPECT_EQ(r.ft.turns(), 2u);
}

TEST(FollowTurn, GivenSeekingAfterTurnThenPathSinceTurnGrowsWithTheDistanceRun) {
  Rig r;
  r.board.pose = r.vehicle.pose;
  r.ft.engage(r.board, Point2(0.0, 0.0));
  ASSERT_TRUE(r.until(FollowTurn::Event::kTurnEnded));
  for (int i = 0; i < 300; ++i) (void)r.step();  // 30 s at 1 m/s
  EXPECT_NEAR(r.ft.pathSinceTurn(), 30.0, 0.5);
  r.ft.onDetection(r.vehicle.pose.position_m);
  EXPECT_DOUBLE_EQ(r.ft.pathSinceTurn(), 0.0);
}

TEST(FollowTurn, GivenHelmHeldBySomeoneElseWhenTurnTimesOutThenHoldsTheHeadingItHas) {
  Rig r;
  MissionConfig m;
  r.ft.init(m, 5.0);
  r.board.pose = r.vehicle.pose;
  r.ft.engage(r.board, Point2(0.0, 0.0));
  ASSERT_TRUE(r.until(FollowTurn::Event::kTurnStarted));
  // The vehicle ignores the turn (a safety behavior keeps it on 0.3 rad).
  FollowTurn::Event e = FollowTurn::Event::kNone;
  for (int i = 0; i < 100 && e != FollowTurn::Event::kTurnEnded; ++i) {
    ++r.tick;
    r.board.now = Time::fromNanoseconds(100'000'000LL * r.tick);
    r.board.pose = Pose2{r.vehicle.pose.position_m, 0.3};
    Command c;
    e = r.ft.update(r.board, &c);
  }
  ASSERT_EQ(e, FollowTurn::Event::kTurnEnded);
  EXPECT_NEAR(r.ft.heldHeading(), 0.3, 1e-12);
}

TEST(FollowTurn, GivenReleaseThenIdleAndAlternationKept) {
  Rig r;
  r.board.pose = r.vehicle.pose;
  r.ft.engage(r.board, Point2(0.0, 0.0));
  ASSERT_TRUE(r.until(FollowTurn::Event::kTurnStarted));
  r.ft.release();
  EXPECT_EQ(r.ft.phase(), FollowTurn::Phase::kIdle);
  EXPECT_EQ(r.ft.nextSide(), -1);
  r.ft.onDetection(Point2(1.0, 1.0));  // ignored while idle
  EXPECT_EQ(r.ft.phase(), FollowTurn::Phase::kIdle);
}

}  // namespace
}  // namespace trench_finder::core
