// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/eval/sweep_config.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "trench_finder/mission/mission_config.h"

namespace trench_finder::eval {
namespace {

const std::string kRoot = TRENCH_FINDER_SOURCE_DIR;
const std::string kMission1 = kRoot + "/config/missions/mission1.yaml";
const std::string kMerimbula = kRoot + "/config/missions/merimbula.yaml";

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string allErrors(const std::vector<std::string>& errors) {
  std::string s;
  for (const auto& e : errors) s += e + "\n";
  return s;
}

bool anyContains(const std::vector<std::string>& errors, const std::string& needle) {
  for (const auto& e : errors) {
    if (e.find(needle) != std::string::npos) return true;
  }
  return false;
}

// Two worlds, 2 random starts, seeds [3, 5], axes a (2 values) x b (3 values): 48 runs.
std::string gridSweep() {
  return "name: grid\n"
         "missions:\n"
         "  basin: " +
         kMission1 +
         "\n"
         "  merimbula: " +
         kMerimbula +
         "\n"
         "duration_s: 3600\n"
         "coverage_step_h: 0.5\n"
         "starts: {mode: random, count: 2, seed: 7, min_depth_m: 3.0}\n"
         "seeds: [3, 5]\n"
         "axes:\n"
         "  a:\n"
         "    x: {}\n"
         "    y: {behavior.overrides.search.mode: lawnmower}\n"
         "  b:\n"
         "    p: {}\n"
         "    q: {behavior.overrides.planner.adjacency_radius_cells: 3}\n"
         "    r: {navigation.heading_bias_deg: -1.1, current.east_mps: 0.011}\n";
}

TEST(SweepConfig, GivenTwoWorldsStartsSeedsAndAxesWhenExpandedThenContractOrderAndCount) {
  const SweepLoadResult r = loadSweep(writeTemp("grid.yaml", gridSweep()));
  ASSERT_TRUE(r.ok()) << allErrors(r.errors);
  const std::vector<SweepRun> runs = expandSweep(r.config);
  ASSERT_EQ(runs.size(), 2u * 2u * 2u * 6u);
  for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].run_index, static_cast<int>(i));
  // The axis combination varies fastest, the first axis slowest.
  EXPECT_EQ(runs[0].run_id, "basin/x/p/start0/seed3");
  EXPECT_EQ(runs[1].run_id, "basin/x/q/start0/seed3");
  EXPECT_EQ(runs[2].run_id, "basin/x/r/start0/seed3");
  EXPECT_EQ(runs[3].run_id, "basin/y/p/start0/seed3");
  EXPECT_EQ(runs[5].run_id, "basin/y/r/start0/seed3");
  // Then the seed, then the start, then the world.
  EXPECT_EQ(runs[6].run_id, "basin/x/p/start0/seed5");
  EXPECT_EQ(runs[12].run_id, "basin/x/p/start1/seed3");
  EXPECT_EQ(runs[24].run_id, "merimbula/x/p/start0/seed3");
  EXPECT_EQ(runs[47].run_id, "merimbula/y/r/start1/seed5");
  EXPECT_EQ(runs[47].world_index, 1);
  EXPECT_EQ(runs[47].start_index, 1);
  EXPECT_EQ(runs[47].seed, 5u);
  // The overrides of the combination, axes in order, keys in file order.
  const Overrides want{{"behavior.overrides.search.mode", "lawnmower"},
                       {"navigation.heading_bias_deg", "-1.1"},
                       {"current.east_mps", "0.011"}};
  EXPECT_EQ(runs[5].overrides, want);
  EXPECT_TRUE(runs[0].overrides.empty());
  std::set<std::string> ids;
  for (const SweepRun& run : runs) ids.insert(run.run_id);
  EXPECT_EQ(ids.size(), runs.size()) << "run ids are unique";
}

