// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/mission_config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace trench_finder::mission {
namespace {

const std::string kRoot = TRENCH_FINDER_SOURCE_DIR;

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

bool anyContains(const std::vector<std::string>& errors, const std::string& needle) {
  for (const auto& e : errors) {
    if (e.find(needle) != std::string::npos) return true;
  }
  return false;
}

TEST(MissionSpec, GivenMission1ThenPaperValuesInTheCoreFrame) {
  const MissionLoadResult r = loadMission(kRoot + "/config/missions/mission1.yaml");
  ASSERT_TRUE(r.ok()) << r.errors.front();
  const MissionSpec& m = r.config;
  EXPECT_EQ(m.name, "mission1");
  EXPECT_EQ(m.world.type, WorldConfig::Type::kCharlesBasin);
  EXPECT_DOUBLE_EQ(m.start.position_m.x(), 700.0);  // East
  EXPECT_DOUBLE_EQ(m.start.position_m.y(), 800.0);  // North
  EXPECT_NEAR(m.start.heading_rad, 0.0, 1e-12) << "compass 090 = East = ENU yaw 0";
  EXPECT_DOUBLE_EQ(m.duration_s, 18000.0);
  EXPECT_DOUBLE_EQ(m.behavior.search.interval_m, 15.75);
  EXPECT_DOUBLE_EQ(m.behavior.mission.search_origin_m.x(), 700.0);
  EXPECT_DOUBLE_EQ(m.output.target_level_m, 7.0);
}

TEST(MissionSpec, GivenMission3ThenBiasesAndCurrentConverted) {
  const MissionLoadResult r = loadMission(kRoot + "/config/missions/mission3.yaml");
  ASSERT_TRUE(r.ok()) << r.errors.front();
  EXPECT_NEAR(r.config.navigation.heading_bias_rad, -1.1 * M_PI / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.config.navigation.speed_bias_mps, -0.05);
  EXPECT_DOUBLE_EQ(r.config.current.constant_mps.x(), 0.11);   // East
  EXPECT_DOUBLE_EQ(r.config.current.constant_mps.y(), 0.004);  // North
  EXPECT_DOUBLE_EQ(r.config.duration_s, 30000.0);
}

TEST(MissionSpec, GivenEveryShippedMissionThenItLoads) {
  for (const char* name :
       {"mission1", "mission2", "mission3", "mission3_weak_current", "merimbula", "procedural"}) {
    const MissionLoadResult r = loadMission(kRoot + "/config/missions/" + name + ".yaml");
    EXPECT_TRUE(r.ok()) << name << ": " << (r.errors.empty() ? "" : r.errors.front());
  }
}

TEST(MissionSpec, GivenCommandLineOverridesThenTheyWinBeforeValidation) {
  const MissionLoadResult r = loadMission(
      kRoot + "/config/missions/mission1.yaml",
      {{"duration_s", "3600"}, {"behavior.overrides.search.mode", "lawnmower"}, {"seed", "42"}});
  ASSERT_TRUE(r.ok()) << r.errors.front();
  EXPECT_DOUBLE_EQ(r.config.duration_s, 3600.0);
  EXPECT_EQ(r.config.behavior.search.mode, core::SearchMode::kLawnmower);
  EXPECT_EQ(r.config.seed, 42u);
}

TEST(MissionSpec, GivenBadOverrideValueThenErrorNamesTheKey) {
  const MissionLoadResult r = loadMission(kRoot + "/config/missions/mission1.yaml",
                                          {{"behavior.overrides.detection.dead_band", "-1"}});
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(anyContains(r.errors, "detection.dead_band")) << r.errors.front();
}

TEST(MissionSpec, GivenUnknownKeyThenErrorWithFileLineAndKey) {
  const std::string path = writeTemp("unknown.yaml",
                                     "name: x\n"
                                     "duration_s: 10\n"
                                     "navigation:\n"
                                     "  heading_bais_deg: 1.0\n");
  const MissionLoadResult r = loadMission(path);
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(anyContains(r.errors, path + ":4:3: navigation.heading_bais_deg: unknown key"))
      << r.errors.front();
}

TEST(MissionSpec, GivenWrongTypeOrRangeThenErrorNamesTheKey) {
  const std::string path = writeTemp("types.yaml",
                                     "duration_s: ten\n"
                                     "altimeter: {dropout_probability: 1.5}\n"
                                     "start: {north_m: 1}\n");
  const MissionLoadResult r = loadMission(path);
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(anyContains(r.errors, path + ":1:1: duration_s: expected a number, got 'ten'"));
  EXPECT_TRUE(anyContains(r.errors, "altimeter.dropout_probability: value 1.5 is outside"));
  EXPECT_TRUE(anyContains(r.errors, "start: needs both north_m and east_m"));
}

// Every key once through the schema layer: a duplicate is an error (yaml-cpp alone keeps one
// silently), a --set value's error names the argument, and a behavior override's error points at
// its line in the mission file (not at the behavior config it is merged into).
TEST(MissionSpec, GivenADuplicateKeyThenErrorAtTheSecond) {
  const std::string path = writeTemp("dup.yaml",
                                     "duration_s: 60\n"
                                     "vehicle:\n"
                                     "  max_speed_mps: 2\n"
                                     "  max_speed_mps: 3\n"
                                     "duration_s: 70\n");
  const MissionLoadResult r = loadMission(path);
  ASSERT_EQ(r.errors.size(), 2u) << r.errors.front();
  EXPECT_EQ(r.errors[0], path + ":4:3: vehicle.max_speed_mps: duplicate key (first at line 3)");
  EXPECT_EQ(r.errors[1], path + ":5:1: duration_s: duplicate key (first at line 1)");
}

TEST(MissionSpec, GivenBadSetValuesThenErrorsNameTheArgument) {
  const MissionLoadResult r = loadMission(kRoot + "/config/missions/mission1.yaml",
                                          {{"duration_s", "soon"},
                                           {"vehicle.max_speed_mps", "99"},
                                           {"behavior.overrides.detection.dead_band", "-1"},
                                           {"start.east_m", "x"}});
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(anyContains(r.errors,
                          "--set duration_s=soon: duration_s: expected a number, got "
                          "'soon'"));
  EXPECT_TRUE(anyContains(r.errors,
                          "--set vehicle.max_speed_mps=99: vehicle.max_speed_mps: value 99 is "
                          "outside [0.01, 10]"));
  EXPECT_TRUE(anyContains(r.errors, "--set start.east_m=x: start.east_m: expected a number"));
  EXPECT_TRUE(anyContains(r.errors,
                          "--set behavior.overrides.detection.dead_band=-1: detection.dead_band:"));
  for (const std::string& e : r.errors) {
    EXPECT_EQ(e.rfind("--set ", 0), 0u) << "every error here is a --set value's: " << e;
  }
}

TEST(MissionSpec, GivenABadBehaviorOverrideThenErrorAtItsLineInTheMissionFile) {
  const std::string path = writeTemp("over.yaml",
                                     "duration_s: 60\n"
                                     "behavior:\n"
                                     "  overrides:\n"
                                     "    detection:\n"
                                     "      dead_band: -1\n"
                                     "      treshold: 7\n");
  const MissionLoadResult r = loadMission(path);
  ASSERT_EQ(r.errors.size(), 2u) << r.errors.front();
  EXPECT_TRUE(anyContains(r.errors, path + ":6:7: detection.treshold: unknown key 'treshold'; "
                                           "did you mean 'threshold'?"));
  EXPECT_TRUE(anyContains(r.errors, path + ":5:7: detection.dead_band:"));
}

TEST(MissionSpec, GivenMissingWorldFileOrMissingMissionThenClearErrors) {
  const std::string path =
      writeTemp("world.yaml", "world: {type: grid, path: no/such/file.yaml}\n");
  const MissionLoadResult r = loadMission(path);
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(anyContains(r.errors, "world.path: no such file: no/such/file.yaml"));
  const MissionLoadResult m = loadMission("/nonexistent/mission.yaml");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.errors.front(), "/nonexistent/mission.yaml: cannot open file");
}

