// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/baselines/lawnmower_survey_behavior.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "support/board_loop.h"
#include "support/closed_loop.h"

namespace trench_finder::core {
namespace {

using S = LawnmowerSurveyBehavior::State;

TrenchFinderConfig smallZone() {
  TrenchFinderConfig c;
  c.adaptive.kind = BehaviorKind::kLawnmower;
  c.mission.zone = Box2{0.0, 0.0, 300.0, 160.0};
  c.mission.search_origin_m = Point2(150.0, 80.0);
  c.mission.vehicle_depth_m = 1.0;
  return c;
}

TEST(LawnmowerSurvey, GivenSmallZoneWhenSurveyRunsThenEveryLaneIsSweptAtTheIntervalThenDone) {
  const TrenchFinderConfig cfg = smallZone();
  LawnmowerSurveyBehavior b(cfg);
  test::BoardLoop loop(Pose2{Point2(10.0, 10.0), 0.0});
  EXPECT_FALSE(loop.step(b).has_value());  // delay
  std::vector<Point2> track;
  for (int i = 0; i < 40000 && b.state() != S::kDone; ++i) {
    (void)loop.step(b);
    track.push_back(loop.vehicle.pose.position_m);
  }
  ASSERT_EQ(b.state(), S::kDone);
  const LawnmowerPath& path = b.pattern().path();
  // 160 m - 15.75 m of insets: 10 lanes 15.75 m apart (the last strip is narrower).
  ASSERT_EQ(path.lanes(), 10);
  const double interval = cfg.search.interval_m;
  for (int k = 0; k < path.lanes(); ++k) {
    const double y = path.y0_m + path.dir_y * path.laneOffset(k);
    if (k < path.regular_lanes) {
      EXPECT_NEAR(y, interval / 2.0 + k * interval, 1e-9);
    }
    // The vehicle ran along the lane: track points within 2 m of it over most of its length.
    double x_min = 1e9;
    double x_max = -1e9;
    for (const Point2& p : track) {
      if (std::abs(p.y() - y) < 2.0) {
        x_min = std::min(x_min, p.x());
        x_max = std::max(x_max, p.x());
      }
    }
    EXPECT_GT(x_max - x_min, 0.9 * path.lane_m) << "lane " << k << " at y = " << y;
  }
  // Every 10 m cell of the zone was sensed (within half an interval of a lane).
  EXPECT_GE(b.maps().visitedCount(), static_cast<int>(0.60 * 30 * 16));
  // Done: steer to the zone centre.
  const std::optional<Command> c = loop.step(b);
  ASSERT_TRUE(c.has_value());
  EXPECT_TRUE(b.adaptiveStatus().has_target);
  EXPECT_EQ(b.adaptiveStatus().target_m, cfg.mission.zone.centre());
}

TEST(LawnmowerSurvey, GivenDetectionsThenThePathDoesNotChangeButTheFeatureMapDoes) {
  const TrenchFinderConfig cfg = smallZone();
  LawnmowerSurveyBehavior quiet(cfg);
  LawnmowerSurveyBehavior busy(cfg);
  test::BoardLoop a(Pose2{Point2(10.0, 10.0), 0.0});
  test::BoardLoop b(Pose2{Point2(10.0, 10.0), 0.0});
  for (int i = 0; i < 3000; ++i) {
    const std::optional<Command> ca = a.step(quiet);
    const std::optional<Command> cb = b.step(busy, i % 50 == 0);
    ASSERT_EQ(ca.has_value(), cb.has_value());
    if (ca) {
      ASSERT_EQ(ca->heading_rad, cb->heading_rad) << "tick " << i;
    }
  }
  EXPECT_EQ(quiet.maps().featureCount(), 0);
  EXPECT_GT(busy.maps().featureCount(), 10);
  EXPECT_EQ(busy.adaptiveStatus().transitions, 1u);  // delay -> survey only
}

TEST(LawnmowerSurvey, GivenShallowWaterOnTheLaneThenSkipsAhead) {
  const TrenchFinderConfig cfg = smallZone();
  LawnmowerSurveyBehavior b(cfg);
  test::BoardLoop loop(Pose2{Point2(10.0, 10.0), 0.0});
  loop.run(b, cfg.mission.delay_s + 5.0);
  const double before = b.progress();
  // The next board reads an altitude below safety.min_altitude_m.
  struct Shallow final : Behavior {
    explicit Shallow(Behavior& inner) : inner_(inner) {}
    const char* name() const noexcept override { return "shallow"; }
    std::optional<Command> tick(const Blackboard& board) noexcept override {
      Blackboard b = board;
      b.filtered_altitude_m = 0.5;
      return inner_.tick(b);
    }
    Behavior& inner_;
  } shallow(b);
  (void)loop.step(shallow);
  EXPECT_EQ(b.adaptiveStatus().pattern_skips, 1u);
  EXPECT_GT(b.progress(), before + 0.01);
}

TEST(LawnmowerSurvey, GivenStraightTrenchWhenClosedLoopThenEveryLaneDetectsBothEdges) {
  TrenchFinderConfig cfg = smallZone();
  cfg.mission.zone = Box2{0.0, 0.0, 600.0, 200.0};
  const test::StraightTrench trench;  // N-S contour lines at x = 229.4 and 370.6 m
  test::ClosedLoop<test::StraightTrench> loop(cfg, trench, Pose2{Point2(10.0, 10.0), 0.0}, 5);
  const LawnmowerSurveyBehavior* b = loop.stack.lawnmower();
  ASSERT_NE(b, nullptr);
  for (int i = 0; i < 3 * 3600 * 10 && b->state() != S::kDone; ++i) (void)loop.step();
  ASSERT_EQ(b->state(), S::kDone);
  const int lanes = b->pattern().path().lanes();
  // Each lane crosses both contour lines: at least one feature cell per lane and line.
  EXPECT_GE(b->maps().featureCount(), 2 * lanes);
  int near = 0;
  const GridGeometry& g = b->maps().geometry();
  for (int row = 0; row < g.rows(); ++row) {
    for (int col = 0; col < g.cols(); ++col) {
      if (!b->maps().feature(Cell{col, row})) continue;
      const double x = g.cellCentre(Cell{col, row}).x();
      if (std::abs(x - 229.4) < 15.0 || std::abs(x - 370.6) < 15.0) ++near;
    }
  }
  EXPECT_EQ(near, b->maps().featureCount()) << "feature cells only at the contour";
}

}  // namespace
}  // namespace trench_finder::core