TEST(SweepConfig, GivenMissionStartsAndNoAxesWhenExpandedThenOneRunPerWorldAndSeed) {
  const SweepLoadResult r =
      loadSweep(writeTemp("mission_starts.yaml",
                          "missions: {basin: " + kMission1 +
                              "}\nduration_s: 600\nstarts: {mode: mission}\nseeds: [1, 2, 3]\n"));
  ASSERT_TRUE(r.ok()) << allErrors(r.errors);
  EXPECT_EQ(r.config.name, "mission_starts") << "the file stem by default";
  const std::vector<SweepRun> runs = expandSweep(r.config);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].run_id, "basin/start0/seed1");
  EXPECT_EQ(runs[2].run_id, "basin/start0/seed3");
}

TEST(SweepConfig, GivenShardsWhenUnitedThenThePartitionIsExact) {
  const SweepLoadResult r = loadSweep(writeTemp("grid_shards.yaml", gridSweep()), false);
  ASSERT_TRUE(r.ok()) << allErrors(r.errors);
  const std::vector<SweepRun> runs = expandSweep(r.config);
  for (const int n : {1, 2, 5, 7, 48, 100}) {
    std::vector<int> seen(runs.size(), 0);
    std::size_t smallest = runs.size();
    std::size_t largest = 0;
    for (int k = 1; k <= n; ++k) {
      const std::vector<SweepRun> shard = shardOf(runs, k, n);
      smallest = std::min(smallest, shard.size());
      largest = std::max(largest, shard.size());
      int last = -1;
      for (const SweepRun& run : shard) {
        EXPECT_EQ(run.run_index % n, k - 1);
        EXPECT_GT(run.run_index, last) << "in run order";
        last = run.run_index;
        ++seen[static_cast<std::size_t>(run.run_index)];
      }
    }
    for (std::size_t i = 0; i < seen.size(); ++i)
      EXPECT_EQ(seen[i], 1) << "n=" << n << " run " << i;
    EXPECT_LE(largest - smallest, 1u) << "n=" << n;
  }
  EXPECT_TRUE(shardOf(runs, 0, 3).empty());
  EXPECT_TRUE(shardOf(runs, 4, 3).empty());
  EXPECT_TRUE(shardOf(runs, 1, 0).empty());
}

TEST(SweepConfig, GivenShardTextWhenParsedThenOnlyKOfNWithKInRange) {
  int k = 0;
  int n = 0;
  std::string error;
  ASSERT_TRUE(parseShard("2/5", &k, &n, &error));
  EXPECT_EQ(k, 2);
  EXPECT_EQ(n, 5);
  ASSERT_TRUE(parseShard("1/1", &k, &n, &error));
  for (const char* bad : {"0/5", "6/5", "1/0", "5", "a/b", "", "/", "-1/3", "1/3/", "2 /3"}) {
    EXPECT_FALSE(parseShard(bad, &k, &n, &error)) << bad;
    EXPECT_NE(error.find("k/N"), std::string::npos);
  }
}

TEST(SweepConfig, GivenUnknownKeysWhenLoadedThenFileLineColumnAndKey) {
  const std::string path = writeTemp("unknown.yaml",
                                     "name: u\n"
                                     "missions: {basin: " +
                                         kMission1 +
                                         "}\n"
                                         "duration_s: 600\n"
                                         "sedes: [1]\n"
                                         "starts:\n"
                                         "  mode: random\n"
                                         "  count: 3\n"
                                         "  cout: 4\n");
  const SweepLoadResult r = loadSweep(path);
  ASSERT_EQ(r.errors.size(), 2u) << allErrors(r.errors);
  EXPECT_NE(r.errors[0].find(path + ":4:1: sedes: unknown key"), std::string::npos) << r.errors[0];
  EXPECT_NE(r.errors[1].find(path + ":8:3: starts.cout: unknown key"), std::string::npos)
      << r.errors[1];
}

