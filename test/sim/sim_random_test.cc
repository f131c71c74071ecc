// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/sim/sim_random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace trench_finder::sim {
namespace {

constexpr int kDraws = 1000000;

// Golden values from an independent implementation of splitmix64 seeding
// xoshiro256** 1.0 (Python, 64-bit integers): they pin the stream on every
// compiler and standard library.
TEST(Random, GivenSeedZeroStreamZeroWhenNextThenReferenceXoshiroOutputs) {
  Random rng(0, 0);
  EXPECT_EQ(rng.next(), 0x99ec5f36cb75f2b4ULL);
  EXPECT_EQ(rng.next(), 0xbf6e1f784956452aULL);
  EXPECT_EQ(rng.next(), 0x1a5f849d4933e6e0ULL);
  EXPECT_EQ(rng.next(), 0x6aa594f1262d2d2cULL);
}

TEST(Random, GivenSeedAndStreamWhenNextThenStreamMixedIntoSeedByGoldenRatio) {
  Random rng(42, 7);
  EXPECT_EQ(rng.next(), 0x22459fd7633d5944ULL);
  EXPECT_EQ(rng.next(), 0x37c9eaa70ac82688ULL);
  EXPECT_EQ(rng.next(), 0x9e130061b0b2b476ULL);
  EXPECT_EQ(rng.next(), 0x4b30f7169eb06557ULL);
}

TEST(Random, GivenSameSeedAndStreamWhenDrawingMixedCallsThenIdenticalSequences) {
  Random a(1234, 5);
  Random b(1234, 5);
  for (int i = 0; i < 10000; ++i) {
    ASSERT_EQ(a.next(), b.next());
    ASSERT_EQ(a.uniform(), b.uniform());
    ASSERT_EQ(a.gaussian(2.0), b.gaussian(2.0));
    ASSERT_EQ(a.bernoulli(0.3), b.bernoulli(0.3));
  }
}

TEST(Random, GivenDifferentStreamOrSeedWhenDrawingThenSequencesDiffer) {
  Random base(1234, 5);
  Random other_stream(1234, 6);
  Random other_seed(1235, 5);
  int same_stream_matches = 0;
  int same_seed_matches = 0;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t v = base.next();
    same_stream_matches += v == other_stream.next() ? 1 : 0;
    same_seed_matches += v == other_seed.next() ? 1 : 0;
  }
  EXPECT_EQ(same_stream_matches, 0);
  EXPECT_EQ(same_seed_matches, 0);
}

TEST(Random, GivenDefaultConstructedWhenComparedToSeedOneStreamZeroThenSame) {
  Random a;
  Random b(1, 0);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a.next(), b.next());
}

TEST(Random, GivenMillionUniformDrawsThenInUnitIntervalWithUniformMoments) {
  Random rng(7, 1);
  double sum = 0.0;
  double sum2 = 0.0;
  double lo = 1.0;
  double hi = 0.0;
  int below_tenth = 0;
  for (int i = 0; i < kDraws; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    below_tenth += u < 0.1 ? 1 : 0;
  }
  const double n = static_cast<double>(kDraws);
  const double mean = sum / n;
  const double var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 0.002);         // SE 0.00029
  EXPECT_NEAR(var, 1.0 / 12.0, 0.0005);  // SE 0.000075
  EXPECT_LT(lo, 1e-5);
  EXPECT_GT(hi, 1.0 - 1e-5);
  EXPECT_NEAR(static_cast<double>(below_tenth) / n, 0.1, 0.0015);  // 5 SE
}

TEST(Random, GivenRangeWhenUniformThenWithinHalfOpenRangeAndCentred) {
  Random rng(9, 2);
  double sum = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double v = rng.uniform(-3.0, 5.0);
    ASSERT_GE(v, -3.0);
    ASSERT_LT(v, 5.0);
    sum += v;
  }
  EXPECT_NEAR(sum / 100000.0, 1.0, 0.05);  // SE 0.0073
}

