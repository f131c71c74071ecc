// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/sim/contour.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace trench_finder::sim {
namespace {

#ifndef TRENCH_FINDER_SOURCE_DIR
#define TRENCH_FINDER_SOURCE_DIR "."
#endif

constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();

// A grid whose cell centres hold f(x, y).
template <typename F>
Bathymetry sampled(int rows, int cols, double cell, double x0, double y0, F f) {
  std::vector<float> v(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double x = x0 + (c + 0.5) * cell;
      const double y = y0 + (rows - r - 0.5) * cell;
      v[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
        static_cast<std::size_t>(c)] = static_cast<float>(f(x, y));
    }
  }
  return Bathymetry(rows, cols, cell, x0, y0, std::move(v), "sampled");
}

// A bowl 10 m deep at (cx, cy), depth falling linearly with the radius: the `level` contour is
// the circle of radius (10 - level) / slope.
Bathymetry bowl(double cx, double cy, double slope, double x0, double y0) {
  return sampled(80, 90, 10.0, x0, y0,
                 [=](double x, double y) { return 10.0 - slope * std::hypot(x - cx, y - cy); });
}

// Twice the signed area (shoelace): positive for counter-clockwise.
double signedArea(const Polyline& line) {
  double a = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i) {
    a += line[i - 1].x() * line[i].y() - line[i].x() * line[i - 1].y();
  }
  return 0.5 * a;
}

TEST(ContourLines, GivenCircularBowlWhenTracedThenOneClosedCounterClockwiseLoopOfCircleLength) {
  const double radius = 300.0;
  const double slope = 0.01;  // 10 m at the centre, 7 m at 300 m
  const core::Point2 centre(400.0, 350.0);
  const Bathymetry grid = bowl(centre.x(), centre.y(), slope, -50.0, -30.0);
  const std::vector<Polyline> lines = contourLines(grid, 10.0 - slope * radius);
  ASSERT_EQ(lines.size(), 1u);
  const Polyline& loop = lines.front();
  ASSERT_GT(loop.size(), 50u);
  EXPECT_EQ(loop.front(), loop.back());  // closed, bit for bit
  EXPECT_NEAR(totalLength_m(lines), 2.0 * core::kPi * radius, 0.02 * 2.0 * core::kPi * radius);
  // Deeper water on the left: a loop around a pit runs counter-clockwise.
  EXPECT_GT(signedArea(loop), 0.9 * core::kPi * radius * radius);
  // Every vertex lies on the circle (in the grid's frame, offset origin included).
  for (const core::Point2& p : loop) EXPECT_NEAR((p - centre).norm(), radius, 2.0);
}

TEST(ContourLines, GivenRawValuesWhenTracedThenSameAsBathymetryOverload) {
  const Bathymetry grid = bowl(300.0, 300.0, 0.02, 0.0, 0.0);
  const core::Box2 e = grid.extent();
  const auto a = contourLines(grid, 7.0);
  const auto b = contourLines(grid.data(), grid.rows(), grid.cols(), grid.cellSize_m(), e.west_m,
                              e.south_m, 7.0);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a.front(), b.front());
}

TEST(ContourLines, GivenPlaneCrossingTheGridWhenTracedThenOneOpenStraightLineDeepSideLeft) {
  // depth = 0.01 x + 3: deeper to the east; the 5.55 m contour is the line x = 255.
  const Bathymetry grid =
      sampled(30, 50, 10.0, 0.0, 0.0, [](double x, double) { return 0.01 * x + 3.0; });
  const std::vector<Polyline> lines = contourLines(grid, 5.55);
  ASSERT_EQ(lines.size(), 1u);
  const Polyline& line = lines.front();
  EXPECT_NE(line.front(), line.back());
  for (const core::Point2& p : line) EXPECT_NEAR(p.x(), 255.0, 1e-3);
  // From the northmost to the southmost cell centre row: 29 cells of 10 m.
  EXPECT_NEAR(totalLength_m(lines), 290.0, 1e-3);
  // Deeper (east) on the left means running south.
  EXPECT_GT(line.front().y(), line.back().y());
}

