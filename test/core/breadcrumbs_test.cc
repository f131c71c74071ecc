// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The breadcrumb ring, and the real-time discipline of the minimum-altitude
// reflex's retrace escape: this binary replaces the global operator new with a
// counting one (as realtime_test.cc) and runs the whole stack in a closed loop
// over a bottom with a bank, so that the reflex triggers, retraces and stops.
#include "trench_finder/core/breadcrumbs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <new>

#include "support/closed_loop.h"
#include "support/counting_allocator.h"
#include "trench_finder/core/behavior_stack.h"

namespace trench_finder::core {
namespace {

TEST(Breadcrumbs, GivenMovesShorterThanTheSpacingThenNoNewCrumb) {
  Breadcrumbs b(8, 5.0);
  EXPECT_TRUE(b.empty());
  EXPECT_TRUE(b.record(Point2(0.0, 0.0), 3.0));
  EXPECT_FALSE(b.record(Point2(4.9, 0.0), 3.0));
  EXPECT_TRUE(b.record(Point2(5.0, 0.0), 2.0));
  EXPECT_EQ(b.size(), 2);
  EXPECT_EQ(b.newestSeq(), 1u);
  EXPECT_EQ(b.oldestSeq(), 0u);
  EXPECT_DOUBLE_EQ(b.at(1).bottom_depth_m, 2.0);
  EXPECT_FALSE(b.record(Point2(NAN, 0.0), 2.0));
  EXPECT_FALSE(b.record(Point2(20.0, 0.0), INFINITY));
}

TEST(Breadcrumbs, GivenAFullRingThenTheOldestAreOverwrittenAndNumbersStayValid) {
  Breadcrumbs b(4, 1.0);
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(b.record(Point2(i, 0.0), i));
  EXPECT_EQ(b.size(), 4);
  EXPECT_EQ(b.capacity(), 4);
  EXPECT_EQ(b.oldestSeq(), 6u);
  EXPECT_EQ(b.newestSeq(), 9u);
  EXPECT_FALSE(b.contains(5));
  EXPECT_TRUE(b.contains(6));
  EXPECT_DOUBLE_EQ(b.at(6).position_m.x(), 6.0);
  EXPECT_DOUBLE_EQ(b.at(9).position_m.x(), 9.0);
  b.clear();
  EXPECT_TRUE(b.empty());
  EXPECT_FALSE(b.contains(9));
}

TEST(Breadcrumbs, FindDeepGivesTheMostRecentCrumbAtLeastThatDeep) {
  Breadcrumbs b(16, 1.0);
  const double depths[] = {4.0, 3.0, 2.6, 2.4, 2.2, 2.0};
  for (int i = 0; i < 6; ++i) ASSERT_TRUE(b.record(Point2(i, 0.0), depths[i]));
  std::uint64_t seq = 99;
  ASSERT_TRUE(b.findDeep(b.newestSeq(), 2.5, &seq));
  EXPECT_EQ(seq, 2u);
  ASSERT_TRUE(b.findDeep(1, 2.5, &seq));
  EXPECT_EQ(seq, 1u);
  EXPECT_FALSE(b.findDeep(b.newestSeq(), 5.0, &seq));
  EXPECT_TRUE(b.findDeep(1000, 2.0, &seq)) << "from past the newest: from the newest";
  EXPECT_EQ(seq, 5u);
  EXPECT_EQ(b.deepest(b.newestSeq()), 0u);
  EXPECT_EQ(b.deepest(3), 0u);
  ASSERT_TRUE(b.record(Point2(10.0, 0.0), 4.0));
  EXPECT_EQ(b.deepest(b.newestSeq()), 6u) << "the most recent of equals";
}

// The whole stack, default escape (retrace), over a basin 3 m deep whose West side is a bank
// rising to 0.3 m at x = 0, driven 1 m deep: the reflex triggers at the bank (bottom < 2 m).
struct Banked {
  [[nodiscard]] double depth(const Point2& p) const {
    return std::clamp(0.3 + 0.027 * p.x(), 0.3, 3.0) +
           8.0 * std::exp(-0.5 * std::pow((p.x() - 300.0) / 60.0, 2.0));
  }
};

TEST(BreadcrumbsRealtime, GivenTheRetraceEscapeWhenTickingThenNoAllocationAndTheReflexActs) {
  TrenchFinderConfig c;
  c.mission.zone = Box2{0.0, 0.0, 600.0, 1000.0};
  c.mission.search_origin_m = Point2(90.0, 500.0);
  c.mission.vehicle_depth_m = 1.0;
  c.safety.depth_envelope = false;
  c.safety.mission_time_limit_s = 3000.0;
  c.safety.escape = EscapeMode::kRetrace;
  const Banked bottom;
  test::ClosedLoop<Banked> loop(c, bottom, Pose2{Point2(90.0, 500.0), kPi}, 3);
  double lowest_m = 1e9;
  bool retraced = false;
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 36000; ++i) {
    (void)loop.step();
    lowest_m = std::min(lowest_m, bottom.depth(loop.vehicle.pose.position_m) - 1.0);
    retraced = retraced || loop.stack.minAltitude().retracing();
  }
  g_counting = false;
  EXPECT_EQ(g_allocations, 0);
  EXPECT_GE(loop.stack.minAltitude().triggerCount(), 1u);
  EXPECT_TRUE(retraced);
  EXPECT_GT(lowest_m, 0.3);
}

}  // namespace
}  // namespace trench_finder::core
