// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/grid_map.h"

#include <gtest/gtest.h>

#include <random>

namespace trench_finder::core {
namespace {

GridGeometry smallGrid() { return GridGeometry(Box2{0.0, 0.0, 100.0, 50.0}, 10.0); }  // 10 x 5

TEST(FeatureMaps, GivenFreshMapsWhenQueriedThenNothingVisited) {
  FeatureMaps maps;
  maps.init(smallGrid());
  EXPECT_EQ(maps.visitedCount(), 0);
  EXPECT_EQ(maps.featureCount(), 0);
  ASSERT_EQ(maps.visitLayer().size(), 50u);
  ASSERT_EQ(maps.featureLayer().size(), 50u);
  for (int i = 0; i < 50; ++i) {
    const Cell c = maps.geometry().cellOf(i);
    EXPECT_FALSE(maps.visited(c));
    EXPECT_FALSE(maps.feature(c));
    EXPECT_EQ(maps.visitCount(c), 0);
  }
}

TEST(FeatureMaps, GivenUnvisitedCellWhenVisitedTwiceThenNewOnceCountTwoVersionOnce) {
  FeatureMaps maps;
  maps.init(smallGrid());
  const Cell c{3, 2};
  const auto v0 = maps.version();
  EXPECT_TRUE(maps.markVisited(c));
  const auto v1 = maps.version();
  EXPECT_GT(v1, v0);
  EXPECT_FALSE(maps.markVisited(c));
  EXPECT_EQ(maps.version(), v1) << "a repeat visit does not change the visited set";
  EXPECT_EQ(maps.visitCount(c), 2);
  EXPECT_EQ(maps.visitedCount(), 1);
  EXPECT_TRUE(maps.visited(c));
  EXPECT_FALSE(maps.feature(c));
  EXPECT_EQ(maps.visitLayer()[static_cast<std::size_t>(maps.geometry().index(c))], 2);
}

TEST(FeatureMaps, GivenManyVisitsWhenCountingThenSaturatesAt65535) {
  FeatureMaps maps;
  maps.init(smallGrid());
  const Cell c{0, 0};
  for (int i = 0; i < 70000; ++i) maps.markVisited(c);
  EXPECT_EQ(maps.visitCount(c), 65535);
  EXPECT_EQ(maps.visitedCount(), 1);
  EXPECT_TRUE(maps.visited(c));
}

TEST(FeatureMaps, GivenUnvisitedCellWhenFeatureMarkedThenAlsoVisited) {
  FeatureMaps maps;
  maps.init(smallGrid());
  const Cell c{9, 4};
  const auto v0 = maps.version();
  EXPECT_TRUE(maps.markFeature(c));
  EXPECT_GT(maps.version(), v0);
  EXPECT_TRUE(maps.feature(c));
  EXPECT_TRUE(maps.visited(c));
  EXPECT_EQ(maps.visitCount(c), 1);
  EXPECT_EQ(maps.visitedCount(), 1);
  EXPECT_EQ(maps.featureCount(), 1);
  const auto v1 = maps.version();
  EXPECT_FALSE(maps.markFeature(c));
  EXPECT_EQ(maps.version(), v1);
  EXPECT_EQ(maps.featureCount(), 1);
}

TEST(FeatureMaps, GivenVisitedCellWhenFeatureMarkedThenVisitCountUnchangedAndVersionBumps) {
  FeatureMaps maps;
  maps.init(smallGrid());
  const Cell c{4, 1};
  maps.markVisited(c);
  maps.markVisited(c);
  const auto v = maps.version();
  EXPECT_TRUE(maps.markFeature(c));
  EXPECT_GT(maps.version(), v);
  EXPECT_EQ(maps.visitCount(c), 2);
  EXPECT_EQ(maps.visitedCount(), 1);
  EXPECT_EQ(maps.featureCount(), 1);
}

TEST(FeatureMaps, GivenOffGridCellsWhenMarkedThenIgnored) {
  FeatureMaps maps;
  maps.init(smallGrid());
  const auto v = maps.version();
  for (const Cell& c : {Cell{-1, 0}, Cell{0, -1}, Cell{10, 0}, Cell{0, 5}, Cell{1000000, 3}}) {
    EXPECT_FALSE(maps.markVisited(c));
    EXPECT_FALSE(maps.markFeature(c));
    EXPECT_FALSE(maps.visited(c));
    EXPECT_FALSE(maps.feature(c));
    EXPECT_EQ(maps.visitCount(c), 0);
  }
  EXPECT_EQ(maps.version(), v);
  EXPECT_EQ(maps.visitedCount(), 0);
  EXPECT_EQ(maps.featureCount(), 0);
}

TEST(FeatureMaps, GivenMarkedMapsWhenClearedThenEmptyAndVersionBumpsOnlyIfChanged) {
  FeatureMaps maps;
  maps.init(smallGrid());
  maps.markFeature(Cell{1, 1});
  maps.markVisited(Cell{2, 2});
  const auto v = maps.version();
  maps.clear();
  EXPECT_GT(maps.version(), v);
  EXPECT_EQ(maps.visitedCount(), 0);
  EXPECT_EQ(maps.featureCount(), 0);
  EXPECT_FALSE(maps.visited(Cell{1, 1}));
  EXPECT_FALSE(maps.feature(Cell{1, 1}));
  EXPECT_EQ(maps.visitCount(Cell{2, 2}), 0);
  const auto v2 = maps.version();
  maps.clear();
  EXPECT_EQ(maps.version(), v2);
  // Still usable after clear.
  EXPECT_TRUE(maps.markVisited(Cell{1, 1}));
}

TEST(FeatureMaps, GivenReinitWhenVersionComparedThenDiffersFromBefore) {
  FeatureMaps maps;
  maps.init(smallGrid());
  const auto v = maps.version();
  maps.init(smallGrid());
  EXPECT_NE(maps.version(), v);
}

TEST(FeatureMaps, GivenRandomMarksWhenCheckedThenFeatureSubsetOfVisitedAndCountsMatchLayers) {
  FeatureMaps maps;
  maps.init(smallGrid());
  std::mt19937 rng(42);  // mt19937's sequence is fixed by the standard; distributions are not
  std::uint64_t last_version = maps.version();
  for (int i = 0; i < 500; ++i) {
    const Cell c{static_cast<int>(rng() % 14) - 2,
                 static_cast<int>(rng() % 9) - 2};  // some off-grid
    const bool changed = rng() % 10 < 3 ? maps.markFeature(c) : maps.markVisited(c);
    EXPECT_EQ(maps.version() != last_version, changed);
    last_version = maps.version();
  }
  int visited = 0;
  int features = 0;
  for (std::size_t i = 0; i < maps.visitLayer().size(); ++i) {
    visited += maps.visitLayer()[i] != 0 ? 1 : 0;
    features += maps.featureLayer()[i] != 0 ? 1 : 0;
    if (maps.featureLayer()[i] != 0) {
      EXPECT_NE(maps.visitLayer()[i], 0) << "F within V at " << i;
    }
  }
  EXPECT_EQ(maps.visitedCount(), visited);
  EXPECT_EQ(maps.featureCount(), features);
  EXPECT_GT(features, 0);
}

}  // namespace
}  // namespace trench_finder::core
