// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/feature_end.h"

#include <gtest/gtest.h>

#include <cmath>

namespace trench_finder::core {
namespace {

const Box2 kZone{0.0, 0.0, 400.0, 300.0};  // 40 x 30 cells of 10 m
constexpr double kCell = 10.0;
constexpr double kLead = 20.0;

struct Fixture {
  Fixture() : geometry(kZone, kCell) {
    maps.init(geometry);
    finder.init(geometry);
  }
  void feature(int col, int row) { maps.markFeature(Cell{col, row}); }
  /// A straight chain along a row, columns [c0, c1].
  void rowChain(int row, int c0, int c1) {
    for (int c = c0; c <= c1; ++c) feature(c, row);
  }
  GridGeometry geometry;
  FeatureMaps maps;
  FeatureEndFinder finder;
};

TEST(FeatureEndFinder, GivenNoFeaturesWhenFindThenNone) {
  Fixture f;
  FeatureEnd end;
  end.cell = Cell{-7, -7};
  EXPECT_FALSE(f.finder.find(f.maps, Point2(100.0, 100.0), kLead, &end));
  EXPECT_EQ(end.cell.col, -7) << "out untouched";
}

TEST(FeatureEndFinder, GivenStraightChainThenOnlyItsTwoTipsAreEnds) {
  Fixture f;
  f.rowChain(15, 10, 25);
  int ends = 0;
  for (int c = 10; c <= 25; ++c) {
    if (f.finder.isEnd(f.maps, Cell{c, 15})) {
      ++ends;
      // Within 3 cells of a tip the neighbours are lopsided too; the interior is not.
      EXPECT_TRUE(c <= 12 || c >= 23) << "column " << c;
    }
  }
  EXPECT_GE(ends, 2);
  Point2 out;
  ASSERT_TRUE(f.finder.isEnd(f.maps, Cell{25, 15}, &out));
  EXPECT_NEAR(out.x(), 1.0, 1e-12) << "the east tip points east";
  EXPECT_NEAR(out.y(), 0.0, 1e-12);
  ASSERT_TRUE(f.finder.isEnd(f.maps, Cell{10, 15}, &out));
  EXPECT_NEAR(out.x(), -1.0, 1e-12);
  EXPECT_FALSE(f.finder.isEnd(f.maps, Cell{17, 15})) << "a cell inside the chain";
  EXPECT_FALSE(f.finder.isEnd(f.maps, Cell{17, 16})) << "not a feature cell";
}

TEST(FeatureEndFinder, GivenClosedSmoothLoopThenNoEnds) {
  Fixture f;
  // A digitised circle of radius 10 cells around cell (20, 15).
  for (int i = 0; i < 720; ++i) {
    const double a = kTwoPi * i / 720.0;
    f.feature(20 + static_cast<int>(std::lround(10.0 * std::cos(a))),
              15 + static_cast<int>(std::lround(10.0 * std::sin(a))));
  }
  FeatureEnd end;
  EXPECT_FALSE(f.finder.find(f.maps, Point2(0.0, 0.0), kLead, &end))
      << "a closed loop has no end; found " << end.cell.col << "," << end.cell.row;
}

TEST(FeatureEndFinder, GivenRightAngledCornerThenItIsAnEndPointingOutward) {
  Fixture f;
  f.rowChain(10, 10, 20);
  for (int r = 10; r <= 20; ++r) f.feature(10, r);
  Point2 out;
  ASSERT_TRUE(f.finder.isEnd(f.maps, Cell{10, 10}, &out)) << "documented: corners qualify";
  EXPECT_NEAR(out.x(), -std::sqrt(0.5), 1e-12) << "away from both legs";
  EXPECT_NEAR(out.y(), -std::sqrt(0.5), 1e-12);
}

TEST(FeatureEndFinder, GivenOneCellGapInAChainThenItsNeighboursAreNoEnds) {
  Fixture f;
  f.rowChain(15, 5, 19);
  f.rowChain(15, 21, 35);  // column 20 never crossed
  for (int c = 8; c <= 32; ++c) {
    EXPECT_FALSE(f.finder.isEnd(f.maps, Cell{c, 15})) << "column " << c;
  }
}

TEST(FeatureEndFinder, GivenJunctionThenNoEndButTheBranchTipIs) {
  Fixture f;
  f.rowChain(15, 5, 35);
  for (int r = 16; r <= 25; ++r) f.feature(20, r);  // a branch north from column 20
  EXPECT_FALSE(f.finder.isEnd(f.maps, Cell{20, 15})) << "junction";
  EXPECT_FALSE(f.finder.isEnd(f.maps, Cell{20, 16})) << "the branch's root";
  Point2 out;
  ASSERT_TRUE(f.finder.isEnd(f.maps, Cell{20, 25}, &out)) << "the branch's tip";
  EXPECT_NEAR(out.y(), 1.0, 1e-12);
}

TEST(FeatureEndFinder, GivenThickChainThenOnlyNearItsTips) {
  Fixture f;
  f.rowChain(15, 10, 25);
  f.rowChain(16, 10, 25);  // two cells wide, as where the contour runs along a cell edge
  for (int c = 13; c <= 22; ++c) {
    EXPECT_FALSE(f.finder.isEnd(f.maps, Cell{c, 15})) << "column " << c;
    EXPECT_FALSE(f.finder.isEnd(f.maps, Cell{c, 16})) << "column " << c;
  }
  EXPECT_TRUE(f.finder.isEnd(f.maps, Cell{25, 15}));
  EXPECT_TRUE(f.finder.isEnd(f.maps, Cell{10, 16}));
}

TEST(FeatureEndFinder, GivenChainEndingAtTheGridEdgeThenTheEdgeCellIsAnEnd) {
  Fixture f;
  f.rowChain(15, 0, 12);  // runs off the west edge
  Point2 out;
  ASSERT_TRUE(f.finder.isEnd(f.maps, Cell{0, 15}, &out)) << "off the grid counts as no feature";
  EXPECT_NEAR(out.x(), -1.0, 1e-12);
  EXPECT_TRUE(f.finder.isEnd(f.maps, Cell{12, 15}));
}

TEST(FeatureEndFinder, GivenIsolatedDetectionThenNotAnEnd) {
  Fixture f;
  f.feature(20, 15);
  FeatureEnd end;
  EXPECT_FALSE(f.finder.find(f.maps, Point2(0.0, 0.0), kLead, &end));
}

TEST(FeatureEndFinder, FindReturnsNearestTipAndRestartPointPastIt) {
  Fixture f;
  f.rowChain(15, 10, 25);
  FeatureEnd end;
  // From the far east the east tip (column 25) is nearest.
  ASSERT_TRUE(f.finder.find(f.maps, Point2(390.0, 155.0), kLead, &end));
  EXPECT_EQ(end.cell.col, 25);
  EXPECT_EQ(end.cell.row, 15);
  EXPECT_NEAR(end.restart_m.x(), 255.0 + kLead, 1e-9);
  EXPECT_NEAR(end.restart_m.y(), 155.0, 1e-9);
  // From the far west, the west tip.
  ASSERT_TRUE(f.finder.find(f.maps, Point2(5.0, 155.0), kLead, &end));
  EXPECT_EQ(end.cell.col, 10);
  EXPECT_NEAR(end.restart_m.x(), 105.0 - kLead, 1e-9);
}

TEST(FeatureEndFinder, GivenTriedTipThenTheOtherTipNext) {
  Fixture f;
  f.rowChain(15, 10, 25);
  FeatureEnd end;
  ASSERT_TRUE(f.finder.find(f.maps, Point2(390.0, 155.0), kLead, &end));
  f.finder.markTried(end.cell);
  EXPECT_TRUE(f.finder.tried(Cell{23, 13}));
  EXPECT_FALSE(f.finder.tried(Cell{22, 15}));
  // Columns 23..25 are blocked; column 22 is no end (3 neighbours west, 3 east of it).
  ASSERT_TRUE(f.finder.find(f.maps, Point2(390.0, 155.0), kLead, &end));
  EXPECT_LE(end.cell.col, 12) << "the west tip, not a neighbour of the tried one";
  f.finder.markTried(end.cell);
  EXPECT_FALSE(f.finder.find(f.maps, Point2(390.0, 155.0), kLead, &end));
  f.finder.clear();
  EXPECT_TRUE(f.finder.find(f.maps, Point2(390.0, 155.0), kLead, &end));
}

TEST(FeatureEndFinder, DiagonalTipPointsAlongTheChain) {
  Fixture f;
  for (int i = 0; i < 10; ++i) f.feature(5 + i, 5 + i);
  Point2 out;
  ASSERT_TRUE(f.finder.isEnd(f.maps, Cell{14, 14}, &out));
  EXPECT_NEAR(out.x(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(out.y(), std::sqrt(0.5), 1e-12);
}

TEST(FeatureEndFinder, RestartPointIsClampedIntoTheZone) {
  Fixture f;
  f.rowChain(15, 30, 39);  // the east tip is the zone's last column
  FeatureEnd end;
  ASSERT_TRUE(f.finder.find(f.maps, Point2(399.0, 155.0), 50.0, &end));
  EXPECT_EQ(end.cell.col, 39);
  EXPECT_DOUBLE_EQ(end.restart_m.x(), kZone.east_m);
}

TEST(FeatureEndFinder, GivenMapsOfAnotherGridThenNone) {
  Fixture f;
  f.rowChain(15, 10, 25);
  GridGeometry other(Box2{0.0, 0.0, 200.0, 300.0}, kCell);
  FeatureMaps maps;
  maps.init(other);
  for (int c = 2; c <= 12; ++c) maps.markFeature(Cell{c, 3});
  FeatureEnd end;
  EXPECT_FALSE(f.finder.find(maps, Point2(0.0, 0.0), kLead, &end));
}

}  // namespace
}  // namespace trench_finder::core