TEST(ContourLines, GivenNoDataOnTheLoopWhenTracedThenLineOpensAtTheGap) {
  Bathymetry whole = bowl(400.0, 350.0, 0.01, 0.0, 0.0);
  std::vector<float> values = whole.data();
  // Knock out the cell nearest the contour at the east end of the bowl: (700, 350).
  const int col = 70;
  const int row = whole.rows() - 1 - 35;
  values[static_cast<std::size_t>(row) * static_cast<std::size_t>(whole.cols()) +
         static_cast<std::size_t>(col)] = kNaNf;
  const Bathymetry holed(whole.rows(), whole.cols(), 10.0, 0.0, 0.0, values);
  const std::vector<Polyline> closed = contourLines(whole, 7.0);
  const std::vector<Polyline> open = contourLines(holed, 7.0);
  ASSERT_EQ(closed.size(), 1u);
  ASSERT_EQ(open.size(), 1u);
  EXPECT_NE(open.front().front(), open.front().back());
  // The 4 squares around the NaN cell are skipped: about 20 m of line is lost.
  const double lost = totalLength_m(closed) - totalLength_m(open);
  EXPECT_GT(lost, 10.0);
  EXPECT_LT(lost, 30.0);
  // The gap is at the knocked-out cell.
  EXPECT_GT((open.front().front() - core::Point2(705.0, 355.0)).norm(), 4.0);
  EXPECT_LT((open.front().front() - core::Point2(705.0, 355.0)).norm(), 25.0);
}

TEST(ContourLines, GivenSaddleSquareWhenMeanDecidesThenCornersSeparatedConsistently) {
  // One square: north-west 1, north-east 0, south-west 0, south-east 1 (row 0 north).
  // Corner centres: NW (5, 15), NE (15, 15), SW (5, 5), SE (15, 5).
  const std::vector<float> v = {1.0F, 0.0F, 0.0F, 1.0F};
  const core::Point2 ne(15.0, 15.0);
  const core::Point2 sw(5.0, 5.0);
  const core::Point2 nw(5.0, 15.0);
  const core::Point2 se(15.0, 5.0);
  const auto near = [](const Polyline& l, const core::Point2& corner) {
    return (0.5 * (l.front() + l.back()) - corner).norm() < 5.0;
  };
  // Mean 0.5 >= 0.4: the deep diagonal NW-SE is connected; the shallow NE and SW corners are cut
  // off.
  const auto deep = contourLines(v, 2, 2, 10.0, 0.0, 0.0, 0.4);
  ASSERT_EQ(deep.size(), 2u);
  EXPECT_TRUE((near(deep[0], ne) && near(deep[1], sw)) || (near(deep[0], sw) && near(deep[1], ne)));
  // Mean 0.5 < 0.6: the deep corners NW and SE are isolated.
  const auto shallow = contourLines(v, 2, 2, 10.0, 0.0, 0.0, 0.6);
  ASSERT_EQ(shallow.size(), 2u);
  EXPECT_TRUE((near(shallow[0], nw) && near(shallow[1], se)) ||
              (near(shallow[0], se) && near(shallow[1], nw)));
  // Either way each segment keeps the deep side on its left: the corner it cuts off is on its
  // right when that corner is shallow (mean deep) and on its left when it is deep.
  const std::vector<core::Point2> corners = {ne, sw, nw, se};
  for (const auto* set : {&deep, &shallow}) {
    for (const Polyline& l : *set) {
      ASSERT_EQ(l.size(), 2u);
      const core::Point2 d = l.back() - l.front();
      const core::Point2 mid = 0.5 * (l.front() + l.back());
      const core::Point2 corner = *std::min_element(
          corners.begin(), corners.end(), [&](const core::Point2& a, const core::Point2& b) {
            return (a - mid).norm() < (b - mid).norm();
          });
      const core::Point2 to_corner = corner - mid;
      const double cross =
          d.x() * to_corner.y() - d.y() * to_corner.x();  // > 0: corner on the left
      if (set == &deep) {
        EXPECT_LT(cross, 0.0);
      } else {
        EXPECT_GT(cross, 0.0);
      }
    }
  }
}

