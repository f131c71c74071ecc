// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/sim/charles_basin.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <queue>
#include <vector>

#include "trench_finder/sim/contour.h"

namespace trench_finder::sim {
namespace {

constexpr double kLevel_m = 7.0;
constexpr core::Box2 kZone{200.0, 200.0, 2000.0, 1600.0};
core::Point2 mission1Start() { return {700.0, 800.0}; }   // the paper's [800N, 700E]
core::Point2 mission2Start() { return {900.0, 1650.0}; }  // the paper's [1650N, 900E]
core::Point2 pit1() { return {1380.0, 1380.0}; }
core::Point2 pit2() { return {1570.0, 1295.0}; }

double distanceToLine(const Polyline& line, const core::Point2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < line.size(); ++i) {
    const core::Point2 ab = line[i] - line[i - 1];
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - line[i - 1]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (line[i - 1] + t * ab - p).norm());
  }
  return best;
}

double distanceBetween(const Polyline& a, const Polyline& b) {
  double best = std::numeric_limits<double>::infinity();
  for (const core::Point2& p : a) best = std::min(best, distanceToLine(b, p));
  for (const core::Point2& p : b) best = std::min(best, distanceToLine(a, p));
  return best;
}

// Even-odd point-in-polygon test for a closed loop.
bool inside(const Polyline& loop, const core::Point2& p) {
  bool in = false;
  for (std::size_t i = 1; i < loop.size(); ++i) {
    const core::Point2& a = loop[i - 1];
    const core::Point2& b = loop[i];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < a.x() + (p.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x())) {
      in = !in;
    }
  }
  return in;
}

struct Loops {
  const Polyline* main = nullptr;
  const Polyline* pit1 = nullptr;
  const Polyline* pit2 = nullptr;
};

class CharlesBasin : public ::testing::Test {
 protected:
  void SetUp() override {
    basin_ = makeCharlesBasin();
    lines_ = contourLines(basin_, kLevel_m);
    for (const Polyline& l : lines_) {
      if (inside(l, pit1())) loops_.pit1 = &l;
      if (inside(l, pit2())) loops_.pit2 = &l;
      if (distanceToLine(l, mission1Start()) < 100.0) loops_.main = &l;
    }
  }
  Bathymetry basin_;
  std::vector<Polyline> lines_;
  Loops loops_;
};

TEST_F(CharlesBasin, GivenDefaultParamsThenDomainIs2200By1800AtTenMetres) {
  EXPECT_EQ(basin_.rows(), 180);
  EXPECT_EQ(basin_.cols(), 220);
  EXPECT_DOUBLE_EQ(basin_.cellSize_m(), 10.0);
  EXPECT_DOUBLE_EQ(basin_.extent().west_m, 0.0);
  EXPECT_DOUBLE_EQ(basin_.extent().south_m, 0.0);
  EXPECT_DOUBLE_EQ(basin_.extent().east_m, 2200.0);
  EXPECT_DOUBLE_EQ(basin_.extent().north_m, 1800.0);
  EXPECT_DOUBLE_EQ(basin_.nativeOffset_m().norm(), 0.0);
  EXPECT_FALSE(basin_.name().empty());
}

TEST_F(CharlesBasin, GivenTwoBuildsThenIdenticalBitForBit) {
  const Bathymetry again = makeCharlesBasin();
  ASSERT_EQ(again.data().size(), basin_.data().size());
  EXPECT_EQ(
      std::memcmp(again.data().data(), basin_.data().data(), basin_.data().size() * sizeof(float)),
      0);
  const Bathymetry other = makeCharlesBasin(CharlesBasinParams{10.0, 4.5});
  EXPECT_NE(
      std::memcmp(other.data().data(), basin_.data().data(), basin_.data().size() * sizeof(float)),
      0);
}

TEST_F(CharlesBasin, GivenSevenMetreContourThenExactlyTwoClosedLoops) {
  ASSERT_EQ(lines_.size(), 2u);
  for (const Polyline& l : lines_) EXPECT_EQ(l.front(), l.back());
  ASSERT_NE(loops_.main, nullptr);
  ASSERT_NE(loops_.pit1, nullptr);
  ASSERT_NE(loops_.pit2, nullptr);
  EXPECT_EQ(loops_.pit1, loops_.pit2);  // one loop round both pits: the saddle is deeper than 7 m
  EXPECT_NE(loops_.main, loops_.pit1);
  EXPECT_NE(loops_.main, loops_.pit2);
}

