// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/waypoint_ranker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace trench_finder::core {
namespace {

constexpr double kCell = 10.0;
constexpr double kNorth = kPi / 2.0;
constexpr double kSouth = -kPi / 2.0;
constexpr double kEast = 0.0;

/// A 30 x 30 grid of 10 m cells with the origin at (0, 0).
GridGeometry grid() { return GridGeometry(Box2{0.0, 0.0, 300.0, 300.0}, kCell); }

/// A candidate set holding exactly `cells` (built through the public API: one feature in the
/// far corner with a radius covering the grid, then every other cell visited).
struct Candidates {
  explicit Candidates(const std::vector<Cell>& cells) {
    const GridGeometry g = grid();
    maps.init(g);
    set.init(g, 1000);
    const Cell seed{29, 29};
    maps.markFeature(seed);
    set.onFeature(maps, seed);
    for (int i = 0; i < g.cellCount(); ++i) {
      const Cell c = g.cellOf(i);
      if (std::find(cells.begin(), cells.end(), c) != cells.end()) continue;
      if (maps.markVisited(c)) set.onVisited(c);
    }
  }
  FeatureMaps maps;
  CandidateSet set;
};

Pose2 poseAtCentreOf(const Cell& c, double heading_rad) {
  Pose2 p;
  p.position_m = grid().cellCentre(c);
  p.heading_rad = heading_rad;
  return p;
}

PlannerConfig lookupConfig(LookupFrame frame, int h, std::vector<int> ranks = {}) {
  PlannerConfig config;
  config.method = RankingMethod::kLookup;
  config.lookup.frame = frame;
  config.lookup.half_width_cells = h;
  config.lookup.ranks = std::move(ranks);
  return config;
}

PlannerConfig costConfig(double alpha, double beta) {
  PlannerConfig config;
  config.method = RankingMethod::kCost;
  config.cost_alpha_per_m = alpha;
  config.cost_beta_per_rad = beta;
  return config;
}

std::vector<Cell> rankedCells(WaypointRanker& ranker, const CandidateSet& set, const Pose2& pose) {
  std::vector<RankedCandidate> out(static_cast<std::size_t>(set.size()) + 1);
  const int n = ranker.rank(set, pose, out.data(), static_cast<int>(out.size()));
  std::vector<Cell> cells;
  cells.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) cells.push_back(out[static_cast<std::size_t>(i)].cell);
  return cells;
}

// A table biased ahead (3 x 3, vehicle frame): the row ahead first, the row astern last.
std::vector<int> aheadBiased() {
  return {1, 0,  2,  //
          3, -1, 4,  //
          6, 5,  7};
}

TEST(WaypointRanker, GivenEmptyRanksWhenHalfWidthOneThenRingTableClockwiseFromAhead) {
  WaypointRanker ranker;
  ranker.init(lookupConfig(LookupFrame::kWorld, 1), grid());
  // Row 0 = North, column 0 = West: N 0, E 1, S 2, W 3, then NE 4, SE 5, SW 6, NW 7.
  const std::vector<int> expected = {7, 0,  4,  //
                                     3, -1, 1,  //
                                     6, 2,  5};
  EXPECT_EQ(ranker.table(), expected);
  EXPECT_EQ(ranker.halfWidth(), 1);
}

TEST(WaypointRanker, GivenDefaultHalfWidthWhenGeneratedThenRanksArePermutationInDistanceOrder) {
  WaypointRanker ranker;
  ranker.init(lookupConfig(LookupFrame::kWorld, 4), grid());
  const std::vector<int>& t = ranker.table();
  ASSERT_EQ(t.size(), 81u);
  EXPECT_EQ(t[40], -1);  // the centre: the vehicle's own cell
  std::vector<int> sorted = t;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < 81; ++i) EXPECT_EQ(sorted[static_cast<std::size_t>(i)], i - 1);
  // Rank order never decreases in distance.
  std::vector<std::pair<int, int>> by_rank;  // (rank, squared distance)
  for (int row = 0; row < 9; ++row) {
    for (int col = 0; col < 9; ++col) {
      const int d2 = (row - 4) * (row - 4) + (col - 4) * (col - 4);
      const int index = row * 9 + col;
      by_rank.emplace_back(t[static_cast<std::size_t>(index)], d2);
    }
  }
  std::sort(by_rank.begin(), by_rank.end());
  for (std::size_t i = 2; i < by_rank.size(); ++i) {
    EXPECT_LE(by_rank[i - 1].second, by_rank[i].second) << "rank " << by_rank[i].first;
  }
}

