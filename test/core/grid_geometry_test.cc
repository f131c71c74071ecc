// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/grid_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace trench_finder::core {
namespace {

const Box2 kTableIZone{200.0, 200.0, 2000.0, 1600.0};  // 1800 m x 1400 m

TEST(GridGeometry, GivenTableIZoneWhenTenMetreCellsThenExactly180By140) {
  const GridGeometry g(kTableIZone, 10.0);
  EXPECT_EQ(g.cols(), 180);
  EXPECT_EQ(g.rows(), 140);
  EXPECT_EQ(g.cellCount(), 180 * 140);
  EXPECT_DOUBLE_EQ(g.cellSize_m(), 10.0);
}

TEST(GridGeometry, GivenExtentWithFloatingNoiseWhenCountingCellsThenNoExtraCell) {
  // 0.1 + 0.2 = 0.30000000000000004: a naive ceil(0.3.../0.1) gives 4.
  const GridGeometry g(Box2{0.0, 0.0, 0.1 + 0.2, 0.7}, 0.1);
  EXPECT_EQ(g.cols(), 3);
  EXPECT_EQ(g.rows(), 7);
}

TEST(GridGeometry, GivenExtentNotAMultipleWhenCountingCellsThenLastCellOverhangs) {
  const GridGeometry g(Box2{0.0, 0.0, 105.0, 20.0}, 10.0);
  EXPECT_EQ(g.cols(), 11);
  EXPECT_EQ(g.rows(), 2);
  // The overhanging last column still contains points up to its own east edge.
  Cell c;
  ASSERT_TRUE(g.cellAt(Point2(105.0, 5.0), &c));
  EXPECT_EQ(c.col, 10);
  ASSERT_TRUE(g.cellAt(Point2(110.0, 5.0), &c));
  EXPECT_EQ(c.col, 10);
  EXPECT_FALSE(g.cellAt(Point2(110.001, 5.0), &c));
  EXPECT_DOUBLE_EQ(g.cellCentre(Cell{10, 0}).x(), 105.0);
}

TEST(GridGeometry, GivenEveryCellWhenCentreLookedUpThenRoundTrips) {
  const GridGeometry g(kTableIZone, 10.0);
  for (int row = 0; row < g.rows(); ++row) {
    for (int col = 0; col < g.cols(); ++col) {
      const Cell c{col, row};
      Cell back{-1, -1};
      ASSERT_TRUE(g.cellAt(g.cellCentre(c), &back));
      ASSERT_EQ(back, c);
      ASSERT_EQ(g.cellOf(g.index(c)), c);
    }
  }
  EXPECT_EQ(g.index(Cell{179, 139}), g.cellCount() - 1);
}

TEST(GridGeometry, GivenCellZeroWhenCentreThenHalfACellInsideTheSouthWestCorner) {
  const GridGeometry g(kTableIZone, 10.0);
  const Point2 p = g.cellCentre(Cell{0, 0});
  EXPECT_DOUBLE_EQ(p.x(), 205.0);
  EXPECT_DOUBLE_EQ(p.y(), 205.0);
  const Point2 q = g.cellCentre(Cell{3, 7});
  EXPECT_DOUBLE_EQ(q.x(), 235.0);
  EXPECT_DOUBLE_EQ(q.y(), 275.0);
}

TEST(GridGeometry, GivenPointsOnZoneEdgesWhenCellAtThenEdgeCellsAndEastNorthEdgeInLastCell) {
  const GridGeometry g(kTableIZone, 10.0);
  Cell c;
  ASSERT_TRUE(g.cellAt(Point2(200.0, 200.0), &c));
  EXPECT_EQ(c, (Cell{0, 0}));
  ASSERT_TRUE(g.cellAt(Point2(2000.0, 1600.0), &c));
  EXPECT_EQ(c, (Cell{179, 139}));
  ASSERT_TRUE(g.cellAt(Point2(2000.0, 200.0), &c));
  EXPECT_EQ(c, (Cell{179, 0}));
  ASSERT_TRUE(g.cellAt(Point2(200.0, 1600.0), &c));
  EXPECT_EQ(c, (Cell{0, 139}));
  // An interior cell boundary belongs to the cell east/north of it.
  ASSERT_TRUE(g.cellAt(Point2(210.0, 220.0), &c));
  EXPECT_EQ(c, (Cell{1, 2}));
}

TEST(GridGeometry, GivenPointsJustOffTheGridWhenCellAtThenFalseAndOutputUntouched) {
  const GridGeometry g(kTableIZone, 10.0);
  const Cell sentinel{-7, -9};
  for (const Point2& p : {Point2(199.999, 800.0), Point2(2000.001, 800.0), Point2(700.0, 199.999),
                          Point2(700.0, 1600.001), Point2(-1e300, 1e300)}) {
    Cell c = sentinel;
    EXPECT_FALSE(g.cellAt(p, &c)) << p.transpose();
    EXPECT_EQ(c, sentinel);
  }
}

TEST(GridGeometry, GivenNonFinitePointWhenCellAtThenFalseAndOutputUntouched) {
  const GridGeometry g(kTableIZone, 10.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Cell sentinel{-7, -9};
  for (const Point2& p : {Point2(nan, 800.0), Point2(700.0, nan), Point2(inf, 800.0),
                          Point2(700.0, -inf), Point2(nan, nan)}) {
    Cell c = sentinel;
    EXPECT_FALSE(g.cellAt(p, &c));
    EXPECT_EQ(c, sentinel);
  }
  EXPECT_FALSE(g.cellAt(Point2(700.0, 800.0), nullptr));
}

TEST(GridGeometry, GivenCellsWhenContainsThenOnlyInsideBounds) {
  const GridGeometry g(kTableIZone, 10.0);
  EXPECT_TRUE(g.contains(Cell{0, 0}));
  EXPECT_TRUE(g.contains(Cell{179, 139}));
  EXPECT_FALSE(g.contains(Cell{180, 0}));
  EXPECT_FALSE(g.contains(Cell{0, 140}));
  EXPECT_FALSE(g.contains(Cell{-1, 0}));
  EXPECT_FALSE(g.contains(Cell{0, -1}));
}

TEST(GridGeometry, GivenInvalidInputWhenConstructedThenEmptyGridRejectingEveryPoint) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const GridGeometry bad_cell(kTableIZone, 0.0);
  const GridGeometry nan_cell(kTableIZone, nan);
  const GridGeometry inverted(Box2{2000.0, 200.0, 200.0, 1600.0}, 10.0);
  const GridGeometry nan_zone(Box2{nan, 200.0, 2000.0, 1600.0}, 10.0);
  const GridGeometry default_grid;
  for (const GridGeometry* g : {&bad_cell, &nan_cell, &inverted, &nan_zone, &default_grid}) {
    EXPECT_EQ(g->cellCount(), 0);
    Cell c;
    EXPECT_FALSE(g->cellAt(Point2(700.0, 800.0), &c));
    EXPECT_FALSE(g->contains(Cell{0, 0}));
    EXPECT_EQ(g->cellOf(5), (Cell{0, 0}));  // no division by zero
  }
}

TEST(GridGeometry, GivenCellLargerThanZoneWhenConstructedThenOneCell) {
  const GridGeometry g(Box2{0.0, 0.0, 5.0, 5.0}, 10.0);
  EXPECT_EQ(g.cols(), 1);
  EXPECT_EQ(g.rows(), 1);
  Cell c;
  EXPECT_TRUE(g.cellAt(Point2(5.0, 5.0), &c));
  EXPECT_TRUE(g.cellAt(Point2(9.0, 9.0), &c));  // inside the single overhanging cell
}

}  // namespace
}  // namespace trench_finder::core
