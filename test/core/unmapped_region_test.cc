// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/unmapped_region.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace trench_finder::core {
namespace {

const Box2 kTableIZone{200.0, 200.0, 2000.0, 1600.0};  // 180 x 140 cells of 10 m
constexpr double kCell = 10.0;

struct Fixture {
  explicit Fixture(const Box2& zone = kTableIZone, double cell = kCell) : geometry(zone, cell) {
    maps.init(geometry);
    finder.init(geometry);
  }
  void visitColumn(int col) {
    for (int row = 0; row < geometry.rows(); ++row) maps.markVisited(Cell{col, row});
  }
  GridGeometry geometry;
  FeatureMaps maps;
  UnmappedRegionFinder finder;
};

/// Brute force: the largest distance [cells] from a free cell's centre to the nearest mapped
/// cell centre, the ring just outside the grid counting as mapped.
double bruteForceRadiusCells(const Fixture& f) {
  const int cols = f.geometry.cols();
  const int rows = f.geometry.rows();
  double best = 0.0;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const Cell cell{c, r};
      if (f.maps.visited(cell) || f.finder.covered(cell)) continue;
      double nearest2 = std::numeric_limits<double>::infinity();
      for (int r2 = -1; r2 <= rows; ++r2) {
        for (int c2 = -1; c2 <= cols; ++c2) {
          const Cell o{c2, r2};
          const bool mapped = !f.geometry.contains(o) || f.maps.visited(o) || f.finder.covered(o);
          if (!mapped) continue;
          const double dc = c2 - c;
          const double dr = r2 - r;
          nearest2 = std::min(nearest2, dc * dc + dr * dr);
        }
      }
      best = std::max(best, std::sqrt(nearest2));
    }
  }
  return best;
}

TEST(UnmappedRegionFinder, GivenEmptyMapWhenFindThenZoneCentreAndHalfTheShorterSide) {
  Fixture f;
  UnmappedRegion region;
  ASSERT_TRUE(f.finder.find(f.maps, 0.0, &region));
  const Point2 zone_centre = kTableIZone.centre();  // (1100, 900)
  EXPECT_NEAR(region.centre_m.x(), zone_centre.x(), kCell);
  EXPECT_NEAR(region.centre_m.y(), zone_centre.y(), kCell);
  EXPECT_NEAR(region.radius_m, 0.5 * kTableIZone.height_m(), kCell);  // 700 m
  EXPECT_EQ(f.geometry.cellCentre(region.centre_cell), region.centre_m);
}

TEST(UnmappedRegionFinder, GivenVisitedColumnWhenFindThenCentreOfTheLargerSide) {
  Fixture f;
  f.visitColumn(120);  // west side: columns 0..119 (1200 m); east side: 121..179 (590 m)
  UnmappedRegion region;
  ASSERT_TRUE(f.finder.find(f.maps, 0.0, &region));
  const double west_side_centre_x = 200.0 + 600.0;
  EXPECT_NEAR(region.centre_m.x(), west_side_centre_x, kCell);
  EXPECT_NEAR(region.centre_m.y(), kTableIZone.centre().y(), kCell);
  EXPECT_NEAR(region.radius_m, 600.0, kCell);  // limited by the column and the west edge

  // Mirror: the column near the west edge makes the east side the larger one.
  Fixture g;
  g.visitColumn(40);  // east side: columns 41..179, centre x = 610 + 695 = 1305
  ASSERT_TRUE(g.finder.find(g.maps, 0.0, &region));
  EXPECT_NEAR(region.centre_m.x(), 1305.0, kCell);
  EXPECT_NEAR(region.radius_m, 700.0, kCell);  // limited by the north and south edges
}

TEST(UnmappedRegionFinder, GivenCoveredDiscWhenFindThenNewCentreOutsideIt) {
  Fixture f;
  const Point2 centre = kTableIZone.centre();
  f.finder.markCovered(centre, 300.0);
  Cell c;
  ASSERT_TRUE(f.geometry.cellAt(centre, &c));
  EXPECT_TRUE(f.finder.covered(c));
  UnmappedRegion region;
  ASSERT_TRUE(f.finder.find(f.maps, 0.0, &region));
  EXPECT_GT((region.centre_m - centre).norm(), 300.0);
  EXPECT_FALSE(f.finder.covered(region.centre_cell));
  EXPECT_FALSE(f.maps.visited(region.centre_cell)) << "covering does not touch the maps";
  EXPECT_LT(region.radius_m, 700.0 - kCell) << "the empty zone's best disc is gone";
  EXPECT_GE(region.radius_m, 300.0 - kCell) << "e.g. the 600 m strip east of the disc";
}

