// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Real-time discipline: after setup, a tick of the whole stack allocates
// nothing. This binary replaces the global operator new/delete with counting
// versions and runs long closed-loop missions through every state under
// several configurations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "support/closed_loop.h"
#include "support/counting_allocator.h"
#include "trench_finder/core/behavior_stack.h"
#include "trench_finder/core/drift_estimator.h"
#include "trench_finder/core/map_history.h"

namespace trench_finder::core {
namespace {

using test::ClosedLoop;
using test::StraightTrench;

TrenchFinderConfig baseConfig() {
  TrenchFinderConfig c;
  c.mission.zone = Box2{0.0, 0.0, 600.0, 1000.0};
  c.mission.search_origin_m = Point2(150.0, 500.0);
  c.mission.vehicle_depth_m = 1.0;
  c.safety.mission_time_limit_s = 3000.0;     // the timer fires inside the run
  c.planner.waypoint_timeout_s = 120.0;       // abandonment happens too
  c.planner.tracking = TrackingMode::kPaper;  // the paper's planner; predictive: its own test
  return c;
}

struct RunStats {
  long allocations = 0;
  int states_seen = 0;
};

RunStats runCounted(const TrenchFinderConfig& cfg, int ticks) {
  const StraightTrench trench;
  ClosedLoop<StraightTrench> loop(cfg, trench, Pose2{Point2(150.0, 500.0), 0.0}, 11);
  RankedCandidate ranked[16];
  bool seen[kTrenchFinderStateCount] = {};
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < ticks; ++i) {
    (void)loop.step();
    TrenchFinderBehavior& tf = loop.stack.trenchFinder();
    seen[static_cast<int>(tf.state())] = true;
    if (i % 50 == 0) (void)tf.rank(loop.vehicle.pose, ranked, 16);
  }
  g_counting = false;
  RunStats r;
  r.allocations = g_allocations;
  for (bool s : seen) r.states_seen += s ? 1 : 0;
  return r;
}

TEST(Realtime, GivenSetupDoneWhenTickingThroughStatesWithLookupThenNoAllocation) {
  const RunStats r = runCounted(baseConfig(), 36000);
  EXPECT_EQ(r.allocations, 0);
  // delay, transit, search, follow, waypoint (initialize lasts no full tick).
  EXPECT_GE(r.states_seen, 5);
}

TEST(Realtime, GivenCostRankingAndVehicleTableAndGradientThenNoAllocation) {
  TrenchFinderConfig c = baseConfig();
  c.planner.method = RankingMethod::kCost;
  EXPECT_EQ(runCounted(c, 20000).allocations, 0);
  c.planner.method = RankingMethod::kLookup;
  c.planner.lookup.frame = LookupFrame::kVehicle;
  EXPECT_EQ(runCounted(c, 20000).allocations, 0);
  c.detection.type = DetectionType::kGradient;
  c.detection.mode = FeatureMode::kRange;
  c.detection.range_min = 0.02;
  c.detection.range_max = 0.2;
  EXPECT_EQ(runCounted(c, 20000).allocations, 0);
}

TEST(Realtime, GivenEverySearchModeAndSurveyThenNoAllocation) {
  for (SearchMode m : {SearchMode::kSpiral, SearchMode::kLawnmower, SearchMode::kBox,
                       SearchMode::kWagonWheel, SearchMode::kReactive}) {
    TrenchFinderConfig c = baseConfig();
    c.search.mode = m;
    c.survey.pattern = SurveyPattern::kLawnmower;
    c.survey.interval_factor = 10.0;
    EXPECT_EQ(runCounted(c, 15000).allocations, 0) << static_cast<int>(m);
  }
}

TEST(Realtime, GivenSeekEndsFirstThenFeatureEndsAreTriedWithoutAllocation) {
  TrenchFinderConfig c = baseConfig();
  c.search.seek = SeekMode::kEndsFirst;
  // Table I's ~99 m spiral laps: the trench's ends are reached (and tried) within the run.
  c.search.feature_size_m = 0.0;
  const StraightTrench trench;
  ClosedLoop<StraightTrench> loop(c, trench, Pose2{Point2(150.0, 500.0), 0.0}, 11);
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 36000; ++i) (void)loop.step();
  g_counting = false;
  EXPECT_EQ(g_allocations, 0);
  EXPECT_GT(loop.stack.trenchFinder().status().feature_ends_tried, 0u)
      << "the run must reach the ends-first phase for this test to mean anything";
}