TEST(WaypointRanker, GivenWorldTableWhenRankedThenNearestRingFirst) {
  const Cell vehicle{10, 10};
  // Distance 2 east, 1 north, sqrt(2) south-west, off the table (6 east).
  const Candidates c({{12, 10}, {10, 11}, {9, 9}, {16, 10}});
  WaypointRanker ranker;
  ranker.init(lookupConfig(LookupFrame::kWorld, 4), grid());
  const std::vector<Cell> order = rankedCells(ranker, c.set, poseAtCentreOf(vehicle, kEast));
  ASSERT_EQ(order.size(), 4u);
  EXPECT_EQ(order[0], (Cell{10, 11}));
  EXPECT_EQ(order[1], (Cell{9, 9}));
  EXPECT_EQ(order[2], (Cell{12, 10}));
  EXPECT_EQ(order[3], (Cell{16, 10}));
  // kWorld ignores the heading.
  EXPECT_EQ(rankedCells(ranker, c.set, poseAtCentreOf(vehicle, kSouth)), order);
  // The scores are the table ranks; off the table: max rank + 1 + distance in cells.
  EXPECT_DOUBLE_EQ(ranker.score(Cell{10, 11}, poseAtCentreOf(vehicle, kEast)), 0.0);
  EXPECT_DOUBLE_EQ(ranker.score(Cell{9, 9}, poseAtCentreOf(vehicle, kEast)), 6.0);
  EXPECT_DOUBLE_EQ(ranker.score(Cell{16, 10}, poseAtCentreOf(vehicle, kEast)), 79.0 + 1.0 + 6.0);
}

TEST(WaypointRanker, GivenVehicleTableBiasedAheadWhenHeadingFlipsThenChoiceFlips) {
  const Cell vehicle{10, 10};
  const Candidates c({{10, 11}, {10, 9}});  // one cell north, one cell south: equally close
  WaypointRanker ranker;
  ranker.init(lookupConfig(LookupFrame::kVehicle, 1, aheadBiased()), grid());
  RankedCandidate best;
  ASSERT_TRUE(ranker.best(c.set, poseAtCentreOf(vehicle, kNorth), &best));
  EXPECT_EQ(best.cell, (Cell{10, 11}));
  EXPECT_DOUBLE_EQ(best.score, 0.0);
  ASSERT_TRUE(ranker.best(c.set, poseAtCentreOf(vehicle, kNorth + kPi), &best));
  EXPECT_EQ(best.cell, (Cell{10, 9}));
  EXPECT_DOUBLE_EQ(best.score, 0.0);

  // Same table in the world frame: North always wins, whatever the heading.
  WaypointRanker world;
  world.init(lookupConfig(LookupFrame::kWorld, 1, aheadBiased()), grid());
  ASSERT_TRUE(world.best(c.set, poseAtCentreOf(vehicle, kSouth), &best));
  EXPECT_EQ(best.cell, (Cell{10, 11}));
}

TEST(WaypointRanker, GivenVehicleTableWhenHeadingEastThenLeftIsNorthAndAheadIsEast) {
  const Cell vehicle{10, 10};
  const Candidates c({{11, 10}, {9, 10}, {10, 11}, {10, 9}});
  WaypointRanker ranker;
  ranker.init(lookupConfig(LookupFrame::kVehicle, 1, aheadBiased()), grid());
  const Pose2 pose = poseAtCentreOf(vehicle, kEast);
  EXPECT_DOUBLE_EQ(ranker.score(Cell{11, 10}, pose), 0.0);  // ahead
  EXPECT_DOUBLE_EQ(ranker.score(Cell{10, 11}, pose), 3.0);  // left
  EXPECT_DOUBLE_EQ(ranker.score(Cell{10, 9}, pose), 4.0);   // right
  EXPECT_DOUBLE_EQ(ranker.score(Cell{9, 10}, pose), 5.0);   // astern
  // A diagonal heading rounds the rotated offsets: north-east heading, east cell -> ahead-right.
  const Pose2 ne = poseAtCentreOf(vehicle, kPi / 4.0);
  EXPECT_DOUBLE_EQ(ranker.score(Cell{11, 10}, ne), 2.0);
  EXPECT_DOUBLE_EQ(ranker.score(Cell{11, 11}, ne), 0.0);
}

