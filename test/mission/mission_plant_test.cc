// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/mission_plant.h"

#include <gtest/gtest.h>

#include <limits>

#include "trench_finder/mission/mission_config.h"

namespace trench_finder::mission {
namespace {

TEST(StartDepth, GivenTheEnvelopeThenAStartOverShallowWaterBeginsAtTheEnvelopesDepth) {
  MissionSpec c;  // vehicle depth 2 m, minimum altitude 1 m, envelope on down to 0.5 m
  ASSERT_TRUE(c.behavior.safety.depth_envelope);
  ASSERT_DOUBLE_EQ(c.behavior.mission.vehicle_depth_m, 2.0);
  EXPECT_DOUBLE_EQ(startDepth_m(c, 10.0), 2.0);    // deep water: the operating depth
  EXPECT_DOUBLE_EQ(startDepth_m(c, 3.0), 1.75);    // 3 - 1 - 0.25
  EXPECT_NEAR(startDepth_m(c, 1.9), 0.65, 1e-12);  // shallower than the vehicle
  EXPECT_DOUBLE_EQ(startDepth_m(c, 1.6), 0.5);     // no shallower than 0.5 m
  EXPECT_DOUBLE_EQ(startDepth_m(c, std::numeric_limits<double>::quiet_NaN()), 2.0);
}

TEST(StartDepth, GivenOneConstantDepthThenTheOperatingDepthAsThePapersVehicle) {
  MissionSpec c;
  c.behavior.safety.depth_envelope = false;
  EXPECT_DOUBLE_EQ(startDepth_m(c, 1.9), 2.0);
  EXPECT_DOUBLE_EQ(startDepth_m(c, 30.0), 2.0);
}

}  // namespace
}  // namespace trench_finder::mission
