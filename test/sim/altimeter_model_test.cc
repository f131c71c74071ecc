// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/sim/altimeter_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace trench_finder::sim {
namespace {

using core::Point2;
using core::Time;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A 100 x 100 grid of 1 m cells, lower-left corner (0, 0), depth f(x, y) at cell centres.
Bathymetry grid(const std::function<double(double, double)>& f, int n = 100) {
  std::vector<float> d(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const double x = c + 0.5;
      const double y = (n - 1 - r) + 0.5;  // row 0 = north edge
      d[static_cast<std::size_t>(r * n + c)] = static_cast<float>(f(x, y));
    }
  }
  return Bathymetry(n, n, 1.0, 0.0, 0.0, std::move(d));
}

VehicleState at(double x, double y, double depth_m) {
  VehicleState s;
  s.pose.position_m = {x, y};
  s.depth_m = depth_m;
  return s;
}

AltimeterParams noiseless() {
  AltimeterParams p;
  p.noise_sigma_m = 0.0;
  return p;
}

TEST(AltimeterModel,
     GivenFlatBottomWhenMeasuringManyTimesThenMeanIsAltitudeAndSigmaWithinFivePercent) {
  const Bathymetry flat = grid([](double, double) { return 20.0; });
  AltimeterModel alt(AltimeterParams{}, 1);  // sigma 0.03 m
  const VehicleState truth = at(50.0, 50.0, 5.0);
  EXPECT_DOUBLE_EQ(alt.trueRange(flat, truth), 15.0);
  constexpr int kN = 100000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < kN; ++i) {
    const core::AltimeterSample s = alt.measure(flat, truth, Time::fromSeconds(0.2 * i));
    ASSERT_TRUE(s.valid);
    ASSERT_EQ(s.stamp, Time::fromSeconds(0.2 * i));
    sum += s.altitude_m;
    sum2 += s.altitude_m * s.altitude_m;
  }
  const double mean = sum / kN;
  const double sigma = std::sqrt(sum2 / kN - mean * mean);
  EXPECT_NEAR(mean, 15.0, 3.0 * 0.03 / std::sqrt(kN));
  EXPECT_NEAR(sigma, 0.03, 0.05 * 0.03);
  EXPECT_EQ(alt.counters().samples, static_cast<std::uint64_t>(kN));
  EXPECT_EQ(alt.counters().dropouts + alt.counters().outliers + alt.counters().out_of_range +
                alt.counters().no_bottom,
            0u);
}

TEST(AltimeterModel, GivenSlopeWhenMeasuringThenBeamSeesNearestBottomInFootprint) {
  constexpr double kSlope = 0.2;
  const AltimeterParams p = noiseless();  // 0.052 rad half angle, 2 rings
  const double h = 15.0;
  const double footprint = h * std::tan(p.beam_half_angle_rad);
  // Shallower to the West, to the North, to the East: the outer ring point up-slope wins.
  const std::vector<std::function<double(double, double)>> bottoms = {
      [](double x, double) { return 10.0 + kSlope * x; },
      [](double, double y) { return 30.0 - kSlope * y; },
      [](double x, double) { return 30.0 - kSlope * x; }};
  for (const auto& f : bottoms) {
    const Bathymetry b = grid(f);
    const VehicleState truth = at(50.0, 50.0, f(50.0, 50.0) - h);
    AltimeterModel alt(p, 1);
    const double expected = h - kSlope * footprint;  // ~14.844 m
    EXPECT_NEAR(alt.trueRange(b, truth), expected, 1e-4);
    const core::AltimeterSample s = alt.measure(b, truth, Time());
    EXPECT_TRUE(s.valid);
    EXPECT_NEAR(s.altitude_m, expected, 1e-4);
    EXPECT_LT(s.altitude_m, h - 0.1);  // clearly below the point-below range
  }
  // The point below only (0 rings): the range straight down.
  AltimeterParams point = p;
  point.footprint_rings = 0;
  const Bathymetry b = grid(bottoms[0]);
  EXPECT_NEAR(AltimeterModel(point, 1).trueRange(b, at(50.0, 50.0, 5.0)), h, 1e-4);
}

TEST(AltimeterModel, GivenWiderBeamWhenOverSlopeThenRangeShortensByAltitudeTanAngleSlope) {
  constexpr double kSlope = 0.1;
  const Bathymetry b = grid([](double x, double) { return 40.0 - kSlope * x; });
  for (double half_angle : {0.02, 0.052, 0.15}) {
    AltimeterParams p = noiseless();
    p.beam_half_angle_rad = half_angle;
    p.footprint_rings = 3;
    const double h = 20.0;
    const AltimeterModel alt(p, 1);
    EXPECT_NEAR(alt.trueRange(b, at(50.0, 50.0, 35.0 - h)), h - h * std::tan(half_angle) * kSlope,
                1e-4)
        << "half angle " << half_angle;
  }
}

