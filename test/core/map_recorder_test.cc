// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/map_recorder.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace trench_finder::core {
namespace {

Blackboard boardWith(std::initializer_list<Point2> sensed, std::initializer_list<Point2> det) {
  Blackboard b;
  for (const Point2& p : sensed)
    b.sensed[static_cast<std::size_t>(b.sensed_count++)].position_m = p;
  for (const Point2& p : det)
    b.detections[static_cast<std::size_t>(b.detection_count++)].position_m = p;
  return b;
}

TEST(MapRecorder, GivenSensedPointsThenCellsVisitedAndCountedPerSample) {
  MapRecorder r;
  r.init(Box2{0.0, 0.0, 100.0, 50.0}, 10.0);
  const MapUpdate u = r.update(boardWith({{5.0, 5.0}, {6.0, 6.0}, {55.0, 25.0}}, {}));
  EXPECT_EQ(u.detections, 0);
  EXPECT_EQ(r.maps().visitedCount(), 2);
  EXPECT_EQ(r.maps().visitCount(Cell{0, 0}), 2);
  EXPECT_EQ(r.maps().featureCount(), 0);
}

TEST(MapRecorder, GivenDetectionsThenFeatureCellsOnlyNewOnesCountedAndFWithinV) {
  MapRecorder r;
  r.init(Box2{0.0, 0.0, 100.0, 50.0}, 10.0);
  MapUpdate u = r.update(boardWith({}, {{15.0, 15.0}, {16.0, 14.0}}));
  EXPECT_EQ(u.detections, 2);
  EXPECT_EQ(u.new_features, 1);
  EXPECT_TRUE(u.last_detection_in_zone);
  EXPECT_EQ(u.last_detection_m, Point2(16.0, 14.0));
  EXPECT_TRUE(r.maps().feature(Cell{1, 1}));
  EXPECT_TRUE(r.maps().visited(Cell{1, 1}));
  u = r.update(boardWith({}, {{15.0, 15.0}}));
  EXPECT_EQ(u.new_features, 0) << "a known feature cell is not new";
}

TEST(MapRecorder, GivenOffGridOrNonFiniteOrOverfullBoardThenIgnoredSafely) {
  MapRecorder r;
  r.init(Box2{0.0, 0.0, 100.0, 50.0}, 10.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  MapUpdate u = r.update(boardWith({{-5.0, 5.0}, {nan, 1.0}}, {{500.0, 5.0}}));
  EXPECT_EQ(u.detections, 1);
  EXPECT_EQ(u.new_features, 0);
  EXPECT_FALSE(u.last_detection_in_zone);
  EXPECT_EQ(r.maps().visitedCount(), 0);
  Blackboard b;
  b.sensed_count = kMaxSensedPerTick + 100;  // corrupt counts: clamped
  b.detection_count = -3;
  u = r.update(b);
  EXPECT_EQ(u.detections, 0);
  EXPECT_EQ(r.maps().visitedCount(), 1);  // the default (0, 0) points, one cell
}

// What a planner hears: each change once, in the documented order, detections off the grid
// not at all.
class Log final : public MapListener {
 public:
  void onVisited(const Cell& c) noexcept override { add('V', c); }
  void onFeature(const Cell& c, const Detection& /*d*/) noexcept override { add('F', c); }
  void onDetection(const Detection& d, const Blackboard& /*board*/) noexcept override {
    events += 'D';
    last_detection_m = d.position_m;
  }
  std::string events;
  Point2 last_detection_m{0.0, 0.0};

 private:
  void add(char kind, const Cell& c) {
    events += kind;
    events += static_cast<char>('0' + c.col);
  }
};

TEST(MapRecorder, GivenListenerThenEachChangeOnceInOrderAndNothingOffTheGrid) {
  MapRecorder r(Box2{0.0, 0.0, 100.0, 50.0}, 10.0);
  Log log;
  // Sensed: cell 0 twice (one onVisited), cell 5. Detections: cell 1 (new visited, new
  // feature), cell 1 again (neither new), cell 0 (visited already, new feature), off the grid.
  (void)r.update(boardWith({{5.0, 5.0}, {6.0, 6.0}, {55.0, 5.0}},
                           {{15.0, 5.0}, {16.0, 6.0}, {4.0, 4.0}, {500.0, 5.0}}),
                 &log);
  EXPECT_EQ(log.events, "V0V5V1F1DDF0D");
  EXPECT_EQ(log.last_detection_m, Point2(4.0, 4.0));
  log.events.clear();
  (void)r.update(boardWith({{5.0, 5.0}}, {{15.0, 5.0}}), &log);
  EXPECT_EQ(log.events, "D");  // nothing new: the detection only
}

}  // namespace
}  // namespace trench_finder::core
