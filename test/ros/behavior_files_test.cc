// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The behavior node's own readers and writers (ros/behavior_files.h) against the mission
// layer they stand in for: the same behavior configuration from every mission file (the
// same missions, step for step) and byte-identical map CSVs. The mission layer is linked
// here as the reference only; the node does not link it.
#include "trench_finder/ros/behavior_files.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "trench_finder/mission/mission_config.h"
#include "trench_finder/mission/mission_runner.h"
#include "trench_finder/mission/output_writers.h"

namespace trench_finder::ros1 {
namespace {

namespace fs = std::filesystem;
using Overrides = std::vector<std::pair<std::string, std::string>>;

std::string missionPath(const std::string& name) {
  return std::string(TRENCH_FINDER_SOURCE_DIR) + "/config/missions/" + name;
}

std::string readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& e : v) out += e + "\n";
  return out;
}

// A folder under the test's temporary directory, emptied.
std::string scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("trench_finder_behavior_files_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

struct Run {
  std::string track_csv;
  std::vector<std::uint8_t> features;
  std::vector<std::uint16_t> visits;
};

Run runWith(const mission::MissionSpec& config) {
  sim::Bathymetry world;
  std::string error;
  EXPECT_TRUE(mission::loadWorld(config.world, &world, &error)) << error;
  mission::MissionRunner runner(config, world);
  const mission::MissionResult result = runner.run();
  Run r;
  const std::string path = scratch("track") + "/track.csv";
  EXPECT_TRUE(mission::writeTrackCsv(path, result.record, &error)) << error;
  r.track_csv = readFile(path);
  r.features = runner.stack().adaptive().adaptiveMaps().featureLayer();
  r.visits = runner.stack().adaptive().adaptiveMaps().visitLayer();
  return r;
}

void expectSameMission(const std::string& file, const Overrides& ov) {
  SCOPED_TRACE(file);
  const mission::MissionLoadResult reference = mission::loadMission(missionPath(file), ov);
  ASSERT_TRUE(reference.ok()) << joined(reference.errors);
  MissionBehavior mine;
  std::vector<std::string> errors;
  ASSERT_TRUE(loadMissionBehavior(missionPath(file), ov, &mine, &errors)) << joined(errors);
  EXPECT_EQ(mine.behavior_source, reference.config.behavior_source);
  EXPECT_EQ(mine.duration_s, reference.config.duration_s);
  EXPECT_EQ(mine.config.safety.mission_time_limit_s, reference.config.duration_s);
  EXPECT_EQ(mine.config.mission.cell_size_m, reference.config.behavior.mission.cell_size_m);
  EXPECT_EQ(mine.config.mission.zone.west_m, reference.config.behavior.mission.zone.west_m);
  EXPECT_EQ(mine.config.mission.zone.north_m, reference.config.behavior.mission.zone.north_m);
  EXPECT_EQ(mine.config.adaptive.kind, reference.config.behavior.adaptive.kind);
  EXPECT_EQ(mine.config.planner.tracking, reference.config.behavior.planner.tracking);
  EXPECT_EQ(mine.config.detection.threshold, reference.config.behavior.detection.threshold);
  EXPECT_EQ(mine.config.search.mode, reference.config.behavior.search.mode);
  // Every other key: the same mission, step for step, with either configuration.
  mission::MissionSpec swapped = reference.config;
  swapped.behavior = mine.config;
  const Run a = runWith(reference.config);
  const Run b = runWith(swapped);
  EXPECT_GT(a.track_csv.size(), 1000U);
  EXPECT_TRUE(a.track_csv == b.track_csv) << "track.csv differs";
  EXPECT_EQ(a.features, b.features);
  EXPECT_EQ(a.visits, b.visits);
}

TEST(LoadMissionBehavior, GivenEveryMissionFileWhenReadThenTheMissionLoadersBehavior) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(missionPath(""))) {
    if (entry.path().extension() != ".yaml") continue;
    expectSameMission(entry.path().filename().string(), {{"duration_s", "1200"}});
    ++files;
  }
  EXPECT_GE(files, 9);  // config/missions: the paper's missions, the baselines, merimbula, ...
}

