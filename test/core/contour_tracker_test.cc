// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/contour_tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/closed_loop.h"
#include "support/kinematic_vehicle.h"
#include "trench_finder/core/behavior_stack.h"

namespace trench_finder::core {
namespace {

// A 1000 x 1000 m zone of 10 m cells; the contour is the line y = 502 (x increasing), 3 m
// south of the centres of the cells in row 50 (a line along a cell edge would be degenerate).
constexpr double kLineY = 502.0;

class ContourTrackerTest : public ::testing::Test {
 protected:
  ContourTrackerTest() : geometry(Box2{0.0, 0.0, 1000.0, 1000.0}, 10.0) {
    maps.init(geometry);
    tracker.init(config, geometry);
  }
  /// A detection at (x, 500 + dy): the vehicle just past it, heading across the line
  /// towards +y when `up` (the deep side is +y: side +1 there).
  bool detect(double x, double dy, bool up) {
    const Point2 p(x, kLineY + dy);
    Cell c;
    if (geometry.cellAt(p, &c)) maps.markFeature(c);
    const double heading = up ? kPi / 4.0 : -kPi / 4.0;
    const Pose2 pose{p + 1.5 * Point2(std::cos(heading), std::sin(heading)), heading};
    return tracker.onDetection(p, pose, up ? +1 : -1, maps);
  }