TEST(MissionSpec, GivenAFileWithoutWorldOrOutputSectionsThenTheirDefaults) {
  // An absent section's keys are absent (they were once reported as given).
  const MissionLoadResult r = loadMission(writeTemp("bare.yaml", "duration_s: 60\n"));
  ASSERT_TRUE(r.ok()) << r.errors.front();
  EXPECT_EQ(r.config.world.type, WorldConfig::Type::kCharlesBasin);
  EXPECT_EQ(r.config.output.coverage_times_h.size(), 4u);
}

TEST(MissionSpec, GivenAPathForTheBundledBasinThenAnErrorNotIgnored) {
  // `--set world.path=...` on a charles_basin mission once ran the basin, the path unread.
  const MissionLoadResult r =
      loadMission(writeTemp("basin_path.yaml", "world: {type: charles_basin, path: grid.yaml}\n"));
  EXPECT_TRUE(anyContains(r.errors, "world.path: not used by the charles_basin world"))
      << (r.errors.empty() ? "no error" : r.errors.front());
}

TEST(MissionSpec, GivenCoverageTimesOutOfOrderOrRepeatedThenAnErrorAtTheEntry) {
  // Each time labels one coverage column: out of order they were once mislabelled.
  const MissionLoadResult r =
      loadMission(writeTemp("times.yaml", "output:\n  coverage_times_h: [1, 3, 2]\n"));
  ASSERT_EQ(r.errors.size(), 1U);
  EXPECT_TRUE(anyContains(r.errors,
                          "times.yaml:2:28: output.coverage_times_h: entries must "
                          "increase (each once): 2 h after 3 h"))
      << r.errors.front();
  const MissionLoadResult twice =
      loadMission(writeTemp("twice.yaml", "output: {coverage_times_h: [1, 1]}\n"));
  EXPECT_TRUE(anyContains(twice.errors, "1 h after 1 h")) << twice.errors.front();
  const MissionLoadResult ok =
      loadMission(writeTemp("sorted.yaml", "output: {coverage_times_h: [0.5, 1, 10]}\n"));
  EXPECT_TRUE(ok.ok());
}

