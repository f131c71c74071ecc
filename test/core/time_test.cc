// Copyright 2026 trench_finder developers. Apache-2.0.
//
// core/time.h: conversions rounded to the nanosecond; absurd spans saturate instead of
// overflowing (a fuzzed navigation position of 1e300 m once made an infinite transit deadline,
// converted to int64 with undefined behaviour).
#include "trench_finder/core/time.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

namespace trench_finder::core {
namespace {

TEST(Duration, GivenSecondsWhenConvertedThenRoundedToTheNanosecond) {
  EXPECT_EQ(Duration::fromSeconds(0.1).nanoseconds(), 100'000'000);
  EXPECT_EQ(Duration::fromSeconds(-0.1).nanoseconds(), -100'000'000);
  EXPECT_EQ(Duration::fromSeconds(1.4e-9).nanoseconds(), 1);
  EXPECT_EQ(Time::fromSeconds(18000.0).nanoseconds(), 18'000'000'000'000);
}

TEST(Duration, GivenInfiniteHugeOrNaNSecondsWhenConvertedThenSaturatedOrZero) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(Duration::fromSeconds(inf).nanoseconds(), INT64_MAX);
  EXPECT_EQ(Duration::fromSeconds(-inf).nanoseconds(), -INT64_MAX);
  EXPECT_EQ(Duration::fromSeconds(1e300).nanoseconds(), INT64_MAX);
  EXPECT_EQ(Duration::fromSeconds(std::numeric_limits<double>::quiet_NaN()).nanoseconds(), 0);
  EXPECT_EQ(Duration::fromSeconds(9.0e9).nanoseconds(), 9'000'000'000'000'000'000);
}

TEST(Duration, GivenSumsBeyondTheRangeWhenAddedOrSubtractedThenSaturated) {
  const Duration big = Duration::fromSeconds(1e300);
  const Time t = Time::fromSeconds(100.0);
  EXPECT_EQ((t + big).nanoseconds(), INT64_MAX);
  EXPECT_EQ((big + big).nanoseconds(), INT64_MAX);
  EXPECT_EQ((t - big).nanoseconds(), -INT64_MAX + 100'000'000'000);
  EXPECT_EQ(((t + big) - Time::fromSeconds(-1e300)).nanoseconds(), INT64_MAX);
  EXPECT_EQ((Time::fromSeconds(-1e300) - (t + big)).nanoseconds(), -INT64_MAX);
  EXPECT_TRUE(t < t + big) << "a saturated deadline is still in the future";
}

}  // namespace
}  // namespace trench_finder::core
