// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/map_history.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "trench_finder/core/map_recorder.h"

namespace trench_finder::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(MapHistory, GivenSensedPointsThenOneVisitRecordPerSpacingCountingThePoints) {
  MapHistory h;
  h.init(100, 5.0);
  // 1 m apart along x: records at 0, 5, 10 (each standing for 5 points), then 15 (1 point).
  for (int i = 0; i <= 15; ++i) h.addVisit(i, Point2(i, 0.0));
  ASSERT_EQ(h.size(), 4);
  EXPECT_EQ(h.at(0).dr_m, Point2(0.0, 0.0));
  EXPECT_EQ(h.at(1).dr_m, Point2(5.0, 0.0));
  EXPECT_EQ(h.at(0).visits, 5);
  EXPECT_EQ(h.at(3).visits, 1);
  EXPECT_EQ(h.at(1).tau_s, 5.0);
  EXPECT_FALSE(h.at(1).detection);
  EXPECT_DOUBLE_EQ(h.maxTau_s(), 15.0);
  EXPECT_TRUE(h.complete());
}

TEST(MapHistory, GivenANewEpochThenANewRecordEvenAtTheSamePoint) {
  MapHistory h;
  h.init(100, 5.0);
  h.addVisit(100.0, Point2(0.0, 0.0));
  h.addVisit(0.0, Point2(0.5, 0.0));  // a fix: tau starts again
  EXPECT_EQ(h.size(), 2);
  EXPECT_DOUBLE_EQ(h.maxTau_s(), 100.0);
}

TEST(MapHistory, GivenDetectionsThenEachKeptAndVisitsDoNotJoinAcrossThem) {
  MapHistory h;
  h.init(100, 5.0);
  h.addVisit(0.0, Point2(0.0, 0.0));
  h.addDetection(1.0, Point2(1.0, 0.0));
  h.addDetection(1.5, Point2(1.0, 0.0));
  h.addVisit(2.0, Point2(2.0, 0.0));  // joins the visit record at 0
  ASSERT_EQ(h.size(), 3);
  EXPECT_TRUE(h.at(1).detection);
  EXPECT_TRUE(h.at(2).detection);
  EXPECT_EQ(h.at(0).visits, 2);
}

TEST(MapHistory, GivenNonFiniteInputThenIgnored) {
  MapHistory h;
  h.init(10, 5.0);
  h.addVisit(kNaN, Point2(0.0, 0.0));
  h.addVisit(0.0, Point2(kNaN, 0.0));
  h.addDetection(0.0, Point2(0.0, std::numeric_limits<double>::infinity()));
  EXPECT_EQ(h.size(), 0);
  EXPECT_TRUE(h.complete());
}

TEST(MapHistory, GivenAFullStoreThenVisitsThinnedDetectionsKeptAndEveryPointCounted) {
  MapHistory h;
  h.init(8, 1.0);
  int points = 0;
  for (int i = 0; i < 20; ++i) {
    h.addVisit(i, Point2(2.0 * i, 0.0));  // 2 m apart: a record each
    ++points;
    if (i == 3) h.addDetection(i, Point2(2.0 * i + 1.0, 0.0));
  }
  EXPECT_TRUE(h.complete());
  EXPECT_GE(h.thinnings(), 1);
  EXPECT_LE(h.size(), h.capacity());
  EXPECT_GT(h.visitSpacing_m(), 1.0);
  int visits = 0;
  int detections = 0;
  for (int i = 0; i < h.size(); ++i) {
    if (h.at(i).detection) {
      ++detections;
      EXPECT_EQ(h.at(i).dr_m, Point2(7.0, 0.0));
    } else {
      visits += h.at(i).visits;
    }
    if (i > 0) {
      EXPECT_GE(h.at(i).tau_s, h.at(i - 1).tau_s) << "kept in order";
    }
  }
  EXPECT_EQ(detections, 1);
  EXPECT_EQ(visits, points) << "a thinned record counts the points of both";
  EXPECT_DOUBLE_EQ(h.maxTau_s(), h.at(h.size() - 1).tau_s) << "the records' largest";
}

