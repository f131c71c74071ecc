// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/metrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

namespace trench_finder::mission {
namespace {

// A 10 x 10 grid of 10 m cells; the "true contour" is column 5.
struct Fixture {
  core::GridGeometry geometry{core::Box2{0.0, 0.0, 100.0, 100.0}, 10.0};
  std::vector<std::uint8_t> contour() const {
    std::vector<std::uint8_t> c(static_cast<std::size_t>(geometry.cellCount()), 0);
    for (int row = 0; row < 10; ++row) c[static_cast<std::size_t>(geometry.index({5, row}))] = 1;
    return c;
  }
};

TEST(Metrics, GivenDetectionsThenCoverageCountsDistinctTrueContourCells) {
  Fixture f;
  MetricsAccumulator m(f.geometry, f.contour());
  m.onDetection(10.0, core::Point2(55.0, 5.0));
  m.onDetection(11.0, core::Point2(56.0, 6.0));   // same cell again
  m.onDetection(12.0, core::Point2(55.0, 15.0));  // row 1
  m.onDetection(13.0, core::Point2(75.0, 15.0));  // two columns off: not near
  const Metrics out = m.finish(3, 3);
  EXPECT_DOUBLE_EQ(out.contour_coverage, 0.2);
  EXPECT_EQ(out.contour_cells, 10);
  EXPECT_EQ(out.contour_cells_mapped, 2);
  EXPECT_NEAR(out.feature_precision, 2.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(out.time_to_first_detection_s, 10.0);
}

TEST(Metrics, GivenTheBehaviorsOwnMapThenItsPrecisionAndCoverageAgainstTheTrueContour) {
  // The behavior's map (its navigation frame) is judged as it stands, whatever the true
  // points of its detections: 4 cells on column 5 (contour), 1 on column 6 (near), 1 on 8.
  Fixture f;
  MetricsAccumulator m(f.geometry, f.contour());
  std::vector<std::uint8_t> map(static_cast<std::size_t>(f.geometry.cellCount()), 0);
  for (int row = 0; row < 4; ++row) map[static_cast<std::size_t>(f.geometry.index({5, row}))] = 1;
  map[static_cast<std::size_t>(f.geometry.index({6, 7}))] = 1;
  map[static_cast<std::size_t>(f.geometry.index({8, 7}))] = 1;
  Metrics out = m.finish(6, 6);
  m.judgeBehaviorMap(map, &out);
  EXPECT_NEAR(out.map_precision, 5.0 / 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(out.map_contour_coverage, 0.4);
  EXPECT_DOUBLE_EQ(out.contour_coverage, 0.0) << "no true-position detection";
  m.judgeBehaviorMap(std::vector<std::uint8_t>(map.size(), 0), &out);
  EXPECT_DOUBLE_EQ(out.map_precision, 0.0);
  EXPECT_DOUBLE_EQ(out.map_contour_coverage, 0.0);
}

TEST(Metrics, GivenSteadyTrackingThenRateCountsCellsUntilNinetyPercent) {
  Fixture f;
  MetricsAccumulator m(f.geometry, f.contour());
  m.onTick(50.0, core::Point2(5.0, 5.0), core::Point2(5.0, 5.0), core::Point2(5.0, 5.0), 1.0);
  m.onDetection(80.0, core::Point2(95.0, 95.0));  // off the contour: the first detection
  // One new contour cell every 360 s from t = 80 s: 10 cells per hour.
  for (int row = 0; row < 10; ++row) {
    const double t = 80.0 + 360.0 * row;
    m.onDetection(t, core::Point2(55.0, 10.0 * row + 5.0));
    m.onDetection(t + 1.0, core::Point2(56.0, 10.0 * row + 4.0));  // the same cell: no count
  }
  m.onTick(7200.0, core::Point2(5.0, 5.0), core::Point2(5.0, 5.0), core::Point2(5.0, 5.0), 1.0);
  const Metrics out = m.finish(0, 0);
  // 9 of 10 cells (0.9) at 80 + 8 * 360 = 2960 s; the tenth, later, does not count.
  EXPECT_DOUBLE_EQ(out.time_to_90pct_s, 2960.0);
  EXPECT_NEAR(out.tracking_rate_cells_per_h, 9.0 / ((2960.0 - 80.0) / 3600.0), 1e-9);
  EXPECT_GT(out.tracking_rate_cells_per_h, 10.0);  // 11.25: faster than the steady 10/h
  EXPECT_LT(out.tracking_rate_cells_per_h, 12.0);
  EXPECT_DOUBLE_EQ(out.contour_coverage, 1.0);
}

TEST(Metrics, GivenCoverageNeverAtNinetyPercentThenRateRunsToTheMissionEnd) {
  Fixture f;
  MetricsAccumulator m(f.geometry, f.contour());
  for (int row = 0; row < 5; ++row)
    m.onDetection(100.0 + 10.0 * row, core::Point2(55.0, 10.0 * row + 5.0));
  m.onTick(7300.0, core::Point2(5.0, 5.0), core::Point2(5.0, 5.0), core::Point2(5.0, 5.0), 1.0);
  const Metrics out = m.finish(0, 0);
  EXPECT_DOUBLE_EQ(out.time_to_90pct_s, -1.0);
  EXPECT_NEAR(out.tracking_rate_cells_per_h, 5.0 / 2.0, 1e-9);  // 5 cells over 2 h

  MetricsAccumulator never(f.geometry, f.contour());
  never.onTick(3600.0, core::Point2(5.0, 5.0), core::Point2(5.0, 5.0), core::Point2(5.0, 5.0), 1.0);
  const Metrics none = never.finish(0, 0);
  EXPECT_DOUBLE_EQ(none.time_to_90pct_s, -1.0);
  EXPECT_DOUBLE_EQ(none.tracking_rate_cells_per_h, -1.0);
}

TEST(Metrics, GivenTrackThenPathTimeOnTargetRevisitsAndNavErrors) {
  Fixture f;
  MetricsAccumulator m(f.geometry, f.contour());
  // 100 s going East along row 0 at 1 m/s: x = 0..100; cells 4, 5, 6 are within one cell (30 s).
  for (int i = 0; i <= 100; ++i) {
    const double x = std::min(99.9, static_cast<double>(i));
    m.onTick(i, core::Point2(x, 5.0), core::Point2(x, 5.0 + 0.1 * i),
             core::Point2(x, 5.0 + 0.1 * i), 1.0);
  }
  Metrics out = m.finish(0, 10);
  EXPECT_NEAR(out.path_length_m, 99.9, 1e-9);
  EXPECT_NEAR(out.time_on_target, 30.0 / 100.0, 0.02);
  EXPECT_DOUBLE_EQ(out.revisit_ratio, 1.0);
  EXPECT_NEAR(out.nav_error_final_m, 10.0, 1e-9);
  EXPECT_NEAR(out.nav_error_max_m, 10.0, 1e-9);
  // Back West over the same cells: every entry is a revisit.
  for (int i = 101; i <= 200; ++i) {
    m.onTick(i, core::Point2(200.0 - i, 5.0), core::Point2(200.0 - i, 5.0),
             core::Point2(200.0 - i, 5.0), 1.0);
  }
  out = m.finish(0, 10);
  EXPECT_NEAR(out.revisit_ratio, 2.0, 0.11);
  EXPECT_DOUBLE_EQ(out.time_to_first_detection_s, -1.0);
  EXPECT_FALSE(out.grounded);
}

TEST(Metrics, GivenTrueDepthsThenCrossingsMarkTheContourCellsTheTrackCrossedOnce) {
  Fixture f;
  MetricsAccumulator m(f.geometry, f.contour());
  // The bottom deepens eastward: depth = x / 10, so the 5.5 m level lies at x = 55 (column 5).
  const auto depth = [](const core::Point2& p) { return p.x() / 10.0; };
  const auto pass = [&](double y, double x0, double x1) {
    // Each pass starts afresh (a NaN sample: no side known), so the jump between passes is
    // not taken for a crossing.
    m.onTrueDepth(core::Point2(x0, y), std::numeric_limits<double>::quiet_NaN(), 5.5);
    for (int i = 0; i <= 100; ++i) {
      const core::Point2 p(x0 + (x1 - x0) * i / 100.0, y);
      m.onTrueDepth(p, depth(p), 5.5);
    }
  };
  pass(5.0, 40.0, 70.0);   // row 0: crosses at x = 55
  pass(5.0, 70.0, 40.0);   // row 0 again: the same cell, counted once
  pass(25.0, 40.0, 70.0);  // row 2
  pass(45.0, 40.0, 50.0);  // row 4: stays shallower, no crossing
  // Over land (NaN) the track loses its previous side: no crossing is invented across it.
  m.onTrueDepth(core::Point2(50.0, 65.0), depth(core::Point2(50.0, 65.0)), 5.5);
  m.onTrueDepth(core::Point2(55.0, 65.0), std::numeric_limits<double>::quiet_NaN(), 5.5);
  m.onTrueDepth(core::Point2(60.0, 65.0), depth(core::Point2(60.0, 65.0)), 5.5);
  // A crossing outside the contour cells (level 7.5 at x = 75, column 7) is not counted.
  m.onTrueDepth(core::Point2(70.0, 85.0), std::numeric_limits<double>::quiet_NaN(), 7.5);
  for (int i = 0; i <= 10; ++i) {
    const core::Point2 p(70.0 + i, 85.0);
    m.onTrueDepth(p, depth(p), 7.5);
  }
  const Metrics out = m.finish(0, 0);
  EXPECT_EQ(out.contour_cells_crossed, 2);
  EXPECT_DOUBLE_EQ(out.contour_crossed, 0.2);
  EXPECT_EQ(out.contour_cells_mapped, 0);  // crossing is not detecting
}

}  // namespace
}  // namespace trench_finder::mission
