// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The whole stack, closed loop against a small kinematic vehicle over an
// analytic trench (test/support): the behavior must find the 7 m contour by
// searching, then map it, with few false feature cells, inside the zone.
#include "trench_finder/core/behavior_stack.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "support/closed_loop.h"

namespace trench_finder::core {
namespace {

using test::ClosedLoop;
using test::StraightTrench;

TrenchFinderConfig trenchConfig() {
  TrenchFinderConfig c;
  c.mission.zone = Box2{0.0, 0.0, 600.0, 1000.0};
  c.mission.search_origin_m = Point2(150.0, 500.0);
  c.mission.vehicle_depth_m = 1.0;
  c.safety.mission_time_limit_s = 4.0 * 3600.0;
  return c;
}

struct Score {
  int contour_cells = 0;   // cells the true contour passes through
  int contour_mapped = 0;  // of those, feature cells (or with a feature cell next to them)
  int feature_cells = 0;
  int feature_near = 0;  // feature cells within one cell of a true contour cell
};

// Contour cells: the columns containing x = axis +/- offset, every row.
Score score(const TrenchFinderBehavior& tf, const StraightTrench& trench) {
  const GridGeometry& g = tf.geometry();
  const FeatureMaps& m = tf.maps();
  const double off = trench.contourOffset();
  const int cols[2] = {static_cast<int>((trench.axis_x_m - off) / g.cellSize_m()),
                       static_cast<int>((trench.axis_x_m + off) / g.cellSize_m())};
  Score s;
  for (int row = 0; row < g.rows(); ++row) {
    for (int col : cols) {
      ++s.contour_cells;
      if (m.feature(Cell{col, row})) ++s.contour_mapped;
    }
  }
  for (int row = 0; row < g.rows(); ++row) {
    for (int col = 0; col < g.cols(); ++col) {
      if (!m.feature(Cell{col, row})) continue;
      ++s.feature_cells;
      if (std::abs(col - cols[0]) <= 1 || std::abs(col - cols[1]) <= 1) ++s.feature_near;
    }
  }
  return s;
}

TEST(BehaviorStack, GivenPrioritiesThenSafetyOutranksTheAdaptiveBehavior) {
  BehaviorStack stack(trenchConfig());
  const Arbiter& a = stack.arbiter();
  ASSERT_EQ(a.size(), 4);
  EXPECT_STREQ(a.behavior(0).name(), "trench_finder");
  EXPECT_EQ(a.priority(0), kPriorityTrenchFinder);
  EXPECT_LT(kPriorityTrenchFinder, kPriorityOperatingRegion);
  EXPECT_LT(kPriorityOperatingRegion, kPriorityMinAltitude);
  EXPECT_LT(kPriorityMinAltitude, kPriorityMissionTimer);
}

TEST(BehaviorStack, GivenEachBehaviorKindThenItAloneHoldsTheAdaptiveSlot) {
  struct Case {
    BehaviorKind kind;
    const char* name;
  };
  for (const Case& c : {Case{BehaviorKind::kTrenchFinder, "trench_finder"},
                        Case{BehaviorKind::kReactive, "reactive_baseline"},
                        Case{BehaviorKind::kSclc, "sclc_baseline"},
                        Case{BehaviorKind::kLawnmower, "lawnmower_survey"}}) {
    TrenchFinderConfig cfg = trenchConfig();
    cfg.adaptive.kind = c.kind;
    BehaviorStack stack(cfg);
    EXPECT_EQ(stack.kind(), c.kind);
    ASSERT_EQ(stack.arbiter().size(), 4);
    EXPECT_STREQ(stack.arbiter().behavior(0).name(), c.name);
    EXPECT_EQ(stack.arbiter().priority(0), kPriorityTrenchFinder);
    EXPECT_STREQ(stack.adaptive().name(), c.name);
    EXPECT_EQ(stack.reactive() != nullptr, c.kind == BehaviorKind::kReactive);
    EXPECT_EQ(stack.sclc() != nullptr, c.kind == BehaviorKind::kSclc);
    EXPECT_EQ(stack.lawnmower() != nullptr, c.kind == BehaviorKind::kLawnmower);
  }
}

TEST(BehaviorStack, GivenTrenchFinderKindThenAdaptiveViewMirrorsTheBehavior) {
  const TrenchFinderConfig cfg = trenchConfig();
  const StraightTrench trench;
  ClosedLoop<StraightTrench> loop(cfg, trench, Pose2{Point2(150.0, 500.0), 0.0}, 7);
  bool saw_transition = false;
  for (int i = 0; i < 3000; ++i) {
    (void)loop.step();
    const TrenchFinderBehavior& tf = loop.stack.trenchFinder();
    const AdaptiveBehavior& a = loop.stack.adaptive();
    ASSERT_STREQ(a.adaptiveStatus().state, toString(tf.state()));
    ASSERT_EQ(&a.adaptiveMaps(), &tf.maps());
    ASSERT_EQ(a.adaptiveTransitioned(), tf.transitioned());
    if (tf.transitioned()) {
      saw_transition = true;
      EXPECT_STREQ(a.adaptiveTransition().to, toString(tf.lastTransition().to));
      EXPECT_STREQ(a.adaptiveTransition().reason, tf.lastTransition().reason);
    }
  }
  EXPECT_TRUE(saw_transition);
}

TEST(BehaviorStack, GivenBaselineKindThenTrenchFinderIsNeverTicked) {
  TrenchFinderConfig cfg = trenchConfig();
  cfg.adaptive.kind = BehaviorKind::kSclc;
  const StraightTrench trench;
  ClosedLoop<StraightTrench> loop(cfg, trench, Pose2{Point2(150.0, 500.0), 0.0}, 7);
  for (int i = 0; i < 600; ++i) (void)loop.step();
  EXPECT_EQ(loop.stack.trenchFinder().state(), TrenchFinderState::kInitialize);
  EXPECT_EQ(loop.stack.trenchFinder().maps().visitedCount(), 0);
  EXPECT_GT(loop.stack.adaptive().adaptiveMaps().visitedCount(), 0);
}

// Each baseline, closed loop over the analytic trench for 2 h: it finds the
// 7 m contour and its feature cells lie on it.
TEST(BehaviorStack, GivenEachBaselineWhenClosedLoopTwoHoursThenContourDetectedPrecisely) {
  for (BehaviorKind kind :
       {BehaviorKind::kReactive, BehaviorKind::kSclc, BehaviorKind::kLawnmower}) {
    TrenchFinderConfig cfg = trenchConfig();
    cfg.adaptive.kind = kind;
    const StraightTrench trench;
    ClosedLoop<StraightTrench> loop(cfg, trench, Pose2{Point2(150.0, 500.0), 0.0}, 7);
    const int ticks = static_cast<int>(2.0 * 3600.0 * cfg.arbiter.tick_rate_hz);
    const Box2 hard_box = cfg.mission.zone.inflated(cfg.safety.region_margin_m);
    int outside_box_ticks = 0;
    for (int i = 0; i < ticks; ++i) {
      (void)loop.step();
      if (!hard_box.contains(loop.vehicle.pose.position_m)) ++outside_box_ticks;
    }
    const FeatureMaps& m = loop.stack.adaptive().adaptiveMaps();
    const GridGeometry& g = m.geometry();
    const double off = trench.contourOffset();
    const int cols[2] = {static_cast<int>((trench.axis_x_m - off) / g.cellSize_m()),
                         static_cast<int>((trench.axis_x_m + off) / g.cellSize_m())};
    int features = 0;
    int near = 0;
    for (int row = 0; row < g.rows(); ++row) {
      for (int col = 0; col < g.cols(); ++col) {
        if (!m.feature(Cell{col, row})) continue;
        ++features;
        if (std::abs(col - cols[0]) <= 1 || std::abs(col - cols[1]) <= 1) ++near;
      }
    }
    const char* name = loop.stack.adaptive().name();
    std::printf(
        "%s closed loop 2 h: feature cells %d, near the contour %d, lost %llu\n", name, features,
        near,
        static_cast<unsigned long long>(loop.stack.adaptive().adaptiveStatus().features_lost));
    EXPECT_GE(features, 10) << name;
    EXPECT_GE(static_cast<double>(near) / std::max(features, 1), 0.95) << name;
    EXPECT_LT(outside_box_ticks, ticks / 20) << name;
  }
}

TEST(BehaviorStack, GivenTimeGoingBackwardsThenTickRejectedAndSamplesKept) {
  BehaviorStack stack(trenchConfig());
  (void)stack.tick(Time::fromSeconds(1.0));
  const ArbiterResult r = stack.tick(Time::fromSeconds(0.5));
  EXPECT_TRUE(r.rejected);
  EXPECT_EQ(stack.arbiter().rejectedTicks(), 1u);
}

TEST(BehaviorStack, GivenStraightTrenchWhenClosedLoopTwoHoursThenContourFoundAndTracked) {
  const TrenchFinderConfig cfg = trenchConfig();
  const StraightTrench trench;  // contour lines at x = 229.4 m and 370.6 m
  ClosedLoop<StraightTrench> loop(cfg, trench, Pose2{Point2(150.0, 500.0), 0.0}, /*seed=*/7);
  const int ticks = static_cast<int>(2.0 * 3600.0 * cfg.arbiter.tick_rate_hz);
  double first_detection_s = -1.0;
  int outside_box_ticks = 0;
  const Box2 hard_box = cfg.mission.zone.inflated(cfg.safety.region_margin_m);
  for (int i = 0; i < ticks; ++i) {
    const ArbiterResult r = loop.step();
    if (first_detection_s < 0.0 && loop.stack.trenchFinder().maps().featureCount() > 0) {
      first_detection_s = r.time.seconds();
    }
    if (!hard_box.contains(loop.vehicle.pose.position_m)) ++outside_box_ticks;
  }
  const Score s = score(loop.stack.trenchFinder(), trench);
  const double coverage = static_cast<double>(s.contour_mapped) / s.contour_cells;
  const double precision = static_cast<double>(s.feature_near) / s.feature_cells;
  RecordProperty("coverage", std::to_string(coverage));
  RecordProperty("precision", std::to_string(precision));
  std::printf(
      "closed loop 2 h: first detection %.0f s, contour cells %d, mapped %d (%.2f), "
      "feature cells %d, precision %.3f, transitions %llu\n",
      first_detection_s, s.contour_cells, s.contour_mapped, coverage, s.feature_cells, precision,
      static_cast<unsigned long long>(loop.stack.trenchFinder().status().transitions));
  ASSERT_GT(first_detection_s, 0.0) << "the search never found the contour";
  EXPECT_LT(first_detection_s, 900.0) << "the contour is 80 m from the start";
  EXPECT_GE(precision, 0.95);
  EXPECT_GE(coverage, 0.30);
  EXPECT_EQ(outside_box_ticks, 0);
}

// The vehicle held at `vehicle_depth_m` over a flat bottom at `bottom_depth_m`, ticked at 10 Hz.
struct FlatBottomFeed {
  BehaviorStack* stack;
  double bottom_depth_m;
  double vehicle_depth_m;
  int tick = 0;
  ArbiterResult step() {
    ++tick;
    const Time now = Time::fromSeconds(0.1 * tick);
    NavigationSample nav;
    nav.stamp = now;
    nav.pose = Pose2{Point2(150.0, 500.0), 0.0};
    nav.vehicle_depth_m = vehicle_depth_m;
    nav.speed_mps = 1.0;
    (void)stack->addNavigation(nav);
    AltimeterSample alt;
    alt.stamp = now;
    alt.altitude_m = bottom_depth_m - vehicle_depth_m;
    (void)stack->addAltimeter(alt);
    return stack->tick(now);
  }
};

TEST(BehaviorStack, GivenShallowBottomThenTheWinnersDepthIsLimitedAndTheReflexStaysOff) {
  TrenchFinderConfig cfg = trenchConfig();
  cfg.mission.vehicle_depth_m = 2.0;  // over 2.6 m: 0.6 m of altitude, 2.1 m at 0.5 m depth
  BehaviorStack stack(cfg);
  FlatBottomFeed feed{&stack, 2.6, 2.0};
  ArbiterResult r;
  for (int i = 0; i < 300; ++i) r = feed.step();  // past the 10 s delay state
  ASSERT_TRUE(r.has_command);
  EXPECT_FALSE(stack.minAltitude().engaged());
  EXPECT_EQ(stack.minAltitude().triggerCount(), 0u);
  EXPECT_STREQ(r.winner_name, "trench_finder");
  const double target = 2.6 - cfg.safety.min_altitude_m - kDepthEnvelopeMarginM;
  EXPECT_NEAR(r.command.depth_m, target, 1e-9);
  EXPECT_EQ(stack.depthEnvelope().depthLimit_m(), r.command.depth_m);
  EXPECT_TRUE(stack.depthEnvelope().limiting());
  EXPECT_EQ(stack.depthEnvelope().limitedTicks(), 299u) << "every tick after the first";
  // A rejected tick repeats the limited command.
  const ArbiterResult repeated = stack.tick(Time::fromSeconds(0.1 * feed.tick));
  EXPECT_TRUE(repeated.rejected);
  EXPECT_EQ(repeated.command.depth_m, r.command.depth_m);
}

TEST(BehaviorStack, GivenShallowBottomWhenEnvelopeOffThenTheReflexTurnsAwayAtTheOperatingDepth) {
  TrenchFinderConfig cfg = trenchConfig();
  cfg.mission.vehicle_depth_m = 2.0;
  cfg.safety.depth_envelope = false;
  BehaviorStack stack(cfg);
  FlatBottomFeed feed{&stack, 2.6, 2.0};
  ArbiterResult r;
  for (int i = 0; i < 300; ++i) r = feed.step();  // past the 10 s delay state
  ASSERT_TRUE(r.has_command);
  EXPECT_TRUE(stack.minAltitude().engaged());
  EXPECT_STREQ(r.winner_name, "min_altitude");
  EXPECT_EQ(r.command.depth_m, 2.0);
  EXPECT_EQ(stack.depthEnvelope().limitedTicks(), 0u);
}

TEST(BehaviorStack, GivenABottomTooShallowEvenAtTheMinimumDepthThenTheReflexWinsThere) {
  TrenchFinderConfig cfg = trenchConfig();
  cfg.mission.vehicle_depth_m = 2.0;
  BehaviorStack stack(cfg);
  FlatBottomFeed feed{&stack, 1.4, 0.5};  // 0.9 m of altitude at the 0.5 m minimum depth
  ArbiterResult r;
  for (int i = 0; i < 300; ++i) r = feed.step();  // past the 10 s delay state
  EXPECT_TRUE(stack.minAltitude().engaged());
  EXPECT_STREQ(r.winner_name, "min_altitude");
  EXPECT_EQ(r.command.depth_m, cfg.safety.min_vehicle_depth_m) << "the reflex's depth, limited";
}

TEST(BehaviorStack, GivenTheReflexEngagedThenTheNextBlackboardSaysSoAndTheShallowLayerLearnsIt) {
  TrenchFinderConfig cfg = trenchConfig();
  cfg.mission.vehicle_depth_m = 2.0;
  BehaviorStack stack(cfg);
  FlatBottomFeed feed{&stack, 1.4, 0.5};  // too shallow even at the minimum depth
  for (int i = 0; i < 300; ++i) (void)feed.step();
  ASSERT_TRUE(stack.minAltitude().engaged());
  EXPECT_TRUE(stack.blackboard().min_altitude_engaged);
  EXPECT_GT(stack.trenchFinder().status().shallow_cells, 0);
  EXPECT_GT(stack.trenchFinder().shallowMap().count(), 0);
  EXPECT_TRUE(stack.trenchFinder().shallowMap().shallow(stack.blackboard().pose.position_m));
  // Off: nothing is learned.
  cfg.safety.learned_shallow = false;
  BehaviorStack paper(cfg);
  FlatBottomFeed paper_feed{&paper, 1.4, 0.5};
  for (int i = 0; i < 300; ++i) (void)paper_feed.step();
  EXPECT_EQ(paper.trenchFinder().shallowMap().count(), 0);
}

TEST(BehaviorStack, GivenDeepWaterThenEnvelopeOnAndOffGiveIdenticalCommands) {
  TrenchFinderConfig on = trenchConfig();  // 1 m deep over >= 3 m: the envelope never acts
  TrenchFinderConfig off = on;
  off.safety.depth_envelope = false;
  const StraightTrench trench;
  ClosedLoop<StraightTrench> a(on, trench, Pose2{Point2(150.0, 500.0), 0.0}, 5);
  ClosedLoop<StraightTrench> b(off, trench, Pose2{Point2(150.0, 500.0), 0.0}, 5);
  for (int i = 0; i < 20000; ++i) {
    const ArbiterResult ra = a.step();
    const ArbiterResult rb = b.step();
    ASSERT_EQ(ra.winner, rb.winner) << i;
    ASSERT_EQ(ra.command.heading_rad, rb.command.heading_rad) << i;
    ASSERT_EQ(ra.command.speed_mps, rb.command.speed_mps) << i;
    ASSERT_EQ(ra.command.depth_m, rb.command.depth_m) << i;
  }
  EXPECT_EQ(a.stack.depthEnvelope().limitedTicks(), 0u);
  EXPECT_GT(a.stack.trenchFinder().maps().featureCount(), 0);
}

TEST(BehaviorStack, GivenSameSeedThenIdenticalRunAndDifferentSeedDiffers) {
  const TrenchFinderConfig cfg = trenchConfig();
  const StraightTrench trench;
  auto run = [&](std::uint64_t seed) {
    ClosedLoop<StraightTrench> loop(cfg, trench, Pose2{Point2(150.0, 500.0), 0.0}, seed);
    for (int i = 0; i < 6000; ++i) (void)loop.step();
    return loop.vehicle.pose.position_m;
  };
  const Point2 a = run(3);
  const Point2 b = run(3);
  EXPECT_EQ(a.x(), b.x());
  EXPECT_EQ(a.y(), b.y());
  const Point2 c = run(4);
  EXPECT_FALSE(a.x() == c.x() && a.y() == c.y()) << "the noise seed has no effect";
}

}  // namespace
}  // namespace trench_finder::core