TEST(LoadMissionBehavior, GivenBehaviorOverridesWhenReadThenAppliedAsTheMissionLoaderDoes) {
  expectSameMission("mission1.yaml", {{"duration_s", "1500"},
                                      {"behavior.overrides.planner.tracking", "predictive"},
                                      {"behavior.overrides.search.mode", "lawnmower"},
                                      {"behavior.overrides.detection.dead_band", "0.3"}});
  expectSameMission("mission2.yaml",
                    {{"duration_s", "900"}, {"behavior.config", "config/trench_finder.yaml"}});
}

TEST(LoadMissionBehavior, GivenNoDurationOverrideWhenReadThenTheMissionTimerIsTheFilesDuration) {
  const mission::MissionLoadResult reference = mission::loadMission(missionPath("mission1.yaml"));
  MissionBehavior mine;
  std::vector<std::string> errors;
  ASSERT_TRUE(loadMissionBehavior(missionPath("mission1.yaml"), {}, &mine, &errors));
  EXPECT_EQ(mine.duration_s, reference.config.duration_s);
  EXPECT_EQ(mine.config.safety.mission_time_limit_s, reference.config.duration_s);
}

std::vector<std::string> errorsFor(const std::string& path, const Overrides& ov) {
  MissionBehavior mine;
  std::vector<std::string> errors;
  EXPECT_FALSE(loadMissionBehavior(path, ov, &mine, &errors));
  EXPECT_FALSE(errors.empty());
  return errors;
}

TEST(LoadMissionBehavior, GivenAMissingFileWhenReadThenTheErrorNamesIt) {
  const std::string missing = scratch("missing") + "/no_such_mission.yaml";
  const std::string e = joined(errorsFor(missing, {}));
  EXPECT_NE(e.find(missing), std::string::npos) << e;
}

TEST(LoadMissionBehavior, GivenABadBehaviorValueWhenReadThenTheConfigLoadersMessage) {
  const std::string e = joined(
      errorsFor(missionPath("mission1.yaml"), {{"behavior.overrides.detection.dead_band", "-1"}}));
  // Named at the override it came from, as the mission loader names a --set argument.
  EXPECT_NE(e.find("overrides: behavior.overrides.detection.dead_band=-1: detection.dead_band: "),
            std::string::npos)
      << e;
}

TEST(LoadMissionBehavior, GivenABadOverrideInTheFileThenItsLineInTheMissionFile) {
  const std::string path = scratch("fileoverride") + "/m.yaml";
  std::ofstream(path) << "duration_s: 60\nbehavior:\n  config: " << TRENCH_FINDER_SOURCE_DIR
                      << "/config/trench_finder.yaml\n  overrides:\n    detection: "
                         "{dead_band: -1}\n";
  const std::string e = joined(errorsFor(path, {}));
  EXPECT_NE(e.find(path + ":5:17: detection.dead_band"), std::string::npos) << e;
}

TEST(LoadMissionBehavior, GivenAKeyTwiceWhenReadThenAnErrorAsTheMissionLoaderGives) {
  const std::string path = scratch("twice") + "/m.yaml";
  std::ofstream(path) << "duration_s: 60\nduration_s: 90\n";
  const std::string e = joined(errorsFor(path, {}));
  EXPECT_NE(e.find(path + ":2:1: duration_s"), std::string::npos) << e;
  EXPECT_FALSE(mission::loadMission(path).ok());
}

TEST(LoadMissionBehavior, GivenBadOverridesWhenReadThenEachNamesItsKey) {
  const std::string m1 = missionPath("mission1.yaml");
  std::string e = joined(errorsFor(m1, {{"duration_s", "0.5"}}));
  EXPECT_NE(e.find("duration_s: value 0.5 is outside"), std::string::npos) << e;
  e = joined(errorsFor(m1, {{"duration_s", "long"}}));
  EXPECT_NE(e.find("duration_s: expected a number, got 'long'"), std::string::npos) << e;
  e = joined(errorsFor(m1, {{"name.first", "x"}}));
  EXPECT_NE(e.find("'name' is not a map"), std::string::npos) << e;
  e = joined(errorsFor(m1, {{"behavior..config", "x"}}));
  EXPECT_NE(e.find("empty key segment"), std::string::npos) << e;
  e = joined(errorsFor(m1, {{"behavior.overrides", "[1, 2"}}));
  EXPECT_NE(e.find("not valid YAML"), std::string::npos) << e;
}