TEST(MissionSpec, GivenRasterWorldThenValuesVariableAndTheirErrors) {
  const std::string data = kRoot + "/data/bathymetry/merimbula_anuga_10m_crop2000x1600/";
  const std::string tif = data + "merimbula_anuga_10m_crop2000x1600_depth_f32.tif";
  const MissionLoadResult r = loadMission(writeTemp(
      "raster.yaml", "world: {type: raster, path: " + tif + ", values: elevation, variable: z}\n"));
  ASSERT_TRUE(r.ok()) << r.errors.front();
  EXPECT_EQ(r.config.world.type, WorldConfig::Type::kRaster);
  EXPECT_EQ(r.config.world.path, tif);
  EXPECT_TRUE(r.config.world.elevation);
  EXPECT_EQ(r.config.world.variable, "z");
  const MissionLoadResult d =
      loadMission(writeTemp("raster_depth.yaml", "world: {type: raster, path: " + tif + "}\n"));
  ASSERT_TRUE(d.ok()) << d.errors.front();
  EXPECT_FALSE(d.config.world.elevation);  // depth, as the sidecar format
  EXPECT_TRUE(d.config.world.variable.empty());

  const auto errorsOf = [&](const std::string& name, const std::string& world) {
    return loadMission(writeTemp(name, "world: " + world + "\n")).errors;
  };
  EXPECT_TRUE(anyContains(errorsOf("v.yaml", "{type: raster, path: " + tif + ", values: height}"),
                          "world.values: 'height' is not one of depth, elevation"));
  EXPECT_TRUE(anyContains(
      errorsOf("c.yaml", "{type: raster, path: " + tif + ", values: depth, elevation: true}"),
      "world.elevation: contradicts values: depth"));
  EXPECT_TRUE(
      anyContains(errorsOf("g.yaml", "{type: grid, path: " + data +
                                         "merimbula_anuga_10m_crop2000x1600.yaml, values: depth}"),
                  "world.values: only with type: asc or raster"));
  EXPECT_TRUE(anyContains(errorsOf("a.yaml", "{type: asc, path: " + tif + ", variable: z}"),
                          "world.variable: only with type: raster"));
  EXPECT_TRUE(anyContains(errorsOf("p.yaml", "{type: raster}"), "a raster world needs a path"));
  EXPECT_TRUE(anyContains(errorsOf("t.yaml", "{type: geotiff, path: " + tif + "}"),
                          "'geotiff' is not one of charles_basin, grid, asc, raster, procedural"));
}

TEST(MissionSpec, GivenSyntaxErrorThenLineIsReported) {
  const std::string path = writeTemp("syntax.yaml", "name: [unclosed\n");
  const MissionLoadResult r = loadMission(path);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.errors.front().find("YAML syntax error"), std::string::npos);
  EXPECT_EQ(r.errors.front().rfind(path + ":", 0), 0u);
}

