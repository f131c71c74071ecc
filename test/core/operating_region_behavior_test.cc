// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/operating_region_behavior.h"

#include <gtest/gtest.h>

namespace trench_finder::core {
namespace {

Blackboard at(double x, double y) {
  Blackboard b;
  b.navigation_valid = true;
  b.pose.position_m = Point2(x, y);
  return b;
}

TEST(OperatingRegionBehavior, GivenVehicleInsideTheBoxThenInactive) {
  SafetyConfig s;
  s.region_margin_m = 200.0;
  OperatingRegionBehavior b(s, MissionConfig{});  // zone [200..2000] x [200..1600]
  EXPECT_FALSE(b.tick(at(100.0, 100.0)).has_value()) << "outside the zone but inside the margin";
  EXPECT_FALSE(b.tick(at(1000.0, 800.0)).has_value());
}

TEST(OperatingRegionBehavior, GivenVehicleOutsideTheBoxThenHeadsForTheZoneCentre) {
  SafetyConfig s;
  s.region_margin_m = 200.0;
  OperatingRegionBehavior b(s, MissionConfig{});
  const auto cmd = b.tick(at(2300.0, 900.0));  // east of the box, level with the centre
  ASSERT_TRUE(cmd.has_value());
  EXPECT_NEAR(cmd->heading_rad, kPi, 1e-9);  // due West
}

TEST(OperatingRegionBehavior, GivenEngagedThenReleasedOnlyHalfAMarginInside) {
  SafetyConfig s;
  s.region_margin_m = 200.0;
  OperatingRegionBehavior b(s, MissionConfig{});
  ASSERT_TRUE(b.tick(at(2250.0, 900.0)).has_value());
  EXPECT_TRUE(b.tick(at(2150.0, 900.0)).has_value()) << "inside the box, not yet released";
  EXPECT_FALSE(b.tick(at(2090.0, 900.0)).has_value());
}

TEST(OperatingRegionBehavior, GivenNoNavigationThenInactive) {
  OperatingRegionBehavior b(SafetyConfig{}, MissionConfig{});
  Blackboard bb = at(1e6, 1e6);
  bb.navigation_valid = false;
  EXPECT_FALSE(b.tick(bb).has_value());
}

}  // namespace
}  // namespace trench_finder::core