TEST(LoadMissionBehavior, GivenAnUnknownBehaviorKeyWhenReadThenFileLineAndKey) {
  const std::string path = scratch("unknown") + "/m.yaml";
  std::ofstream(path) << "name: m\nduration_s: 60\nbehavior:\n  overrides: {}\n  colour: red\n";
  const std::string e = joined(errorsFor(path, {}));
  EXPECT_NE(e.find(path + ":5:3: behavior.colour: unknown key"), std::string::npos) << e;
  // The mission loader rejects it too.
  EXPECT_FALSE(mission::loadMission(path).ok());
}

TEST(LoadMissionBehavior, GivenAMissingBehaviorConfigWhenReadThenTheErrorNamesIt) {
  const std::string path = scratch("noconfig") + "/m.yaml";
  std::ofstream(path) << "duration_s: 60\nbehavior:\n  config: no_such_behavior.yaml\n";
  const std::string e = joined(errorsFor(path, {}));
  EXPECT_NE(e.find("no_such_behavior.yaml"), std::string::npos) << e;
}

// --- Map files ---------------------------------------------------------------------------------

void expectSameCsvs(const core::FeatureMaps& maps, const std::string& name) {
  SCOPED_TRACE(name);
  const std::string mine = scratch(name + "_mine");
  const std::string ref = scratch(name + "_ref");
  std::string error;
  ASSERT_TRUE(writeBehaviorMaps(mine, maps, &error)) << error;
  ASSERT_TRUE(
      mission::writeMapCsv(ref + "/feature_map.csv", maps, mission::MapLayer::kFeatures, &error))
      << error;
  ASSERT_TRUE(
      mission::writeMapCsv(ref + "/visitation_map.csv", maps, mission::MapLayer::kVisits, &error))
      << error;
  for (const char* f : {"/feature_map.csv", "/visitation_map.csv"}) {
    const std::string a = readFile(mine + f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_TRUE(a == readFile(ref + f)) << f << " differs";
  }
}

TEST(WriteBehaviorMaps, GivenAMissionsMapsWhenWrittenThenByteIdenticalToTheHeadlessRunners) {
  const mission::MissionLoadResult loaded =
      mission::loadMission(missionPath("mission1.yaml"), {{"duration_s", "3600"}});
  ASSERT_TRUE(loaded.ok());
  sim::Bathymetry world;
  std::string error;
  ASSERT_TRUE(mission::loadWorld(loaded.config.world, &world, &error)) << error;
  mission::MissionRunner runner(loaded.config, world);
  (void)runner.run();
  const core::FeatureMaps& maps = runner.stack().adaptive().adaptiveMaps();
  ASSERT_GT(maps.featureCount(), 0);
  expectSameCsvs(maps, "mission1");
}

TEST(WriteBehaviorMaps, GivenOddPlacementsWhenWrittenThenByteIdenticalToTheHeadlessRunners) {
  // Negative, fractional and negative-zero origins (the "-0" rule), an empty map.
  for (const core::Box2& zone :
       {core::Box2{-0.0, -0.0, 30.0, 20.0}, core::Box2{-125.25, 3.125, 10.0, 50.0},
        core::Box2{1e6 + 0.1, -2e6, 1e6 + 40.1, -2e6 + 25.0}}) {
    core::FeatureMaps maps;
    maps.init(core::GridGeometry(zone, 2.5));
    for (int k = 0; k < 300; ++k) (void)maps.markVisited(core::Cell{1, 2});
    (void)maps.markFeature(core::Cell{3, 1});
    expectSameCsvs(maps, "odd");
  }
  core::FeatureMaps empty;
  empty.init(core::GridGeometry());
  expectSameCsvs(empty, "empty");
}

TEST(WriteBehaviorMaps, GivenAFolderThatCannotBeMadeWhenWrittenThenAnErrorNamesIt) {
  const std::string file = scratch("blocked") + "/file";
  std::ofstream(file) << "x";
  core::FeatureMaps maps;
  maps.init(core::GridGeometry(core::Box2{0.0, 0.0, 10.0, 10.0}, 5.0));
  std::string error;
  EXPECT_FALSE(writeBehaviorMaps(file + "/sub", maps, &error));
  EXPECT_NE(error.find(file), std::string::npos) << error;
}

}  // namespace
}  // namespace trench_finder::ros1