TEST(ContourLines, GivenSaddleBetweenTwoPitsWhenTracedThenLoopsShareNoPointAndAllClosed) {
  // Two Gaussian pits whose 7 m loops nearly touch: saddle squares between them.
  const Bathymetry grid = sampled(40, 60, 10.0, 0.0, 0.0, [](double x, double y) {
    const double a = std::exp(-(std::pow(x - 200.0, 2) + std::pow(y - 200.0, 2)) / 6000.0);
    const double b = std::exp(-(std::pow(x - 360.0, 2) + std::pow(y - 200.0, 2)) / 6000.0);
    return 4.0 + 4.0 * (a + b);
  });
  for (double level : {5.0, 6.0, 6.5, 7.0, 7.5}) {
    const std::vector<Polyline> lines = contourLines(grid, level);
    ASSERT_FALSE(lines.empty()) << level;
    for (const Polyline& l : lines) EXPECT_EQ(l.front(), l.back()) << level;
    EXPECT_LE(lines.size(), 2u) << level;
  }
  // Deep levels: two separate loops; shallow: one around both.
  EXPECT_EQ(contourLines(grid, 7.5).size(), 2u);
  EXPECT_EQ(contourLines(grid, 5.0).size(), 1u);
}

TEST(ContourLines, GivenDegenerateInputWhenTracedThenNoLines) {
  const std::vector<float> v = {1.0F, 2.0F, 3.0F, 4.0F};
  EXPECT_TRUE(contourLines(v, 2, 2, 10.0, 0.0, 0.0, 10.0).empty());  // level above everything
  EXPECT_TRUE(contourLines(v, 2, 2, 10.0, 0.0, 0.0, 0.0).empty());   // level below everything
  EXPECT_TRUE(contourLines(v, 2, 3, 10.0, 0.0, 0.0, 2.5).empty());   // size mismatch
  EXPECT_TRUE(contourLines(v, 1, 4, 10.0, 0.0, 0.0, 2.5).empty());   // a single row
  EXPECT_TRUE(contourLines(v, 2, 2, 0.0, 0.0, 0.0, 2.5).empty());    // no cell size
  EXPECT_TRUE(
      contourLines(v, 2, 2, 10.0, 0.0, 0.0, std::numeric_limits<double>::quiet_NaN()).empty());
  EXPECT_EQ(contourLines(v, 2, 2, 10.0, 0.0, 0.0, 2.5).size(), 1u);
  const std::vector<float> with_nan = {1.0F, kNaNf, 3.0F, 4.0F};
  EXPECT_TRUE(contourLines(with_nan, 2, 2, 10.0, 0.0, 0.0, 2.5).empty());
  EXPECT_TRUE(contourLines(Bathymetry(), 7.0).empty());
}

TEST(TotalLength, GivenPolylinesThenSumOfSegmentLengths) {
  const Polyline triangle = {{0.0, 0.0}, {3.0, 0.0}, {3.0, 4.0}, {0.0, 0.0}};
  const Polyline single = {{1.0, 1.0}};
  EXPECT_DOUBLE_EQ(totalLength_m({triangle}), 12.0);
  EXPECT_DOUBLE_EQ(totalLength_m({triangle, single, triangle}), 24.0);
  EXPECT_DOUBLE_EQ(totalLength_m({}), 0.0);
}

// ---------------------------------------------------------------------------
// contourCells
// ---------------------------------------------------------------------------

TEST(ContourCells, GivenStraightContourWhenMarkedThenExactlyTheCrossedColumn) {
  // depth = 0.01 x + 3; the 5.55 m contour is x = 255, inside map column (255 - 100) / 10 = 15.
  const Bathymetry grid =
      sampled(30, 50, 10.0, 0.0, 0.0, [](double x, double) { return 0.01 * x + 3.0; });
  const core::GridGeometry geometry(core::Box2{100.0, 50.0, 400.0, 250.0}, 10.0);
  const std::vector<std::uint8_t> cells = contourCells(grid, geometry, 5.55);
  ASSERT_EQ(cells.size(), static_cast<std::size_t>(geometry.cellCount()));
  int marked = 0;
  for (int i = 0; i < geometry.cellCount(); ++i) {
    const core::Cell c = geometry.cellOf(i);
    EXPECT_EQ(cells[static_cast<std::size_t>(i)], c.col == 15 ? 1 : 0) << c.col << "," << c.row;
    marked += cells[static_cast<std::size_t>(i)];
  }
  EXPECT_EQ(marked, geometry.rows());
  // Only the corners sampled: still the same column.
  EXPECT_EQ(contourCells(grid, geometry, 5.55, 0), cells);
}