TEST_F(CharlesBasin, GivenMainTrenchThenLoopOf2To2Point5KmPassingTheMission1Start) {
  ASSERT_NE(loops_.main, nullptr);
  const double length = totalLength_m({*loops_.main});
  EXPECT_GE(length, 2000.0);
  EXPECT_LE(length, 2500.0);
  EXPECT_LE(distanceToLine(*loops_.main, mission1Start()), 50.0);
  // The start is on the trench edge, not at its centre: within 1 m of the contour depth.
  EXPECT_NEAR(basin_.depth(mission1Start()), kLevel_m, 1.0);
  EXPECT_GT(basin_.maxDepth_m() - basin_.depth(mission1Start()), 2.0);
  // Elongated WSW -> ENE: much longer east-west than north-south.
  double west = 1e9, east = -1e9, south = 1e9, north = -1e9;
  for (const core::Point2& p : *loops_.main) {
    west = std::min(west, p.x());
    east = std::max(east, p.x());
    south = std::min(south, p.y());
    north = std::max(north, p.y());
  }
  EXPECT_GT(east - west, 2.0 * (north - south));
  for (const core::Point2& p : *loops_.main) EXPECT_TRUE(kZone.contains(p));
}

TEST_F(CharlesBasin, GivenNorthEastTrenchThenOneWaistedLoopInTheZoneAwayFromTheMainTrench) {
  ASSERT_NE(loops_.main, nullptr);
  ASSERT_NE(loops_.pit1, nullptr);
  ASSERT_NE(loops_.pit2, nullptr);
  for (const Polyline* loop : {loops_.pit1, loops_.pit2}) {
    const double length = totalLength_m({*loop});
    EXPECT_GT(length, 500.0);
    EXPECT_LT(length, 1200.0);
    for (const core::Point2& p : *loop) EXPECT_TRUE(kZone.contains(p));
    EXPECT_GE(distanceBetween(*loop, *loops_.main), 250.0);
  }
  // Reachable by a spiral search from the mission 2 start (and the point just inside the zone).
  for (const core::Point2& start : {mission2Start(), core::Point2(900.0, 1550.0)}) {
    const double nearer =
        std::min(distanceToLine(*loops_.pit1, start), distanceToLine(*loops_.pit2, start));
    EXPECT_LE(nearer, 600.0);
  }
}

// The highest level at which the two pits' deep water (depth >= level, 4-connected cells) joins.
double saddleDepth(const Bathymetry& b, const core::Point2& a, const core::Point2& c) {
  const auto cellOf = [&](const core::Point2& p) {
    const int col = static_cast<int>(p.x() / b.cellSize_m());
    const int row = b.rows() - 1 - static_cast<int>(p.y() / b.cellSize_m());
    return row * b.cols() + col;
  };
  const int from = cellOf(a);
  const int to = cellOf(c);
  const auto connected = [&](double level) {
    std::vector<char> seen(b.data().size(), 0);
    std::queue<int> open;
    if (!(static_cast<double>(b.data()[static_cast<std::size_t>(from)]) >= level)) return false;
    open.push(from);
    seen[static_cast<std::size_t>(from)] = 1;
    while (!open.empty()) {
      const int i = open.front();
      open.pop();
      if (i == to) return true;
      const int r = i / b.cols();
      const int col = i % b.cols();
      const int nr[4] = {r - 1, r + 1, r, r};
      const int nc[4] = {col, col, col - 1, col + 1};
      for (int k = 0; k < 4; ++k) {
        if (nr[k] < 0 || nc[k] < 0 || nr[k] >= b.rows() || nc[k] >= b.cols()) continue;
        const int j = nr[k] * b.cols() + nc[k];
        if (seen[static_cast<std::size_t>(j)] ||
            !(static_cast<double>(b.at(nr[k], nc[k])) >= level))
          continue;
        seen[static_cast<std::size_t>(j)] = 1;
        open.push(j);
      }
    }
    return false;
  };
  double lo = 0.0;   // connected
  double hi = 20.0;  // not connected
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    (connected(mid) ? lo : hi) = mid;
  }
  return lo;
}

