// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The trench_finder state machine, edge by edge (the rule numbers are those
// of the precedence table in trench_finder_behavior.h), driven by scripted
// blackboards.
#include "trench_finder/core/trench_finder_behavior.h"

#include <gtest/gtest.h>

#include <initializer_list>
#include <memory>

namespace trench_finder::core {
namespace {

using S = TrenchFinderState;

TrenchFinderConfig testConfig() {
  TrenchFinderConfig c;
  c.mission.zone = Box2{0.0, 0.0, 400.0, 300.0};
  c.mission.cell_size_m = 10.0;
  c.mission.has_search_origin = true;
  c.mission.search_origin_m = Point2(100.0, 100.0);
  c.mission.delay_s = 1.0;
  c.mission.follow_pass_distance_m = 10.0;
  c.planner.waypoint_timeout_s = 600.0;
  c.planner.tracking = TrackingMode::kPaper;  // the rules as the paper's planner runs them
  return c;
}

class TrenchFinderTest : public ::testing::Test {
 protected:
  void make() { tf = std::make_unique<TrenchFinderBehavior>(cfg); }

  /// One tick at time t (advancing by 0.1 s), pose (x, y, heading), with
  /// optional sensed points and detections.
  std::optional<Command> step(double x, double y, double heading = 0.0,
                              std::initializer_list<Point2> sensed = {},
                              std::initializer_list<Point2> detections = {},
                              bool nav_valid = true) {
    t += 0.1;
    Blackboard b;
    b.now = Time::fromSeconds(t);
    b.navigation_valid = nav_valid;
    b.pose.position_m = Point2(x, y);
    b.pose.heading_rad = heading;
    b.altitude_valid = altitude_valid;
    b.filtered_altitude_m = altitude_m;
    for (const Point2& p : sensed) {
      b.sensed[static_cast<std::size_t>(b.sensed_count)].position_m = p;
      ++b.sensed_count;
    }
    for (const Point2& p : detections) {
      b.detections[static_cast<std::size_t>(b.detection_count)].position_m = p;
      ++b.detection_count;
    }
    return tf->tick(b);
  }

  /// initialize -> delay -> transit -> search at the search origin.
  void toSearch() {
    make();
    step(100.0, 100.0);
    ASSERT_EQ(tf->state(), S::kDelay);
    t += cfg.mission.delay_s;
    step(100.0, 100.0);
    ASSERT_EQ(tf->state(), S::kTransit);
    step(100.0, 100.0);
    ASSERT_EQ(tf->state(), S::kSearch);
  }

  /// ... -> follow (detection at (200, 150)) -> waypoint.
  void toWaypoint() {
    toSearch();
    step(200.0, 150.0, 0.0, {}, {Point2(200.0, 150.0)});
    ASSERT_EQ(tf->state(), S::kFollow);
    step(211.0, 150.0, 0.0);
    ASSERT_EQ(tf->state(), S::kWaypoint);
  }

  /// ... -> search; a chain of feature cells along row 15, columns 10..15 (centres x 105..155
  /// m, y 155 m); every candidate visited: C is empty and the seek-new-features rule runs.
  void chainThenEmptyCandidates() {
    toSearch();
    for (int col = 10; col <= 15; ++col) {
      const Point2 p(5.0 + 10.0 * col, 155.0);
      step(p.x(), p.y(), 0.0, {p}, {p});
    }
    for (int i = 0; i < 400 && !tf->candidates().empty(); ++i) {
      const Point2 c =
          tf->geometry().cellCentre(tf->geometry().cellOf(tf->candidates().indexAt(0)));
      step(c.x(), c.y(), 0.0, {c});
    }
    ASSERT_TRUE(tf->candidates().empty());
    if (tf->state() != S::kSearch) step(130.0, 130.0);
    ASSERT_EQ(tf->state(), S::kSearch);
  }