  PredictiveTrackingConfig config;
  GridGeometry geometry;
  FeatureMaps maps;
  ContourTracker tracker;
};

TEST_F(ContourTrackerTest, GivenOneDetectionThenNoLineAndNotActive) {
  detect(100.0, 0.0, true);
  EXPECT_FALSE(tracker.hasLine());
  EXPECT_FALSE(tracker.active());
  EXPECT_EQ(tracker.pointCount(), 1);
}

TEST_F(ContourTrackerTest, GivenAlternatingCrossingsOfAStraightLineThenLineFitsAndAimCrossesAhead) {
  bool up = true;
  for (int i = 0; i < 6; ++i, up = !up) detect(100.0 + 10.0 * i, up ? 0.4 : -0.4, up);
  ASSERT_TRUE(tracker.active());
  EXPECT_NEAR(tracker.line().heading_rad, 0.0, 0.05);
  EXPECT_LT(std::fabs(tracker.line().curvature_per_m), 0.01);
  EXPECT_NEAR(tracker.line().anchor_m.y(), kLineY, 0.5);
  // The last crossing went down (-y): the vehicle is on the shallow (-y) side, so the aim
  // is past the line on the +y side, ahead of the newest crossing by min_spacing at least.
  EXPECT_GT(tracker.aim().y(), kLineY + config.overshoot_min_m - 1.0);
  EXPECT_GE(tracker.crossing().x(), 150.0 + config.min_spacing_m - 1.0);
  EXPECT_NEAR(tracker.crossing().y(), kLineY, 1.0);
  // The target is an unmapped cell of the strip along the line.
  EXPECT_FALSE(maps.feature(tracker.targetCell()));
  EXPECT_LE((geometry.cellCentre(tracker.targetCell()) - tracker.crossing()).norm(), 5.0 + 1e-9);
}

TEST_F(ContourTrackerTest, GivenARepeatDetectionNearTheNewestThenLineAndAimStand) {
  bool up = true;
  for (int i = 0; i < 6; ++i, up = !up) detect(100.0 + 10.0 * i, up ? 0.4 : -0.4, up);
  ASSERT_TRUE(tracker.active());
  const TrackLine line = tracker.line();
  const Point2 aim = tracker.aim();
  const std::uint64_t aims = tracker.counters().aims;
  // The detector chatters 1.5 m past the newest crossing (150, 501.6), off the line by 2 m:
  // fitted, it would tilt the line by ~0.15 rad.
  detect(151.5, -2.0, true);
  EXPECT_EQ(tracker.counters().repeat_detections, 1U);
  EXPECT_EQ(tracker.counters().aims, aims);
  EXPECT_EQ(tracker.pointCount(), 6);
  EXPECT_EQ(tracker.line().heading_rad, line.heading_rad);
  EXPECT_EQ(tracker.aim(), aim);
  EXPECT_TRUE(tracker.active());
  // Half of min_spacing_m (3 m) and more away, it is a crossing: fitted and aimed from.
  detect(150.0 + 0.5 * config.min_spacing_m + 0.5, 0.4, true);
  EXPECT_EQ(tracker.counters().repeat_detections, 1U);
  EXPECT_EQ(tracker.counters().aims, aims + 1);
}

TEST_F(ContourTrackerTest, GivenPointsOnACircleThenCurvatureIsEstimated) {
  const double r = 60.0;
  const Point2 centre(500.0, 400.0);
  bool up = true;
  for (int i = 0; i < 6; ++i, up = !up) {
    const double a = -kPi / 2.0 + 0.15 * i;  // counter-clockwise: curving left
    const Point2 p = centre + r * Point2(std::cos(a), std::sin(a));
    Cell c;
    ASSERT_TRUE(geometry.cellAt(p, &c));
    maps.markFeature(c);
    const double tangent = a + kPi / 2.0;
    tracker.onDetection(p, Pose2{p, tangent + (up ? 0.7 : -0.7)}, up ? 1 : -1, maps);
  }
  ASSERT_TRUE(tracker.hasLine());
  EXPECT_NEAR(tracker.line().curvature_per_m, 1.0 / r, 0.4 / r);
  EXPECT_NEAR(wrapAngle(tracker.line().heading_rad - (-kPi / 2.0 + 0.75 + kPi / 2.0)), 0.0, 0.1);
}

TEST_F(ContourTrackerTest, GivenCellsAheadAlreadyMappedThenTheAimSkipsThem) {
  detect(100.0, 0.0, true);
  detect(110.0, 0.0, false);
  ASSERT_TRUE(tracker.active());
  const double first_x = tracker.crossing().x();
  // Map the strip from x = 110 to 20 m past that crossing; re-plan from a crossing at 114
  // (more than half of min_spacing_m from the newest: not a repeat of it).
  for (double x = 110.0; x < first_x + 20.0; x += 10.0) {
    Cell c;
    ASSERT_TRUE(geometry.cellAt(Point2(x, kLineY), &c));
    maps.markFeature(c);
  }
  detect(114.0, 0.0, true);
  ASSERT_TRUE(tracker.active()) << toString(tracker.lastEnd());
  EXPECT_GE(tracker.crossing().x(), first_x + 20.0);
}

TEST_F(ContourTrackerTest, GivenEverythingAheadMappedThenTrackingEndsAsMappedAhead) {
  for (int col = 0; col < geometry.cols(); ++col) {
    maps.markFeature(Cell{col, 50});
  }
  detect(100.0, 0.0, true);
  detect(110.0, 0.0, false);
  EXPECT_FALSE(tracker.active());
  EXPECT_EQ(tracker.lastEnd(), TrackEnd::kMappedAhead);
  EXPECT_EQ(tracker.counters().mapped_ahead, 1u);
}

TEST_F(ContourTrackerTest, GivenNoCrossingPastTheAimThenOverrunThenLost) {
  detect(100.0, 0.0, true);
  detect(110.0, 0.0, false);
  ASSERT_TRUE(tracker.active());
  const Point2 aim = tracker.aim();
  // Drive along the straight course to the aim and on, never crossing.
  Point2 p(111.0, 499.0);
  const Point2 dir = (aim - p).normalized();
  int ticks = 0;
  while (tracker.update(Pose2{p, std::atan2(dir.y(), dir.x())}) && ticks < 10000) {
    p += 0.1 * (tracker.aim() - p).normalized();
    ++ticks;
  }
  EXPECT_FALSE(tracker.active());
  EXPECT_EQ(tracker.lastEnd(), TrackEnd::kLost);
  EXPECT_EQ(tracker.counters().aims_overrun, 1u);
  // Lost after about lost_distance_m beyond the aim, across the line.
  EXPECT_NEAR((p - aim).norm(), config.lost_distance_m, 0.3 * config.lost_distance_m);
}

TEST_F(ContourTrackerTest, GivenADetectionFarFromTheLineThenTheLineRestarts) {
  detect(100.0, 0.0, true);
  detect(110.0, 0.0, false);
  ASSERT_TRUE(tracker.active());
  detect(130.0, 200.0, true);  // another contour, 200 m away
  EXPECT_FALSE(tracker.active());
  EXPECT_EQ(tracker.pointCount(), 1);
  EXPECT_EQ(tracker.counters().jumps, 1u);
  EXPECT_EQ(tracker.lastEnd(), TrackEnd::kJump);
}

TEST_F(ContourTrackerTest, GivenTheLineRunningOutOfTheZoneThenTrackingEndsAtTheZoneEdge) {
  detect(985.0, 0.0, true);
  detect(995.0, 0.0, false);  // the next strip cell would be past x = 1000
  EXPECT_FALSE(tracker.active());
  EXPECT_EQ(tracker.lastEnd(), TrackEnd::kZoneEdge);
}

TEST_F(ContourTrackerTest, GivenACrossingThatSkipsACellThenItIsAHoleAndHoleFillingCrossesIt) {
  detect(100.0, 0.0, true);
  detect(110.0, 0.0, false);
  detect(135.0, 0.0, true);  // on the line, 25 m on: the cells between were skipped
  // The chord (110, 502) - (135, 502) runs 3 m from the centres of row 50 and 7 m from row
  // 49's: the holes are row 50's cells between the two crossings, columns 12 (120-130 m).
  ASSERT_EQ(tracker.holeCount(), 1);
  EXPECT_EQ(tracker.counters().holes_found, 1u);
  tracker.stop(TrackEnd::kNone);
  const Pose2 pose{Point2(150.0, 480.0), 0.0};  // south of the line
  ASSERT_TRUE(tracker.startHole(pose, maps));
  EXPECT_TRUE(tracker.fillingHole());
  const Cell hole = tracker.targetCell();
  EXPECT_FALSE(maps.feature(hole));
  // Approach from the vehicle's (south) side, then cross to the north.
  EXPECT_LT(tracker.aim().y(), kLineY);
  Point2 p = pose.position_m;
  bool crossed_north = false;
  for (int i = 0; i < 3000 && tracker.active(); ++i) {
    p += 0.1 * (tracker.aim() - p).normalized();
    (void)tracker.update(Pose2{p, 0.0});
    if (tracker.active() && tracker.aim().y() > kLineY) crossed_north = true;
  }
  EXPECT_TRUE(crossed_north);
  EXPECT_FALSE(tracker.active());
  EXPECT_EQ(tracker.counters().holes_visited, 1u);
}

TEST_F(ContourTrackerTest, GivenCrossingsFarApartThenTheChordBetweenThemMakesNoHoles) {
  detect(100.0, 0.0, true);
  detect(110.0, 0.0, false);
  detect(155.0, 0.0, true);  // 45 m on: more than four cells, the chord is no estimate
  EXPECT_EQ(tracker.holeCount(), 0);
  EXPECT_EQ(tracker.counters().holes_found, 0u);
}

TEST_F(ContourTrackerTest, GivenADetectionOnTheWayToAHoleThenTheHoleIsStillCrossed) {
  detect(100.0, 0.0, true);
  detect(110.0, 0.0, false);
  detect(135.0, 0.0, true);
  ASSERT_EQ(tracker.holeCount(), 1);
  tracker.stop(TrackEnd::kNone);
  const Pose2 far{Point2(400.0, 480.0), kPi};  // 275 m east, south of the line
  ASSERT_TRUE(tracker.startHole(far, maps));
  const Cell hole = tracker.targetCell();
  // The vehicle crosses the contour elsewhere on its way (the map keeps that detection).
  const Point2 elsewhere(300.0, kLineY);
  Cell c;
  ASSERT_TRUE(geometry.cellAt(elsewhere, &c));
  maps.markFeature(c);
  EXPECT_FALSE(tracker.onDetection(elsewhere, Pose2{elsewhere, kPi}, +1, maps));
  EXPECT_TRUE(tracker.fillingHole());
  EXPECT_EQ(tracker.targetCell(), hole);
  EXPECT_EQ(tracker.counters().holes_visited, 0u);
  // At the hole, the crossing's detection ends it, and maps it.
  const Point2 at = tracker.crossing();
  Point2 p = far.position_m;
  for (int i = 0; i < 6000 && (p - at).norm() > 1.0; ++i) {
    p += 0.1 * (tracker.aim() - p).normalized();
    (void)tracker.update(Pose2{p, 0.0});
    if (p.y() > kLineY - 1.0 && (p - at).norm() < 12.0) break;  // crossing the line at the hole
  }
  ASSERT_TRUE(tracker.fillingHole());
  maps.markFeature(hole);
  (void)tracker.onDetection(at, Pose2{p, kPi / 2.0}, +1, maps);
  EXPECT_FALSE(tracker.fillingHole());
  EXPECT_EQ(tracker.counters().holes_visited, 1u);
  EXPECT_EQ(tracker.counters().holes_filled, 1u);
}

// ---------------------------------------------------------------------------
// Closed loop: the whole stack over a straight trench, paper vs predictive.

int mappedContourCells(const TrenchFinderBehavior& tf, const test::StraightTrench& trench) {
  const GridGeometry& g = tf.geometry();
  const double xs[2] = {trench.axis_x_m - trench.contourOffset(),
                        trench.axis_x_m + trench.contourOffset()};
  int n = 0;
  for (int i = 0; i < g.cellCount(); ++i) {
    const Cell c = g.cellOf(i);
    if (!tf.maps().feature(c)) continue;
    const double x = g.cellCentre(c).x();
    if (std::fabs(x - xs[0]) <= 0.5 * g.cellSize_m() ||
        std::fabs(x - xs[1]) <= 0.5 * g.cellSize_m()) {
      ++n;
    }
  }
  return n;
}

TrenchFinderConfig trenchConfig(TrackingMode mode) {
  TrenchFinderConfig c;
  c.mission.zone = Box2{0.0, 0.0, 600.0, 1000.0};
  c.mission.search_origin_m = Point2(200.0, 500.0);
  c.mission.vehicle_depth_m = 1.0;
  c.planner.tracking = mode;
  c.sensor.filter_window_samples = 3;
  return c;
}

int runTrench(TrackingMode mode, std::uint64_t seed, double seconds) {
  const test::StraightTrench trench;
  test::ClosedLoop<test::StraightTrench> loop(trenchConfig(mode), trench,
                                              Pose2{Point2(200.0, 500.0), 0.0}, seed);
  const int ticks = static_cast<int>(seconds * 10.0);
  for (int i = 0; i < ticks; ++i) (void)loop.step();
  return mappedContourCells(loop.stack.trenchFinder(), trench);
}

TEST(ContourTrackerClosedLoop, GivenAStraightTrenchThenPredictiveMapsTwiceThePaperPerHour) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const int paper = runTrench(TrackingMode::kPaper, seed, 3600.0);
    const int predictive = runTrench(TrackingMode::kPredictive, seed, 3600.0);
    // 2 lines of 100 cells, 1 h (search included). Measured: paper 46, predictive 99-116.
    std::printf("seed %d: paper %d, predictive %d contour cells in 1 h\n", static_cast<int>(seed),
                paper, predictive);
    EXPECT_GE(predictive, 90) << "seed " << seed;
    EXPECT_GE(predictive, 2 * paper) << "seed " << seed << ": paper " << paper;
  }
}

}  // namespace
}  // namespace trench_finder::core
