// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/candidate_set.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <random>
#include <vector>

namespace trench_finder::core {
namespace {

constexpr int kRadius = 2;  // Table I

struct Fixture {
  explicit Fixture(int cols = 30, int rows = 20, int radius = kRadius)
      : geometry(Box2{0.0, 0.0, 10.0 * cols, 10.0 * rows}, 10.0) {
    maps.init(geometry);
    candidates.init(geometry, radius);
  }
  void feature(const Cell& c) {
    if (maps.markFeature(c)) candidates.onFeature(maps, c);
  }
  void visit(const Cell& c) {
    if (maps.markVisited(c)) candidates.onVisited(c);
  }
  GridGeometry geometry;
  FeatureMaps maps;
  CandidateSet candidates;
};

std::vector<int> sortedIndices(const CandidateSet& set) {
  std::vector<int> out;
  out.reserve(static_cast<std::size_t>(set.size()));
  for (int i = 0; i < set.size(); ++i) out.push_back(set.indexAt(i));
  std::sort(out.begin(), out.end());
  return out;
}

/// The definition, straight: unvisited cells within the Chebyshev radius of a feature cell.
std::vector<int> bruteForce(const FeatureMaps& maps, int radius,
                            const std::vector<int>& abandoned) {
  const GridGeometry& g = maps.geometry();
  std::vector<int> out;
  for (int i = 0; i < g.cellCount(); ++i) {
    const Cell c = g.cellOf(i);
    if (maps.visited(c)) continue;
    if (std::find(abandoned.begin(), abandoned.end(), i) != abandoned.end()) continue;
    bool near_feature = false;
    for (int j = 0; j < g.cellCount() && !near_feature; ++j) {
      const Cell f = g.cellOf(j);
      near_feature =
          maps.feature(f) && std::abs(f.col - c.col) <= radius && std::abs(f.row - c.row) <= radius;
    }
    if (near_feature) out.push_back(i);
  }
  return out;
}

TEST(CandidateSet, GivenOneInteriorFeatureCellWhenRadiusTwoThenTwentyFourCandidates) {
  Fixture f;
  const Cell c{10, 10};
  f.feature(c);
  EXPECT_EQ(f.candidates.size(), 24);
  EXPECT_FALSE(f.candidates.contains(c));
  for (int dr = -2; dr <= 2; ++dr) {
    for (int dc = -2; dc <= 2; ++dc) {
      if (dr == 0 && dc == 0) continue;
      EXPECT_TRUE(f.candidates.contains(Cell{c.col + dc, c.row + dr})) << dc << "," << dr;
    }
  }
  EXPECT_FALSE(f.candidates.contains(Cell{13, 10}));
  EXPECT_FALSE(f.candidates.contains(Cell{10, 7}));
}

TEST(CandidateSet, GivenFeatureAtCornerOrEdgeWhenRadiusTwoThenOnlyInGridCells) {
  Fixture corner;
  corner.feature(Cell{0, 0});
  EXPECT_EQ(corner.candidates.size(), 3 * 3 - 1);
  Fixture far_corner;
  far_corner.feature(Cell{29, 19});
  EXPECT_EQ(far_corner.candidates.size(), 3 * 3 - 1);
  Fixture edge;
  edge.feature(Cell{0, 10});
  EXPECT_EQ(edge.candidates.size(), 3 * 5 - 1);
  Fixture next_to_edge;
  next_to_edge.feature(Cell{1, 1});
  EXPECT_EQ(next_to_edge.candidates.size(), 4 * 4 - 1);
}

TEST(CandidateSet, GivenVisitedCellsWhenFeatureFoundThenTheyAreNotCandidates) {
  Fixture f;
  f.visit(Cell{9, 10});
  f.visit(Cell{11, 11});
  f.visit(Cell{12, 12});
  f.feature(Cell{10, 10});
  EXPECT_EQ(f.candidates.size(), 21);
  EXPECT_FALSE(f.candidates.contains(Cell{9, 10}));
  EXPECT_FALSE(f.candidates.contains(Cell{11, 11}));
  EXPECT_FALSE(f.candidates.contains(Cell{12, 12}));
}

TEST(CandidateSet, GivenCandidateWhenVisitedThenRemovedAndVersionBumps) {
  Fixture f;
  f.feature(Cell{10, 10});
  const auto v = f.candidates.version();
  f.visit(Cell{11, 10});
  EXPECT_FALSE(f.candidates.contains(Cell{11, 10}));
  EXPECT_EQ(f.candidates.size(), 23);
  EXPECT_GT(f.candidates.version(), v);
  // Visiting a cell that is not a candidate changes nothing.
  const auto v2 = f.candidates.version();
  f.visit(Cell{20, 5});
  f.candidates.onVisited(Cell{-3, 5});
  EXPECT_EQ(f.candidates.version(), v2);
  EXPECT_EQ(f.candidates.size(), 23);
}

TEST(CandidateSet, GivenCandidateWhenItBecomesAFeatureThenRemovedAndItsNeighboursAdded) {
  Fixture f;
  f.feature(Cell{10, 10});
  ASSERT_TRUE(f.candidates.contains(Cell{12, 10}));
  f.feature(Cell{12, 10});
  EXPECT_FALSE(f.candidates.contains(Cell{12, 10}));
  EXPECT_TRUE(f.candidates.contains(Cell{14, 10}));
  // Union of two 5 x 5 squares two columns apart (5 x 7 = 35) minus the two feature cells.
  EXPECT_EQ(f.candidates.size(), 33);
}

TEST(CandidateSet, GivenOverlappingFeaturesWhenAddedThenNoDuplicates) {
  Fixture f;
  f.feature(Cell{10, 10});
  f.feature(Cell{11, 10});
  EXPECT_EQ(f.candidates.size(), 5 * 6 - 2);
  const std::vector<int> idx = sortedIndices(f.candidates);
  EXPECT_EQ(std::adjacent_find(idx.begin(), idx.end()), idx.end());
}

TEST(CandidateSet, GivenAbandonedCandidateWhenNeighbourFeatureFoundThenNotReAdded) {
  Fixture f;
  f.feature(Cell{10, 10});
  const Cell gone{11, 11};
  const auto v = f.candidates.version();
  f.candidates.remove(gone);
  EXPECT_GT(f.candidates.version(), v);
  EXPECT_FALSE(f.candidates.contains(gone));
  EXPECT_EQ(f.candidates.size(), 23);
  f.feature(Cell{12, 12});  // gone is within its radius too
  EXPECT_FALSE(f.candidates.contains(gone));
  f.candidates.rebuild(f.maps);
  EXPECT_FALSE(f.candidates.contains(gone)) << "rebuild respects abandoned cells";
  f.candidates.clear();
  EXPECT_TRUE(f.candidates.empty());
  f.candidates.rebuild(f.maps);
  EXPECT_TRUE(f.candidates.contains(gone)) << "clear() forgets abandoned cells";
}

TEST(CandidateSet, GivenAbsentCellWhenRemovedThenNoOpAndNotAbandoned) {
  Fixture f;
  const auto v = f.candidates.version();
  f.candidates.remove(Cell{11, 11});
  f.candidates.remove(Cell{-1, 400});
  EXPECT_EQ(f.candidates.version(), v);
  f.feature(Cell{10, 10});
  EXPECT_TRUE(f.candidates.contains(Cell{11, 11}));
}

TEST(CandidateSet, GivenOffGridCellsWhenCalledThenIgnored) {
  Fixture f;
  f.candidates.onFeature(f.maps, Cell{-1, -1});
  f.candidates.onFeature(f.maps, Cell{30, 0});
  EXPECT_TRUE(f.candidates.empty());
  EXPECT_FALSE(f.candidates.contains(Cell{-1, 0}));
  EXPECT_FALSE(f.candidates.contains(Cell{0, 20}));
}

TEST(CandidateSet, GivenRadiusZeroWhenFeatureFoundThenNoCandidates) {
  Fixture f(30, 20, 0);
  f.feature(Cell{10, 10});
  EXPECT_TRUE(f.candidates.empty());
  Fixture negative(30, 20, -3);
  negative.feature(Cell{10, 10});
  EXPECT_TRUE(negative.candidates.empty());
}

TEST(CandidateSet, GivenListWhenIndexedThenDenseAndConsistentWithContains) {
  Fixture f;
  f.feature(Cell{5, 5});
  f.visit(Cell{6, 6});
  f.candidates.remove(Cell{4, 4});
  for (int i = 0; i < f.candidates.size(); ++i) {
    const int index = f.candidates.indexAt(i);
    ASSERT_GE(index, 0);
    ASSERT_LT(index, f.geometry.cellCount());
    EXPECT_TRUE(f.candidates.contains(f.geometry.cellOf(index)));
  }
  EXPECT_EQ(f.candidates.size(), 22);
}

TEST(CandidateSet, GivenRandomSequenceOf500MarksWhenComparedThenIncrementalEqualsRebuild) {
  Fixture f;
  std::mt19937 rng(2026);  // fixed seed; only raw mt19937 output is used (portable)
  std::vector<int> abandoned;
  for (int step = 0; step < 500; ++step) {
    const Cell c{static_cast<int>(rng() % 32) - 1, static_cast<int>(rng() % 22) - 1};
    const unsigned kind = rng() % 10;
    if (kind < 2) {
      f.feature(c);
    } else if (kind < 9) {
      f.visit(c);
    } else if (!f.candidates.empty()) {  // abandon a candidate
      const int index = f.candidates.indexAt(static_cast<int>(rng() % f.candidates.size()));
      f.candidates.remove(f.geometry.cellOf(index));
      abandoned.push_back(index);
    }
    if (step % 50 == 49) {
      const std::vector<int> incremental = sortedIndices(f.candidates);
      ASSERT_EQ(incremental, bruteForce(f.maps, kRadius, abandoned)) << "step " << step;
      // rebuild() on the live set (it keeps its abandoned cells) gives the same set.
      const auto v = f.candidates.version();
      f.candidates.rebuild(f.maps);
      EXPECT_GT(f.candidates.version(), v);
      ASSERT_EQ(sortedIndices(f.candidates), incremental) << "step " << step;
    }
  }
  EXPECT_GT(f.maps.featureCount(), 50);
  EXPECT_GT(f.candidates.size(), 0);
  EXPECT_FALSE(abandoned.empty());
}

TEST(CandidateSet, GivenNoAbandonedCellsWhenFreshSetRebuiltThenEqualsIncremental) {
  Fixture f;
  std::mt19937 rng(99);
  for (int step = 0; step < 500; ++step) {
    const Cell c{static_cast<int>(rng() % 30), static_cast<int>(rng() % 20)};
    if (rng() % 4 == 0) {
      f.feature(c);
    } else {
      f.visit(c);
    }
  }
  CandidateSet fresh;
  fresh.init(f.geometry, kRadius);
  fresh.rebuild(f.maps);
  EXPECT_EQ(sortedIndices(fresh), sortedIndices(f.candidates));
  EXPECT_EQ(sortedIndices(fresh), bruteForce(f.maps, kRadius, {}));
  EXPECT_GT(fresh.size(), 0);
}

}  // namespace
}  // namespace trench_finder::core