TEST(ContourCells, GivenCircleWhenMarkedThenCellsHugTheCircleAndAreConnected) {
  const double radius = 300.0;
  const core::Point2 centre(400.0, 350.0);
  const Bathymetry grid = bowl(centre.x(), centre.y(), 0.01, 0.0, 0.0);
  const core::GridGeometry geometry(core::Box2{0.0, 0.0, 900.0, 800.0}, 10.0);
  const std::vector<std::uint8_t> cells = contourCells(grid, geometry, 7.0);
  int marked = 0;
  for (int i = 0; i < geometry.cellCount(); ++i) {
    if (cells[static_cast<std::size_t>(i)] == 0) continue;
    ++marked;
    const double r = (geometry.cellCentre(geometry.cellOf(i)) - centre).norm();
    EXPECT_LT(std::fabs(r - radius), 10.0 * std::sqrt(0.5) + 1.0);
  }
  // A circle of 1885 m crosses roughly 4/pi * 1885 / 10 = 240 cells of 10 m.
  EXPECT_GT(marked, 200);
  EXPECT_LT(marked, 280);
}

TEST(ContourCells, GivenLandAndOffGridSamplesWhenMarkedThenIgnored) {
  // A plane whose east half is land (NaN): the contour at the coast is not a contour cell.
  const Bathymetry grid = sampled(10, 20, 10.0, 0.0, 0.0, [](double x, double) {
    return x < 100.0 ? 0.01 * x + 3.0 : std::numeric_limits<double>::quiet_NaN();
  });
  // The 3.55 m contour is at x = 55; the map also covers ground past the grid (x > 200).
  const core::GridGeometry geometry(core::Box2{0.0, 0.0, 300.0, 100.0}, 10.0);
  const std::vector<std::uint8_t> cells = contourCells(grid, geometry, 3.55);
  for (int i = 0; i < geometry.cellCount(); ++i) {
    EXPECT_EQ(cells[static_cast<std::size_t>(i)], geometry.cellOf(i).col == 5 ? 1 : 0);
  }
  // The coast (valid water next to no data) never counts, whatever the level.
  const std::vector<std::uint8_t> deep = contourCells(grid, geometry, 50.0);
  for (std::uint8_t c : deep) EXPECT_EQ(c, 0);
}

TEST(ContourCells, GivenDegenerateInputWhenMarkedThenEmptyOrAllZero) {
  const Bathymetry grid = bowl(400.0, 350.0, 0.01, 0.0, 0.0);
  EXPECT_TRUE(contourCells(grid, core::GridGeometry(), 7.0).empty());
  const core::GridGeometry geometry(core::Box2{0.0, 0.0, 900.0, 800.0}, 10.0);
  const auto none = contourCells(grid, geometry, std::numeric_limits<double>::quiet_NaN());
  ASSERT_EQ(none.size(), static_cast<std::size_t>(geometry.cellCount()));
  for (std::uint8_t c : none) EXPECT_EQ(c, 0);
  const auto empty_grid = contourCells(Bathymetry(), geometry, 7.0);
  for (std::uint8_t c : empty_grid) EXPECT_EQ(c, 0);
}

// ---------------------------------------------------------------------------
// The shipped real grid
// ---------------------------------------------------------------------------

TEST(ContourLines, GivenMerimbulaWhenTracedAtSevenMetresThenOneClosedLoopOfAboutThreeAndAHalfKm) {
  Bathymetry grid;
  std::string error;
  ASSERT_TRUE(Bathymetry::loadSidecar(std::string(TRENCH_FINDER_SOURCE_DIR) +
                                          "/data/bathymetry/merimbula_anuga_10m_crop2000x1600/"
                                          "merimbula_anuga_10m_crop2000x1600.yaml",
                                      {}, &grid, &error))
      << error;
  const std::vector<Polyline> lines = contourLines(grid, 7.0);
  std::vector<const Polyline*> loops;
  for (const Polyline& l : lines) {
    if (l.front() == l.back() && totalLength_m({l}) > 1000.0) loops.push_back(&l);
  }
  ASSERT_EQ(loops.size(), 1u);
  const double length = totalLength_m({*loops.front()});
  EXPECT_GT(length, 3300.0);
  EXPECT_LT(length, 3700.0);
  const core::Box2 zone{0.0, 0.0, 2000.0, 1600.0};
  for (const core::Point2& p : *loops.front()) EXPECT_TRUE(zone.contains(p));
  EXPECT_GT(signedArea(*loops.front()), 0.0);  // around a deep basin
}

}  // namespace
}  // namespace trench_finder::sim