TEST(SweepConfig, GivenBadValuesWhenLoadedThenEachIsReported) {
  const SweepLoadResult r = loadSweep(writeTemp("bad_values.yaml",
                                                "name: 'a b'\n"
                                                "missions: {basin: " +
                                                    kMission1 +
                                                    ", moon: config/missions/none.yaml}\n"
                                                    "duration_s: -5\n"
                                                    "coverage_step_h: 0\n"
                                                    "starts: {mode: randm}\n"
                                                    "seeds: [1, 1, -2]\n"));
  EXPECT_TRUE(anyContains(r.errors, "name: use letters")) << allErrors(r.errors);
  EXPECT_TRUE(anyContains(r.errors, "missions.moon: no such mission file"));
  EXPECT_TRUE(anyContains(r.errors, "duration_s: value -5 is outside"));
  EXPECT_TRUE(anyContains(r.errors, "coverage_step_h: value 0 is outside"));
  EXPECT_TRUE(anyContains(r.errors, "starts.mode: 'randm' is not one of mission, random"));
  EXPECT_TRUE(anyContains(r.errors, "seeds: duplicate seed 1"));
  EXPECT_TRUE(anyContains(r.errors, "seeds: expected a non-negative integer, got '-2'"));
}

TEST(SweepConfig, GivenMissingRequiredKeysWhenLoadedThenNamed) {
  const SweepLoadResult r =
      loadSweep(writeTemp("missing.yaml", "starts: {mode: random}\naxes: {empty: {}}\n"));
  EXPECT_TRUE(anyContains(r.errors, "missions: is required")) << allErrors(r.errors);
  EXPECT_TRUE(anyContains(r.errors, "duration_s: is required"));
  EXPECT_TRUE(anyContains(r.errors, "starts.count: is required with mode: random"));
  EXPECT_TRUE(anyContains(r.errors, "axes.empty: must be a non-empty map"));
  EXPECT_FALSE(loadSweep(::testing::TempDir() + "no_such_sweep.yaml").ok());
}

TEST(SweepConfig, GivenRandomOnlyKeysWithMissionStartsThenError) {
  const SweepLoadResult r = loadSweep(writeTemp(
      "mission_count.yaml", "missions: {basin: " + kMission1 +
                                "}\nduration_s: 600\nstarts: {mode: mission, count: 5}\n"));
  EXPECT_TRUE(anyContains(r.errors, "starts.count: only with mode: random")) << allErrors(r.errors);
}

TEST(SweepConfig, GivenABadOverrideKeyWhenLoadedThenTheAxisValueAndKeyAreNamed) {
  const std::string path =
      writeTemp("bad_override.yaml", "missions: {basin: " + kMission1 +
                                         "}\n"
                                         "duration_s: 600\n"
                                         "axes:\n"
                                         "  p:\n"
                                         "    good: {behavior.overrides.planner.method: cost}\n"
                                         "    bad:\n"
                                         "      behavior.overrides.planner.methd: cost\n"
                                         "      navigaton.heading_bias_deg: 1.0\n");
  const SweepLoadResult r = loadSweep(path);
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(anyContains(r.errors, path + ":7:7: axes.p.bad.behavior.overrides.planner.methd:"))
      << allErrors(r.errors);
  EXPECT_TRUE(anyContains(r.errors, "planner.methd: unknown key")) << allErrors(r.errors);
  EXPECT_TRUE(anyContains(r.errors, path + ":8:7: axes.p.bad.navigaton.heading_bias_deg:"));
  EXPECT_FALSE(anyContains(r.errors, "axes.p.good")) << "a valid value is not reported";
  // Without the checks the file is structurally fine (what --list needs).
  EXPECT_TRUE(loadSweep(path, false).ok());
}

TEST(SweepConfig, GivenAKeyValueOutOfRangeWhenLoadedThenTheKeyAndRangeAreNamed) {
  const SweepLoadResult r = loadSweep(
      writeTemp("range_override.yaml",
                "missions: {basin: " + kMission1 +
                    "}\n"
                    "duration_s: 600\n"
                    "axes: {cell: {huge: {behavior.overrides.mission.cell_size_m: -5}}}\n"));
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(anyContains(r.errors, "axes.cell.huge.behavior.overrides.mission.cell_size_m"))
      << allErrors(r.errors);
  EXPECT_TRUE(anyContains(r.errors, "mission.cell_size_m")) << allErrors(r.errors);
}