TEST(UnmappedRegionFinder, GivenMarkCoveredWhenCheckedThenExactlyTheCellsWhoseCentresAreInside) {
  Fixture f(Box2{0.0, 0.0, 200.0, 200.0}, kCell);
  const Point2 centre(95.0, 102.0);
  const double radius = 37.0;
  f.finder.markCovered(centre, radius);
  int covered = 0;
  for (int i = 0; i < f.geometry.cellCount(); ++i) {
    const Cell c = f.geometry.cellOf(i);
    const bool inside = (f.geometry.cellCentre(c) - centre).norm() <= radius;
    EXPECT_EQ(f.finder.covered(c), inside) << c.col << "," << c.row;
    covered += inside ? 1 : 0;
  }
  EXPECT_GT(covered, 30);
  EXPECT_FALSE(f.finder.covered(Cell{-1, 0}));
  EXPECT_FALSE(f.finder.covered(Cell{0, 20}));
}

TEST(UnmappedRegionFinder, GivenDiscOverlappingTheEdgeWhenMarkCoveredThenClippedToTheGrid) {
  Fixture f(Box2{0.0, 0.0, 100.0, 100.0}, kCell);
  f.finder.markCovered(Point2(-20.0, 50.0), 35.0);  // centre off the grid
  EXPECT_TRUE(f.finder.covered(Cell{0, 5}));
  EXPECT_FALSE(f.finder.covered(Cell{2, 5}));
  f.finder.markCovered(Point2(50.0, 50.0), std::numeric_limits<double>::infinity());
  for (int i = 0; i < f.geometry.cellCount(); ++i) {
    EXPECT_TRUE(f.finder.covered(f.geometry.cellOf(i)));
  }
}

TEST(UnmappedRegionFinder, GivenBadCoverInputWhenMarkCoveredThenNothingCovered) {
  Fixture f(Box2{0.0, 0.0, 100.0, 100.0}, kCell);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  f.finder.markCovered(Point2(nan, 50.0), 30.0);
  f.finder.markCovered(Point2(50.0, 50.0), nan);
  f.finder.markCovered(Point2(50.0, 50.0), -5.0);
  f.finder.markCovered(Point2(1e6, 1e6), 30.0);
  for (int i = 0; i < f.geometry.cellCount(); ++i) {
    EXPECT_FALSE(f.finder.covered(f.geometry.cellOf(i)));
  }
}

TEST(UnmappedRegionFinder, GivenFullyVisitedMapWhenFindThenFalseAndOutputUntouched) {
  Fixture f(Box2{0.0, 0.0, 100.0, 60.0}, kCell);
  for (int i = 0; i < f.geometry.cellCount(); ++i) f.maps.markVisited(f.geometry.cellOf(i));
  UnmappedRegion region;
  region.radius_m = -42.0;
  EXPECT_FALSE(f.finder.find(f.maps, 0.0, &region));
  EXPECT_EQ(region.radius_m, -42.0);
}

TEST(UnmappedRegionFinder, GivenFullyCoveredMapWhenFindThenFalse) {
  Fixture f(Box2{0.0, 0.0, 100.0, 60.0}, kCell);
  f.finder.markCovered(Point2(50.0, 30.0), 1000.0);
  UnmappedRegion region;
  EXPECT_FALSE(f.finder.find(f.maps, 0.0, &region));
  f.finder.clear();
  EXPECT_TRUE(f.finder.find(f.maps, 0.0, &region)) << "clear() forgets the covered cells";
}

TEST(UnmappedRegionFinder, GivenOneFreeCellWhenFindThenThatCellWithRadiusOneCell) {
  Fixture f(Box2{0.0, 0.0, 100.0, 60.0}, kCell);
  const Cell hole{6, 3};
  for (int i = 0; i < f.geometry.cellCount(); ++i) {
    if (f.geometry.cellOf(i) != hole) f.maps.markVisited(f.geometry.cellOf(i));
  }
  UnmappedRegion region;
  ASSERT_TRUE(f.finder.find(f.maps, kCell, &region));
  EXPECT_EQ(region.centre_cell, hole);
  EXPECT_DOUBLE_EQ(region.radius_m, kCell);
  EXPECT_FALSE(f.finder.find(f.maps, kCell + 0.5, &region)) << "below the minimum radius";
  EXPECT_FALSE(f.finder.find(f.maps, std::numeric_limits<double>::quiet_NaN(), &region));
}

