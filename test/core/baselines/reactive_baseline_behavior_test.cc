// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/baselines/reactive_baseline_behavior.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "support/board_loop.h"
#include "support/closed_loop.h"

namespace trench_finder::core {
namespace {

TrenchFinderConfig reactiveConfig() {
  TrenchFinderConfig c;
  c.adaptive.kind = BehaviorKind::kReactive;
  c.mission.zone = Box2{0.0, 0.0, 600.0, 1000.0};
  c.mission.search_origin_m = Point2(150.0, 500.0);
  c.mission.vehicle_depth_m = 1.0;
  c.safety.mission_time_limit_s = 4.0 * 3600.0;
  return c;
}

/// A round pit: 11 m deep at `centre`, 3 m far away; its 7 m contour is a
/// circle of radius sigma * sqrt(2 ln 2) (about 47 m for sigma 40 m).
struct RoundPit {
  Point2 centre{300.0, 500.0};
  double sigma_m = 40.0;
  [[nodiscard]] double depth(const Point2& p) const {
    const double d = (p - centre).norm() / sigma_m;
    return 3.0 + 8.0 * std::exp(-0.5 * d * d);
  }
};

TEST(ReactiveBaseline, GivenDelayWhenNotElapsedThenInactiveAndThenWandersOnTheLaunchHeading) {
  const TrenchFinderConfig cfg = reactiveConfig();
  ReactiveBaselineBehavior b(cfg);
  test::BoardLoop loop(Pose2{Point2(150.0, 500.0), 0.7});
  EXPECT_FALSE(loop.step(b).has_value());
  EXPECT_STREQ(b.adaptiveStatus().state, "delay");
  loop.run(b, cfg.mission.delay_s);
  const std::optional<Command> c = loop.step(b);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(b.state(), ReactiveBaselineBehavior::State::kWander);
  EXPECT_NEAR(c->heading_rad, 0.7, 1e-12) << "no random heading before the zone edge";
  EXPECT_DOUBLE_EQ(c->speed_mps, cfg.mission.cruise_speed_mps);
  EXPECT_STREQ(b.name(), "reactive_baseline");
}

TEST(ReactiveBaseline, GivenOneDetectionAndNoMoreWhenLostDistanceRunAfterTheTurnThenWanderAndLost) {
  const TrenchFinderConfig cfg = reactiveConfig();
  ReactiveBaselineBehavior b(cfg);
  test::BoardLoop loop(Pose2{Point2(150.0, 500.0), 0.0});
  loop.run(b, cfg.mission.delay_s + 1.0);
  const double detection_x = loop.vehicle.pose.position_m.x();
  (void)loop.step(b, /*detection=*/true);
  EXPECT_EQ(b.state(), ReactiveBaselineBehavior::State::kFollow);
  std::vector<std::string> transitions;
  for (int i = 0; i < 2000 && b.adaptiveStatus().features_lost == 0; ++i) {
    (void)loop.step(b);
    if (b.adaptiveTransitioned()) transitions.push_back(b.adaptiveTransition().reason);
  }
  ASSERT_EQ(transitions.size(), 3u);
  EXPECT_EQ(transitions[0], "feature passed");
  EXPECT_EQ(transitions[1], "course reversed");
  EXPECT_EQ(transitions[2], "feature lost");
  EXPECT_EQ(b.state(), ReactiveBaselineBehavior::State::kWander);
  EXPECT_EQ(b.adaptiveStatus().features_lost, 1u);
  // Lost 50 m after the turn ended; the turn (a half circle) ended level with
  // where it started, 10 m (the pass distance) past the detection.
  EXPECT_NEAR(loop.vehicle.pose.position_m.x(), detection_x + 10.0 - 50.0, 2.0);
  // Wander keeps the heading it was holding (West).
  const std::optional<Command> c = loop.step(b);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(std::abs(c->heading_rad), kPi, 1e-9);
}

TEST(ReactiveBaseline, GivenWanderWhenLeavingTheZoneThenTurnsBackInOnARandomHeading) {
  const TrenchFinderConfig cfg = reactiveConfig();
  ReactiveBaselineBehavior b(cfg);
  test::BoardLoop loop(Pose2{Point2(550.0, 500.0), 0.0});  // 50 m from the east edge, heading East
  loop.run(b, cfg.mission.delay_s + 120.0);
  EXPECT_TRUE(b.bouncing());
  EXPECT_LT(loop.vehicle.pose.position_m.x(), 600.0 + 20.0) << "came back towards the zone";
  const std::optional<Command> c = loop.step(b);
  ASSERT_TRUE(c.has_value());
  EXPECT_LT(std::cos(c->heading_rad), 0.0) << "the new heading points back West into the zone";
}

TEST(ReactiveBaseline, GivenStraightTrenchWhenClosedLoopThenZigzagsAlongItWithAlternatingTurns) {
  const TrenchFinderConfig cfg = reactiveConfig();
  const test::StraightTrench trench;  // 7 m contour at x = 229.4 m and 370.6 m
  test::ClosedLoop<test::StraightTrench> loop(cfg, trench, Pose2{Point2(150.0, 500.0), 0.0}, 7);
  const ReactiveBaselineBehavior* b = loop.stack.reactive();
  ASSERT_NE(b, nullptr);
  std::vector<int> sides;
  for (int i = 0; i < 20 * 60 * 10; ++i) {
    const int before = b->followTurn().nextSide();
    (void)loop.step();
    if (b->adaptiveTransitioned() && b->state() == ReactiveBaselineBehavior::State::kTurn) {
      sides.push_back(before);
    }
  }
  ASSERT_GE(sides.size(), 6u) << "too few turns: it did not zigzag";
  for (std::size_t i = 1; i < sides.size(); ++i) EXPECT_EQ(sides[i], -sides[i - 1]) << i;
  EXPECT_EQ(sides[0], 1) << "the first turn is to the left";
  // A left turn from East and then right turns from West both step North.
  EXPECT_GT(loop.vehicle.pose.position_m.y(), 500.0 + 5.0 * static_cast<double>(sides.size()))
      << "the zigzag advances along the contour";
  EXPECT_GE(b->maps().featureCount(), 10);
}

TEST(ReactiveBaseline, GivenRoundPitWhenClosedLoopThenATurnGoesTheWrongWayAndTheFeatureIsLost) {
  TrenchFinderConfig cfg = reactiveConfig();
  const RoundPit pit;
  test::ClosedLoop<RoundPit> loop(cfg, pit, Pose2{Point2(150.0, 500.0), 0.0}, 3);
  const ReactiveBaselineBehavior* b = loop.stack.reactive();
  ASSERT_NE(b, nullptr);
  double first_loss_s = -1.0;
  for (int i = 0; i < 60 * 60 * 10 && first_loss_s < 0.0; ++i) {
    const ArbiterResult r = loop.step();
    if (b->adaptiveStatus().features_lost > 0) first_loss_s = r.time.seconds();
  }
  ASSERT_GT(first_loss_s, 0.0) << "a curved contour must defeat the alternating turns";
  EXPECT_GE(b->adaptiveStatus().turns, 2u) << "it followed the pit before losing it";
  EXPECT_EQ(b->state(), ReactiveBaselineBehavior::State::kWander);
}

}  // namespace
}  // namespace trench_finder::core
