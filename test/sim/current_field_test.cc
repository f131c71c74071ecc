// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/sim/current_field.h"

#include <gtest/gtest.h>

#include <cmath>

namespace trench_finder::sim {
namespace {

using core::Point2;

CurrentParams gyre(double radius_m, double peak_mps) {
  CurrentParams p;
  p.gyre_centre_m = {100.0, 200.0};
  p.gyre_radius_m = radius_m;
  p.gyre_peak_speed_mps = peak_mps;
  return p;
}

TEST(CurrentField, GivenDefaultParamsWhenQueriedAnywhereThenStillWater) {
  const CurrentField field;
  for (const Point2& p : {Point2{0.0, 0.0}, Point2{-500.0, 1e4}, Point2{3.0, -7.0}}) {
    EXPECT_EQ(field.velocity(p), Point2(0.0, 0.0));
  }
}

TEST(CurrentField, GivenConstantCurrentWhenQueriedAnywhereThenThatVector) {
  CurrentParams p;
  p.constant_mps = {0.11, 0.004};  // Mission 3
  const CurrentField field(p);
  for (const Point2& q : {Point2{0.0, 0.0}, Point2{800.0, 700.0}, Point2{-1e5, 1e5}}) {
    EXPECT_EQ(field.velocity(q), Point2(0.11, 0.004));
  }
}

TEST(CurrentField, GivenShearWhenMovingNorthThenEastComponentGrowsLinearly) {
  CurrentParams p;
  p.constant_mps = {0.05, 0.01};
  p.shear_east_per_north_per_s = 1e-4;
  p.shear_reference_north_m = 300.0;
  const CurrentField field(p);
  EXPECT_NEAR(field.velocity({0.0, 300.0}).x(), 0.05, 1e-15);
  EXPECT_NEAR(field.velocity({55.0, 1300.0}).x(), 0.15, 1e-12);
  EXPECT_NEAR(field.velocity({-9.0, -700.0}).x(), -0.05, 1e-12);
  // Shear touches the East component only and does not depend on x.
  EXPECT_DOUBLE_EQ(field.velocity({55.0, 1300.0}).y(), 0.01);
  EXPECT_DOUBLE_EQ(field.velocity({-4000.0, 1300.0}).x(), field.velocity({55.0, 1300.0}).x());
}

TEST(CurrentField, GivenGyreWhenInsideThenSolidBodyRotationCounterClockwise) {
  const CurrentField field(gyre(50.0, 0.2));
  EXPECT_NEAR(field.velocity({100.0, 200.0}).norm(), 0.0, 1e-15);  // centre
  // East of the centre, half way out: northward (CCW) at half the peak.
  const Point2 v = field.velocity({125.0, 200.0});
  EXPECT_NEAR(v.x(), 0.0, 1e-15);
  EXPECT_NEAR(v.y(), 0.1, 1e-12);
  // North of the centre at the edge: westward at the peak.
  const Point2 w = field.velocity({100.0, 250.0});
  EXPECT_NEAR(w.x(), -0.2, 1e-12);
  EXPECT_NEAR(w.y(), 0.0, 1e-15);
}

TEST(CurrentField, GivenGyreWhenOutsideThenDecaysAsOneOverRadiusAndContinuousAtEdge) {
  const CurrentField field(gyre(50.0, 0.2));
  EXPECT_NEAR(field.velocity({100.0, 100.0}).norm(), 0.1, 1e-12);           // r = 2R
  EXPECT_NEAR(field.velocity({100.0 + 500.0, 200.0}).norm(), 0.02, 1e-12);  // r = 10R
  const Point2 in = field.velocity({100.0 + 50.0 * (1.0 - 1e-9), 200.0});
  const Point2 out = field.velocity({100.0 + 50.0 * (1.0 + 1e-9), 200.0});
  EXPECT_NEAR((in - out).norm(), 0.0, 1e-9);
}

TEST(CurrentField, GivenGyreWhenQueriedOnACircleThenVelocityIsTangential) {
  const CurrentField field(gyre(50.0, 0.2));
  for (int i = 0; i < 16; ++i) {
    const double a = core::kTwoPi * i / 16.0;
    for (double r : {10.0, 50.0, 120.0}) {
      const Point2 d{r * std::cos(a), r * std::sin(a)};
      const Point2 v = field.velocity(Point2{100.0, 200.0} + d);
      EXPECT_NEAR(v.dot(d), 0.0, 1e-9);
      EXPECT_GT(d.x() * v.y() - d.y() * v.x(), 0.0);  // CCW
    }
  }
}

TEST(CurrentField, GivenNegativePeakWhenQueriedThenClockwise) {
  const CurrentField field(gyre(50.0, -0.2));
  EXPECT_NEAR(field.velocity({125.0, 200.0}).y(), -0.1, 1e-12);
}

TEST(CurrentField, GivenZeroGyreRadiusWhenPeakSetThenNoGyre) {
  const CurrentField field(gyre(0.0, 0.2));
  EXPECT_EQ(field.velocity({125.0, 200.0}), Point2(0.0, 0.0));
  const CurrentField negative(gyre(-10.0, 0.2));
  EXPECT_EQ(negative.velocity({125.0, 200.0}), Point2(0.0, 0.0));
}

TEST(CurrentField, GivenAllPartsWhenQueriedThenTheySuperpose) {
  CurrentParams p = gyre(50.0, 0.2);
  p.constant_mps = {0.1, 0.0};
  p.shear_east_per_north_per_s = 1e-3;
  p.shear_reference_north_m = 200.0;
  const CurrentField field(p);
  // 25 m east of the gyre centre, at the shear reference: constant + gyre.
  const Point2 a = field.velocity({125.0, 200.0});
  EXPECT_NEAR(a.x(), 0.1, 1e-12);
  EXPECT_NEAR(a.y(), 0.1, 1e-12);
  // 25 m north: constant + shear (0.025) + gyre (-0.1 East).
  const Point2 b = field.velocity({100.0, 225.0});
  EXPECT_NEAR(b.x(), 0.1 + 0.025 - 0.1, 1e-12);
  EXPECT_NEAR(b.y(), 0.0, 1e-12);
}

}  // namespace
}  // namespace trench_finder::sim
