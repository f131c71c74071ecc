// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/moving_average.h"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <limits>
#include <random>

namespace trench_finder::core {
namespace {

// Mean of the values in `window`, summed in long double (the reference).
double exactMean(const std::deque<double>& window) {
  long double sum = 0.0L;
  for (double v : window) sum += static_cast<long double>(v);
  return static_cast<double>(sum / static_cast<long double>(window.size()));
}

TEST(MovingAverage, GivenWindowFiveWhenFewerSamplesThenMeanOfAvailableSamples) {
  MovingAverage f(5);
  EXPECT_DOUBLE_EQ(f.add(1.0), 1.0);
  EXPECT_DOUBLE_EQ(f.add(2.0), 1.5);
  EXPECT_DOUBLE_EQ(f.add(6.0), 3.0);
  EXPECT_EQ(f.count(), 3);
  EXPECT_FALSE(f.full());
  EXPECT_DOUBLE_EQ(f.mean(), 3.0);
}

TEST(MovingAverage, GivenFullWindowWhenMoreSamplesThenMeanOfLastWindowOnly) {
  MovingAverage f(3);
  f.add(1.0);
  f.add(2.0);
  EXPECT_FALSE(f.full());
  EXPECT_DOUBLE_EQ(f.add(3.0), 2.0);
  EXPECT_TRUE(f.full());
  EXPECT_DOUBLE_EQ(f.add(10.0), 5.0);   // 2, 3, 10
  EXPECT_DOUBLE_EQ(f.add(20.0), 11.0);  // 3, 10, 20
  EXPECT_DOUBLE_EQ(f.add(30.0), 20.0);  // 10, 20, 30
  EXPECT_DOUBLE_EQ(f.add(0.0), 50.0 / 3.0);
  EXPECT_EQ(f.count(), 3);
}

TEST(MovingAverage, GivenNoSamplesWhenMeanThenZeroAndNotFull) {
  MovingAverage f(4);
  EXPECT_EQ(f.count(), 0);
  EXPECT_FALSE(f.full());
  EXPECT_EQ(f.mean(), 0.0);
}

TEST(MovingAverage, GivenWindowOneWhenSamplesThenOutputEqualsInput) {
  MovingAverage f(1);
  EXPECT_DOUBLE_EQ(f.add(4.25), 4.25);
  EXPECT_TRUE(f.full());
  EXPECT_DOUBLE_EQ(f.add(-7.5), -7.5);
}

TEST(MovingAverage, GivenWindowOutOfRangeWhenConstructedThenClampedToOneAndMax) {
  MovingAverage zero(0);
  EXPECT_EQ(zero.window(), 1);
  zero.add(3.0);
  EXPECT_TRUE(zero.full());

  MovingAverage negative(-3);
  EXPECT_EQ(negative.window(), 1);

  MovingAverage huge(1000);
  EXPECT_EQ(huge.window(), kMaxFilterWindow);
  for (int i = 0; i < kMaxFilterWindow - 1; ++i) huge.add(1.0);
  EXPECT_FALSE(huge.full());
  huge.add(1.0);
  EXPECT_TRUE(huge.full());
  // Mean over exactly kMaxFilterWindow samples: one more 65 replaces a 1.
  EXPECT_DOUBLE_EQ(huge.add(65.0), (63.0 + 65.0) / 64.0);
}

TEST(MovingAverage, GivenNonFiniteSampleWhenAddedThenIgnored) {
  MovingAverage f(3);
  f.add(1.0);
  f.add(2.0);
  EXPECT_DOUBLE_EQ(f.add(std::numeric_limits<double>::quiet_NaN()), 1.5);
  EXPECT_DOUBLE_EQ(f.add(std::numeric_limits<double>::infinity()), 1.5);
  EXPECT_DOUBLE_EQ(f.add(-std::numeric_limits<double>::infinity()), 1.5);
  EXPECT_EQ(f.count(), 2);
  EXPECT_DOUBLE_EQ(f.add(3.0), 2.0);
  EXPECT_DOUBLE_EQ(f.add(4.0), 3.0);
  EXPECT_TRUE(std::isfinite(f.mean()));
}

TEST(MovingAverage, GivenResetWhenSamplesAddedThenOldSamplesForgotten) {
  MovingAverage f(3);
  f.add(100.0);
  f.add(100.0);
  f.add(100.0);
  f.reset();
  EXPECT_EQ(f.count(), 0);
  EXPECT_FALSE(f.full());
  EXPECT_DOUBLE_EQ(f.add(1.0), 1.0);
  EXPECT_DOUBLE_EQ(f.add(2.0), 1.5);
}

// 1e6 samples of 1e3 + small values (a 10-hour mission at 10 Hz is 3.6e5):
// every output must match the exact mean of the window to 1e-9.
TEST(MovingAverage, GivenMillionSamplesNearOneThousandWhenAveragedThenWithinOneNanoOfExactMean) {
  for (int window : {5, 7, 64}) {
    MovingAverage f(window);
    std::deque<double> reference;
    std::mt19937 rng(12345U + static_cast<unsigned>(window));
    std::uniform_real_distribution<double> small(-0.05, 0.05);
    double max_error = 0.0;
    for (int i = 0; i < 1000000; ++i) {
      const double v = 1e3 + small(rng);
      reference.push_back(v);
      if (static_cast<int>(reference.size()) > window) reference.pop_front();
      const double got = f.add(v);
      if (i % 97 == 0 || i > 1000000 - 200) {  // the reference sum is O(window): sample it
        max_error = std::max(max_error, std::fabs(got - exactMean(reference)));
      }
    }
    EXPECT_LT(max_error, 1e-9) << "window " << window;
    EXPECT_NEAR(f.mean(), exactMean(reference), 1e-9) << "window " << window;
  }
}

// A lone huge outlier destroys the low digits of a running sum; without the
// exact recomputation at each wrap the error (here ~0.1) would stay forever.
TEST(MovingAverage, GivenHugeOutlierWhenItHasLeftTheWindowThenNoResidueInTheMean) {
  MovingAverage f(5);
  std::deque<double> reference;
  auto add = [&](double v) {
    reference.push_back(v);
    if (reference.size() > 5) reference.pop_front();
    return f.add(v);
  };
  add(0.123);
  add(0.456);
  add(1e17);
  for (int i = 0; i < 10; ++i) add(0.1 * (i + 1));  // two windows: outlier gone, ring wrapped
  EXPECT_NEAR(f.mean(), exactMean(reference), 1e-12);
  for (int i = 0; i < 1000; ++i) add(0.37 + 0.001 * i);
  EXPECT_NEAR(f.mean(), exactMean(reference), 1e-12);
}

}  // namespace
}  // namespace trench_finder::core