TEST(AltimeterModel, GivenDropoutProbabilityWhenManySamplesThenRateWithinThreeSigma) {
  const Bathymetry flat = grid([](double, double) { return 20.0; });
  AltimeterParams p;
  p.dropout_probability = 0.1;
  AltimeterModel alt(p, 3);
  constexpr int kN = 100000;
  int invalid = 0;
  for (int i = 0; i < kN; ++i) {
    const auto s = alt.measure(flat, at(50.0, 50.0, 5.0), Time());
    invalid += s.valid ? 0 : 1;
  }
  EXPECT_NEAR(static_cast<double>(invalid), 0.1 * kN, 3.0 * std::sqrt(kN * 0.1 * 0.9));
  EXPECT_EQ(alt.counters().dropouts, static_cast<std::uint64_t>(invalid));
}

TEST(AltimeterModel, GivenOutlierProbabilityWhenManySamplesThenRateWithinThreeSigmaAndUniform) {
  const Bathymetry flat = grid([](double, double) { return 20.0; });
  AltimeterParams p;
  p.outlier_probability = 0.05;
  p.dropout_probability = 0.1;
  AltimeterModel alt(p, 4);
  constexpr int kN = 100000;
  int far = 0;
  double far_sum = 0.0;
  for (int i = 0; i < kN; ++i) {
    const auto s = alt.measure(flat, at(50.0, 50.0, 5.0), Time());
    if (!s.valid) continue;
    ASSERT_GE(s.altitude_m, 0.0);
    ASSERT_LT(s.altitude_m, p.max_range_m);
    if (std::fabs(s.altitude_m - 15.0) > 0.5) {
      ++far;
      far_sum += s.altitude_m;
    }
  }
  // Outliers are drawn among the samples that did not drop out.
  const double q = 0.9 * 0.05;
  const double n_out = static_cast<double>(alt.counters().outliers);
  EXPECT_NEAR(n_out, q * kN, 3.0 * std::sqrt(kN * q * (1.0 - q)));
  // Uniform on [0, 50): all but the 2% within 0.5 m of the truth are far, mean ~25 m.
  EXPECT_NEAR(static_cast<double>(far), 0.98 * n_out, 3.0 * std::sqrt(n_out * 0.02));
  EXPECT_NEAR(far_sum / far, 25.0, 0.5);
}

TEST(AltimeterModel, GivenLandBelowOrOffGridWhenMeasuringThenNoReturn) {
  const Bathymetry land = grid([](double, double) { return kNaN; });
  const Bathymetry water = grid([](double, double) { return 20.0; });
  AltimeterModel alt(noiseless(), 1);
  const auto a = alt.measure(land, at(50.0, 50.0, 1.0), Time());
  EXPECT_FALSE(a.valid);
  const auto b = alt.measure(water, at(-500.0, 50.0, 1.0), Time());  // off the grid
  EXPECT_FALSE(b.valid);
  const auto c = alt.measure(Bathymetry(), at(0.0, 0.0, 1.0), Time());  // empty grid
  EXPECT_FALSE(c.valid);
  EXPECT_EQ(alt.counters().no_bottom, 3u);
  EXPECT_EQ(alt.counters().dropouts, 0u);
  EXPECT_TRUE(std::isnan(alt.trueRange(land, at(50.0, 50.0, 1.0))));
}

TEST(AltimeterModel, GivenShoreInsideFootprintWhenMeasuringThenWaterSamplesStillReturn) {
  // West half land, east half 20 m; the vehicle 0.2 m east of the shore cell boundary.
  const Bathymetry shore = grid([](double x, double) { return x < 50.0 ? kNaN : 20.0; });
  AltimeterModel alt(noiseless(), 1);
  const auto s = alt.measure(shore, at(50.7, 50.0, 5.0), Time());
  EXPECT_TRUE(s.valid);
  EXPECT_NEAR(s.altitude_m, 15.0, 1e-4);
}

TEST(AltimeterModel, GivenBottomBeyondMaxRangeWhenMeasuringThenDropoutCountedOutOfRange) {
  const Bathymetry deep = grid([](double, double) { return 80.0; });
  AltimeterModel alt(noiseless(), 1);                                // max 50 m
  const auto far = alt.measure(deep, at(50.0, 50.0, 10.0), Time());  // 70 m
  EXPECT_FALSE(far.valid);
  EXPECT_EQ(alt.counters().out_of_range, 1u);
  const auto edge = alt.measure(deep, at(50.0, 50.0, 30.0), Time());  // exactly 50 m
  EXPECT_TRUE(edge.valid);
  EXPECT_NEAR(edge.altitude_m, 50.0, 1e-9);
  EXPECT_NEAR(alt.trueRange(deep, at(50.0, 50.0, 10.0)), 70.0, 1e-9);  // not cut
}

TEST(AltimeterModel, GivenVehicleBelowBottomWhenMeasuringThenNegativeRangeReportedAsIs) {
  const Bathymetry flat = grid([](double, double) { return 20.0; });
  AltimeterModel alt(noiseless(), 1);
  const auto s = alt.measure(flat, at(50.0, 50.0, 23.0), Time());
  EXPECT_TRUE(s.valid);
  EXPECT_NEAR(s.altitude_m, -3.0, 1e-9);
}