TEST(WaypointRanker, GivenNegativeTableEntryWhenRankedThenAfterEveryTableEntry) {
  const Cell vehicle{10, 10};
  std::vector<int> ranks = aheadBiased();
  ranks[1] = -1;  // the cell ahead is "not in the table"
  const Candidates c({{10, 11}, {11, 9}});
  WaypointRanker ranker;
  ranker.init(lookupConfig(LookupFrame::kWorld, 1, ranks), grid());
  const Pose2 pose = poseAtCentreOf(vehicle, kNorth);
  const std::vector<Cell> order = rankedCells(ranker, c.set, pose);
  ASSERT_EQ(order.size(), 2u);
  EXPECT_EQ(order[0], (Cell{11, 9}));
  EXPECT_EQ(order[1], (Cell{10, 11}));
  EXPECT_DOUBLE_EQ(ranker.score(Cell{10, 11}, pose), 7.0 + 1.0 + 1.0);
}

TEST(WaypointRanker, GivenCandidatesOffTheTableWhenRankedThenByDistance) {
  const Cell vehicle{10, 10};
  const Candidates c({{25, 10}, {10, 27}, {0, 0}, {20, 12}});
  WaypointRanker ranker;
  ranker.init(lookupConfig(LookupFrame::kWorld, 2), grid());
  const Pose2 pose = poseAtCentreOf(vehicle, kEast);
  const std::vector<Cell> order = rankedCells(ranker, c.set, pose);
  ASSERT_EQ(order.size(), 4u);
  for (std::size_t i = 1; i < order.size(); ++i) {
    EXPECT_LT((grid().cellCentre(order[i - 1]) - pose.position_m).norm(),
              (grid().cellCentre(order[i]) - pose.position_m).norm());
  }
}

TEST(WaypointRanker, GivenWrongSizeTableWhenInitThenGeneratedTableUsed) {
  WaypointRanker bad;
  bad.init(lookupConfig(LookupFrame::kWorld, 2, {0, 1, 2}), grid());
  WaypointRanker generated;
  generated.init(lookupConfig(LookupFrame::kWorld, 2), grid());
  EXPECT_EQ(bad.table(), generated.table());
  EXPECT_EQ(bad.table().size(), 25u);
}

TEST(WaypointRanker, GivenBadHalfWidthsWhenInitThenSafeTables) {
  WaypointRanker negative;
  negative.init(lookupConfig(LookupFrame::kWorld, -3), grid());
  EXPECT_EQ(negative.table(), std::vector<int>{-1});
  const Candidates c({{12, 10}, {10, 11}});
  RankedCandidate best;
  ASSERT_TRUE(negative.best(c.set, poseAtCentreOf(Cell{10, 10}, kEast), &best));
  EXPECT_EQ(best.cell, (Cell{10, 11})) << "everything off the table: by distance";

  WaypointRanker huge;
  huge.init(lookupConfig(LookupFrame::kVehicle, 1000000), grid());
  EXPECT_EQ(huge.halfWidth(), 30);
  EXPECT_EQ(huge.table().size(), 61u * 61u);
}

TEST(WaypointRanker, GivenCostWithZeroBetaWhenRankedThenNearestFirst) {
  const Cell vehicle{10, 10};
  const Candidates c({{10, 14}, {10, 8}});  // 40 m ahead, 20 m astern
  WaypointRanker ranker;
  ranker.init(costConfig(1.0, 0.0), grid());
  const Pose2 pose = poseAtCentreOf(vehicle, kNorth);
  RankedCandidate best;
  ASSERT_TRUE(ranker.best(c.set, pose, &best));
  EXPECT_EQ(best.cell, (Cell{10, 8}));
  EXPECT_NEAR(best.score, 20.0, 1e-9);
  EXPECT_NEAR(best.distance_m, 20.0, 1e-9);
}

