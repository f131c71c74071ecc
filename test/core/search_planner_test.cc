// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/search_planner.h"

#include <gtest/gtest.h>

#include "trench_finder/core/validate.h"

namespace trench_finder::core {
namespace {

TrenchFinderConfig searchConfig() {
  TrenchFinderConfig c;
  c.mission.zone = Box2{0.0, 0.0, 400.0, 300.0};
  c.mission.cell_size_m = 10.0;
  c.mission.search_origin_m = Point2(200.0, 150.0);
  c.search.mode = SearchMode::kSpiral;
  c.search.feature_size_m = 0.0;  // Table I's interval
  c.search.max_radius_m = 40.0;   // a short initial spiral
  c.planner.waypoint_timeout_s = 600.0;
  return c;
}

Blackboard at(double t_s, const Point2& p) {
  Blackboard b;
  b.now = Time::fromSeconds(t_s);
  b.pose = Pose2{p, 0.0};
  b.navigation_valid = true;
  b.altitude_valid = true;
  b.filtered_altitude_m = 5.0;
  return b;
}

class SearchPlannerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const ConfigError& e : validate(cfg)) ADD_FAILURE() << e.key << ": " << e.message;
    maps.init(grid);
  }
  /// Drives the vehicle onto each goal (a perfect follower) until the phase leaves `phase`
  /// or `max_ticks` pass; returns the last goal.
  PatternGoal runWhile(SearchPlanner& sp, SearchPhase phase, int max_ticks = 20000) {
    PatternGoal g;
    for (int i = 0; i < max_ticks && sp.status().phase == phase; ++i) {
      t_s += 1.0;
      bool onset = false;
      g = sp.update(at(t_s, pos), maps, &onset);
      if (g.kind == PatternGoal::Kind::kPoint) pos = g.point_m;
    }
    return g;
  }

  TrenchFinderConfig cfg = searchConfig();
  GridGeometry grid{cfg.mission.zone, cfg.mission.cell_size_m};
  FeatureMaps maps;
  Point2 pos{200.0, 150.0};
  double t_s = 0.0;
};

TEST_F(SearchPlannerTest, GivenEnteredThenInitialPatternFromTheVehicle) {
  SearchPlanner sp(cfg, grid, nullptr);
  EXPECT_EQ(sp.status().phase, SearchPhase::kNone);
  sp.enter(at(0.0, pos), maps, false);
  EXPECT_EQ(sp.status().phase, SearchPhase::kInitialPattern);
  bool onset = false;
  const PatternGoal g = sp.update(at(1.0, pos), maps, &onset);
  ASSERT_EQ(g.kind, PatternGoal::Kind::kPoint);
  EXPECT_LT((g.point_m - pos).norm(), cfg.search.max_radius_m + cfg.search.lookahead_m);
}

TEST_F(SearchPlannerTest, GivenInitialPatternDoneThenItsDiscSearchedAndTheLargestRegionNext) {
  SearchPlanner sp(cfg, grid, nullptr);
  sp.enter(at(0.0, pos), maps, false);
  (void)runWhile(sp, SearchPhase::kInitialPattern);
  EXPECT_EQ(sp.status().phase, SearchPhase::kToRegion);
  EXPECT_EQ(sp.status().regions_searched, 1u);
  // The way to the region: a point goal away from the searched disc round the start.
  bool onset = false;
  const PatternGoal g = sp.update(at(t_s + 1.0, pos), maps, &onset);
  ASSERT_EQ(g.kind, PatternGoal::Kind::kPoint);
  EXPECT_GT((g.point_m - Point2(200.0, 150.0)).norm(), cfg.search.max_radius_m);
}

TEST_F(SearchPlannerTest, GivenShallowOnsetOnTheWayThenRegionGivenUpAndTheOnsetTaken) {
  SearchPlanner sp(cfg, grid, nullptr);
  sp.enter(at(0.0, pos), maps, false);
  (void)runWhile(sp, SearchPhase::kInitialPattern);
  ASSERT_EQ(sp.status().phase, SearchPhase::kToRegion);
  bool onset = true;
  (void)sp.update(at(t_s + 1.0, pos), maps, &onset);
  EXPECT_FALSE(onset);
  EXPECT_EQ(sp.status().regions_abandoned, 1u);
}