TEST(SweepConfig, GivenContradictoryValuesOfTwoAxesWhenLoadedThenTheRunIsNamed) {
  // alpha = 0 and beta = 0 are each valid, not together.
  const SweepLoadResult r = loadSweep(
      writeTemp("contradiction.yaml",
                "missions: {basin: " + kMission1 +
                    "}\n"
                    "duration_s: 600\n"
                    "axes:\n"
                    "  alpha: {a1: {}, a0: {behavior.overrides.planner.cost_alpha_per_m: 0}}\n"
                    "  beta: {b10: {}, b0: {behavior.overrides.planner.cost_beta_per_rad: 0}}\n"));
  ASSERT_EQ(r.errors.size(), 1u) << allErrors(r.errors);
  EXPECT_NE(r.errors[0].find("runs basin/a0/b0/...:"), std::string::npos) << r.errors[0];
  EXPECT_NE(r.errors[0].find("planner.cost_alpha_per_m"), std::string::npos) << r.errors[0];
}

TEST(SweepConfig, GivenKeysTheSweepSetsWhenOverriddenByAnAxisThenError) {
  const SweepLoadResult r = loadSweep(writeTemp(
      "reserved.yaml", "missions: {basin: " + kMission1 +
                           "}\n"
                           "duration_s: 600\n"
                           "axes: {d: {long: {duration_s: 7200, seed: 4, start.north_m: 5}}}\n"));
  EXPECT_EQ(r.errors.size(), 3u) << allErrors(r.errors);
  EXPECT_TRUE(anyContains(r.errors, "axes.d.long.duration_s: is set by the sweep"));
  EXPECT_TRUE(anyContains(r.errors, "axes.d.long.start.north_m: is set by the sweep"));
}

TEST(SweepConfig, GivenADuplicateTopLevelOrStartsKeyWhenLoadedThenError) {
  const std::string path = writeTemp("dup_top.yaml", "missions: {basin: " + kMission1 +
                                                         "}\n"
                                                         "duration_s: 600\n"
                                                         "starts:\n"
                                                         "  mode: random\n"
                                                         "  count: 2\n"
                                                         "  count: 3\n"
                                                         "duration_s: 700\n");
  const SweepLoadResult r = loadSweep(path, false);
  ASSERT_EQ(r.errors.size(), 2u) << allErrors(r.errors);
  EXPECT_EQ(r.errors[0], path + ":6:3: starts.count: duplicate key (first at line 5)");
  EXPECT_EQ(r.errors[1], path + ":7:1: duration_s: duplicate key (first at line 2)");
}

TEST(SweepConfig, GivenDuplicateNamesWhenLoadedThenError) {
  const SweepLoadResult r =
      loadSweep(writeTemp("duplicates.yaml", "missions: {basin: " + kMission1 +
                                                 "}\n"
                                                 "duration_s: 600\n"
                                                 "axes:\n"
                                                 "  b:\n"
                                                 "    one: {}\n"
                                                 "    one: {}\n"
                                                 "    'bad/name': {}\n"));
  EXPECT_TRUE(anyContains(r.errors, ":6:5: axes.b.one: duplicate key")) << allErrors(r.errors);
  EXPECT_TRUE(anyContains(r.errors, "axes.b.bad/name: value names use letters"));
}

TEST(SweepConfig, GivenNonScalarOverrideValuesThenPassedInFlowStyle) {
  const SweepLoadResult r = loadSweep(writeTemp(
      "flow.yaml", "missions: {basin: " + kMission1 +
                       "}\n"
                       "duration_s: 600\n"
                       "axes:\n"
                       "  zone:\n"
                       "    small: {behavior.overrides.mission.zone: {west_m: 300, south_m: 300, "
                       "east_m: 1500, north_m: 1200}}\n"));
  ASSERT_TRUE(r.ok()) << allErrors(r.errors);
  const SweepRun run = expandSweep(r.config).at(0);
  const mission::MissionLoadResult m =
      mission::loadMission(kMission1, missionOverrides(r.config, run));
  ASSERT_TRUE(m.ok()) << allErrors(m.errors);
  EXPECT_DOUBLE_EQ(m.config.behavior.mission.zone.east_m, 1500.0);
  EXPECT_DOUBLE_EQ(m.config.behavior.mission.zone.west_m, 300.0);
}