TEST(WaypointRanker, GivenCostWithLargeBetaWhenRankedThenAheadFirstEvenIfFarther) {
  const Cell vehicle{10, 10};
  const Candidates c({{10, 14}, {10, 8}});
  WaypointRanker ranker;
  ranker.init(costConfig(1.0, 100.0), grid());
  const Pose2 pose = poseAtCentreOf(vehicle, kNorth);
  const std::vector<Cell> order = rankedCells(ranker, c.set, pose);
  ASSERT_EQ(order.size(), 2u);
  EXPECT_EQ(order[0], (Cell{10, 14}));
  EXPECT_NEAR(ranker.score(Cell{10, 14}, pose), 40.0, 1e-9);
  EXPECT_NEAR(ranker.score(Cell{10, 8}, pose), 20.0 + 100.0 * kPi, 1e-9);
  // The heading change is folded: 90 deg either side costs the same.
  EXPECT_NEAR(ranker.score(Cell{12, 10}, pose), ranker.score(Cell{8, 10}, pose), 1e-9);
  EXPECT_NEAR(ranker.score(Cell{12, 10}, pose), 20.0 + 100.0 * kPi / 2.0, 1e-9);
}

TEST(WaypointRanker, GivenEqualScoresWhenRankedThenLowerCellIndexFirst) {
  const Cell vehicle{10, 10};
  const Candidates c({{11, 10}, {9, 10}});  // east and west: same W heading North
  WaypointRanker ranker;
  ranker.init(costConfig(1.0, 10.0), grid());
  const std::vector<Cell> order = rankedCells(ranker, c.set, poseAtCentreOf(vehicle, kNorth));
  ASSERT_EQ(order.size(), 2u);
  EXPECT_EQ(order[0], (Cell{9, 10}));
  RankedCandidate best;
  ASSERT_TRUE(ranker.best(c.set, poseAtCentreOf(vehicle, kNorth), &best));
  EXPECT_EQ(best.cell, (Cell{9, 10}));
}

TEST(WaypointRanker, GivenRandomCandidatesWhenRankedThenSortedAndBestAgreesAndTopKIsPrefix) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<Cell> cells;
    const int n = 1 + static_cast<int>(rng() % 40);
    cells.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      cells.push_back(Cell{static_cast<int>(rng() % 29), static_cast<int>(rng() % 29)});
    }
    const Candidates c(cells);
    Pose2 pose;
    pose.position_m =
        Point2(static_cast<double>(rng() % 3000) / 10.0, static_cast<double>(rng() % 3000) / 10.0);
    pose.heading_rad = static_cast<double>(rng() % 6283) / 1000.0 - kPi;
    PlannerConfig config = trial % 3 == 0   ? costConfig(1.0, 25.0)
                           : trial % 3 == 1 ? lookupConfig(LookupFrame::kWorld, 4)
                                            : lookupConfig(LookupFrame::kVehicle, 3);
    WaypointRanker ranker;
    ranker.init(config, grid());
    std::vector<RankedCandidate> all(static_cast<std::size_t>(c.set.size()));
    const int m = ranker.rank(c.set, pose, all.data(), c.set.size());
    ASSERT_EQ(m, c.set.size());
    for (int i = 1; i < m; ++i) {
      const RankedCandidate& a = all[static_cast<std::size_t>(i - 1)];
      const RankedCandidate& b = all[static_cast<std::size_t>(i)];
      ASSERT_TRUE(a.score < b.score || (a.score == b.score && a.distance_m <= b.distance_m));
      EXPECT_DOUBLE_EQ(a.score, ranker.score(a.cell, pose));
    }
    RankedCandidate best;
    ASSERT_TRUE(ranker.best(c.set, pose, &best));
    EXPECT_EQ(best.cell, all[0].cell);
    const int k = std::max(1, m / 3);
    std::vector<RankedCandidate> top(static_cast<std::size_t>(k));
    ASSERT_EQ(ranker.rank(c.set, pose, top.data(), k), k);
    for (int i = 0; i < k; ++i) {
      EXPECT_EQ(top[static_cast<std::size_t>(i)].cell, all[static_cast<std::size_t>(i)].cell);
    }
  }
}

TEST(WaypointRanker, GivenWorldTableAndRandomCandidatesWhenRankedThenTableOffsetsByRing) {
  std::mt19937 rng(5);
  const Cell vehicle{15, 15};
  std::vector<Cell> cells;
  cells.reserve(40);
  for (int i = 0; i < 40; ++i) {
    cells.push_back(Cell{11 + static_cast<int>(rng() % 9), 11 + static_cast<int>(rng() % 9)});
  }
  cells.erase(std::remove(cells.begin(), cells.end(), vehicle), cells.end());
  const Candidates c(cells);
  WaypointRanker ranker;
  ranker.init(lookupConfig(LookupFrame::kWorld, 4), grid());
  const std::vector<Cell> order = rankedCells(ranker, c.set, poseAtCentreOf(vehicle, 1.0));
  ASSERT_GT(order.size(), 10u);
  for (std::size_t i = 1; i < order.size(); ++i) {
    const auto d2 = [&](const Cell& x) {
      return (x.col - vehicle.col) * (x.col - vehicle.col) +
             (x.row - vehicle.row) * (x.row - vehicle.row);
    };
    EXPECT_LE(d2(order[i - 1]), d2(order[i]));
  }
}

