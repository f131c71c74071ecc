// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/ros/input_gate.h"

#include <gtest/gtest.h>

namespace trench_finder::ros1 {
namespace {

core::Time at(double s) { return core::Time::fromSeconds(s); }

TEST(InputGate, GivenMessagesInOrderInTheFrameWhenCheckedThenAllAcceptedAndCounted) {
  InputGate gate("odom", core::Duration::fromSeconds(1.0));
  for (int k = 1; k <= 5; ++k) {
    EXPECT_EQ(gate.check("odom", at(0.1 * k), at(0.1 * k), true), InputVerdict::kAccept);
  }
  EXPECT_EQ(gate.counters().accepted, 5u);
  EXPECT_EQ(gate.counters().out_of_order + gate.counters().stale + gate.counters().wrong_frame +
                gate.counters().not_finite,
            0u);
}

TEST(InputGate, GivenAWrongFrameWhenCheckedThenRejectedAsWrongFrameBeforeAnythingElse) {
  InputGate gate("odom", core::Duration::fromSeconds(1.0));
  EXPECT_EQ(gate.check("map", at(1.0), at(1.0), false), InputVerdict::kWrongFrame);
  EXPECT_EQ(gate.check("", at(1.0), at(1.0), true), InputVerdict::kWrongFrame);
  EXPECT_EQ(gate.counters().wrong_frame, 2u);
  EXPECT_EQ(gate.counters().accepted, 0u);
}

TEST(InputGate, GivenALeadingSlashWhenCheckedThenTheFrameMatches) {
  InputGate gate("/odom", core::Duration::fromSeconds(1.0));
  EXPECT_EQ(gate.expectedFrame(), "odom");
  EXPECT_EQ(gate.check("/odom", at(1.0), at(1.0), true), InputVerdict::kAccept);
  EXPECT_EQ(gate.check("odom", at(2.0), at(2.0), true), InputVerdict::kAccept);
}

TEST(InputGate, GivenANonFiniteFieldWhenCheckedThenRejectedAndLaterMessagesStillAccepted) {
  InputGate gate("altimeter", core::Duration::fromSeconds(1.0));
  EXPECT_EQ(gate.check("altimeter", at(1.0), at(1.0), false), InputVerdict::kNotFinite);
  // A rejected message does not move the ordering point.
  EXPECT_EQ(gate.check("altimeter", at(0.5), at(1.0), true), InputVerdict::kAccept);
  EXPECT_EQ(gate.counters().not_finite, 1u);
}

TEST(InputGate, GivenTimeGoingBackwardsOrADuplicateStampWhenCheckedThenOutOfOrder) {
  InputGate gate("odom", core::Duration::fromSeconds(10.0));
  EXPECT_EQ(gate.check("odom", at(5.0), at(5.0), true), InputVerdict::kAccept);
  EXPECT_EQ(gate.check("odom", at(4.9), at(5.0), true), InputVerdict::kOutOfOrder);
  EXPECT_EQ(gate.check("odom", at(5.0), at(5.0), true), InputVerdict::kOutOfOrder);
  EXPECT_EQ(gate.check("odom", at(5.1), at(5.1), true), InputVerdict::kAccept);
  EXPECT_EQ(gate.counters().out_of_order, 2u);
  EXPECT_EQ(gate.counters().accepted, 2u);
}

TEST(InputGate, GivenAMessageOlderThanMaxAgeWhenCheckedThenStale) {
  InputGate gate("odom", core::Duration::fromSeconds(1.0));
  EXPECT_EQ(gate.check("odom", at(10.0), at(11.5), true), InputVerdict::kStale);
  EXPECT_EQ(gate.check("odom", at(10.6), at(11.5), true), InputVerdict::kAccept);
  // A stamp in the future of `now` is not stale (clocks of sender and receiver differ).
  EXPECT_EQ(gate.check("odom", at(12.0), at(11.5), true), InputVerdict::kAccept);
  EXPECT_EQ(gate.counters().stale, 1u);
}

TEST(InputGate, GivenZeroMaxAgeWhenCheckedThenNoStalenessCheck) {
  InputGate gate("odom", core::Duration::fromSeconds(0.0));
  EXPECT_EQ(gate.check("odom", at(1.0), at(1000.0), true), InputVerdict::kAccept);
}

TEST(InputCounters, GivenTwoGatesWhenSummedThenEveryCounterAdds) {
  InputCounters a{1, 2, 3, 4, 5};
  const InputCounters b{10, 20, 30, 40, 50};
  a += b;
  EXPECT_EQ(a.accepted, 11u);
  EXPECT_EQ(a.wrong_frame, 22u);
  EXPECT_EQ(a.not_finite, 33u);
  EXPECT_EQ(a.out_of_order, 44u);
  EXPECT_EQ(a.stale, 55u);
}

}  // namespace
}  // namespace trench_finder::ros1