TEST(MapHistory, GivenAStoreOfDetectionsOnlyThenTheNextDroppedAndNotComplete) {
  MapHistory h;
  h.init(3, 1.0);
  for (int i = 0; i < 3; ++i) h.addDetection(i, Point2(i, 0.0));
  EXPECT_TRUE(h.complete());
  h.addDetection(3.0, Point2(3.0, 0.0));
  EXPECT_EQ(h.size(), 3);
  EXPECT_EQ(h.dropped(), 1U);
  EXPECT_FALSE(h.complete()) << "a rebuild would lose the dropped detection's cell";
  h.clear();
  EXPECT_TRUE(h.complete());
  EXPECT_EQ(h.size(), 0);
}

TEST(MapHistory, GivenNoCapacityThenNeverComplete) {
  MapHistory h;
  h.init(0, 5.0);
  h.addVisit(0.0, Point2(0.0, 0.0));
  EXPECT_EQ(h.size(), 0);
  EXPECT_FALSE(h.complete());
}

// --- MapRecorder::rebuild ------------------------------------------------------------------

Blackboard boardWith(const std::vector<Point2>& sensed, const std::vector<Point2>& det) {
  Blackboard b;
  for (const Point2& p : sensed) {
    b.sensed[static_cast<std::size_t>(b.sensed_count++)].position_m = p;
  }
  for (const Point2& p : det) {
    b.detections[static_cast<std::size_t>(b.detection_count++)].position_m = p;
  }
  return b;
}

TEST(MapRecorderRebuild, GivenNoDriftThenTheMapsAsRecordedIncludingVisitCounts) {
  // A track with the spacing a stack uses (half a cell): the rebuilt maps are the live ones.
  MapRecorder live;
  live.init(Box2{0.0, 0.0, 200.0, 100.0}, 10.0);
  MapHistory h;
  h.init(1000, 1.0);
  for (int i = 0; i < 150; ++i) {
    const double tau = i;
    const Point2 p(5.0 + i, 50.0 + 20.0 * std::sin(i / 20.0));
    std::vector<Point2> det;
    if (i % 37 == 0) det.push_back(p);
    (void)live.update(boardWith({p}, det));
    h.addVisit(tau, p);
    for (const Point2& d : det) h.addDetection(tau, d);
  }
  MapRecorder rebuilt;
  rebuilt.init(Box2{0.0, 0.0, 200.0, 100.0}, 10.0);
  (void)rebuilt.update(boardWith({Point2(195.0, 5.0)}, {Point2(195.0, 5.0)}));  // cleared
  rebuilt.rebuild(h, Point2(0.0, 0.0));
  EXPECT_EQ(rebuilt.maps().featureLayer(), live.maps().featureLayer());
  // Visit counts: a record's points all go to its cell (1 m spacing, 10 m cells: the
  // visited cells are the same; the counts differ by the points near a cell's edge).
  int same_visited = 0;
  const GridGeometry& g = live.geometry();
  for (int row = 0; row < g.rows(); ++row) {
    for (int col = 0; col < g.cols(); ++col) {
      const Cell c{col, row};
      if (live.maps().visited(c) == rebuilt.maps().visited(c)) ++same_visited;
    }
  }
  EXPECT_EQ(same_visited, g.rows() * g.cols());
  EXPECT_EQ(rebuilt.maps().visitedCount(), live.maps().visitedCount());
}

TEST(MapRecorderRebuild, GivenADriftRateThenEachRecordMovesByItsOwnTau) {
  MapRecorder r;
  r.init(Box2{0.0, 0.0, 200.0, 100.0}, 10.0);
  MapHistory h;
  h.init(10, 5.0);
  h.addDetection(0.0, Point2(15.0, 15.0));    // tau 0: stays in cell (1, 1)
  h.addDetection(100.0, Point2(15.0, 15.0));  // moves 100 s x (0.3, 0.2) = (30, 20) m
  h.addVisit(1000.0, Point2(5.0, 5.0));       // moves (300, 200) m: off the grid
  r.rebuild(h, Point2(0.3, 0.2));
  EXPECT_TRUE(r.maps().feature(Cell{1, 1}));
  EXPECT_TRUE(r.maps().feature(Cell{4, 3}));
  EXPECT_EQ(r.maps().featureCount(), 2);
  EXPECT_EQ(r.maps().visitedCount(), 2) << "the off-grid record maps nothing";
  r.rebuild(h, Point2(0.0, 0.0));  // back: the maps as first recorded
  EXPECT_TRUE(r.maps().feature(Cell{1, 1}));
  EXPECT_FALSE(r.maps().feature(Cell{4, 3}));
  EXPECT_TRUE(r.maps().visited(Cell{0, 0}));
}

}  // namespace
}  // namespace trench_finder::core