  TrenchFinderConfig cfg = testConfig();
  std::unique_ptr<TrenchFinderBehavior> tf;
  double t = 0.0;
  bool altitude_valid = false;  // the filtered altitude every step() publishes
  double altitude_m = 5.0;
};

TEST_F(TrenchFinderTest, Rule1GivenFirstTickThenDelayAndNoCommand) {
  make();
  EXPECT_EQ(tf->state(), S::kInitialize);
  EXPECT_FALSE(step(100.0, 100.0).has_value());
  EXPECT_EQ(tf->state(), S::kDelay);
  EXPECT_TRUE(tf->transitioned());
  EXPECT_EQ(tf->lastTransition().from, S::kInitialize);
}

TEST_F(TrenchFinderTest, Rule2GivenDelayThenTransitOnlyAfterDelayWithNavigation) {
  make();
  step(100.0, 100.0);
  EXPECT_FALSE(step(100.0, 100.0).has_value());
  EXPECT_EQ(tf->state(), S::kDelay) << "delay not over";
  t += 2.0;
  step(100.0, 100.0, 0.0, {}, {}, /*nav_valid=*/false);
  EXPECT_EQ(tf->state(), S::kDelay) << "no navigation yet";
  step(50.0, 50.0);
  EXPECT_EQ(tf->state(), S::kTransit);
}

TEST_F(TrenchFinderTest, Rule7GivenTransitThenSteersToOriginAndSearchesOnArrival) {
  make();
  step(20.0, 100.0);
  t += 2.0;
  step(20.0, 100.0);
  ASSERT_EQ(tf->state(), S::kTransit);
  const auto cmd = step(20.0, 100.0);
  ASSERT_TRUE(cmd.has_value());
  EXPECT_NEAR(cmd->heading_rad, 0.0, 1e-9) << "origin (100, 100) is due East";
  EXPECT_DOUBLE_EQ(cmd->speed_mps, cfg.mission.cruise_speed_mps);
  EXPECT_DOUBLE_EQ(cmd->depth_m, cfg.mission.vehicle_depth_m);
  step(97.0, 100.0);
  EXPECT_EQ(tf->state(), S::kSearch);
  EXPECT_EQ(tf->status().search_phase, SearchPhase::kInitialPattern);
}

TEST_F(TrenchFinderTest, Rule7GivenSurveyConfiguredThenTransitEndsInSurvey) {
  cfg.survey.pattern = SurveyPattern::kSpiral;
  cfg.survey.interval_factor = 10.0;
  make();
  step(100.0, 100.0);
  t += 2.0;
  step(100.0, 100.0);
  step(100.0, 100.0);
  EXPECT_EQ(tf->state(), S::kSurvey);
}

TEST_F(TrenchFinderTest, Rule7GivenUnreachableOriginThenTransitTimesOutToSearch) {
  cfg.planner.waypoint_timeout_s = 10.0;
  make();
  step(20.0, 100.0);
  t += 2.0;
  step(20.0, 100.0);
  ASSERT_EQ(tf->state(), S::kTransit);
  t += 2.0 * 80.0 + 10.0;  // 2 x distance / speed + timeout
  step(20.0, 100.0);
  EXPECT_EQ(tf->state(), S::kSearch);
  EXPECT_STREQ(tf->lastTransition().reason, "transit timed out");
}

TEST_F(TrenchFinderTest, Rule5GivenTransitInsideZoneWhenNewFeatureThenFollow) {
  make();
  step(20.0, 100.0);
  t += 2.0;
  step(20.0, 100.0);
  step(50.0, 100.0, 0.0, {}, {Point2(50.0, 100.0)});
  EXPECT_EQ(tf->state(), S::kFollow);
  EXPECT_EQ(tf->maps().featureCount(), 1);
}

TEST_F(TrenchFinderTest, Rule5GivenTransitOutsideZoneThenDetectionsAreNotMappedAndTransitGoesOn) {
  make();
  step(-50.0, 100.0);
  t += 2.0;
  step(-50.0, 100.0);
  step(-40.0, 100.0, 0.0, {Point2(-40.0, 100.0)}, {Point2(-40.0, 100.0)});
  EXPECT_EQ(tf->state(), S::kTransit);
  EXPECT_EQ(tf->maps().featureCount(), 0);
  EXPECT_EQ(tf->maps().visitedCount(), 0);
}

TEST_F(TrenchFinderTest, Rule5GivenSearchWhenNewFeatureThenFollowHoldsHeadingAndCandidatesAppear) {
  toSearch();
  step(200.0, 150.0, 0.7, {}, {Point2(200.0, 150.0)});
  EXPECT_EQ(tf->state(), S::kFollow);
  EXPECT_EQ(tf->candidates().size(), 24) << "5 x 5 around an interior feature cell";
  const auto cmd = step(203.0, 152.0, 0.9);
  ASSERT_TRUE(cmd.has_value());
  EXPECT_NEAR(cmd->heading_rad, 0.7, 1e-12) << "follow holds the course of the detection";
}

TEST_F(TrenchFinderTest, Rule9IsPreemptedByRule5GivenSearchWhenNewFeatureThenFollowNotWaypoint) {
  toSearch();
  step(200.0, 150.0, 0.0, {}, {Point2(200.0, 150.0)});
  EXPECT_EQ(tf->state(), S::kFollow);
  EXPECT_FALSE(tf->candidates().empty());
}

TEST_F(TrenchFinderTest, Rule5GivenKnownFeatureCellThenNoFollow) {
  toWaypoint();
  const Point2 known(201.0, 151.0);  // same cell as the first detection
  step(201.0, 151.0, 0.0, {}, {known});
  EXPECT_EQ(tf->state(), S::kWaypoint);
}

TEST_F(TrenchFinderTest, Rule6GivenFollowThenWaypointOnlyAfterPassDistance) {
  toSearch();
  step(200.0, 150.0, 0.0, {}, {Point2(200.0, 150.0)});
  step(205.0, 150.0);
  EXPECT_EQ(tf->state(), S::kFollow) << "5 m past, pass distance 10 m";
  step(210.5, 150.0);
  EXPECT_EQ(tf->state(), S::kWaypoint);
}

TEST_F(TrenchFinderTest, Rule6GivenFollowWithoutCandidatesThenSearchSeeksNewFeatures) {
  toSearch();
  // Visit the 5 x 5 neighbourhood of cell (20, 15) first: no candidate can appear.
  for (int dc = -2; dc <= 2; ++dc) {
    for (int dr = -2; dr <= 2; ++dr) {
      step(205.0 + 10.0 * dc, 155.0 + 10.0 * dr, 0.0,
           {Point2(205.0 + 10.0 * dc, 155.0 + 10.0 * dr)});
    }
  }
  ASSERT_EQ(tf->state(), S::kSearch);
  step(205.0, 155.0, 0.0, {}, {Point2(205.0, 155.0)});
  ASSERT_EQ(tf->state(), S::kFollow);
  EXPECT_TRUE(tf->candidates().empty());
  step(220.0, 155.0);
  EXPECT_EQ(tf->state(), S::kSearch);
  EXPECT_EQ(tf->status().search_phase, SearchPhase::kToRegion);
}

TEST_F(TrenchFinderTest, Rule5GivenFollowWhenAnotherNewFeatureThenFollowRestartsFromIt) {
  toSearch();
  step(200.0, 150.0, 0.0, {}, {Point2(200.0, 150.0)});
  step(210.5, 150.0, 0.0, {}, {Point2(210.5, 150.0)});  // a new cell (21, 15)
  EXPECT_EQ(tf->state(), S::kFollow);
  EXPECT_EQ(tf->lastTransition().from, S::kFollow);
  step(212.0, 150.0);
  EXPECT_EQ(tf->state(), S::kFollow) << "10 m is counted from the latest detection";
}

TEST_F(TrenchFinderTest, WaypointGivenCandidatesThenSteersToBestRankedCandidate) {
  toWaypoint();
  const auto cmd = step(211.0, 150.0, 0.0);
  ASSERT_TRUE(cmd.has_value());
  const TrenchFinderStatus& st = tf->status();
  ASSERT_TRUE(st.has_target_cell);
  EXPECT_TRUE(tf->candidates().contains(st.target_cell));
  RankedCandidate best[1];
  ASSERT_EQ(tf->rank(Pose2{Point2(211.0, 150.0), 0.0}, best, 1), 1);
  EXPECT_EQ(best[0].cell, st.target_cell);
  EXPECT_NEAR(cmd->heading_rad, bearing(Point2(211.0, 150.0), st.target_m), 1e-9);
}

TEST_F(TrenchFinderTest, WaypointGivenTargetVisitedThenReRanksToAnotherCandidate) {
  toWaypoint();
  step(211.0, 150.0);
  const Cell first = tf->status().target_cell;
  const Point2 centre = tf->status().target_m;
  step(centre.x(), centre.y(), 0.0, {centre});
  EXPECT_FALSE(tf->candidates().contains(first));
  ASSERT_TRUE(tf->status().has_target_cell);
  EXPECT_NE(tf->status().target_cell, first);
}

TEST_F(TrenchFinderTest, WaypointGivenTargetNotReachedInTimeThenItIsAbandoned) {
  cfg.planner.waypoint_timeout_s = 30.0;
  toWaypoint();
  step(211.0, 150.0);
  const Cell first = tf->status().target_cell;
  const int before = tf->candidates().size();
  t += 31.0;
  step(211.0, 150.0);
  EXPECT_EQ(tf->status().abandoned_candidates, 1u);
  EXPECT_FALSE(tf->candidates().contains(first));
  EXPECT_EQ(tf->candidates().size(), before - 1);
  EXPECT_NE(tf->status().target_cell, first);
}

TEST_F(TrenchFinderTest, WaypointGivenShallowWaterOnTheWayThenTargetAbandonedAtOnce) {
  toWaypoint();
  altitude_valid = true;
  step(211.0, 150.0);  // deep: nothing happens
  const Cell first = tf->status().target_cell;
  const int before = tf->candidates().size();
  EXPECT_EQ(tf->status().abandoned_candidates, 0u);
  altitude_m = 0.5 * cfg.safety.min_altitude_m;  // the minimum-altitude reflex takes over
  step(212.0, 150.0);
  EXPECT_EQ(tf->status().abandoned_candidates, 1u);
  EXPECT_FALSE(tf->candidates().contains(first));
  EXPECT_EQ(tf->candidates().size(), before - 1);
  ASSERT_TRUE(tf->status().has_target_cell);
  EXPECT_NE(tf->status().target_cell, first);
  // Still shallow (no new onset): the new target is kept.
  const Cell second = tf->status().target_cell;
  step(212.5, 150.0);
  EXPECT_EQ(tf->status().abandoned_candidates, 1u);
  EXPECT_EQ(tf->status().target_cell, second);
  EXPECT_EQ(tf->state(), S::kWaypoint);
}

TEST_F(TrenchFinderTest, Rule10GivenWaypointWhenLastCandidateVisitedThenSearchGoesToLargestRegion) {
  toWaypoint();
  // Visit every candidate.
  for (int i = 0; i < 40 && !tf->candidates().empty(); ++i) {
    const Point2 c = tf->geometry().cellCentre(tf->geometry().cellOf(tf->candidates().indexAt(0)));
    step(c.x(), c.y(), 0.0, {c});
  }
  ASSERT_TRUE(tf->candidates().empty());
  if (tf->state() == S::kWaypoint) step(200.0, 150.0);
  EXPECT_EQ(tf->state(), S::kSearch);
  EXPECT_EQ(tf->status().search_phase, SearchPhase::kToRegion);
  EXPECT_TRUE(tf->status().has_target);
}

TEST_F(TrenchFinderTest, SeekEndsFirstGivenChainWithTwoTipsThenOneTipThenTheOtherThenSpiralsThere) {
  cfg.search.seek = SeekMode::kEndsFirst;
  chainThenEmptyCandidates();
  ASSERT_EQ(tf->state(), S::kSearch);
  ASSERT_EQ(tf->status().search_phase, SearchPhase::kToFeatureEnd);
  EXPECT_EQ(tf->status().feature_ends_tried, 1u);
  const Point2 west_restart(105.0 - cfg.search.end_lead_m, 155.0);
  const Point2 east_restart(155.0 + cfg.search.end_lead_m, 155.0);
  const Point2 first = tf->status().target_m;
  const bool west_first = (first - west_restart).norm() < 1e-9;
  EXPECT_TRUE(west_first || (first - east_restart).norm() < 1e-9)
      << "restart point " << first.transpose() << " is neither tip's";
  // Not reached in time: the other tip.
  t += 5000.0;
  step(130.0, 130.0);
  ASSERT_EQ(tf->status().search_phase, SearchPhase::kToFeatureEnd);
  EXPECT_EQ(tf->status().feature_ends_tried, 2u);
  const Point2 second = tf->status().target_m;
  // Past the other tip, lead_m beyond its tip cell or the one next to it (both are ends;
  // the nearer is taken).
  EXPECT_NEAR(second.y(), 155.0, 1e-9);
  if (west_first) {
    EXPECT_GE(second.x(), east_restart.x() - 10.0 - 1e-9);
  } else {
    EXPECT_LE(second.x(), west_restart.x() + 10.0 + 1e-9);
  }
  // Arrival starts the re-acquisition spiral there ...
  step(second.x(), second.y());
  EXPECT_EQ(tf->status().search_phase, SearchPhase::kFeatureEndPattern);
  EXPECT_TRUE(tf->status().has_target);
  EXPECT_LT((tf->status().target_m - second).norm(), cfg.search.end_radius_m);
  // ... which a new feature element interrupts (rule 5).
  const Point2 found = second + Point2(0.0, 20.0);
  step(found.x(), found.y(), 0.0, {found}, {found});
  EXPECT_EQ(tf->state(), S::kFollow);
}

TEST_F(TrenchFinderTest, SeekEndsFirstGivenEveryTipTriedThenTheLargestRegion) {
  cfg.search.seek = SeekMode::kEndsFirst;
  chainThenEmptyCandidates();
  ASSERT_EQ(tf->status().search_phase, SearchPhase::kToFeatureEnd);
  altitude_valid = true;
  altitude_m = 0.5 * cfg.safety.min_altitude_m;  // shallow water on the way: given up at once
  step(130.0, 130.0);
  ASSERT_EQ(tf->status().search_phase, SearchPhase::kToFeatureEnd) << "the other tip";
  altitude_m = 5.0;
  step(130.0, 130.0);
  t += 5000.0;
  step(130.0, 130.0);
  EXPECT_EQ(tf->status().feature_ends_tried, 2u);
  EXPECT_EQ(tf->status().search_phase, SearchPhase::kToRegion) << "no untried end is left";
}

TEST_F(TrenchFinderTest, SeekRegionsGivenChainWithTipsThenTheLargestRegionAsThePaper) {
  ASSERT_EQ(cfg.search.seek, SeekMode::kRegions) << "the paper's rule by default";
  chainThenEmptyCandidates();
  EXPECT_EQ(tf->status().search_phase, SearchPhase::kToRegion);
  EXPECT_EQ(tf->status().feature_ends_tried, 0u);
}

TEST_F(TrenchFinderTest, Rule3GivenWaypointWhenVehicleLeavesZoneThenBoundarySteersToCentre) {
  toWaypoint();
  const auto cmd = step(410.0, 150.0, 0.0);
  EXPECT_EQ(tf->state(), S::kBoundary);
  ASSERT_TRUE(cmd.has_value());
  EXPECT_NEAR(cmd->heading_rad, bearing(Point2(410.0, 150.0), Point2(200.0, 150.0)), 1e-9);
}

TEST_F(TrenchFinderTest, Rule3OutranksRule5GivenOutsideZoneWithNewFeatureThenBoundary) {
  toWaypoint();
  step(401.0, 150.0, 0.0, {}, {Point2(399.0, 150.0)});  // detection inside, vehicle outside
  EXPECT_EQ(tf->state(), S::kBoundary);
}

TEST_F(TrenchFinderTest, Rule3GivenSearchOrFollowOutsideZoneThenBoundary) {
  toSearch();
  step(-1.0, 100.0);
  EXPECT_EQ(tf->state(), S::kBoundary);
  step(10.0, 100.0);
  step(20.0, 100.0, 0.0, {}, {Point2(20.0, 100.0)});
  ASSERT_EQ(tf->state(), S::kFollow);
  step(20.0, 301.0);
  EXPECT_EQ(tf->state(), S::kBoundary);
}

TEST_F(TrenchFinderTest, Rule4GivenBoundaryThenLeavesOnlyOnReentryToWaypointWhenCandidates) {
  toWaypoint();
  step(410.0, 150.0);
  ASSERT_EQ(tf->state(), S::kBoundary);
  step(405.0, 150.0);
  EXPECT_EQ(tf->state(), S::kBoundary);
  step(399.0, 150.0, 0.0, {}, {Point2(399.0, 150.0)});  // reentry with a new feature
  EXPECT_EQ(tf->state(), S::kWaypoint) << "rule 4 before rule 5";
}

TEST_F(TrenchFinderTest, Rule4GivenBoundaryFromSearchWithoutCandidatesThenSearchResumes) {
  toSearch();
  step(150.0, 100.0);
  ASSERT_EQ(tf->status().search_phase, SearchPhase::kInitialPattern);
  step(-5.0, 100.0);
  ASSERT_EQ(tf->state(), S::kBoundary);
  step(1.0, 100.0);
  EXPECT_EQ(tf->state(), S::kSearch);
  EXPECT_EQ(tf->status().search_phase, SearchPhase::kInitialPattern) << "the pattern resumes";
}

TEST_F(TrenchFinderTest, Rule4GivenBoundaryFromSurveyThenSurveyResumes) {
  cfg.survey.pattern = SurveyPattern::kLawnmower;
  cfg.survey.interval_factor = 10.0;
  make();
  step(100.0, 100.0);
  t += 2.0;
  step(100.0, 100.0);
  step(100.0, 100.0);
  ASSERT_EQ(tf->state(), S::kSurvey);
  step(100.0, -2.0);
  ASSERT_EQ(tf->state(), S::kBoundary);
  step(100.0, 2.0);
  EXPECT_EQ(tf->state(), S::kSurvey);
}

TEST_F(TrenchFinderTest, SurveyGivenDetectionThenFeatureIsMappedButSurveyGoesOn) {
  cfg.survey.pattern = SurveyPattern::kSpiral;
  cfg.survey.interval_factor = 10.0;
  make();
  step(100.0, 100.0);
  t += 2.0;
  step(100.0, 100.0);
  step(100.0, 100.0);
  ASSERT_EQ(tf->state(), S::kSurvey);
  step(110.0, 100.0, 0.0, {}, {Point2(110.0, 100.0)});
  EXPECT_EQ(tf->state(), S::kSurvey);
  EXPECT_EQ(tf->maps().featureCount(), 1);
  EXPECT_FALSE(tf->candidates().empty());
}

TEST_F(TrenchFinderTest, MapsGivenSensedPointsThenVisitedAndFeatureWithinVisited) {
  toSearch();
  step(150.0, 100.0, 0.0, {Point2(150.0, 100.0), Point2(151.0, 100.0), Point2(161.0, 100.0)},
       {Point2(171.0, 100.0)});
  EXPECT_EQ(tf->maps().visitedCount(), 3);  // (15,10), (16,10) and the feature cell (17,10)
  EXPECT_EQ(tf->maps().featureCount(), 1);
  Cell c;
  ASSERT_TRUE(tf->geometry().cellAt(Point2(171.0, 100.0), &c));
  EXPECT_TRUE(tf->maps().visited(c));
  EXPECT_EQ(tf->status().new_feature_elements, 1u);
}

TEST_F(TrenchFinderTest, StatusCountsTransitionsAndReportsTheirReason) {
  toWaypoint();
  EXPECT_EQ(tf->status().transitions, 5u);  // delay, transit, search, follow, waypoint
  EXPECT_STREQ(tf->lastTransition().reason, "feature passed");
  EXPECT_STREQ(toString(tf->state()), "waypoint");
}

}  // namespace
}  // namespace trench_finder::core