TEST(SweepConfig, GivenARunWhenItsMissionOverridesAreLoadedThenDurationCoverageTimesAndSeed) {
  const SweepLoadResult r = loadSweep(writeTemp("grid_overrides.yaml", gridSweep()));
  ASSERT_TRUE(r.ok()) << allErrors(r.errors);
  const SweepRun run = expandSweep(r.config).at(7);  // basin/x/q/start0/seed5
  const mission::MissionLoadResult m =
      mission::loadMission(kMission1, missionOverrides(r.config, run));
  ASSERT_TRUE(m.ok()) << allErrors(m.errors);
  EXPECT_DOUBLE_EQ(m.config.duration_s, 3600.0);
  EXPECT_EQ(m.config.seed, 5u);
  EXPECT_EQ(m.config.output.coverage_times_h, (std::vector<double>{0.5, 1.0}));
  EXPECT_EQ(m.config.behavior.planner.adjacency_radius_cells, 3);
}

const std::string kProcedural = kRoot + "/config/missions/procedural.yaml";

TEST(SweepConfig, GivenWorldSeedsThenOneWorldPerSeedWithItsOwnWorldSeed) {
  const SweepLoadResult r =
      loadSweep(writeTemp("generated.yaml",
                          "missions:\n"
                          "  basin: " +
                              kMission1 +
                              "\n"
                              "  gen: {mission: " +
                              kProcedural +
                              ", world_seeds: {first: 5, count: 3}}\n"
                              "duration_s: 600\n"
                              "starts: {mode: random, count: 2, min_contour_distance_m: "
                              "200, max_contour_distance_m: 1000}\n"
                              "axes: {behavior: {tf: {}, lm: "
                              "{behavior.overrides.adaptive.kind: lawnmower}}}\n"));
  ASSERT_TRUE(r.ok()) << allErrors(r.errors);
  ASSERT_EQ(r.config.worlds.size(), 4u);
  EXPECT_EQ(r.config.worlds[1].name, "gen.w5");
  EXPECT_EQ(r.config.worlds[3].name, "gen.w7");
  EXPECT_EQ(r.config.worlds[3].mission_file, kProcedural);
  EXPECT_TRUE(r.config.worlds[0].overrides.empty());
  EXPECT_EQ(r.config.worlds[2].overrides, (Overrides{{"world.seed", "6"}}));
  EXPECT_DOUBLE_EQ(r.config.starts.min_contour_distance_m, 200.0);
  EXPECT_DOUBLE_EQ(r.config.starts.max_contour_distance_m, 1000.0);
  EXPECT_TRUE(r.config.starts.constrainsContourDistance());
  const std::vector<SweepRun> runs = expandSweep(r.config);
  ASSERT_EQ(runs.size(), 4u * 2u * 2u);
  EXPECT_EQ(runs[4].run_id, "gen.w5/tf/start0/seed1");
  EXPECT_EQ(runs[15].run_id, "gen.w7/lm/start1/seed1");
  // The world's seed reaches the mission; the run's own overrides stay the axis's.
  EXPECT_EQ(runs[15].overrides, (Overrides{{"behavior.overrides.adaptive.kind", "lawnmower"}}));
  const mission::MissionLoadResult m =
      mission::loadMission(kProcedural, missionOverrides(r.config, runs[15]));
  ASSERT_TRUE(m.ok()) << allErrors(m.errors);
  EXPECT_EQ(m.config.world.seed, 7u);
  EXPECT_EQ(m.config.behavior.adaptive.kind, core::BehaviorKind::kLawnmower);
  // Without a distance the starts are unconstrained.
  EXPECT_FALSE(SweepStarts{}.constrainsContourDistance());
}