TEST(AltimeterModel, GivenNaNVehicleDepthWhenMeasuringThenNoReturnNotNaNAltitude) {
  const Bathymetry flat = grid([](double, double) { return 20.0; });
  AltimeterModel alt(AltimeterParams{}, 1);
  const auto s = alt.measure(flat, at(50.0, 50.0, kNaN), Time());
  EXPECT_FALSE(s.valid);
}

TEST(AltimeterModel, GivenFiveHertzWhenTickedAtHundredHertzThenSamplesEveryTwoHundredMsExactly) {
  AltimeterModel alt(AltimeterParams{}, 1);
  const Time t0 = Time::fromSeconds(7.3);
  std::vector<std::int64_t> due_ns;
  for (int i = 0; i <= 10000; ++i) {  // 100 s inclusive
    const Time now = t0 + core::Duration::fromNanoseconds(10'000'000LL * i);
    if (alt.due(now)) due_ns.push_back((now - t0).nanoseconds());
  }
  ASSERT_EQ(due_ns.size(), 501u);
  for (std::size_t k = 0; k < due_ns.size(); ++k) {
    ASSERT_EQ(due_ns[k], 200'000'000LL * static_cast<std::int64_t>(k));
  }
}

TEST(AltimeterModel, GivenIncommensurateTicksWhenSamplingThenNoDriftAndNoBurstAfterAGap) {
  AltimeterParams p;
  p.sample_rate_hz = 3.0;
  AltimeterModel alt(p, 1);
  int count = 0;
  std::int64_t last = -1;
  // 0.07 s ticks up to 999.95 s: each sample time k / 3 s (k = 0..2999) is caught by the first
  // tick at or after it.
  for (std::int64_t i = 0; i * 70 <= 1'000'000; ++i) {
    const Time now = Time::fromNanoseconds(i * 70'000'000LL);
    if (!alt.due(now)) continue;
    ++count;
    if (last >= 0) {
      const std::int64_t gap = now.nanoseconds() - last;
      ASSERT_GE(gap, 333'333'333LL - 70'000'000LL);
      ASSERT_LE(gap, 333'333'334LL + 70'000'000LL);
    }
    last = now.nanoseconds();
  }
  EXPECT_EQ(count, 3000);
  // A 10 s gap: one sample, then the original schedule (1000 s + k / 3 s), no burst.
  EXPECT_TRUE(alt.due(Time::fromSeconds(1010.0)));
  EXPECT_FALSE(alt.due(Time::fromSeconds(1010.1)));
  EXPECT_FALSE(alt.due(Time::fromNanoseconds(1010'333'333'332LL)));
  EXPECT_TRUE(alt.due(Time::fromNanoseconds(1010'333'333'333LL)));
}

TEST(AltimeterModel, GivenZeroOrNaNRateWhenAskedThenNeverDue) {
  for (double rate : {0.0, -5.0, 1e-12, kNaN, std::numeric_limits<double>::infinity()}) {
    AltimeterParams p;
    p.sample_rate_hz = rate;
    AltimeterModel alt(p, 1);
    for (int i = 0; i < 10; ++i) EXPECT_FALSE(alt.due(Time::fromSeconds(i)));
  }
}

TEST(AltimeterModel, GivenSameSeedThenIdenticalSamplesAndDifferentSeedDiffers) {
  const Bathymetry flat = grid([](double, double) { return 20.0; });
  AltimeterParams p;
  p.dropout_probability = 0.05;
  p.outlier_probability = 0.05;
  AltimeterModel a(p, 9), b(p, 9), c(p, 10);
  int differ = 0;
  for (int i = 0; i < 1000; ++i) {
    const auto sa = a.measure(flat, at(50.0, 50.0, 5.0), Time());
    const auto sb = b.measure(flat, at(50.0, 50.0, 5.0), Time());
    const auto sc = c.measure(flat, at(50.0, 50.0, 5.0), Time());
    ASSERT_EQ(sa.valid, sb.valid);
    if (sa.valid) {
      ASSERT_EQ(sa.altitude_m, sb.altitude_m);
    }
    differ += (sa.valid != sc.valid || (sa.valid && sa.altitude_m != sc.altitude_m)) ? 1 : 0;
  }
  EXPECT_GT(differ, 900);
}

TEST(AltimeterModel, GivenRingCountOutOfRangeWhenMeasuringThenClampedAndFinite) {
  const Bathymetry b = grid([](double x, double) { return 10.0 + 0.2 * x; });
  AltimeterParams neg = noiseless();
  neg.footprint_rings = -3;
  AltimeterParams huge = noiseless();
  huge.footprint_rings = 1000000;
  const VehicleState truth = at(50.0, 50.0, 5.0);
  EXPECT_NEAR(AltimeterModel(neg, 1).trueRange(b, truth), 15.0, 1e-4);
  const double r = AltimeterModel(huge, 1).trueRange(b, truth);
  EXPECT_NEAR(r, 15.0 - 0.2 * 15.0 * std::tan(0.052), 1e-4);
}

}  // namespace
}  // namespace trench_finder::sim