TEST(WaypointRanker, GivenEmptySetOrBadOutputWhenRankedThenNothingWritten) {
  const Candidates c({});
  WaypointRanker ranker;
  ranker.init(lookupConfig(LookupFrame::kWorld, 4), grid());
  RankedCandidate out[4];
  EXPECT_EQ(ranker.rank(c.set, poseAtCentreOf(Cell{3, 3}, 0.0), out, 4), 0);
  EXPECT_FALSE(ranker.best(c.set, poseAtCentreOf(Cell{3, 3}, 0.0), out));
  const Candidates some({{1, 1}, {2, 2}});
  EXPECT_EQ(ranker.rank(some.set, poseAtCentreOf(Cell{3, 3}, 0.0), nullptr, 4), 0);
  EXPECT_EQ(ranker.rank(some.set, poseAtCentreOf(Cell{3, 3}, 0.0), out, 0), 0);
  EXPECT_EQ(ranker.rank(some.set, poseAtCentreOf(Cell{3, 3}, 0.0), out, -1), 0);
  EXPECT_FALSE(ranker.best(some.set, poseAtCentreOf(Cell{3, 3}, 0.0), nullptr));
  EXPECT_EQ(ranker.rank(some.set, poseAtCentreOf(Cell{3, 3}, 0.0), out, 4), 2);
}

TEST(WaypointRanker, GivenUninitialisedRankerWhenUsedThenNoCrash) {
  const Candidates c({{1, 1}, {2, 2}});
  WaypointRanker ranker;
  RankedCandidate out[2];
  EXPECT_EQ(ranker.rank(c.set, Pose2{}, out, 2), 0);  // no scratch yet
  EXPECT_TRUE(ranker.best(c.set, Pose2{}, out));
}

TEST(WaypointRanker, GivenNonFinitePoseWhenRankedThenDeterministicByIndex) {
  const Candidates c({{20, 5}, {1, 1}, {7, 3}});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Pose2 pose;
  pose.position_m = Point2(nan, 50.0);
  for (const PlannerConfig& config :
       {lookupConfig(LookupFrame::kWorld, 4), lookupConfig(LookupFrame::kVehicle, 4),
        costConfig(1.0, 10.0)}) {
    WaypointRanker ranker;
    ranker.init(config, grid());
    const std::vector<Cell> order = rankedCells(ranker, c.set, pose);
    ASSERT_EQ(order.size(), 3u);
    EXPECT_EQ(order[0], (Cell{1, 1}));
    EXPECT_EQ(order[1], (Cell{7, 3}));
    EXPECT_EQ(order[2], (Cell{20, 5}));
    EXPECT_FALSE(std::isnan(ranker.score(Cell{1, 1}, pose)));
  }
  Pose2 bad_heading = poseAtCentreOf(Cell{10, 10}, nan);
  WaypointRanker vehicle;
  vehicle.init(lookupConfig(LookupFrame::kVehicle, 4), grid());
  EXPECT_EQ(rankedCells(vehicle, c.set, bad_heading).size(), 3u);
}

TEST(WaypointRanker, GivenVehicleWestOfTheGridWhenRankedThenOffsetsFromItsVirtualCell) {
  const Candidates c({{0, 10}, {0, 12}});
  WaypointRanker ranker;
  ranker.init(lookupConfig(LookupFrame::kWorld, 1), grid());
  Pose2 pose;
  pose.position_m = Point2(-5.0, 105.0);                   // virtual cell (-1, 10)
  EXPECT_DOUBLE_EQ(ranker.score(Cell{0, 10}, pose), 1.0);  // one cell east
  RankedCandidate best;
  ASSERT_TRUE(ranker.best(c.set, pose, &best));
  EXPECT_EQ(best.cell, (Cell{0, 10}));
}

}  // namespace
}  // namespace trench_finder::core