TEST_F(CharlesBasin, GivenTwoPitsThenSaddleBetweenThemIsSevenPointTwoToSevenPointNineMetres) {
  const double saddle = saddleDepth(basin_, pit1(), pit2());
  EXPECT_GE(saddle, 7.2);
  EXPECT_LE(saddle, 7.9);
  // The waist is shallower than both pits by more than a metre: two pits, not one bowl.
  EXPECT_GT(basin_.depth(pit1()) - saddle, 1.0);
  EXPECT_GT(basin_.depth(pit2()) - saddle, 1.0);
  // Each pit is well below the contour, so the vehicle can migrate from one to the other.
  EXPECT_GT(basin_.depth(pit1()), kLevel_m + 1.0);
  EXPECT_GT(basin_.depth(pit2()), kLevel_m + 1.0);
  // The pits are not connected to the main trench above the floor.
  EXPECT_LT(saddleDepth(basin_, pit1(), {1000.0, 820.0}), 4.3);
}

TEST_F(CharlesBasin, GivenSearchZoneThenAllWaterAtLeastThreeMetresDeep) {
  double shallowest = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 360; ++i) {
    for (int j = 0; j <= 280; ++j) {
      const double x = kZone.west_m + 5.0 * i;
      const double y = kZone.south_m + 5.0 * j;
      const double d = basin_.depth({x, y});
      ASSERT_FALSE(basin_.isLand({x, y})) << x << "," << y;
      shallowest = std::min(shallowest, d);
    }
  }
  EXPECT_GE(shallowest, 3.0);
}

TEST_F(CharlesBasin, GivenEdgeBandThenLandAndBanksShoalTowardsIt) {
  EXPECT_TRUE(basin_.isLand({30.0, 900.0}));
  EXPECT_TRUE(basin_.isLand({1100.0, 1770.0}));
  EXPECT_TRUE(basin_.isLand({2190.0, 10.0}));
  // Banks: shallow next to the land, deepening monotonically to the floor.
  double previous = -1.0;
  for (int i = 0; i <= 12; ++i) {
    const double x = 65.0 + 10.0 * i;
    const double d = basin_.depth({x, 400.0});
    ASSERT_FALSE(std::isnan(d)) << x;
    EXPECT_GE(d, previous - 0.02) << x;
    previous = d;
  }
  EXPECT_LT(basin_.depth({65.0, 400.0}), 0.5);
  EXPECT_NEAR(basin_.depth({195.0, 400.0}), 4.0, 0.2);
}

TEST_F(CharlesBasin, GivenFloorAwayFromTrenchesThenTexturedWithinFifteenCentimetres) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  // The south-east quarter of the zone is far from both trenches.
  for (int i = 0; i <= 50; ++i) {
    for (int j = 0; j <= 50; ++j) {
      const double x = 1500.0 + 10.0 * i;
      const double y = 200.0 + 10.0 * j;
      const double d = basin_.depth({x, y});
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
  }
  EXPECT_GE(lo, 4.0 - 0.15);
  EXPECT_LE(hi, 4.0 + 0.15);
  EXPECT_GT(hi - lo, 0.05);  // not perfectly flat
}

TEST(CharlesBasinParams, GivenCoarserCellAndDeeperFloorThenGridFollows) {
  const Bathymetry coarse = makeCharlesBasin(CharlesBasinParams{20.0, 5.0});
  EXPECT_EQ(coarse.rows(), 90);
  EXPECT_EQ(coarse.cols(), 110);
  EXPECT_NEAR(coarse.depth({1800.0, 400.0}), 5.0, 0.15);
  EXPECT_EQ(makeCharlesBasin(CharlesBasinParams{0.0, 4.0}).rows(), 0);
  EXPECT_EQ(
      makeCharlesBasin(CharlesBasinParams{std::numeric_limits<double>::quiet_NaN(), 4.0}).rows(),
      0);
}

}  // namespace
}  // namespace trench_finder::sim