TEST_F(SearchPlannerTest, GivenTheWayNotMadeInTimeThenRegionGivenUp) {
  SearchPlanner sp(cfg, grid, nullptr);
  sp.enter(at(0.0, pos), maps, false);
  (void)runWhile(sp, SearchPhase::kInitialPattern);
  ASSERT_EQ(sp.status().phase, SearchPhase::kToRegion);
  bool onset = false;
  // Twice the straight-line time plus the timeout is at most 2 * 500 m / 1 m/s + 600 s.
  (void)sp.update(at(t_s + 1700.0, pos), maps, &onset);
  EXPECT_EQ(sp.status().regions_abandoned, 1u);
}

TEST_F(SearchPlannerTest, GivenBackFromTheZoneEdgeThenTheSearchUnderWayGoesOn) {
  SearchPlanner sp(cfg, grid, nullptr);
  sp.enter(at(0.0, pos), maps, false);
  (void)runWhile(sp, SearchPhase::kInitialPattern);
  ASSERT_EQ(sp.status().phase, SearchPhase::kToRegion);
  sp.enter(at(t_s, pos), maps, true);
  EXPECT_EQ(sp.status().phase, SearchPhase::kToRegion);
  EXPECT_EQ(sp.status().regions_searched, 1u);
  sp.enter(at(t_s, pos), maps, false);  // a new search: the next region is sought afresh
  EXPECT_EQ(sp.status().phase, SearchPhase::kToRegion);
}

TEST_F(SearchPlannerTest, GivenEveryRegionSearchedThenZoneExhaustedAndNoGoal) {
  SearchPlanner sp(cfg, grid, nullptr);
  sp.markCovered(Point2(200.0, 150.0), 1000.0);  // shallow water everywhere, say
  sp.enter(at(0.0, pos), maps, false);
  (void)runWhile(sp, SearchPhase::kInitialPattern);
  EXPECT_EQ(sp.status().phase, SearchPhase::kExhausted);
  EXPECT_TRUE(sp.status().zone_exhausted);
  bool onset = false;
  EXPECT_EQ(sp.update(at(t_s + 1.0, pos), maps, &onset).kind, PatternGoal::Kind::kDone);
}

TEST_F(SearchPlannerTest, GivenEndsFirstAndAnOpenFeatureEndThenTheEndBeforeTheRegions) {
  cfg.search.seek = SeekMode::kEndsFirst;
  for (const ConfigError& e : validate(cfg)) ADD_FAILURE() << e.key << ": " << e.message;
  // A line of feature cells along row 15 from column 5 to 14: two open ends.
  for (int col = 5; col < 15; ++col) {
    ASSERT_TRUE(maps.markVisited(Cell{col, 15}));
    ASSERT_TRUE(maps.markFeature(Cell{col, 15}));
  }
  SearchPlanner sp(cfg, grid, nullptr);
  sp.enter(at(0.0, pos), maps, false);
  (void)runWhile(sp, SearchPhase::kInitialPattern);
  EXPECT_EQ(sp.status().phase, SearchPhase::kToFeatureEnd);
  EXPECT_EQ(sp.status().feature_ends_tried, 1u);
  (void)runWhile(sp, SearchPhase::kToFeatureEnd);
  EXPECT_EQ(sp.status().phase, SearchPhase::kFeatureEndPattern);
}

TEST_F(SearchPlannerTest, GivenSurveyThenLanesTheFactorTimesTheSearchIntervalApart) {
  cfg.survey.pattern = SurveyPattern::kLawnmower;
  cfg.survey.interval_factor = 10.0;
  for (const ConfigError& e : validate(cfg)) ADD_FAILURE() << e.key << ": " << e.message;
  SearchPlanner sp(cfg, grid, nullptr);
  sp.startSurvey(at(0.0, Point2(5.0, 5.0)));
  bool onset = false;
  int ticks = 0;
  Point2 p(5.0, 5.0);
  PatternGoal g = sp.updateSurvey(at(1.0, p), &onset);
  double path_m = 0.0;
  while (g.kind == PatternGoal::Kind::kPoint && ticks < 100000) {
    path_m += (g.point_m - p).norm();
    p = g.point_m;
    g = sp.updateSurvey(at(2.0 + ticks, p), &onset);
    ++ticks;
  }
  EXPECT_EQ(g.kind, PatternGoal::Kind::kDone);
  // Lanes 10 * 15.75 m apart over a 400 m x 300 m zone: 2 or 3 lanes (~1,100-1,500 m of
  // path), not the 19 lanes (~7,900 m) of the search's own interval.
  EXPECT_GT(path_m, 700.0) << path_m;
  EXPECT_LT(path_m, 2000.0) << path_m;
  EXPECT_EQ(sp.status().phase, SearchPhase::kNone);  // the search state was never entered
}

}  // namespace
}  // namespace trench_finder::core
