// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/sim/navigation_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "trench_finder/sim/current_field.h"

namespace trench_finder::sim {
namespace {

using core::kPi;
using core::Point2;
using core::Time;

constexpr double kDeg = kPi / 180.0;

struct RunResult {
  double final_error_m = 0.0;
  double max_error_after_first_fix_m = 0.0;
  NavigationCounters counters;
  VehicleState truth;
  core::Pose2 estimate;
};

// Drives the vehicle straight at 1 m/s on `heading_rad` for `duration_s`
// in a constant `current`, updating the navigation model every dt_s.
RunResult run(const NavigationParams& params, double heading_rad, const Point2& current,
              double duration_s, double dt_s, std::uint64_t seed = 1) {
  const VehicleParams vehicle;
  VehicleState truth;
  truth.pose.heading_rad = heading_rad;
  truth.speed_mps = 1.0;
  core::Command cmd;
  cmd.heading_rad = heading_rad;
  cmd.speed_mps = 1.0;
  NavigationModel nav(params, seed);
  nav.reset(truth, Time());
  RunResult r;
  const auto steps = static_cast<int>(std::lround(duration_s / dt_s));
  for (int i = 1; i <= steps; ++i) {
    truth = propagate(truth, cmd, current, vehicle, dt_s);
    (void)nav.update(truth, Time::fromSeconds(i * dt_s), dt_s);
    const double err = (nav.estimate().position_m - truth.pose.position_m).norm();
    if (nav.counters().fixes_accepted > 0) {
      r.max_error_after_first_fix_m = std::max(r.max_error_after_first_fix_m, err);
    }
    r.final_error_m = err;
  }
  r.counters = nav.counters();
  r.truth = truth;
  r.estimate = nav.estimate();
  return r;
}

TEST(NavigationModel, GivenPerfectSensorsWhenStraightRunThenEstimateEqualsTruth) {
  const RunResult r = run(NavigationParams{}, 0.7, {0.0, 0.0}, 3600.0, 0.2);
  EXPECT_LT(r.final_error_m, 1e-6);
  EXPECT_NEAR(r.estimate.heading_rad, 0.7, 1e-12);
}

TEST(NavigationModel, GivenMissionThreeBiasesWhenOneHourStraightThenErrorMatchesGeometry) {
  NavigationParams p;
  p.heading_bias_rad = -1.1 * kDeg;
  p.speed_bias_mps = -0.05;
  const RunResult r = run(p, 0.0, {0.0, 0.0}, 3600.0, 0.5);
  // True track 3600 m East; estimate 0.95 * 3600 m along -1.1 deg (law of cosines).
  const double d = 3600.0;
  const double e = 0.95 * 3600.0;
  const double expected = std::sqrt(d * d + e * e - 2.0 * d * e * std::cos(1.1 * kDeg));
  EXPECT_NEAR(expected, 192.2, 0.1);  // the analytic value itself
  EXPECT_NEAR(r.final_error_m, expected, 0.01 * expected);
  EXPECT_NEAR(r.estimate.position_m.x(), e * std::cos(1.1 * kDeg), 0.01);
  EXPECT_NEAR(r.estimate.position_m.y(), -e * std::sin(1.1 * kDeg), 0.01);
  EXPECT_NEAR(r.estimate.heading_rad, -1.1 * kDeg, 1e-12);
}

TEST(NavigationModel, GivenEastCurrentWhenEightHoursTwentyMinutesThenDriftErrorIsCurrentTimesTime) {
  // Mission 3's current, no other error: 0.11 m/s * 30000 s = 3.3 km.
  const RunResult big = run(NavigationParams{}, 0.5 * kPi, {0.11, 0.0}, 30000.0, 1.0);
  EXPECT_NEAR(big.final_error_m, 3300.0, 0.01 * 3300.0);
  // The estimate lags the truth to the West: the current is not sensed.
  EXPECT_NEAR(big.truth.pose.position_m.x() - big.estimate.position_m.x(), 3300.0, 33.0);
  // A tenth of the current: ~330 m, the size of the paper's reported error.
  const RunResult small = run(NavigationParams{}, 0.5 * kPi, {0.011, 0.0}, 30000.0, 1.0);
  EXPECT_NEAR(small.final_error_m, 330.0, 3.3);
}

TEST(NavigationModel, GivenTenSecondFixesWhenCurrentForAnHourThenErrorStaysBelowTenMetres) {
  NavigationParams p;
  p.fixes_enabled = true;
  p.fix_interval_s = 10.0;
  p.fix_noise_m = 1.0;
  const RunResult r = run(p, 0.0, {0.1, 0.0}, 3600.0, 0.5, 7);
  EXPECT_EQ(r.counters.fixes_accepted, 360u);
  EXPECT_EQ(r.counters.fixes_rejected, 0u);
  EXPECT_LT(r.max_error_after_first_fix_m, 10.0);
  // Without fixes the same run drifts 360 m.
  p.fixes_enabled = false;
  EXPECT_NEAR(run(p, 0.0, {0.1, 0.0}, 3600.0, 0.5, 7).final_error_m, 360.0, 3.6);
}

TEST(NavigationModel, GivenFixIntervalWhenUpdatingAtFinerStepsThenOneFixPerIntervalExactly) {
  NavigationParams p;
  p.fixes_enabled = true;
  p.fix_interval_s = 10.0;
  for (double dt : {0.1, 0.25, 1.0, 7.0}) {
    const RunResult r = run(p, 0.0, {0.0, 0.0}, 700.0, dt);
    const auto fixes =
        r.counters.fixes_accepted + r.counters.fixes_missed + r.counters.fixes_rejected;
    EXPECT_EQ(fixes, 70u) << "dt " << dt;
  }
  // A step longer than the interval gives one fix, not a burst.
  const RunResult coarse = run(p, 0.0, {0.0, 0.0}, 700.0, 35.0);
  EXPECT_EQ(coarse.counters.fixes_accepted, 20u);
}

TEST(NavigationModel, GivenMissProbabilityWhenManyFixesThenMissRateWithinThreeSigma) {
  NavigationParams p;
  p.fixes_enabled = true;
  p.fix_interval_s = 1.0;
  p.fix_miss_probability = 0.3;
  const RunResult r = run(p, 0.0, {0.0, 0.0}, 20000.0, 1.0);
  const double n = 20000.0;
  EXPECT_NEAR(static_cast<double>(r.counters.fixes_missed), 0.3 * n,
              3.0 * std::sqrt(n * 0.3 * 0.7));
  EXPECT_EQ(r.counters.fixes_missed + r.counters.fixes_accepted, 20000u);
}

TEST(NavigationModel, GivenOutliersBeyondGateWhenFixingThenRejectedCountedAndErrorBounded) {
  NavigationParams p;
  p.fixes_enabled = true;
  p.fix_interval_s = 10.0;
  p.fix_noise_m = 1.0;
  p.fix_outlier_probability = 0.2;
  p.fix_outlier_scale_m = 1000.0;  // an outlier lands inside the 20 m gate 0.03% of the time
  p.fix_gate_m = 20.0;
  const RunResult r = run(p, 0.3, {0.02, 0.01}, 7200.0, 1.0, 3);  // 720 fixes
  const double n = 720.0;
  const double injected = static_cast<double>(r.counters.outliers_injected);
  EXPECT_NEAR(injected, 0.2 * n, 3.0 * std::sqrt(n * 0.2 * 0.8));
  EXPECT_EQ(r.counters.fixes_rejected, r.counters.outliers_injected);
  EXPECT_EQ(r.counters.fixes_accepted + r.counters.fixes_rejected, 720u);
  EXPECT_LT(r.max_error_after_first_fix_m, 6.0);
}

TEST(NavigationModel, GivenOutliersPartlyInsideGateWhenFixingThenSlippedOnesBoundedByGate) {
  // With +/- 100 m about 3% of the outliers land inside a 20 m gate and are
  // accepted: the error jumps, but never beyond the gate (plus noise).
  NavigationParams p;
  p.fixes_enabled = true;
  p.fix_interval_s = 10.0;
  p.fix_noise_m = 1.0;
  p.fix_outlier_probability = 0.2;
  p.fix_outlier_scale_m = 100.0;
  p.fix_gate_m = 20.0;
  const RunResult r = run(p, 0.3, {0.0, 0.0}, 7200.0, 1.0, 3);
  const double injected = static_cast<double>(r.counters.outliers_injected);
  EXPECT_GT(static_cast<double>(r.counters.fixes_rejected), 0.9 * injected);
  EXPECT_LT(r.max_error_after_first_fix_m, 25.0);
}

TEST(NavigationModel, GivenOutliersWhenGateWideOpenThenAllAcceptedAndErrorLarge) {
  // Guards the test above: without a working gate the outliers get in.
  NavigationParams p;
  p.fixes_enabled = true;
  p.fix_interval_s = 10.0;
  p.fix_outlier_probability = 0.2;
  p.fix_outlier_scale_m = 100.0;
  p.fix_gate_m = 1e6;
  const RunResult r = run(p, 0.3, {0.0, 0.0}, 7200.0, 1.0, 3);
  EXPECT_EQ(r.counters.fixes_rejected, 0u);
  EXPECT_EQ(r.counters.fixes_accepted, 720u);
  EXPECT_GT(r.max_error_after_first_fix_m, 50.0);
}

TEST(NavigationModel, GivenGateTighterThanFixNoiseWhenFixingThenMostGoodFixesRejected) {
  NavigationParams p;
  p.fixes_enabled = true;
  p.fix_interval_s = 10.0;
  p.fix_noise_m = 1.0;
  p.fix_gate_m = 0.5;
  const RunResult r = run(p, 0.0, {0.0, 0.0}, 36000.0, 1.0);
  EXPECT_EQ(r.counters.outliers_injected, 0u);
  EXPECT_GT(r.counters.fixes_rejected, 5u * r.counters.fixes_accepted);
}

TEST(NavigationModel, GivenDriftBetweenFixesExceedingGateThenLockIsLostForGood) {
  // Documented limitation: 0.1 m/s of current for 100 s between fixes puts the
  // estimate 10 m off, outside a 5 m gate, so every later fix is rejected too.
  NavigationParams p;
  p.fixes_enabled = true;
  p.fix_interval_s = 100.0;
  p.fix_noise_m = 0.5;
  p.fix_gate_m = 5.0;
  const RunResult r = run(p, 0.5 * kPi, {0.1, 0.0}, 3600.0, 1.0);
  EXPECT_EQ(r.counters.fixes_accepted, 0u);
  EXPECT_EQ(r.counters.fixes_rejected, 36u);
  EXPECT_NEAR(r.final_error_m, 360.0, 3.6);  // pure dead reckoning
}

TEST(NavigationModel, GivenNoiseWhenUpdatingThenSampleCarriesMeasuredSpeedDepthAndEstimate) {
  NavigationParams p;
  p.speed_bias_mps = -0.05;
  p.speed_noise_mps = 0.02;
  p.depth_noise_m = 0.1;
  NavigationModel nav(p, 11);
  VehicleState truth;
  truth.speed_mps = 1.0;
  truth.depth_m = 5.0;
  nav.reset(truth, Time::fromSeconds(100.0));
  constexpr int kN = 100000;
  double speed_sum = 0.0, speed_sum2 = 0.0, depth_sum = 0.0, depth_sum2 = 0.0;
  for (int i = 1; i <= kN; ++i) {
    const Time now = Time::fromSeconds(100.0 + 0.1 * i);
    const core::NavigationSample s = nav.update(truth, now, 0.1);
    ASSERT_EQ(s.stamp, now);
    ASSERT_EQ(s.pose.position_m, nav.estimate().position_m);
    ASSERT_EQ(s.pose.heading_rad, nav.estimate().heading_rad);
    speed_sum += s.speed_mps;
    speed_sum2 += s.speed_mps * s.speed_mps;
    depth_sum += s.vehicle_depth_m;
    depth_sum2 += s.vehicle_depth_m * s.vehicle_depth_m;
  }
  const double speed_mean = speed_sum / kN;
  const double depth_mean = depth_sum / kN;
  EXPECT_NEAR(speed_mean, 0.95, 0.001);  // SE 6e-5
  EXPECT_NEAR(std::sqrt(speed_sum2 / kN - speed_mean * speed_mean), 0.02, 0.02 * 0.02);
  EXPECT_NEAR(depth_mean, 5.0, 0.002);  // SE 3e-4
  EXPECT_NEAR(std::sqrt(depth_sum2 / kN - depth_mean * depth_mean), 0.1, 0.1 * 0.02);
  // The vehicle is stationary in truth only in position; the estimate moved at the measured speed.
  EXPECT_NEAR(nav.estimate().position_m.x(), speed_sum * 0.1, 1e-6);
}

TEST(NavigationModel, GivenHeadingNoiseWhenUpdatingThenEstimateHeadingWrapped) {
  NavigationParams p;
  p.heading_noise_rad = 0.05;
  NavigationModel nav(p, 5);
  VehicleState truth;
  truth.pose.heading_rad = kPi;
  truth.speed_mps = 1.0;
  nav.reset(truth, Time());
  int crossed = 0;
  for (int i = 1; i <= 1000; ++i) {
    const auto s = nav.update(truth, Time::fromSeconds(i), 1.0);
    ASSERT_GT(s.pose.heading_rad, -kPi);
    ASSERT_LE(s.pose.heading_rad, kPi);
    crossed += s.pose.heading_rad < 0.0 ? 1 : 0;
    ASSERT_LT(std::fabs(core::wrapAngle(s.pose.heading_rad - kPi)), 0.4);
  }
  EXPECT_GT(crossed, 300);  // about half of the samples wrap to the negative side
}

TEST(NavigationModel, GivenSameSeedWhenNoisyRunsThenIdenticalAndDifferentSeedDiffers) {
  NavigationParams p;
  p.heading_noise_rad = 0.01;
  p.speed_noise_mps = 0.01;
  p.fixes_enabled = true;
  p.fix_outlier_probability = 0.1;
  p.fix_miss_probability = 0.1;
  const RunResult a = run(p, 0.2, {0.02, 0.0}, 2000.0, 0.5, 42);
  const RunResult b = run(p, 0.2, {0.02, 0.0}, 2000.0, 0.5, 42);
  const RunResult c = run(p, 0.2, {0.02, 0.0}, 2000.0, 0.5, 43);
  EXPECT_EQ(a.estimate.position_m, b.estimate.position_m);
  EXPECT_EQ(a.counters.fixes_accepted, b.counters.fixes_accepted);
  EXPECT_EQ(a.counters.outliers_injected, b.counters.outliers_injected);
  EXPECT_NE(a.estimate.position_m, c.estimate.position_m);
}

TEST(NavigationModel, GivenNoResetWhenFirstUpdateThenStartsAtTruth) {
  NavigationModel nav(NavigationParams{}, 1);
  VehicleState truth;
  truth.pose.position_m = {500.0, -300.0};
  truth.speed_mps = 1.0;
  (void)nav.update(truth, Time::fromSeconds(1.0), 1.0);
  EXPECT_NEAR((nav.estimate().position_m - Point2(501.0, -300.0)).norm(), 0.0, 1e-12);
}

TEST(NavigationModel, GivenResetWhenCountersNonZeroThenZeroedAndEstimateAtTruth) {
  NavigationParams p;
  p.fixes_enabled = true;
  p.fix_interval_s = 1.0;
  NavigationModel nav(p, 1);
  VehicleState truth;
  nav.reset(truth, Time());
  for (int i = 1; i <= 5; ++i) (void)nav.update(truth, Time::fromSeconds(i), 1.0);
  EXPECT_EQ(nav.counters().fixes_accepted, 5u);
  truth.pose.position_m = {10.0, 20.0};
  truth.pose.heading_rad = 3.0 * kPi;
  nav.reset(truth, Time::fromSeconds(5.0));
  EXPECT_EQ(nav.counters().fixes_accepted, 0u);
  EXPECT_EQ(nav.estimate().position_m, Point2(10.0, 20.0));
  EXPECT_NEAR(nav.estimate().heading_rad, kPi, 1e-12);
}

TEST(NavigationModel, GivenZeroNegativeOrNaNTimeStepWhenUpdatingThenEstimateDoesNotMove) {
  NavigationModel nav(NavigationParams{}, 1);
  VehicleState truth;
  truth.speed_mps = 1.0;
  nav.reset(truth, Time());
  for (double dt : {0.0, -5.0, std::numeric_limits<double>::quiet_NaN()}) {
    (void)nav.update(truth, Time::fromSeconds(1.0), dt);
    EXPECT_EQ(nav.estimate().position_m, Point2(0.0, 0.0));
  }
}

TEST(NavigationModel, GivenNonPositiveOrUnboundedFixIntervalWhenEnabledThenNoFixes) {
  for (double interval : {0.0, -10.0, std::numeric_limits<double>::infinity(),
                          std::numeric_limits<double>::quiet_NaN()}) {
    NavigationParams p;
    p.fixes_enabled = true;
    p.fix_interval_s = interval;
    const RunResult r = run(p, 0.0, {0.1, 0.0}, 100.0, 1.0);
    EXPECT_EQ(r.counters.fixes_accepted + r.counters.fixes_missed + r.counters.fixes_rejected, 0u)
        << "interval " << interval;
    EXPECT_NEAR(r.final_error_m, 10.0, 1e-6);
  }
}

TEST(NavigationModel, GivenFixesDisabledThenNoFixCounted) {
  NavigationParams p;
  p.fix_interval_s = 1.0;
  p.fix_outlier_probability = 1.0;
  const RunResult r = run(p, 0.0, {0.0, 0.0}, 100.0, 1.0);
  EXPECT_EQ(r.counters.fixes_accepted + r.counters.fixes_missed + r.counters.fixes_rejected +
                r.counters.outliers_injected,
            0u);
}

}  // namespace
}  // namespace trench_finder::sim