TEST(UnmappedRegionFinder, GivenRandomMapsWhenFindThenRadiusEqualsBruteForce) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    Fixture f(Box2{0.0, 0.0, 230.0, 170.0}, kCell);  // 23 x 17
    const int marks = static_cast<int>(rng() % 120);
    for (int i = 0; i < marks; ++i) {
      f.maps.markVisited(Cell{static_cast<int>(rng() % 23), static_cast<int>(rng() % 17)});
    }
    if (trial % 3 == 0) {
      f.finder.markCovered(
          Point2(static_cast<double>(rng() % 230), static_cast<double>(rng() % 170)),
          static_cast<double>(rng() % 60));
    }
    const double expected_cells = bruteForceRadiusCells(f);
    UnmappedRegion region;
    if (expected_cells == 0.0) {
      EXPECT_FALSE(f.finder.find(f.maps, 0.0, &region));
      continue;
    }
    ASSERT_TRUE(f.finder.find(f.maps, 0.0, &region)) << "trial " << trial;
    EXPECT_NEAR(region.radius_m, expected_cells * kCell, 1e-9) << "trial " << trial;
    EXPECT_FALSE(f.maps.visited(region.centre_cell));
    EXPECT_FALSE(f.finder.covered(region.centre_cell));
  }
}

TEST(UnmappedRegionFinder, GivenSymmetricPlateauWhenFindThenDeterministicTieBreak) {
  // 4 x 1 cells: every cell is 1 cell from the north/south ring; the two middle cells are
  // equally near the grid centre, so the lower index (column 1) wins.
  Fixture f(Box2{0.0, 0.0, 40.0, 10.0}, kCell);
  UnmappedRegion region;
  ASSERT_TRUE(f.finder.find(f.maps, 0.0, &region));
  EXPECT_EQ(region.centre_cell, (Cell{1, 0}));
  EXPECT_DOUBLE_EQ(region.radius_m, kCell);
}

TEST(UnmappedRegionFinder, GivenAStripAlongTheEdgeFarFromTracksWhenNoDiscFitsThenTheStripIsFound) {
  // 40 x 4 cells (400 x 40 m): no disc inside the zone is wider than 2 cells, less than the
  // 49.5 m a spiral search asks; the only track is at the west end, so the east end lies
  // 39 cells from it and must still be searched.
  Fixture f(Box2{0.0, 0.0, 400.0, 40.0}, kCell);
  f.visitColumn(0);
  const double min_radius_m = 49.5;
  UnmappedRegion region;
  ASSERT_TRUE(f.finder.find(f.maps, min_radius_m, &region));
  EXPECT_EQ(region.centre_cell.col, 39) << "the cell farthest from the track";
  EXPECT_NEAR(region.radius_m, 390.0, 1e-9);
  // Searched there (covered out to that radius): nothing is left.
  f.finder.markCovered(region.centre_m, region.radius_m);
  EXPECT_FALSE(f.finder.find(f.maps, min_radius_m, &region));
}

TEST(UnmappedRegionFinder, GivenAStripAlongTheEdgeNextToATrackWhenFindThenSearchedAlready) {
  // A 3-cell strip along the south edge with a track along its north side: every strip cell
  // is within 30 m of the track (half a spiral lap is 49.5 m), so the zone is exhausted.
  Fixture f(Box2{0.0, 0.0, 200.0, 100.0}, kCell);
  for (int row = 3; row < f.geometry.rows(); ++row) {
    for (int col = 0; col < f.geometry.cols(); ++col) f.maps.markVisited(Cell{col, row});
  }
  UnmappedRegion region;
  EXPECT_FALSE(f.finder.find(f.maps, 49.5, &region));
  EXPECT_TRUE(f.finder.find(f.maps, 25.0, &region)) << "a smaller minimum keeps it";
  EXPECT_EQ(region.centre_cell.row, 0);
  EXPECT_NEAR(region.radius_m, 30.0, 1e-9);
}

TEST(UnmappedRegionFinder, GivenMapsOfAnotherGridWhenFindThenFalse) {
  Fixture f(Box2{0.0, 0.0, 100.0, 60.0}, kCell);
  FeatureMaps other;
  other.init(GridGeometry(Box2{0.0, 0.0, 50.0, 60.0}, kCell));
  UnmappedRegion region;
  EXPECT_FALSE(f.finder.find(other, 0.0, &region));
  EXPECT_FALSE(f.finder.find(f.maps, 0.0, nullptr));
  UnmappedRegionFinder uninitialised;
  EXPECT_FALSE(uninitialised.find(f.maps, 0.0, &region));
}

}  // namespace
}  // namespace trench_finder::core
