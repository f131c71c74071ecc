// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/sim/vehicle_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace trench_finder::sim {
namespace {

using core::Command;
using core::kPi;
using core::Point2;

constexpr double kDeg = kPi / 180.0;
const Point2 kNoCurrent{0.0, 0.0};

VehicleState cruising(double heading_rad, double speed_mps = 1.0) {
  VehicleState s;
  s.pose.heading_rad = heading_rad;
  s.speed_mps = speed_mps;
  return s;
}

Command command(double heading_rad, double speed_mps = 1.0, double depth_m = 0.0) {
  Command c;
  c.heading_rad = heading_rad;
  c.speed_mps = speed_mps;
  c.depth_m = depth_m;
  return c;
}

// Largest heading excursion [rad] past the commanded step, and the final error.
struct StepResult {
  double overshoot_rad = 0.0;
  double final_error_rad = 0.0;
  double time_to_within_one_degree_s = -1.0;
};

StepResult headingStep(double step_rad, const VehicleParams& params, double dt_s = 0.1) {
  VehicleState s = cruising(0.0);
  const Command c = command(step_rad);
  StepResult r;
  const double sign = step_rad >= 0.0 ? 1.0 : -1.0;
  for (int i = 1; i * dt_s <= 120.0; ++i) {
    s = propagate(s, c, kNoCurrent, params, dt_s);
    const double past = sign * core::wrapAngle(s.pose.heading_rad - step_rad);
    r.overshoot_rad = std::max(r.overshoot_rad, past);
    const double err = std::fabs(core::wrapAngle(s.pose.heading_rad - step_rad));
    if (err > 1.0 * kDeg) {
      r.time_to_within_one_degree_s = -1.0;
    } else if (r.time_to_within_one_degree_s < 0.0) {
      r.time_to_within_one_degree_s = i * dt_s;
    }
    r.final_error_rad = err;
  }
  return r;
}

TEST(VehicleModel, GivenDefaultsWhenFullRudderAtOneMetrePerSecondThenTurningRadiusFiveMetres) {
  const VehicleParams params;
  for (double dt : {0.1, 1.0}) {
    VehicleState s = cruising(0.0);
    double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
    for (int i = 1; i * dt <= 300.0; ++i) {
      // Always 90 deg to the left of the current heading: saturated yaw rate.
      s = propagate(s, command(s.pose.heading_rad + 0.5 * kPi), kNoCurrent, params, dt);
      if (i * dt < 100.0) continue;  // let the lags settle
      min_x = std::min(min_x, s.pose.position_m.x());
      max_x = std::max(max_x, s.pose.position_m.x());
      min_y = std::min(min_y, s.pose.position_m.y());
      max_y = std::max(max_y, s.pose.position_m.y());
    }
    EXPECT_NEAR(s.yaw_rate_radps, params.maxYawRate_radps(), 1e-9) << "dt " << dt;
    EXPECT_NEAR(0.5 * (max_x - min_x), 5.0, 0.25) << "dt " << dt;
    EXPECT_NEAR(0.5 * (max_y - min_y), 5.0, 0.25) << "dt " << dt;
  }
}

TEST(VehicleModel, GivenDefaultsWhenHeadingStepsThenSettleWithoutOvershootBeyondTenDegrees) {
  const VehicleParams params;
  for (double step_deg : {5.0, 10.0, 45.0, 90.0, -90.0, 170.0}) {
    const StepResult r = headingStep(step_deg * kDeg, params);
    EXPECT_LT(r.overshoot_rad, 10.0 * kDeg) << "step " << step_deg;
    EXPECT_LT(r.final_error_rad, 0.01 * kDeg) << "step " << step_deg;
    EXPECT_GT(r.time_to_within_one_degree_s, 0.0) << "step " << step_deg;
    // 170 deg at 0.2 rad/s takes ~15 s plus the lag.
    EXPECT_LT(r.time_to_within_one_degree_s, 25.0) << "step " << step_deg;
  }
}

TEST(VehicleModel, GivenSluggishYawResponseWhenHeadingStepThenOvershootExceedsTenDegrees) {
  // Guards the step test above: the metric does see an under-damped autopilot
  // (a sluggish yaw response, tau_r = 4 s, with the default gain: zeta = 0.25).
  VehicleParams params;
  params.yaw_time_constant_s = 4.0;
  const StepResult r = headingStep(90.0 * kDeg, params);
  EXPECT_GT(r.overshoot_rad, 10.0 * kDeg);
}

TEST(VehicleModel, GivenCommandAcrossPiWhenTurningThenTakesTheShortWay) {
  const VehicleParams params;
  VehicleState s = cruising(170.0 * kDeg);
  s = propagate(s, command(-170.0 * kDeg), kNoCurrent, params, 0.5);
  EXPECT_GT(s.yaw_rate_radps, 0.0);  // left, through 180, not 340 deg right
  for (int i = 0; i < 200; ++i) s = propagate(s, command(-170.0 * kDeg), kNoCurrent, params, 0.5);
  EXPECT_NEAR(core::wrapAngle(s.pose.heading_rad + 170.0 * kDeg), 0.0, 1e-4);
  EXPECT_GT(s.pose.heading_rad, -kPi);
  EXPECT_LE(s.pose.heading_rad, kPi);
}

TEST(VehicleModel, GivenSpeedStepWhenOneTimeConstantElapsedThenFirstOrderResponseExact) {
  const VehicleParams params;  // tau_u = 3 s
  VehicleState s = cruising(0.0, 0.0);
  for (int i = 0; i < 30; ++i) s = propagate(s, command(0.0, 1.0), kNoCurrent, params, 0.1);
  EXPECT_NEAR(s.speed_mps, 1.0 - std::exp(-1.0), 1e-12);
  // Distance = integral of the lag: t - tau (1 - e^{-t/tau}) at t = tau.
  EXPECT_NEAR(s.pose.position_m.x(), 3.0 - 3.0 * (1.0 - std::exp(-1.0)), 1e-9);
  EXPECT_NEAR(s.pose.position_m.y(), 0.0, 1e-12);
}

TEST(VehicleModel, GivenSpeedCommandOutsideLimitsWhenPropagatedThenClamped) {
  VehicleParams params;
  params.min_speed_mps = 0.5;
  VehicleState fast = cruising(0.0, 1.0);
  VehicleState slow = cruising(0.0, 1.0);
  for (int i = 0; i < 600; ++i) {
    fast = propagate(fast, command(0.0, 9.0), kNoCurrent, params, 0.1);
    slow = propagate(slow, command(0.0, -2.0), kNoCurrent, params, 0.1);
  }
  EXPECT_NEAR(fast.speed_mps, params.max_speed_mps, 1e-6);
  EXPECT_NEAR(slow.speed_mps, params.min_speed_mps, 1e-6);
}

TEST(VehicleModel, GivenLargeHeadingErrorThenYawRateNeverExceedsLimit) {
  const VehicleParams params;
  VehicleState s = cruising(0.0);
  for (int i = 0; i < 1000; ++i) {
    s = propagate(s, command(s.pose.heading_rad - 3.0), kNoCurrent, params, 0.05);
    ASSERT_LE(std::fabs(s.yaw_rate_radps), params.maxYawRate_radps() + 1e-12);
  }
  EXPECT_NEAR(s.yaw_rate_radps, -params.maxYawRate_radps(), 1e-9);
}

TEST(VehicleModel, GivenSteadyStraightRunThenPositionExactAlongHeading) {
  const VehicleParams params;
  const double heading = 30.0 * kDeg;
  VehicleState s = cruising(heading);
  for (int i = 0; i < 1000; ++i) s = propagate(s, command(heading), kNoCurrent, params, 0.1);
  EXPECT_NEAR(s.pose.position_m.x(), 100.0 * std::cos(heading), 1e-9);
  EXPECT_NEAR(s.pose.position_m.y(), 100.0 * std::sin(heading), 1e-9);
  EXPECT_NEAR(s.velocity_over_ground_mps.x(), std::cos(heading), 1e-12);
  EXPECT_NEAR(s.velocity_over_ground_mps.y(), std::sin(heading), 1e-12);
}

TEST(VehicleModel, GivenCurrentWhenPropagatedThenAddedToPositionAndGroundVelocity) {
  const VehicleParams params;
  const Point2 current{0.1, -0.2};
  VehicleState s = cruising(0.5 * kPi);  // North at 1 m/s
  for (int i = 0; i < 100; ++i) s = propagate(s, command(0.5 * kPi), current, params, 0.1);
  EXPECT_NEAR(s.pose.position_m.x(), 1.0, 1e-9);
  EXPECT_NEAR(s.pose.position_m.y(), 10.0 - 2.0, 1e-9);
  EXPECT_NEAR(s.velocity_over_ground_mps.x(), 0.1, 1e-12);
  EXPECT_NEAR(s.velocity_over_ground_mps.y(), 0.8, 1e-12);
  EXPECT_NEAR(s.speed_mps, 1.0, 1e-12);  // speed through the water is unchanged
}

TEST(VehicleModel, GivenDepthCommandThenMovesAtLimitedRateWithoutOvershoot) {
  const VehicleParams params;  // 0.3 m/s
  VehicleState s = cruising(0.0);
  for (int i = 0; i < 100; ++i) s = propagate(s, command(0.0, 1.0, 10.0), kNoCurrent, params, 0.1);
  EXPECT_NEAR(s.depth_m, 3.0, 1e-9);
  for (int i = 0; i < 300; ++i) s = propagate(s, command(0.0, 1.0, 10.0), kNoCurrent, params, 0.1);
  EXPECT_DOUBLE_EQ(s.depth_m, 10.0);
  for (int i = 0; i < 10; ++i) s = propagate(s, command(0.0, 1.0, 0.0), kNoCurrent, params, 1.0);
  EXPECT_NEAR(s.depth_m, 7.0, 1e-9);  // surfacing at the same rate
}

TEST(VehicleModel, GivenCoarseAndFineStepsWhenManoeuvringThenTrajectoriesAgree) {
  const VehicleParams params;
  VehicleState fine = cruising(0.0, 0.0);
  VehicleState coarse = fine;
  auto cmd_at = [](double t) { return command(t < 30.0 ? 1.0 : -2.0, t < 45.0 ? 1.2 : 0.8); };
  for (int i = 0; i < 6000; ++i) {
    fine = propagate(fine, cmd_at(i * 0.01), kNoCurrent, params, 0.01);
  }
  for (int i = 0; i < 120; ++i) {
    coarse = propagate(coarse, cmd_at(i * 0.5), kNoCurrent, params, 0.5);
  }
  EXPECT_LT((fine.pose.position_m - coarse.pose.position_m).norm(), 0.5);
  EXPECT_LT(std::fabs(core::wrapAngle(fine.pose.heading_rad - coarse.pose.heading_rad)), 0.02);
}

TEST(VehicleModel, GivenZeroNegativeOrNaNTimeStepThenStateUnchanged) {
  const VehicleParams params;
  VehicleState s = cruising(0.3, 0.7);
  s.pose.position_m = {4.0, 5.0};
  s.depth_m = 2.0;
  for (double dt : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                    std::numeric_limits<double>::infinity()}) {
    const VehicleState n = propagate(s, command(2.0, 1.5, 9.0), kNoCurrent, params, dt);
    EXPECT_EQ(n.pose.position_m, s.pose.position_m);
    EXPECT_EQ(n.pose.heading_rad, s.pose.heading_rad);
    EXPECT_EQ(n.speed_mps, s.speed_mps);
    EXPECT_EQ(n.depth_m, s.depth_m);
  }
}

TEST(VehicleModel, GivenNaNCommandThenStopsHoldsHeadingAndDepthAndStaysFinite) {
  const VehicleParams params;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  VehicleState s = cruising(0.3, 1.0);
  s.depth_m = 4.0;
  Command c;
  c.heading_rad = nan;
  c.speed_mps = nan;
  c.depth_m = nan;
  for (int i = 0; i < 600; ++i) s = propagate(s, c, Point2{nan, 0.0}, params, 0.1);
  EXPECT_TRUE(std::isfinite(s.pose.position_m.x()));
  EXPECT_TRUE(std::isfinite(s.pose.position_m.y()));
  EXPECT_NEAR(s.pose.heading_rad, 0.3, 1e-12);
  EXPECT_NEAR(s.speed_mps, params.min_speed_mps, 1e-6);
  EXPECT_DOUBLE_EQ(s.depth_m, 4.0);
}

}  // namespace
}  // namespace trench_finder::sim
