// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/arbiter.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

namespace trench_finder::core {
namespace {

// A behavior whose activity and output the test controls.
class ScriptedBehavior final : public Behavior {
 public:
  ScriptedBehavior(const char* name, double heading) : name_(name), heading_(heading) {}
  [[nodiscard]] const char* name() const noexcept override { return name_; }
  std::optional<Command> tick(const Blackboard& board) noexcept override {
    ++ticks;
    last_time = board.now;
    if (!active) return std::nullopt;
    return Command{heading_, 1.0, 2.0};
  }
  bool active = false;
  int ticks = 0;
  Time last_time;

 private:
  const char* name_;
  double heading_;
};

Blackboard boardAt(double t_s) {
  Blackboard b;
  b.now = Time::fromSeconds(t_s);
  return b;
}

TEST(Arbiter, GivenTickRateTenHertzThenPeriodIsOneTenthSecond) {
  Arbiter arbiter(ArbiterConfig{10.0});
  EXPECT_EQ(arbiter.period().nanoseconds(), 100000000);
}

TEST(Arbiter, GivenNoActiveBehaviorWhenTickThenNoCommandAndNoWinner) {
  Arbiter arbiter(ArbiterConfig{});
  ScriptedBehavior low("low", 0.1);
  ASSERT_TRUE(arbiter.add(low, 1));
  const ArbiterResult r = arbiter.tick(boardAt(0.1));
  EXPECT_FALSE(r.has_command);
  EXPECT_EQ(r.winner, -1);
  EXPECT_STREQ(r.winner_name, "");
  EXPECT_EQ(r.active_mask, 0u);
  EXPECT_EQ(low.ticks, 1);
}

TEST(Arbiter, GivenTwoActiveBehaviorsThenHigherPriorityWinsAndBothAreTicked) {
  Arbiter arbiter(ArbiterConfig{});
  ScriptedBehavior mission("mission", 0.5);
  ScriptedBehavior safety("safety", -1.0);
  ASSERT_TRUE(arbiter.add(mission, 100));  // registered first, lower priority
  ASSERT_TRUE(arbiter.add(safety, 300));
  mission.active = true;
  safety.active = true;
  const ArbiterResult r = arbiter.tick(boardAt(0.1));
  ASSERT_TRUE(r.has_command);
  EXPECT_DOUBLE_EQ(r.command.heading_rad, -1.0);
  EXPECT_EQ(r.winner, 1);
  EXPECT_STREQ(r.winner_name, "safety");
  EXPECT_EQ(r.winner_priority, 300);
  EXPECT_EQ(r.active_mask, 0b11u);
  EXPECT_EQ(mission.ticks, 1);  // overridden behaviors still run every tick
  EXPECT_EQ(safety.ticks, 1);
}

TEST(Arbiter, GivenSafetyOverrideWhenSafetyReleasesThenMissionBehaviorWinsAgain) {
  Arbiter arbiter(ArbiterConfig{});
  ScriptedBehavior mission("mission", 0.5);
  ScriptedBehavior safety("safety", -1.0);
  ASSERT_TRUE(arbiter.add(mission, 100));
  ASSERT_TRUE(arbiter.add(safety, 300));
  mission.active = true;
  EXPECT_STREQ(arbiter.tick(boardAt(0.1)).winner_name, "mission");
  safety.active = true;
  EXPECT_STREQ(arbiter.tick(boardAt(0.2)).winner_name, "safety");
  safety.active = false;
  const ArbiterResult r = arbiter.tick(boardAt(0.3));
  EXPECT_STREQ(r.winner_name, "mission");
  EXPECT_DOUBLE_EQ(r.command.heading_rad, 0.5);
  EXPECT_EQ(arbiter.wins(0), 2u);
  EXPECT_EQ(arbiter.wins(1), 1u);
  EXPECT_EQ(r.tick, 3u);
}

TEST(Arbiter, GivenDuplicatePriorityOrBehaviorThenAddIsRefused) {
  Arbiter arbiter(ArbiterConfig{});
  ScriptedBehavior a("a", 0.0);
  ScriptedBehavior b("b", 0.0);
  ASSERT_TRUE(arbiter.add(a, 5));
  EXPECT_FALSE(arbiter.add(b, 5));
  EXPECT_FALSE(arbiter.add(a, 6));
  EXPECT_EQ(arbiter.size(), 1);
}

TEST(Arbiter, GivenTickingStartedThenAddIsRefused) {
  Arbiter arbiter(ArbiterConfig{});
  ScriptedBehavior a("a", 0.0);
  ScriptedBehavior b("b", 0.0);
  ASSERT_TRUE(arbiter.add(a, 5));
  (void)arbiter.tick(boardAt(0.1));
  EXPECT_FALSE(arbiter.add(b, 6));
}

TEST(Arbiter, GivenMoreThanCapacityThenExtraBehaviorsAreRefused) {
  Arbiter arbiter(ArbiterConfig{});
  std::vector<std::unique_ptr<ScriptedBehavior>> behaviors;
  for (int i = 0; i < kMaxBehaviors + 2; ++i) {
    behaviors.push_back(std::make_unique<ScriptedBehavior>("x", 0.0));
    const bool added = arbiter.add(*behaviors.back(), i);
    EXPECT_EQ(added, i < kMaxBehaviors) << i;
  }
  EXPECT_EQ(arbiter.size(), kMaxBehaviors);
}

TEST(Arbiter, GivenTimeGoingBackwardsThenTickIsRejectedCountedAndNothingRuns) {
  Arbiter arbiter(ArbiterConfig{});
  ScriptedBehavior a("a", 0.7);
  ASSERT_TRUE(arbiter.add(a, 1));
  a.active = true;
  const ArbiterResult first = arbiter.tick(boardAt(5.0));
  ASSERT_FALSE(first.rejected);
  const ArbiterResult back = arbiter.tick(boardAt(4.0));
  EXPECT_TRUE(back.rejected);
  EXPECT_EQ(a.ticks, 1);
  EXPECT_DOUBLE_EQ(back.command.heading_rad, first.command.heading_rad);
  const ArbiterResult same = arbiter.tick(boardAt(5.0));
  EXPECT_TRUE(same.rejected);
  EXPECT_EQ(arbiter.rejectedTicks(), 2u);
  const ArbiterResult next = arbiter.tick(boardAt(5.1));
  EXPECT_FALSE(next.rejected);
  EXPECT_EQ(next.tick, 2u);
  EXPECT_EQ(a.ticks, 2);
}

TEST(FixedRateTimer, GivenIrregularClockThenTicksAreEvenlySpacedAndNoneIsLost) {
  FixedRateTimer timer(Time::fromSeconds(0.0), Duration::fromSeconds(0.1));
  int ticks = 0;
  Time t;
  Time last = Time::fromSeconds(-1.0);
  // A clock that jumps by 0.37 s: 100 jumps = 37 s -> ticks at 0.0 .. 37.0 = 371.
  for (int i = 0; i <= 100; ++i) {
    const Time now = Time::fromSeconds(0.37 * i);
    while (timer.poll(now, &t)) {
      if (ticks > 0) {
        EXPECT_EQ((t - last).nanoseconds(), 100000000);
      }
      last = t;
      ++ticks;
    }
  }
  EXPECT_EQ(ticks, 371);
}

}  // namespace
}  // namespace trench_finder::core