TEST(SweepConfig, GivenBadWorldSeedsOrDistancesThenFileLineAndKey) {
  const std::string path =
      writeTemp("generated_bad.yaml",
                "missions:\n"
                "  a: {mission: " +
                    kProcedural +
                    ", world_seeds: {first: 1, count: 0}}\n"
                    "  b: {mission: " +
                    kProcedural +
                    ", world_seed: {first: 1, count: 2}}\n"
                    "  c: {world_seeds: {first: 1, count: 2}}\n"
                    "duration_s: 600\n"
                    "starts: {mode: random, count: 1, min_contour_distance_m: 500, "
                    "max_contour_distance_m: 100}\n"
                    "axes: {x: {y: {world.seed: 3}}}\n");
  const SweepLoadResult r = loadSweep(path);
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(anyContains(r.errors, path + ":2:") &&
              anyContains(r.errors, "missions.a.world_seeds.count: must be in [1, 100000]"))
      << allErrors(r.errors);
  EXPECT_TRUE(anyContains(r.errors, path + ":3:") &&
              anyContains(r.errors, "missions.b.world_seed: unknown key"))
      << allErrors(r.errors);
  EXPECT_TRUE(anyContains(r.errors, "missions.c.mission: is required")) << allErrors(r.errors);
  EXPECT_TRUE(anyContains(r.errors, "starts.max_contour_distance_m: is below"))
      << allErrors(r.errors);
  EXPECT_TRUE(anyContains(r.errors, "axes.x.y.world.seed: is set by the sweep"))
      << allErrors(r.errors);
  // Distances are random-start keys; world_seeds needs a procedural world.
  const SweepLoadResult mission = loadSweep(writeTemp(
      "generated_mission.yaml", "missions: {basin: {mission: " + kMission1 +
                                    ", world_seeds: {first: 1, count: 2}}}\n"
                                    "duration_s: 600\n"
                                    "starts: {mode: mission, min_contour_distance_m: 5}\n"));
  EXPECT_TRUE(anyContains(mission.errors, "starts.min_contour_distance_m: only with mode: random"))
      << allErrors(mission.errors);
  const SweepLoadResult basin =
      loadSweep(writeTemp("generated_basin.yaml", "missions: {basin: {mission: " + kMission1 +
                                                      ", world_seeds: {first: 1, count: 2}}}\n"
                                                      "duration_s: 600\n"));
  EXPECT_TRUE(anyContains(basin.errors, "missions.basin.w1: ") &&
              anyContains(basin.errors, "world.seed: only with type: procedural"))
      << allErrors(basin.errors);
}

TEST(SweepConfig, GivenDurationAndStepThenCoverageTimesUpToTheDuration) {
  const std::vector<double> t = coverageTimes_h(36000.0, 0.1);
  ASSERT_EQ(t.size(), 100u) << "0.1 h steps to 10 h, the 10 h mark included despite rounding";
  EXPECT_DOUBLE_EQ(t.front(), 0.1);
  EXPECT_NEAR(t.back(), 10.0, 1e-12);
  EXPECT_EQ(coverageTimes_h(3000.0, 1.0).size(), 0u) << "shorter than one step";
  EXPECT_EQ(coverageTimes_h(5400.0, 1.0).size(), 1u);
  EXPECT_TRUE(coverageTimes_h(3600.0, 0.0).empty());
  EXPECT_TRUE(coverageTimes_h(3600.0, -1.0).empty());
}

TEST(SweepConfig, GivenADoubleWhenWrittenAsYamlThenItParsesBackExactly) {
  for (const double v : {0.1, 1.0 / 3.0, -1234.5678901234567, 1e-300, 800.0}) {
    EXPECT_EQ(std::strtod(yamlNumber(v).c_str(), nullptr), v) << yamlNumber(v);
  }
  EXPECT_EQ(yamlNumber(800.0), "800");
}

TEST(SweepConfig, GivenTheShippedSweepsThenTheyLoadWithTheirRunCounts) {
  const struct {
    const char* name;
    std::size_t runs;
  } sweeps[] = {{"main", 600},       {"lawnmower", 6},    {"navigation", 240},
                {"parameters", 300}, {"procedural", 300}, {"beyond_paper", 120},
                {"drift", 160}};
  for (const auto& s : sweeps) {
    const SweepLoadResult r = loadSweep(kRoot + "/config/sweeps/" + s.name + ".yaml");
    ASSERT_TRUE(r.ok()) << s.name << ": " << allErrors(r.errors);
    EXPECT_EQ(expandSweep(r.config).size(), s.runs) << s.name;
    EXPECT_EQ(r.config.name, s.name);
  }
}

}  // namespace
}  // namespace trench_finder::eval
