// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/shallow_map.h"

#include <gtest/gtest.h>

#include <limits>

namespace trench_finder::core {
namespace {

const GridGeometry kGrid(Box2{0.0, 0.0, 200.0, 100.0}, 10.0);  // 20 x 10 cells

TEST(ShallowMap, GivenAMarkThenTheBlockAroundTheCellIsShallowAndCountedOnce) {
  ShallowMap m(kGrid);
  EXPECT_EQ(m.count(), 0);
  EXPECT_EQ(m.mark(Point2(55.0, 55.0), 1), 9);
  EXPECT_EQ(m.count(), 9);
  EXPECT_TRUE(m.shallow(Point2(41.0, 41.0)));   // the south-west neighbour
  EXPECT_TRUE(m.shallow(Point2(69.0, 69.0)));   // the north-east neighbour
  EXPECT_FALSE(m.shallow(Point2(71.0, 55.0)));  // two cells east
  EXPECT_EQ(m.mark(Point2(56.0, 54.0), 1), 0);  // the same block again: nothing new
  EXPECT_EQ(m.mark(Point2(65.0, 55.0), 1), 3);  // one cell east: one new column
  EXPECT_EQ(m.count(), 12);
  m.clear();
  EXPECT_EQ(m.count(), 0);
  EXPECT_FALSE(m.shallow(Point2(55.0, 55.0)));
}

TEST(ShallowMap, GivenPointsOffTheGridOrNotFiniteThenIgnoredAndEdgesClipped) {
  ShallowMap m(kGrid);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(m.mark(Point2(-5.0, 50.0), 1), 0);
  EXPECT_EQ(m.mark(Point2(nan, 50.0), 1), 0);
  EXPECT_EQ(m.mark(Point2(5.0, 5.0), 1), 4);      // the corner cell: its block is clipped
  EXPECT_EQ(m.mark(Point2(105.0, 55.0), 9), 49);  // radius clamped to 3
  EXPECT_FALSE(m.shallow(Point2(nan, nan)));
  EXPECT_FALSE(m.blocked(Point2(nan, 0.0), Point2(100.0, 50.0)));
}

TEST(ShallowMap, GivenABankAcrossTheLegThenBlockedAndALegBesideItIsNot) {
  ShallowMap m(kGrid);
  EXPECT_FALSE(m.blocked(Point2(5.0, 55.0), Point2(195.0, 55.0)));  // empty layer
  m.mark(Point2(105.0, 55.0), 0);  // one cell, [100, 110] x [50, 60]
  EXPECT_TRUE(m.blocked(Point2(5.0, 55.0), Point2(195.0, 55.0)));
  EXPECT_TRUE(m.blocked(Point2(195.0, 55.0), Point2(5.0, 55.0)));
  EXPECT_FALSE(m.blocked(Point2(5.0, 75.0), Point2(195.0, 75.0)));  // a cell north of it
  EXPECT_TRUE(m.blocked(Point2(5.0, 75.0), Point2(104.0, 52.0)));   // ends in it
  EXPECT_FALSE(m.blocked(Point2(5.0, 55.0), Point2(95.0, 55.0)));   // ends before it
}

TEST(ShallowMap, GivenALegStartingInShallowWaterThenLeavingItIsNotBlocked) {
  // The vehicle is where the reflex acted: its own cells do not hold it there, but a leg
  // that leaves them and meets shallow water again is blocked.
  ShallowMap m(kGrid);
  m.mark(Point2(55.0, 55.0), 1);  // [40, 70] x [40, 70], the vehicle in the middle
  EXPECT_FALSE(m.blocked(Point2(55.0, 55.0), Point2(5.0, 55.0)));
  EXPECT_FALSE(m.blocked(Point2(55.0, 55.0), Point2(195.0, 95.0)));
  m.mark(Point2(125.0, 55.0), 0);  // a bank further east
  EXPECT_TRUE(m.blocked(Point2(55.0, 55.0), Point2(195.0, 55.0)));
  EXPECT_FALSE(m.blocked(Point2(55.0, 55.0), Point2(195.0, 95.0)));
}

}  // namespace
}  // namespace trench_finder::core
