// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/results_report.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "support/scratch_dir.h"

namespace trench_finder::mission {
namespace {

const std::string kScratchRoot = test::scratchRoot("tf_results_");
[[maybe_unused]] ::testing::Environment* const kScratchCleanup =
    ::testing::AddGlobalTestEnvironment(new test::ScratchCleanup(kScratchRoot));
std::string scratchDir() { return test::scratchDirIn(kScratchRoot); }

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

// One synthetic run: coverage 0 until the first detection, then a ramp that reaches 0.8 at
// `t80_h` (never when inf) and levels off at `final_coverage`; samples every 0.5 h to 10 h.
struct Synth {
  std::string sweep = "main";
  int index = 0;
  std::string world = "basin";
  std::string behavior = "trench_finder";
  std::string navigation;  // "" -> no navigation axis
  double detect_h = 0.1;
  double t80_h = 3.0;
  double final_coverage = 0.9;
  double revisit = 1.1;
  int features_lost = 0;
};

std::string line(const Synth& s) {
  std::string cot = "[";
  double t50 = kInf, t80 = kInf, t90 = kInf;
  for (int k = 0; k <= 20; ++k) {
    const double t = 0.5 * k;
    double c = 0.0;
    if (t >= s.detect_h) {
      const double ramp = std::isfinite(s.t80_h) ? 0.8 * (t - s.detect_h) / (s.t80_h - s.detect_h)
                                                 : s.final_coverage * (t - s.detect_h) / 10.0;
      c = std::min(s.final_coverage, ramp);
    }
    if (c >= 0.5 - 1e-9 && !std::isfinite(t50)) t50 = t * 3600.0;
    if (c >= 0.8 - 1e-9 && !std::isfinite(t80)) t80 = t * 3600.0;
    if (c >= 0.9 - 1e-9 && !std::isfinite(t90)) t90 = t * 3600.0;
    cot += (k > 0 ? ", [" : "[") + num(t) + ", " + num(c) + "]";
  }
  cot += "]";
  std::string axes = "{\"behavior\": \"" + s.behavior + "\"";
  if (!s.navigation.empty()) axes += ", \"navigation\": \"" + s.navigation + "\"";
  axes += "}";
  const double final_c = std::min(s.final_coverage, 1.0);
  return "{\"run_index\": " + std::to_string(s.index) + ", \"run_id\": \"" + s.world + "/" +
         s.behavior + "/start" + std::to_string(s.index) + "/seed1\", \"sweep\": \"" + s.sweep +
         "\", \"world\": \"" + s.world +
         "\", \"mission_file\": \"config/missions/mission1.yaml\", \"axes\": " + axes +
         ", \"overrides\": {}, \"seed\": 1, \"start_index\": " + std::to_string(s.index) +
         ", \"start\": {\"north_m\": 800, \"east_m\": 700, \"compass_heading_deg\": 90}, "
         "\"start_distance_to_contour_m\": " +
         num(50.0 + 100.0 * s.index) +
         ", \"duration_s\": 36000, \"contour_coverage\": " + num(final_c) +
         ", \"feature_precision\": 0.9, \"time_on_target\": 0.3, \"path_length_m\": 36000, "
         "\"revisit_ratio\": " +
         num(s.revisit) + ", \"time_to_first_detection_s\": " + num(s.detect_h * 3600.0) +
         ", \"nav_error_final_m\": " + num(s.navigation == "mission3" ? 350.0 : 0.0) +
         ", \"nav_error_max_m\": " + num(s.navigation == "mission3" ? 400.0 : 0.0) +
         ", \"grounded\": false, \"sim_time_s\": 36000, \"wall_time_s\": 1, "
         "\"real_time_factor\": 36000, \"contour_cells\": 200, \"contour_cells_mapped\": " +
         std::to_string(static_cast<int>(200 * final_c)) +
         ", \"feature_cells\": 190, \"visited_cells\": 800, \"contour_length_m\": 2000, "
         "\"adaptive_behavior\": \"" +
         s.behavior + "\", \"features_lost\": " + std::to_string(s.features_lost) +
         ", \"turns\": 0, \"state_transitions\": 10, \"time_to_coverage_s\": {\"0.5\": " +
         num(t50) + ", \"0.8\": " + num(t80) + ", \"0.9\": " + num(t90) +
         "}, \"coverage_over_time\": " + cot + ", \"error\": null}";
}

void writeLines(const std::string& path, const std::vector<std::string>& lines) {
  std::ofstream f(path);
  for (const std::string& l : lines) f << l << "\n";
}

// main: basin, 4 runs each of trench_finder (all reach 80 % at 3 h), reactive (2 of 4 never
// do), SCLC (all at 5 h, revisit 3.0); navigation: trench_finder perfect vs mission3 (0.3).
void writeFixture(const std::string& dir) {
  std::vector<std::string> main_lines;
  int index = 0;
  for (int start = 0; start < 4; ++start) {
    Synth tf;
    tf.index = index++;
    main_lines.push_back(line(tf));
    Synth re;
    re.index = index++;
    re.behavior = "reactive";
    re.revisit = 1.3;
    re.features_lost = 6;
    if (start % 2 == 1) {
      re.t80_h = kInf;
      re.final_coverage = 0.4;
    } else {
      re.t80_h = 6.0;
    }
    main_lines.push_back(line(re));
    Synth sc;
    sc.index = index++;
    sc.behavior = "sclc";
    sc.t80_h = 5.0;
    sc.revisit = 3.0;
    sc.features_lost = 9;
    main_lines.push_back(line(sc));
  }
  writeLines(dir + "/main.jsonl", main_lines);
  std::vector<std::string> nav_lines;
  index = 0;
  for (int start = 0; start < 4; ++start) {
    for (const char* level : {"perfect", "mission3"}) {
      Synth s;
      s.sweep = "navigation";
      s.index = index++;
      s.navigation = level;
      if (std::string(level) == "mission3") {
        s.t80_h = kInf;
        s.final_coverage = 0.3;
      }
      nav_lines.push_back(line(s));
    }
  }
  writeLines(dir + "/navigation.jsonl", nav_lines);
}

struct Built {
  ResultsInput input;
  ResultsOutput output;
  std::string error;
  bool ok = false;
};

Built buildFrom(const std::string& dir) {
  Built b;
  std::vector<std::string> errors;
  EXPECT_TRUE(loadRuns(dir + "/runs", &b.input.files, &b.input.runs, &errors, &b.input.warnings))
      << (errors.empty() ? "" : errors.front());
  b.input.runs_dir = dir + "/runs";
  b.input.report_path = dir + "/docs/RESULTS.md";
  b.input.figures_dir = dir + "/docs/results";
  b.ok = writeResults(b.input, &b.output, &b.error);
  return b;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ResultsReport, GivenSyntheticSweepsWhenBuiltThenTablesHoldTheExpectedNumbers) {
  const std::string dir = scratchDir();
  std::filesystem::create_directories(dir + "/runs");
  writeFixture(dir + "/runs");
  const Built b = buildFrom(dir);
  ASSERT_TRUE(b.ok) << b.error;
  const std::string& md = b.output.markdown;
  EXPECT_EQ(test::readFile(b.input.report_path), md);

  // Outcome table: runs, errors, tracking success, cut short, search success, groundings, lost.
  EXPECT_TRUE(contains(md, "| trench_finder | 4 | 0 | 100% (4/4) | 0 | 100% (4/4) | 0 | - |"))
      << md;
  EXPECT_TRUE(contains(md,
                       "| reactive (Fig. 5) | 4 | 0 | 50% (2/4) | 0 | 100% (4/4) | 0 | "
                       "6 [6, 6] |"));
  EXPECT_TRUE(contains(md, "| SCLC (Fig. 8) | 4 | 0 | 100% (4/4) |"));
  // Time to coverage: trench_finder 80 % at 3 h for every run; reactive's median is "never"
  // (half never reach it).
  EXPECT_TRUE(contains(md, "3.0 [3.0, 3.0] h; 4/4 reached"));
  EXPECT_TRUE(contains(md, "never [6.0, never] h; 2/4 reached")) << md;
  // Coverage at 2 h of trench_finder: 0.8 (2 - 0.1) / (3 - 0.1) = 0.52.
  EXPECT_TRUE(contains(md, "| trench_finder | 0.") && contains(md, "0.52 [0.52, 0.52]"));
  // Efficiency: revisit ratios.
  EXPECT_TRUE(contains(md, "| 3.00 [3.00, 3.00] |"));

  // Claims, with the paper's words and verdicts.
  EXPECT_TRUE(contains(md, "Approximately half of the simulated missions"));
  EXPECT_TRUE(contains(md, "(Sec. V, reactive system"));
  EXPECT_TRUE(contains(md,
                       "| Reactive loses the feature about half the time [basin] | "
                       "reactive tracking failure rate; features lost per run | failure 50% "
                       "(2/4); features lost 6 [6, 6] | agrees (few runs: 4) |"))
      << md;
  EXPECT_TRUE(contains(md, "| SCLC keeps the feature but revisits [basin] |"));
  EXPECT_TRUE(contains(md,
                       "revisit ratio SCLC 3.00 [3.00, 3.00] vs trench_finder 1.10 [1.10, "
                       "1.10] | agrees (few runs: 4) |"));
  EXPECT_TRUE(contains(md, "trench_finder maps the feature, better than the baselines [basin]"));
  EXPECT_TRUE(contains(md,
                       "time to 80 % 3.0 [3.0, 3.0] h; 4/4 reached (SCLC 5.0 [5.0, 5.0] h; "
                       "4/4 reached) | agrees (few runs: 4) |"))
      << md;
  // Mission 3: 0.3 vs 0.9 -> does not agree, said plainly.
  EXPECT_TRUE(contains(md, "does not agree: coverage drops to 33% of perfect")) << md;

  // Missing sweeps are named; the commands are there.
  EXPECT_TRUE(contains(md,
                       "**Missing sweeps** (no records found; their sections say so): "
                       "lawnmower, parameters."));
  EXPECT_TRUE(contains(md, "**The parameters sweep is missing**"));
  EXPECT_TRUE(contains(md, "build/default/trench_finder_batch --sweep config/sweeps/main.yaml"));
  EXPECT_TRUE(contains(md,
                       "build/default/trench_finder_mission_runner --mission "
                       "config/missions/mission1.yaml --seed 1 --set duration_s=36000"));

  // Navigation table rows.
  EXPECT_TRUE(contains(md, "| perfect | 4 | 100% (4/4) |"));
  EXPECT_TRUE(contains(md, "| mission3 | 4 | 0% (0/4) |"));
  EXPECT_TRUE(contains(md, "| 350 [350, 350] | 400 [400, 400] | 0 |"));

  // Figures: written, non-empty, linked relative to the report.
  ASSERT_FALSE(b.output.figures.empty());
  for (const std::string& f : b.output.figures) {
    EXPECT_GT(std::filesystem::file_size(f), 1000u) << f;
  }
  EXPECT_TRUE(contains(md, "](results/coverage_basin.png)"));
  EXPECT_TRUE(contains(md, "](results/navigation_levels_basin.png)"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/docs/results/coverage_basin.png"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/docs/results/tracking_basin.png"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/docs/results/search_basin.png"));
}

TEST(ResultsReport, GivenNoRunsWhenBuiltThenEverySweepIsReportedMissing) {
  const std::string dir = scratchDir();
  std::filesystem::create_directories(dir + "/runs");
  const Built b = buildFrom(dir);
  ASSERT_TRUE(b.ok) << b.error;
  const std::string& md = b.output.markdown;
  EXPECT_TRUE(contains(md, "lawnmower, navigation, parameters") &&
              contains(md, "**Missing sweeps**") && contains(md, "main,"))
      << md;
  EXPECT_TRUE(contains(md, "not tested (main sweep missing)"));
  EXPECT_TRUE(contains(md, "not tested (navigation sweep missing)"));
  EXPECT_TRUE(b.output.figures.empty());
}

TEST(ResultsReport, GivenGeneratedWorldsWhenBuiltThenTheyArePooledInOneSection) {
  const std::string dir = scratchDir();
  std::filesystem::create_directories(dir + "/runs");
  std::vector<std::string> lines;
  int index = 0;
  for (int seed = 1; seed <= 3; ++seed) {
    for (const char* behavior : {"trench_finder", "lawnmower"}) {
      Synth s;
      s.sweep = "procedural";
      s.index = index++;
      s.world = "gen.w" + std::to_string(seed);
      s.behavior = behavior;
      lines.push_back(line(s));
    }
  }
  writeLines(dir + "/runs/procedural.jsonl", lines);
  const Built b = buildFrom(dir);
  ASSERT_TRUE(b.ok) << b.error;
  const std::string& md = b.output.markdown;
  EXPECT_TRUE(contains(md, "### procedural: gen (3 generated worlds)")) << md;
  EXPECT_TRUE(contains(md, "| procedural | 6 | 0 | gen (3 generated worlds) |")) << md;
  EXPECT_FALSE(contains(md, "### procedural: gen.w")) << md;
  // The reproduction command names the generated world's seed.
  EXPECT_TRUE(contains(md, "(`gen.w1/trench_finder/start0/seed1`): `") &&
              contains(md, "--set duration_s=36000 --set world.seed=1 --set start.north_m="))
      << md;
  EXPECT_TRUE(contains(md, "| trench_finder | 3 |")) << md;
  EXPECT_TRUE(contains(md, "| lawnmower | 3 |")) << md;
}

TEST(ResultsReport, GivenParameterSweepWhenBuiltThenOneTablePerAxis) {
  const std::string dir = scratchDir();
  std::filesystem::create_directories(dir + "/runs");
  std::vector<std::string> lines;
  int index = 0;
  for (const char* cell : {"10", "20"}) {
    for (int start = 0; start < 3; ++start) {
      Synth s;
      s.sweep = "parameters";
      s.index = index++;
      s.behavior = "trench_finder";
      s.t80_h = std::string(cell) == "10" ? 3.0 : 4.0;
      std::string l = line(s);
      // Replace the behavior axis by a parameter axis.
      const std::string from = "\"axes\": {\"behavior\": \"trench_finder\"}";
      l.replace(l.find(from), from.size(),
                std::string("\"axes\": {\"cell_size\": \"") + cell + "\", \"planner\": \"cost\"}");
      lines.push_back(l);
    }
  }
  writeLines(dir + "/runs/parameters.jsonl", lines);
  const Built b = buildFrom(dir);
  ASSERT_TRUE(b.ok) << b.error;
  const std::string& md = b.output.markdown;
  EXPECT_TRUE(contains(md, "#### Axis `cell_size` (2 values; the other axes pooled)")) << md;
  EXPECT_TRUE(contains(md, "#### Axis `planner` (1 values; the other axes pooled)"));
  EXPECT_TRUE(contains(md, "| 10 | 3 | 100% (3/3) |"));
  EXPECT_TRUE(contains(md, "are contained in [8].\" (Sec. VI)"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/docs/results/sweep_parameters_basin_cell_size.png"));
}

TEST(ListRunFiles, GivenMergedAndShardFilesWhenListedThenShardsOfAMergedSweepHidden) {
  const std::string dir = scratchDir();
  for (const char* n : {"main.jsonl", "main.shard-1-of-2.jsonl", "nav.shard-1-of-2.jsonl",
                        "nav.shard-2-of-2.jsonl", "main.csv", "notes.txt"}) {
    std::ofstream(dir + "/" + n) << "";
  }
  std::vector<std::string> files;
  std::string error;
  ASSERT_TRUE(listRunFiles(dir, &files, &error)) << error;
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0], dir + "/main.jsonl");
  EXPECT_EQ(files[1], dir + "/nav.shard-1-of-2.jsonl");
  EXPECT_EQ(files[2], dir + "/nav.shard-2-of-2.jsonl");
  EXPECT_FALSE(listRunFiles(dir + "/missing", &files, &error));
  EXPECT_NE(error.find("is not a folder"), std::string::npos);
}

TEST(LoadRuns, GivenDuplicateRunIndicesAndABadLineWhenLoadedThenWarnedAndErrorNamesTheLine) {
  const std::string dir = scratchDir();
  Synth s;
  writeLines(dir + "/a.jsonl", {line(s)});
  writeLines(dir + "/b.jsonl", {line(s), "{\"run_index\": "});
  std::vector<std::string> files, errors, warnings;
  std::vector<RunRecord> runs;
  EXPECT_FALSE(loadRuns(dir, &files, &runs, &errors, &warnings));
  EXPECT_EQ(runs.size(), 1u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("b.jsonl:1: duplicate run_index 0"), std::string::npos) << warnings[0];
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("b.jsonl:2:"), std::string::npos) << errors[0];
}

}  // namespace
}  // namespace trench_finder::mission