TEST(MissionSpec, GivenTheProceduralMissionThenSeedKeysAndTheTargetLevel) {
  const MissionLoadResult r = loadMission(kRoot + "/config/missions/procedural.yaml");
  ASSERT_TRUE(r.ok()) << r.errors.front();
  const WorldConfig& w = r.config.world;
  EXPECT_EQ(w.type, WorldConfig::Type::kProcedural);
  EXPECT_EQ(w.seed, 1u);
  EXPECT_DOUBLE_EQ(w.procedural.level_m, r.config.output.target_level_m);
  EXPECT_DOUBLE_EQ(w.procedural.level_m, 7.0);
  EXPECT_DOUBLE_EQ(w.procedural.floor_depth_min_m, 2.0);
  EXPECT_EQ(w.procedural.trench_count_max, 3);
  EXPECT_TRUE(w.procedural.islands);
  EXPECT_DOUBLE_EQ(r.config.duration_s, 36000.0);
  // --set world.seed=12, and the level follows output.target_level_m unless world.level_m.
  const MissionLoadResult s =
      loadMission(kRoot + "/config/missions/procedural.yaml", {{"world.seed", "12"},
                                                               {"output.target_level_m", "5.5"},
                                                               {"world.islands", "false"},
                                                               {"world.trench_width_min_m", "80"}});
  ASSERT_TRUE(s.ok()) << s.errors.front();
  EXPECT_EQ(s.config.world.seed, 12u);
  EXPECT_DOUBLE_EQ(s.config.world.procedural.level_m, 5.5);
  EXPECT_FALSE(s.config.world.procedural.islands);
  EXPECT_DOUBLE_EQ(s.config.world.procedural.trench_width_min_m, 80.0);
  const MissionLoadResult l =
      loadMission(kRoot + "/config/missions/procedural.yaml", {{"world.level_m", "9"}});
  ASSERT_TRUE(l.ok()) << l.errors.front();
  EXPECT_DOUBLE_EQ(l.config.world.procedural.level_m, 9.0);
  EXPECT_DOUBLE_EQ(l.config.output.target_level_m, 7.0);
}

TEST(MissionSpec, GivenBadProceduralKeysThenFileLineColumnAndKey) {
  const std::string path = writeTemp("procedural_bad.yaml",
                                     "world:\n"
                                     "  type: procedural\n"
                                     "  seed: -3\n"
                                     "  trench_count_max: 2.5\n"
                                     "  trench_widht_min_m: 50\n"
                                     "  islands: maybe\n");
  const MissionLoadResult r = loadMission(path);
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(
      anyContains(r.errors, path + ":3:3: world.seed: expected a non-negative integer, got '-3'"));
  EXPECT_TRUE(
      anyContains(r.errors, path + ":4:3: world.trench_count_max: expected an integer, got '2.5'"));
  EXPECT_TRUE(anyContains(r.errors, path + ":5:3: world.trench_widht_min_m: unknown key"));
  EXPECT_TRUE(
      anyContains(r.errors, path + ":6:3: world.islands: expected true or false, got 'maybe'"));

  // The generator's own checks, at the key that breaks them.
  const std::string range = writeTemp("procedural_range.yaml",
                                      "world:\n"
                                      "  type: procedural\n"
                                      "  floor_depth_min_m: 5\n"
                                      "  floor_depth_max_m: 3\n");
  const MissionLoadResult q = loadMission(range);
  ASSERT_FALSE(q.ok());
  EXPECT_TRUE(anyContains(q.errors, range + ":3:3: world.floor_depth_min_m: must be <="))
      << q.errors.front();
  // A target level too shallow for any floor names level_m and where it came from.
  const MissionLoadResult shallow =
      loadMission(kRoot + "/config/missions/procedural.yaml", {{"output.target_level_m", "1.0"}});
  ASSERT_FALSE(shallow.ok());
  EXPECT_TRUE(anyContains(shallow.errors, "world.level_m: leaves no floor"))
      << shallow.errors.front();
  EXPECT_TRUE(anyContains(shallow.errors, "output.target_level_m"));

  // Generator keys belong to procedural worlds only; a path does not.
  const std::string basin = writeTemp("basin_seed.yaml", "world: {type: charles_basin, seed: 3}\n");
  const MissionLoadResult b = loadMission(basin);
  ASSERT_FALSE(b.ok());
  EXPECT_TRUE(anyContains(b.errors, basin + ":1:30: world.seed: only with type: procedural"))
      << b.errors.front();
  const std::string with_path =
      writeTemp("procedural_path.yaml", "world: {type: procedural, path: x.yaml}\n");
  EXPECT_TRUE(
      anyContains(loadMission(with_path).errors, "world.path: not used by a procedural world"));
}

}  // namespace
}  // namespace trench_finder::mission