TEST(Random, GivenMillionGaussianDrawsThenMeanSigmaAndKurtosisWithinHalfPercent) {
  constexpr double kSigma = 2.0;
  Random rng(2026, 3);
  double sum = 0.0;
  double sum2 = 0.0;
  double sum4 = 0.0;
  int beyond_three = 0;
  for (int i = 0; i < kDraws; ++i) {
    const double g = rng.gaussian(kSigma);
    ASSERT_TRUE(std::isfinite(g));
    sum += g;
    sum2 += g * g;
    sum4 += g * g * g * g;
    beyond_three += std::fabs(g) > 3.0 * kSigma ? 1 : 0;
  }
  const double n = static_cast<double>(kDraws);
  const double mean = sum / n;
  const double var = sum2 / n - mean * mean;
  const double sigma = std::sqrt(var);
  EXPECT_NEAR(mean, 0.0, 0.005 * kSigma);          // SE 0.001 sigma
  EXPECT_NEAR(sigma, kSigma, 0.005 * kSigma);      // SE 0.0007 sigma
  EXPECT_NEAR(sum4 / n / (var * var), 3.0, 0.03);  // Gaussian kurtosis, SE 0.005
  // P(|z| > 3) = 0.0027: SE 5.2e-5.
  EXPECT_NEAR(static_cast<double>(beyond_three) / n, 0.0027, 0.0003);
}

TEST(Random, GivenGaussianPairsThenSpareIsUsedAndPairsUncorrelated) {
  Random rng(11, 4);
  double sxy = 0.0;
  constexpr int kPairs = 200000;
  for (int i = 0; i < kPairs; ++i) {
    const double a = rng.gaussian();
    const double b = rng.gaussian();
    sxy += a * b;
  }
  EXPECT_NEAR(sxy / kPairs, 0.0, 0.01);  // SE 0.0022
  // Box-Muller uses two uniforms per pair: the spare costs no draw.
  Random g(5, 5);
  Random u(5, 5);
  (void)g.gaussian();
  (void)g.gaussian();
  (void)u.uniform();
  (void)u.uniform();
  EXPECT_EQ(g.next(), u.next());
}

TEST(Random, GivenZeroSigmaWhenGaussianThenZero) {
  Random rng(3, 3);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(rng.gaussian(0.0), 0.0);
}

TEST(Random, GivenProbabilityOutOfRangeOrNaNWhenBernoulliThenNeverOrAlways) {
  Random rng(17, 1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < 100000; ++i) {
    ASSERT_FALSE(rng.bernoulli(0.0));
    ASSERT_FALSE(rng.bernoulli(-0.5));
    ASSERT_FALSE(rng.bernoulli(nan));
    ASSERT_TRUE(rng.bernoulli(1.0));
    ASSERT_TRUE(rng.bernoulli(2.0));
  }
}

TEST(Random, GivenProbabilityThirtyPercentWhenBernoulliThenRateWithinThreeSigma) {
  Random rng(19, 1);
  constexpr int kN = 100000;
  int hits = 0;
  for (int i = 0; i < kN; ++i) hits += rng.bernoulli(0.3) ? 1 : 0;
  const double sd = std::sqrt(kN * 0.3 * 0.7);
  EXPECT_NEAR(static_cast<double>(hits), 0.3 * kN, 3.0 * sd);
}

TEST(Random, GivenAnyProbabilityWhenBernoulliThenExactlyOneDrawConsumed) {
  for (double p : {-1.0, 0.0, 0.5, 1.0, 3.0}) {
    Random a(23, 2);
    Random b(23, 2);
    (void)a.bernoulli(p);
    (void)b.uniform();
    EXPECT_EQ(a.next(), b.next()) << "p = " << p;
  }
}

}  // namespace
}  // namespace trench_finder::sim
