// Copyright 2026 trench_finder developers. Apache-2.0.
//
// mission/setup_check.h: the whole-setup checks, one per problem class, on the paper's
// Mission 1 (the bundled basin) with one thing made wrong.
#include "trench_finder/mission/setup_check.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "trench_finder/core/frames.h"
#include "trench_finder/mission/mission_runner.h"
#include "trench_finder/sim/charles_basin.h"

namespace trench_finder::mission {
namespace {

MissionSpec mission1() {
  const MissionLoadResult loaded =
      loadMission(std::string(TRENCH_FINDER_SOURCE_DIR) + "/config/missions/mission1.yaml");
  EXPECT_TRUE(loaded.ok());
  return loaded.config;
}

// The one problem checkSetup() finds, which must name `key` and say `part`.
void expectOneProblem(const MissionSpec& spec, const sim::Bathymetry& world, const std::string& key,
                      const std::string& part) {
  const std::vector<std::string> problems = checkSetup(spec, world);
  ASSERT_EQ(problems.size(), 1U) << setupError(spec, world);
  EXPECT_EQ(problems[0].rfind(key, 0), 0U) << problems[0];
  EXPECT_NE(problems[0].find(part), std::string::npos) << problems[0];
}

class SetupCheck : public ::testing::Test {
 protected:
  sim::Bathymetry world_ = sim::makeCharlesBasin();
  MissionSpec spec_ = mission1();
};

TEST_F(SetupCheck, GivenThePapersMissionsWhenCheckedThenNoProblem) {
  for (const char* name : {"mission1", "mission2", "mission3", "merimbula", "procedural"}) {
    const MissionLoadResult loaded =
        loadMission(std::string(TRENCH_FINDER_SOURCE_DIR) + "/config/missions/" + name + ".yaml");
    ASSERT_TRUE(loaded.ok()) << name;
    sim::Bathymetry world;
    std::string error;
    ASSERT_TRUE(loadWorld(loaded.config.world, &world, &error)) << name << ": " << error;
    EXPECT_EQ(setupError(loaded.config, world), "") << name;
  }
}

TEST_F(SetupCheck, GivenAStartOffTheGridWhenCheckedThenStartNamedWithTheGridsExtent) {
  spec_.start.position_m = core::fromNorthEast(-5000.0, 700.0);
  expectOneProblem(spec_, world_, "start:", "[-5000 N, 700 E] is off the world's grid");
}

TEST_F(SetupCheck, GivenAStartOverLandWhenCheckedThenStartNamed) {
  const std::vector<float>& d = world_.data();
  int land = -1;
  for (std::size_t i = 0; i < d.size() && land < 0; ++i) {
    if (!std::isfinite(d[i])) land = static_cast<int>(i);
  }
  ASSERT_GE(land, 0) << "the basin has land";
  spec_.start.position_m = world_.cellCentre(land / world_.cols(), land % world_.cols());
  expectOneProblem(spec_, world_, "start:", "over land");
}

TEST_F(SetupCheck, GivenAStartShallowerThanTheVehicleWhenCheckedThenStartAndTheDepthNamed) {
  spec_.start.position_m = core::fromNorthEast(100.0, 100.0);  // 0.96 m deep; vehicle at 2 m
  expectOneProblem(spec_, world_, "start, behavior.mission.vehicle_depth_m:",
                   "not deeper than the vehicle's starting depth 2.00 m");
}

TEST_F(SetupCheck, GivenAZoneOffTheGridWhenCheckedThenTheZoneNamed) {
  spec_.behavior.mission.zone = {5000.0, 5000.0, 6000.0, 6000.0};
  expectOneProblem(spec_, world_, "behavior.mission.zone:", "does not overlap");
}

TEST_F(SetupCheck, GivenATargetLevelTheZoneDoesNotReachWhenCheckedThenTheLevelAndDepthsNamed) {
  spec_.output.target_level_m = 50.0;
  expectOneProblem(spec_, world_, "output.target_level_m:", "no 50.00 m contour inside the zone");
  spec_.output.target_level_m = 2.0;  // shallower than all the basin's water
  expectOneProblem(spec_, world_, "output.target_level_m:", "no 2.00 m contour");
}

TEST_F(SetupCheck, GivenAnAltimeterFasterThanTheTicksWhenCheckedThenBothRatesNamed) {
  spec_.altimeter.sample_rate_hz = 20.0;
  expectOneProblem(spec_, world_, "altimeter.sample_rate_hz, behavior.arbiter.tick_rate_hz:",
                   "20 Hz is above the control rate 10 Hz");
  spec_.altimeter.sample_rate_hz = 10.0;  // one sample per tick: fine
  EXPECT_EQ(setupError(spec_, world_), "");
}

TEST_F(SetupCheck, GivenATickRateTooSlowForTheVehicleWhenCheckedThenTheDynamicsAndCellNamed) {
  spec_.behavior.arbiter.tick_rate_hz = 1.0;
  spec_.altimeter.sample_rate_hz = 1.0;
  expectOneProblem(spec_, world_, "behavior.arbiter.tick_rate_hz, vehicle:",
                   "more than half the vehicle's shortest time constant 1 s");
  spec_.vehicle.yaw_time_constant_s = 2.0;
  spec_.vehicle.speed_time_constant_s = 3.0;
  EXPECT_EQ(setupError(spec_, world_), "");
  spec_.behavior.arbiter.tick_rate_hz = 0.1;
  spec_.altimeter.sample_rate_hz = 0.1;
  spec_.vehicle.yaw_time_constant_s = 100.0;
  spec_.vehicle.speed_time_constant_s = 100.0;
  expectOneProblem(spec_, world_, "behavior.arbiter.tick_rate_hz, vehicle.max_speed_mps:",
                   "15 m per control period, more than a map cell (10 m)");
}

TEST_F(SetupCheck, GivenABadSetupWhenRunThenNotRunAndTheProblemIsTheRunsError) {
  spec_.start.position_m = core::fromNorthEast(-5000.0, 700.0);
  MissionRunner runner(spec_, world_);
  const MissionResult r = runner.run();
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error.rfind("mission setup: start:", 0), 0U) << r.error;
}

}  // namespace
}  // namespace trench_finder::mission