TEST(Realtime, GivenPredictiveTrackingThenTrackingAndHoleFillingWithoutAllocation) {
  TrenchFinderConfig c = baseConfig();
  c.planner.tracking = TrackingMode::kPredictive;
  const StraightTrench trench;
  ClosedLoop<StraightTrench> loop(c, trench, Pose2{Point2(150.0, 500.0), 0.0}, 11);
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 30000; ++i) (void)loop.step();
  g_counting = false;
  EXPECT_EQ(g_allocations, 0);
  const ContourTrackerCounters& k = loop.stack.trenchFinder().tracker().counters();
  EXPECT_GT(k.tracked_crossings, 20u) << "the run must track for this test to mean anything";
  EXPECT_GT(k.holes_found, 0u) << "... and record holes";
}

TEST(Realtime, CounterWorks) {
  g_allocations = 0;
  g_counting = true;
  int* p = new int(3);
  g_counting = false;
  delete p;
  EXPECT_EQ(g_allocations, 1) << "the counting operator new is not in use";
}

TEST(Realtime, GivenABufferWhenCheckpointingAndRestoringMidMissionThenNoAllocation) {
  TrenchFinderConfig c = baseConfig();
  c.planner.tracking = TrackingMode::kPredictive;
  const StraightTrench trench;
  ClosedLoop<StraightTrench> loop(c, trench, Pose2{Point2(150.0, 500.0), 0.0}, 11);
  for (int i = 0; i < 8000; ++i) (void)loop.step();
  std::vector<std::uint8_t> buffer(loop.stack.checkpointBytes());
  g_allocations = 0;
  g_counting = true;
  const std::size_t n = loop.stack.saveCheckpoint(7, buffer.data(), buffer.size());
  const CheckpointStatus s = loop.stack.restoreCheckpoint(7, buffer.data(), buffer.size());
  for (int i = 0; i < 2000; ++i) (void)loop.step();
  g_counting = false;
  EXPECT_EQ(n, buffer.size());
  EXPECT_EQ(s, CheckpointStatus::kOk);
  EXPECT_EQ(g_allocations, 0);
}

TEST(Realtime, GivenAMapHistoryWhenTheMapsAreRebuiltMidMissionThenNoAllocation) {
  // Drift estimation's rebuild (map_history.h): the maps and the candidates built again
  // under a drift rate, then the mission goes on.
  TrenchFinderConfig c = baseConfig();
  const StraightTrench trench;
  ClosedLoop<StraightTrench> loop(c, trench, Pose2{Point2(150.0, 500.0), 0.0}, 11);
  for (int i = 0; i < 8000; ++i) (void)loop.step();
  MapHistory history;
  history.init(64, 5.0);  // thinned within the test
  TrenchFinderBehavior& tf = loop.stack.trenchFinder();
  const int features_before = tf.maps().featureCount();
  ASSERT_GT(features_before, 0) << "the run must have mapped features for this to mean anything";
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 200; ++i) {
    history.addVisit(10.0 * i, Point2(150.0 + 2.0 * i, 500.0));
    if (i % 10 == 0) history.addDetection(10.0 * i, Point2(150.0 + 2.0 * i, 500.0));
  }
  tf.rebuildMaps(history, Point2(0.01, 0.0));
  for (int i = 0; i < 2000; ++i) (void)loop.step();
  g_counting = false;
  EXPECT_EQ(g_allocations, 0);
  EXPECT_GT(history.thinnings(), 0);
}

TEST(Realtime, GivenAnInitialisedDriftEstimatorWhenFedAndFittedThenNoAllocation) {
  DriftEstimator e;
  DriftConfig dc;
  dc.max_samples = 1024;  // the store fills and decimates within the run
  e.init(dc, Time());
  auto bottom = [](const Point2& p) {  // slopes every way: the fits run
    return 8.0 + 3.0 * std::sin(p.x() / 80.0) * std::cos(p.y() / 60.0) + 0.002 * p.x();
  };
  // 3 h of 1 m/s legs between waypoints in a 600 m square (dead reckoning), in a current.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> box(0.0, 600.0);
  Point2 dr(300.0, 300.0);
  Point2 truth = dr;
  Point2 goal(box(rng), box(rng));
  const Point2 current(0.011, 0.004);
  g_allocations = 0;
  g_counting = true;
  for (int k = 1; k <= 54000; ++k) {
    if ((goal - dr).norm() < 5.0) goal = Point2(box(rng), box(rng));
    const Point2 h = (goal - dr).normalized();
    dr += h * 0.2;
    truth += (h + current) * 0.2;
    const Time t = Time::fromNanoseconds(200'000'000LL * k);
    e.addSample(t, dr, bottom(truth));
    (void)e.update(t);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations, 0);
  EXPECT_GT(e.estimate().searches, 0u);
  EXPECT_GT(e.estimate().updates, 0u) << "the Gauss-Newton fits ran";
}

}  // namespace
}  // namespace trench_finder::core
