// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/baselines/sclc_baseline_behavior.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "support/board_loop.h"
#include "support/closed_loop.h"

namespace trench_finder::core {
namespace {

using S = SclcBaselineBehavior::State;

TrenchFinderConfig sclcConfig() {
  TrenchFinderConfig c;
  c.adaptive.kind = BehaviorKind::kSclc;
  c.mission.zone = Box2{0.0, 0.0, 600.0, 1000.0};
  c.mission.search_origin_m = Point2(150.0, 500.0);
  c.mission.vehicle_depth_m = 1.0;
  c.safety.mission_time_limit_s = 4.0 * 3600.0;
  return c;
}

TEST(SclcBaseline, GivenStartAwayFromTheOriginThenTransitsThereAndSpirals) {
  const TrenchFinderConfig cfg = sclcConfig();
  SclcBaselineBehavior b(cfg);
  test::BoardLoop loop(Pose2{Point2(100.0, 400.0), 0.0});
  EXPECT_FALSE(loop.step(b).has_value());
  loop.run(b, cfg.mission.delay_s + 0.5);
  EXPECT_EQ(b.state(), S::kTransit);
  EXPECT_TRUE(b.adaptiveStatus().has_target);
  EXPECT_EQ(b.adaptiveStatus().target_m, cfg.mission.search_origin_m);
  for (int i = 0; i < 3000 && b.state() == S::kTransit; ++i) (void)loop.step(b);
  ASSERT_EQ(b.state(), S::kSpiral);
  EXPECT_STREQ(b.adaptiveTransition().reason, "arrived at the search origin");
  EXPECT_LE((b.spiralCentre() - cfg.mission.search_origin_m).norm(), cfg.mission.arrival_radius_m);
  EXPECT_EQ(b.adaptiveStatus().searches, 1u);
}

TEST(SclcBaseline, GivenDetectionOutsideTheZoneDuringTransitThenIgnored) {
  const TrenchFinderConfig cfg = sclcConfig();
  SclcBaselineBehavior b(cfg);
  test::BoardLoop loop(Pose2{Point2(-100.0, 500.0), 0.0});  // West of the zone
  loop.run(b, cfg.mission.delay_s + 0.5);
  ASSERT_EQ(b.state(), S::kTransit);
  (void)loop.step(b, /*detection=*/true);
  EXPECT_EQ(b.state(), S::kTransit);
}

TEST(SclcBaseline, GivenFeatureFoundWhenNoDetectionForTheTimeoutThenSpiralsAgainWhereItIs) {
  const TrenchFinderConfig cfg = sclcConfig();
  SclcBaselineBehavior b(cfg);
  test::BoardLoop loop(Pose2{Point2(150.0, 500.0), 0.0});
  loop.run(b, cfg.mission.delay_s + 1.0);
  for (int i = 0; i < 1000 && b.state() != S::kSpiral; ++i) (void)loop.step(b);
  ASSERT_EQ(b.state(), S::kSpiral);
  loop.run(b, 30.0);
  (void)loop.step(b, /*detection=*/true);
  ASSERT_EQ(b.state(), S::kFollow);
  std::vector<std::string> reasons;
  double lost_after_s = 0.0;
  for (int i = 0; i < 2000 && b.adaptiveStatus().features_lost == 0; ++i) {
    (void)loop.step(b);
    lost_after_s += 0.1;
    if (b.adaptiveTransitioned()) reasons.push_back(b.adaptiveTransition().reason);
  }
  ASSERT_EQ(b.adaptiveStatus().features_lost, 1u);
  EXPECT_NEAR(lost_after_s, cfg.adaptive.sclc.lost_timeout_s, 0.15);
  ASSERT_FALSE(reasons.empty());
  EXPECT_EQ(reasons.front(), "feature passed");  // it followed and turned first
  EXPECT_EQ(reasons.back(), "feature lost");
  EXPECT_EQ(b.state(), S::kSpiral);
  EXPECT_LT((b.spiralCentre() - loop.vehicle.pose.position_m).norm(), 1.5)
      << "the new spiral is centred where the feature was lost";
  EXPECT_EQ(b.adaptiveStatus().searches, 2u);
}

TEST(SclcBaseline, GivenDetectionsKeepComingThenNeverLost) {
  const TrenchFinderConfig cfg = sclcConfig();
  SclcBaselineBehavior b(cfg);
  test::BoardLoop loop(Pose2{Point2(150.0, 500.0), 0.0});
  loop.run(b, cfg.mission.delay_s + 1.0);
  for (int i = 0; i < 6000; ++i) (void)loop.step(b, i % 300 == 0);  // one every 30 s
  EXPECT_EQ(b.adaptiveStatus().features_lost, 0u);
  EXPECT_TRUE(b.state() == S::kFollow || b.state() == S::kTurn);
  EXPECT_GE(b.adaptiveStatus().turns, 5u);
}

TEST(SclcBaseline, GivenStraightTrenchWhenClosedLoopOneHourThenFindsAndFollowsIt) {
  const TrenchFinderConfig cfg = sclcConfig();
  const test::StraightTrench trench;
  test::ClosedLoop<test::StraightTrench> loop(cfg, trench, Pose2{Point2(150.0, 500.0), 0.0}, 7);
  const SclcBaselineBehavior* b = loop.stack.sclc();
  ASSERT_NE(b, nullptr);
  int follow_ticks = 0;
  for (int i = 0; i < 3600 * 10; ++i) {
    (void)loop.step();
    if (b->state() == S::kFollow || b->state() == S::kTurn) ++follow_ticks;
  }
  EXPECT_GE(b->maps().featureCount(), 40);
  EXPECT_GT(follow_ticks, 3600 * 10 / 2) << "spent most of the hour on the feature";
}

}  // namespace
}  // namespace trench_finder::core
