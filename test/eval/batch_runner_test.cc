// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/eval/batch_runner.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "trench_finder/core/frames.h"
#include "trench_finder/eval/sweep_config.h"
#include "trench_finder/eval/sweep_fingerprint.h"
#include "trench_finder/mission/mission_config.h"
#include "trench_finder/mission/output_writers.h"
#include "trench_finder/mission/provenance.h"
#include "trench_finder/sim/charles_basin.h"
#include "trench_finder/sim/contour.h"

namespace trench_finder::eval {
namespace {

const std::string kRoot = TRENCH_FINDER_SOURCE_DIR;
const std::string kMission1 = kRoot + "/config/missions/mission1.yaml";

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// The text without the values of the two wall-clock fields.
std::string withoutWallTime(const std::string& text) {
  static const std::regex json(R"(("wall_time_s"|"real_time_factor"): [^,]*)");
  return std::regex_replace(text, json, "$1: -");
}

SweepConfig loadOrDie(const std::string& path) {
  const SweepLoadResult r = loadSweep(path);
  std::string all;
  for (const auto& e : r.errors) all += e + "\n";
  EXPECT_TRUE(r.ok()) << all;
  return r.config;
}

core::Box2 mission1Zone() {
  const mission::MissionLoadResult m = mission::loadMission(kMission1);
  EXPECT_TRUE(m.ok());
  return m.config.behavior.mission.zone;
}

SweepStarts randomStarts(int count, std::uint64_t seed, double min_depth_m) {
  SweepStarts s;
  s.mode = SweepStarts::Mode::kRandom;
  s.count = count;
  s.seed = seed;
  s.min_depth_m = min_depth_m;
  return s;
}

TEST(BatchRunner, GivenTheBasinWhenRandomStartsAreDrawnThenInTheZoneInWaterDeepEnough) {
  const sim::Bathymetry basin = sim::makeCharlesBasin();
  const core::Box2 zone = mission1Zone();
  std::vector<StartPose> starts;
  std::string error;
  ASSERT_TRUE(drawRandomStarts(zone, basin, randomStarts(200, 7, 3.0), 0, &starts, &error))
      << error;
  ASSERT_EQ(starts.size(), 200u);
  double min_heading = 360.0;
  double max_heading = 0.0;
  for (const StartPose& s : starts) {
    const core::Point2 p = core::fromNorthEast(s.north_m, s.east_m);
    EXPECT_TRUE(zone.contains(p)) << s.north_m << "N " << s.east_m << "E";
    const double depth = basin.depth(p);
    ASSERT_TRUE(std::isfinite(depth));
    EXPECT_GE(depth, 3.0);
    EXPECT_GE(s.compass_heading_deg, 0.0);
    EXPECT_LT(s.compass_heading_deg, 360.0);
    min_heading = std::min(min_heading, s.compass_heading_deg);
    max_heading = std::max(max_heading, s.compass_heading_deg);
  }
  EXPECT_LT(min_heading, 20.0) << "headings spread over the compass";
  EXPECT_GT(max_heading, 340.0);
}

TEST(BatchRunner, GivenTheSameSeedWhenDrawnTwiceThenTheSameStartsAndFewerStartsAreAPrefix) {
  const sim::Bathymetry basin = sim::makeCharlesBasin();
  const core::Box2 zone = mission1Zone();
  std::vector<StartPose> a;
  std::vector<StartPose> b;
  std::vector<StartPose> few;
  std::vector<StartPose> other_seed;
  std::vector<StartPose> other_world;
  std::string error;
  ASSERT_TRUE(drawRandomStarts(zone, basin, randomStarts(30, 7, 3.0), 0, &a, &error));
  ASSERT_TRUE(drawRandomStarts(zone, basin, randomStarts(30, 7, 3.0), 0, &b, &error));
  ASSERT_TRUE(drawRandomStarts(zone, basin, randomStarts(10, 7, 3.0), 0, &few, &error));
  ASSERT_TRUE(drawRandomStarts(zone, basin, randomStarts(30, 8, 3.0), 0, &other_seed, &error));
  ASSERT_TRUE(drawRandomStarts(zone, basin, randomStarts(30, 7, 3.0), 1, &other_world, &error));
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].north_m, b[i].north_m);
    EXPECT_EQ(a[i].east_m, b[i].east_m);
    EXPECT_EQ(a[i].compass_heading_deg, b[i].compass_heading_deg);
    if (i < few.size()) {
      EXPECT_EQ(a[i].north_m, few[i].north_m);
    }
  }
  EXPECT_NE(a[0].north_m, other_seed[0].north_m);
  EXPECT_NE(a[0].north_m, other_world[0].north_m) << "each world has its own stream";
}

TEST(BatchRunner, GivenNoWaterDeepEnoughWhenDrawingThenAnErrorAfterBoundedTries) {
  const sim::Bathymetry basin = sim::makeCharlesBasin();
  std::vector<StartPose> starts;
  std::string error;
  EXPECT_FALSE(
      drawRandomStarts(mission1Zone(), basin, randomStarts(3, 7, 1000.0), 0, &starts, &error));
  EXPECT_NE(error.find("1000 m deep"), std::string::npos) << error;
  EXPECT_TRUE(starts.empty());
  // All land (no data).
  const sim::Bathymetry land(4, 4, 100.0, 0.0, 0.0, std::vector<float>(16, NAN));
  EXPECT_FALSE(drawRandomStarts({0.0, 0.0, 400.0, 400.0}, land, randomStarts(1, 1, 0.0), 0, &starts,
                                &error));
  EXPECT_FALSE(
      drawRandomStarts({0.0, 0.0, 0.0, 400.0}, basin, randomStarts(1, 1, 0.0), 0, &starts, &error));
  EXPECT_NE(error.find("empty"), std::string::npos) << error;
}

TEST(BatchRunner, GivenPolylinesThenTheDistanceIsToTheNearestSegment) {
  const std::vector<sim::Polyline> lines{{{0.0, 0.0}, {100.0, 0.0}}, {{0.0, 50.0}}};
  EXPECT_DOUBLE_EQ(distanceToLines({50.0, -10.0}, lines), 10.0) << "to the segment's inside";
  EXPECT_DOUBLE_EQ(distanceToLines({103.0, 4.0}, lines), 5.0) << "to its end point";
  EXPECT_DOUBLE_EQ(distanceToLines({0.0, 45.0}, lines), 5.0) << "a one-point polyline";
  EXPECT_TRUE(std::isnan(distanceToLines({0.0, 0.0}, {})));
}

// The tiny sweep: the bundled basin, one random start, two behaviors, 10 min.
std::string tinySweep(const std::string& name, const std::string& extra_starts = "") {
  return "name: " + name +
         "\n"
         "missions: {basin: " +
         kMission1 +
         "}\n"
         "duration_s: 600\n"
         "coverage_step_h: 0.05\n"
         "starts: {mode: random, count: 1, seed: 3, min_depth_m: 3.0" +
         extra_starts +
         "}\n"
         "seeds: [1]\n"
         "axes:\n"
         "  behavior:\n"
         "    trench_finder: {}\n"
         "    reactive: {behavior.overrides.adaptive.kind: reactive}\n";
}

TEST(BatchRunner, GivenATinySweepWhenRunOnOneAndTwoThreadsThenIdenticalFilesButWallTime) {
  const SweepConfig sweep = loadOrDie(writeTemp("tiny.yaml", tinySweep("tiny")));
  BatchOptions one;
  one.jobs = 1;
  one.out_dir = ::testing::TempDir() + "batch_j1";
  BatchOptions two = one;
  two.jobs = 2;
  two.out_dir = ::testing::TempDir() + "batch_j2";
  int calls = 0;
  two.progress = [&calls](int done, int total, int, double fraction) {
    ++calls;
    EXPECT_LE(done, total);
    EXPECT_GE(fraction, 0.0);
    EXPECT_LE(fraction, 1.0);
  };
  const BatchResult r1 = runBatch(sweep, one);
  const BatchResult r2 = runBatch(sweep, two);
  ASSERT_TRUE(r1.ok()) << r1.error;
  ASSERT_TRUE(r2.ok()) << r2.error;
  EXPECT_EQ(r1.runs, 2);
  EXPECT_EQ(r1.failed, 0);
  EXPECT_EQ(r2.jobs, 2);
  EXPECT_GE(calls, 1) << "the final progress report";
  EXPECT_EQ(r1.jsonl_path, one.out_dir + "/tiny.jsonl");
  const std::string j1 = readFile(r1.jsonl_path);
  const std::string j2 = readFile(r2.jsonl_path);
  ASSERT_EQ(lines(j1).size(), 2u);
  EXPECT_EQ(withoutWallTime(j1), withoutWallTime(j2));
  EXPECT_NE(withoutWallTime(j1), j1) << "the wall-time fields are there";
  const std::vector<std::string> csv1 = lines(readFile(r1.csv_path));
  const std::vector<std::string> csv2 = lines(readFile(r2.csv_path));
  ASSERT_EQ(csv1.size(), 3u) << "header + 2 rows";
  ASSERT_EQ(csv2.size(), 3u);
  EXPECT_EQ(csv1[0], csv2[0]);
  // The CSV rows match too apart from wall_time_s and real_time_factor (columns 23, 24).
  const std::vector<std::string> header = [&] {
    std::vector<std::string> cols;
    std::istringstream in(csv1[0]);
    for (std::string c; std::getline(in, c, ',');) cols.push_back(c);
    return cols;
  }();
  auto fields = [](const std::string& row) {
    std::vector<std::string> cols;
    std::istringstream in(row);
    for (std::string c; std::getline(in, c, ',');) cols.push_back(c);
    if (!row.empty() && row.back() == ',') cols.push_back("");
    return cols;
  };
  for (std::size_t i = 1; i < 3; ++i) {
    std::vector<std::string> a = fields(csv1[i]);
    std::vector<std::string> b = fields(csv2[i]);
    ASSERT_EQ(a.size(), header.size()) << csv1[i];
    ASSERT_EQ(b.size(), header.size());
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (header[c] == "wall_time_s" || header[c] == "real_time_factor") continue;
      EXPECT_EQ(a[c], b[c]) << header[c];
    }
  }
}

TEST(BatchRunner, GivenStopRaisedWhenRunningThenNoNewRunStartsAndEveryDoneRunIsWritten) {
  std::string sweep_text = tinySweep("stopped");
  sweep_text.replace(sweep_text.find("count: 1"), 8, "count: 4");  // 8 runs
  const SweepConfig sweep = loadOrDie(writeTemp("stopped.yaml", sweep_text));
  std::atomic<bool> stop{false};
  BatchOptions options;
  options.jobs = 1;
  options.out_dir = ::testing::TempDir() + "batch_stopped";
  options.progress_interval_s = 0.01;
  options.progress = [&stop](int done, int, int, double) {
    if (done >= 2) stop.store(true);
  };
  options.stop = &stop;
  const BatchResult r = runBatch(sweep, options);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.runs, 8);
  EXPECT_TRUE(r.interrupted);
  EXPECT_GE(r.done, 2);
  EXPECT_LT(r.done, 8);
  EXPECT_EQ(lines(readFile(r.jsonl_path)).size(), static_cast<std::size_t>(r.done));
  EXPECT_EQ(lines(readFile(r.csv_path)).size(), static_cast<std::size_t>(r.done) + 1);
  EXPECT_NE(batchSummary(sweep, options, r).find("INTERRUPTED"), std::string::npos);

  // Raised before the start: nothing runs, the files hold the CSV header only.
  BatchOptions before = options;
  before.progress = {};
  before.out_dir = ::testing::TempDir() + "batch_stopped_before";
  const BatchResult none = runBatch(sweep, before);
  ASSERT_TRUE(none.ok()) << none.error;
  EXPECT_EQ(none.done, 0);
  EXPECT_TRUE(none.interrupted);
  EXPECT_TRUE(readFile(none.jsonl_path).empty());
  EXPECT_EQ(lines(readFile(none.csv_path)).size(), 1u);
}

TEST(BatchRunner, GivenAStoppedBatchWhenResumedThenTheFilesEndAsAnUninterruptedBatchWritesThem) {
  std::string sweep_text = tinySweep("resumed");
  sweep_text.replace(sweep_text.find("count: 1"), 8, "count: 3");  // 6 runs
  const SweepConfig sweep = loadOrDie(writeTemp("resumed.yaml", sweep_text));
  BatchOptions whole;
  whole.jobs = 2;
  whole.out_dir = ::testing::TempDir() + "batch_whole";
  const BatchResult reference = runBatch(sweep, whole);
  ASSERT_TRUE(reference.ok()) << reference.error;
  ASSERT_EQ(reference.done, 6);

  std::atomic<bool> stop{false};
  BatchOptions part = whole;
  part.out_dir = ::testing::TempDir() + "batch_part";
  part.jobs = 1;
  part.progress_interval_s = 0.01;
  part.progress = [&stop](int done, int, int, double) {
    if (done >= 2) stop.store(true);
  };
  part.stop = &stop;
  const BatchResult first = runBatch(sweep, part);
  ASSERT_TRUE(first.ok()) << first.error;
  ASSERT_TRUE(first.interrupted);
  ASSERT_LT(first.done, 6);
  // A second Ctrl-C killed it while it wrote its next line.
  { std::ofstream(first.jsonl_path, std::ios::app) << "{\"run_index\": 4, \"run_i"; }

  BatchOptions again = whole;
  again.out_dir = part.out_dir;
  again.resume = true;
  const BatchResult rest = runBatch(sweep, again);
  ASSERT_TRUE(rest.ok()) << rest.error;
  EXPECT_EQ(rest.resumed, first.done);
  EXPECT_EQ(rest.done, 6);
  EXPECT_FALSE(rest.interrupted);
  EXPECT_EQ(withoutWallTime(readFile(rest.jsonl_path)),
            withoutWallTime(readFile(reference.jsonl_path)));
  EXPECT_EQ(lines(readFile(rest.csv_path)).size(), 7u);
  EXPECT_EQ(lines(readFile(rest.csv_path))[0], lines(readFile(reference.csv_path))[0]);
  EXPECT_NE(batchSummary(sweep, again, rest).find("kept from the files"), std::string::npos);

  // A record that is not the run its run_index says (here: its run id changed) is dropped
  // and its run run again.
  std::string jsonl = readFile(rest.jsonl_path);
  jsonl.replace(jsonl.find("start0"), 6, "start9");
  { std::ofstream(rest.jsonl_path) << jsonl; }
  std::string notice;
  again.notice = [&notice](const std::string& m) { notice += m; };
  const BatchResult redone = runBatch(sweep, again);
  ASSERT_TRUE(redone.ok()) << redone.error;
  EXPECT_EQ(redone.resumed, 5);
  EXPECT_NE(notice.find("dropped line 1: run_index 0 is run 'basin/trench_finder/start0/seed1' "
                        "in this sweep, not 'basin/trench_finder/start9/seed1'"),
            std::string::npos)
      << notice;
  EXPECT_EQ(withoutWallTime(readFile(redone.jsonl_path)),
            withoutWallTime(readFile(reference.jsonl_path)));
}

TEST(BatchRunner, GivenARunWhenWrittenThenTheContractKeysInOrder) {
  const SweepConfig sweep = loadOrDie(writeTemp("keys.yaml", tinySweep("keys")));
  BatchOptions options;
  options.jobs = 2;
  options.out_dir = ::testing::TempDir() + "batch_keys";
  const BatchResult r = runBatch(sweep, options);
  ASSERT_TRUE(r.ok()) << r.error;
  const std::vector<std::string> l = lines(readFile(r.jsonl_path));
  ASSERT_EQ(l.size(), 2u);
  const std::string& line = l[1];
  EXPECT_EQ(line.rfind("{\"run_index\": 1, \"run_id\": \"basin/reactive/start0/seed1\", "
                       "\"sweep\": \"keys\", \"world\": \"basin\", \"mission_file\": \"" +
                           kMission1 +
                           "\", \"axes\": {\"behavior\": \"reactive\"}, \"overrides\": "
                           "{\"behavior.overrides.adaptive.kind\": \"reactive\"}, \"seed\": 1, "
                           "\"start_index\": 0, \"start\": {\"north_m\": ",
                       0),
            0u)
      << line;
  std::size_t at = 0;
  for (const char* key : {"\"start_distance_to_contour_m\": ",
                          "\"duration_s\": 600, ",
                          "\"contour_coverage\": ",
                          "\"feature_precision\": ",
                          "\"time_on_target\": ",
                          "\"path_length_m\": ",
                          "\"revisit_ratio\": ",
                          "\"time_to_first_detection_s\": ",
                          "\"nav_error_final_m\": ",
                          "\"nav_error_max_m\": ",
                          "\"grounded\": ",
                          "\"sim_time_s\": 600, ",
                          "\"wall_time_s\": ",
                          "\"real_time_factor\": ",
                          "\"contour_cells\": ",
                          "\"contour_cells_mapped\": ",
                          "\"feature_cells\": ",
                          "\"visited_cells\": ",
                          "\"contour_length_m\": ",
                          "\"time_to_90pct_s\": ",
                          "\"tracking_rate_cells_per_h\": ",
                          "\"adaptive_behavior\": \"reactive_baseline\", ",
                          "\"features_lost\": ",
                          "\"turns\": ",
                          "\"state_transitions\": ",
                          "\"time_to_coverage_s\": {\"0.5\": ",
                          "\"0.8\": ",
                          "\"0.9\": ",
                          "\"coverage_over_time\": [[0.05, ",
                          "[0.1, ",
                          "[0.15, ",
                          "\"error\": null}"}) {
    const std::size_t p = line.find(key, at);
    ASSERT_NE(p, std::string::npos) << "missing or out of order: " << key << "\n" << line;
    at = p;
  }
  // coverage_over_time: 0.05 h steps to 10 min, then the end (1/6 h) once.
  EXPECT_EQ(line.find("[0.2, "), std::string::npos) << "past the duration";
  const std::size_t end = line.find("[0.166667, ");
  ASSERT_NE(end, std::string::npos) << "the end is added";
  EXPECT_EQ(line.find("[0.166667, ", end + 1), std::string::npos);
  EXPECT_NE(line.find("]], \"error\": null}", end), std::string::npos) << "the end is last";
  EXPECT_EQ(line.back(), '}');
}

TEST(BatchRunner, GivenStartsThatCannotBeDrawnThenEveryRunCarriesTheErrorAndNoMetrics) {
  SweepConfig sweep = loadOrDie(writeTemp("dry.yaml", tinySweep("dry")));
  sweep.starts.min_depth_m = 1000.0;  // no such water in the basin
  BatchOptions options;
  options.jobs = 2;
  options.out_dir = ::testing::TempDir() + "batch_dry";
  const BatchResult r = runBatch(sweep, options);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.runs, 2);
  EXPECT_EQ(r.failed, 2);
  const std::vector<std::string> l = lines(readFile(r.jsonl_path));
  ASSERT_EQ(l.size(), 2u);
  for (const std::string& line : l) {
    EXPECT_NE(line.find("\"error\": \"world basin: no random start 0"), std::string::npos) << line;
    EXPECT_EQ(line.find("contour_coverage"), std::string::npos) << "metrics absent";
    EXPECT_EQ(line.find("\"start\""), std::string::npos) << "no start drawn";
  }
  const std::vector<std::string> csv = lines(readFile(r.csv_path));
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_NE(csv[1].find("no random start 0"), std::string::npos) << csv[1];
  EXPECT_NE(batchSummary(sweep, options, r).find("2 failed"), std::string::npos);
}

TEST(BatchRunner, GivenContourDistancesThenEveryStartLiesThatFarFromTheTarget) {
  const sim::Bathymetry basin = sim::makeCharlesBasin();
  const std::vector<sim::Polyline> target = sim::contourLines(basin, 7.0);
  SweepStarts near = randomStarts(100, 7, 3.0);
  near.min_contour_distance_m = 200.0;
  near.max_contour_distance_m = 400.0;
  std::vector<StartPose> starts;
  std::string error;
  ASSERT_TRUE(drawRandomStarts(mission1Zone(), basin, near, 0, &starts, &error, target)) << error;
  ASSERT_EQ(starts.size(), 100u);
  for (const StartPose& p : starts) {
    const double d = distanceToLines(core::fromNorthEast(p.north_m, p.east_m), target);
    EXPECT_GE(d, 200.0);
    EXPECT_LE(d, 400.0);
  }
  // Deterministic, and the kept starts are the unconstrained draws that satisfy the distance.
  std::vector<StartPose> again;
  ASSERT_TRUE(drawRandomStarts(mission1Zone(), basin, near, 0, &again, &error, target));
  EXPECT_EQ(again.front().north_m, starts.front().north_m);
  std::vector<StartPose> free_starts;
  ASSERT_TRUE(
      drawRandomStarts(mission1Zone(), basin, randomStarts(400, 7, 3.0), 0, &free_starts, &error));
  std::vector<StartPose> filtered;
  for (const StartPose& p : free_starts) {
    const double d = distanceToLines(core::fromNorthEast(p.north_m, p.east_m), target);
    if (d >= 200.0 && d <= 400.0) filtered.push_back(p);
  }
  ASSERT_GE(filtered.size(), 10u);
  for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(filtered[i].east_m, starts[i].east_m) << i;
  // Too far for the zone: an error that says why; no contour: an error too.
  SweepStarts far = near;
  far.min_contour_distance_m = 5000.0;
  far.max_contour_distance_m = 6000.0;
  EXPECT_FALSE(drawRandomStarts(mission1Zone(), basin, far, 0, &starts, &error, target));
  EXPECT_NE(error.find("5000-6000 m from the target contour after 10000 tries"), std::string::npos)
      << error;
  EXPECT_FALSE(drawRandomStarts(mission1Zone(), basin, near, 0, &starts, &error, {}));
  EXPECT_NE(error.find("no target contour"), std::string::npos) << error;
}

TEST(BatchRunner, GivenGeneratedWorldsThenEachRunsOnItsOwnWorldFromItsDistance) {
  const std::string path = writeTemp(
      "generated_run.yaml",
      "name: generated_run\n"
      "missions: {gen: {mission: " +
          kRoot +
          "/config/missions/procedural.yaml, world_seeds: {first: 3, count: 2}}}\n"
          "duration_s: 600\n"
          "coverage_step_h: 0.05\n"
          "starts: {mode: random, count: 1, seed: 7, min_depth_m: 1.5, min_contour_distance_m: "
          "200, max_contour_distance_m: 1000}\n");
  const SweepConfig sweep = loadOrDie(path);
  BatchOptions options;
  options.jobs = 2;
  options.out_dir = ::testing::TempDir() + "batch_generated";
  const BatchResult r = runBatch(sweep, options);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.failed, 0);
  const std::vector<std::string> l = lines(readFile(r.jsonl_path));
  ASSERT_EQ(l.size(), 2u);
  EXPECT_NE(l[0].find("\"world\": \"gen.w3\""), std::string::npos) << l[0];
  EXPECT_NE(l[1].find("\"world\": \"gen.w4\""), std::string::npos) << l[1];
  auto field = [](const std::string& s, const std::string& key) {
    const std::size_t p = s.find("\"" + key + "\": ");
    return std::strtod(s.c_str() + p + key.size() + 4, nullptr);
  };
  for (const std::string& line : l) {
    const double d = field(line, "start_distance_to_contour_m");
    EXPECT_GE(d, 200.0) << line;
    EXPECT_LE(d, 1000.0) << line;
  }
  // Two seeds, two worlds: their contours differ.
  EXPECT_NE(field(l[0], "contour_length_m"), field(l[1], "contour_length_m"));
}

TEST(BatchRunner, GivenAShardThenItsOwnFilesWithItsRunsOnly) {
  const SweepConfig sweep = loadOrDie(writeTemp("sharded.yaml", tinySweep("sharded")));
  BatchOptions options;
  options.jobs = 1;
  options.shard_k = 2;
  options.shard_n = 2;
  options.out_dir = ::testing::TempDir() + "batch_shard";
  const BatchResult r = runBatch(sweep, options);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.jsonl_path, options.out_dir + "/sharded.shard-2-of-2.jsonl");
  EXPECT_EQ(r.csv_path, options.out_dir + "/sharded.shard-2-of-2.csv");
  const std::vector<std::string> l = lines(readFile(r.jsonl_path));
  ASSERT_EQ(l.size(), 1u);
  EXPECT_EQ(l[0].rfind("{\"run_index\": 1, ", 0), 0u) << l[0];
  options.shard_k = 3;
  EXPECT_FALSE(runBatch(sweep, options).ok()) << "k > N";
}

TEST(BatchRunner, GivenRandomStartsThenTheMissionStartsThereWithTheSearchOriginThereToo) {
  // The JSON line carries the drawn start; the search origin moves with it.
  const SweepConfig sweep = loadOrDie(writeTemp("origin.yaml", tinySweep("origin")));
  const sim::Bathymetry basin = sim::makeCharlesBasin();
  std::vector<StartPose> starts;
  std::string error;
  ASSERT_TRUE(drawRandomStarts(mission1Zone(), basin, sweep.starts, 0, &starts, &error));
  BatchOptions options;
  options.jobs = 1;
  options.out_dir = ::testing::TempDir() + "batch_origin";
  const BatchResult r = runBatch(sweep, options);
  ASSERT_TRUE(r.ok());
  const std::string line = lines(readFile(r.jsonl_path)).at(0);
  // Exactly: the record's start reads back as the drawn doubles, so the run can be repeated
  // from its record (with "%.6g" a start moved by up to 0.5 mm and a run diverged).
  const std::string start_key = "\"start\": {\"north_m\": ";
  const std::size_t at = line.find(start_key);
  ASSERT_NE(at, std::string::npos) << line;
  const char* north_text = line.c_str() + at + start_key.size();
  EXPECT_EQ(std::strtod(north_text, nullptr), starts[0].north_m) << line;
  const std::size_t east_at = line.find("\"east_m\": ", at);
  ASSERT_NE(east_at, std::string::npos) << line;
  EXPECT_EQ(std::strtod(line.c_str() + east_at + 10, nullptr), starts[0].east_m) << line;
  EXPECT_NE(mission::jsonNumber(starts[0].north_m), mission::jsonNumberExact(starts[0].north_m));
  // With search_origin: mission the trench_finder transits to [800N, 700E] first, so its
  // 10-min path differs from the one searching at the start.
  SweepConfig transit = sweep;
  transit.starts.search_origin_at_start = false;
  transit.name = "origin_transit";
  const BatchResult t = runBatch(transit, options);
  ASSERT_TRUE(t.ok());
  const std::string transit_line = lines(readFile(t.jsonl_path)).at(0);
  auto field = [](const std::string& s, const std::string& key) {
    const std::size_t p = s.find("\"" + key + "\": ");
    return s.substr(p, s.find(',', p) - p);
  };
  EXPECT_NE(field(line, "visited_cells"), field(transit_line, "visited_cells"));
}

// ---------------------------------------------------------------------------
// --resume: records checked in full, the fingerprint, the lock (issue 13 item 4).
// ---------------------------------------------------------------------------

// A 6-run sweep (the tiny sweep with 3 starts) on `mission`, written to TempDir()/<name>.yaml.
std::string resumableSweep(const std::string& name, const std::string& mission = kMission1,
                           const std::string& duration_s = "600") {
  std::string text = tinySweep(name);
  text.replace(text.find("count: 1"), 8, "count: 3");
  text.replace(text.find(kMission1), kMission1.size(), mission);
  text.replace(text.find("duration_s: 600"), 15, "duration_s: " + duration_s);
  return writeTemp(name + ".yaml", text);
}

// A whole batch of resumableSweep(name, ...) into TempDir()/<name>: what the tests resume.
struct Written {
  SweepConfig sweep;
  BatchOptions options;  // --out, 2 threads, resume; notice appended to `notice`
  std::string jsonl;     // the files as written
  std::string csv;
  std::string jsonl_path;
  std::string csv_path;
  std::shared_ptr<std::string> notice = std::make_shared<std::string>();
};

Written writeWhole(const std::string& name, const std::string& mission = kMission1) {
  Written w;
  w.sweep = loadOrDie(resumableSweep(name, mission));
  w.options.jobs = 2;
  w.options.out_dir = ::testing::TempDir() + name;
  std::filesystem::remove_all(w.options.out_dir);
  const BatchResult r = runBatch(w.sweep, w.options);
  EXPECT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.done, 6);
  w.jsonl_path = r.jsonl_path;
  w.csv_path = r.csv_path;
  w.jsonl = readFile(r.jsonl_path);
  w.csv = readFile(r.csv_path);
  w.options.resume = true;
  w.options.notice = [notice = w.notice](const std::string& m) { *notice += m + "\n"; };
  return w;
}

TEST(BatchResume, GivenCompleteRecordsWhenResumedThenAllKeptNothingRunAndTheFilesUnchanged) {
  const Written w = writeWhole("resume_clean");
  const auto jsonl_time = std::filesystem::last_write_time(w.jsonl_path);
  const auto csv_time = std::filesystem::last_write_time(w.csv_path);
  const BatchResult r = runBatch(w.sweep, w.options);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.resumed, 6);
  EXPECT_EQ(r.done, 6);
  EXPECT_FALSE(r.interrupted);
  EXPECT_EQ(readFile(w.jsonl_path), w.jsonl) << "byte for byte, wall times too";
  EXPECT_EQ(readFile(w.csv_path), w.csv);
  EXPECT_EQ(std::filesystem::last_write_time(w.jsonl_path), jsonl_time) << "not even rewritten";
  EXPECT_EQ(std::filesystem::last_write_time(w.csv_path), csv_time);
  EXPECT_NE(w.notice->find("resume_clean.jsonl: 6 kept, 0 dropped, 0 of 6 runs to run; " +
                           w.csv_path + " matches the kept records"),
            std::string::npos)
      << *w.notice;
}

TEST(BatchResume, GivenARecordCorruptInItsMiddleWhenResumedThenDroppedAndRunAgain) {
  const Written w = writeWhole("resume_corrupt");
  std::vector<std::string> l = lines(w.jsonl);
  ASSERT_EQ(l.size(), 6u);
  // Line 2: whole JSON, a key gone; line 3: bytes overwritten in its middle.
  const std::size_t turns = l[1].find("\"turns\": ");
  ASSERT_NE(turns, std::string::npos);
  l[1].erase(turns, l[1].find(", ", turns) + 2 - turns);
  l[2].replace(l[2].size() / 2, 16, std::string(16, '\0'));
  std::string text;
  for (const std::string& line : l) text += line + "\n";
  { std::ofstream(w.jsonl_path, std::ios::binary) << text; }
  // Stopped before the dropped records' runs are done again: the files stay as they were (the
  // records after them are not lost).
  const std::atomic<bool> stop{true};
  BatchOptions stopped = w.options;
  stopped.stop = &stop;
  const BatchResult none = runBatch(w.sweep, stopped);
  ASSERT_TRUE(none.ok()) << none.error;
  EXPECT_TRUE(none.interrupted);
  EXPECT_EQ(none.done, 4);
  EXPECT_EQ(readFile(w.jsonl_path), text);
  const BatchResult r = runBatch(w.sweep, w.options);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.resumed, 4);
  EXPECT_EQ(r.done, 6);
  EXPECT_NE(w.notice->find("4 kept, 2 dropped, 2 of 6 runs to run"), std::string::npos)
      << *w.notice;
  EXPECT_NE(w.notice->find("dropped line 2: not a run record as the batch writes it: key "
                           "'turns' missing"),
            std::string::npos)
      << *w.notice;
  EXPECT_NE(w.notice->find("dropped line 3: not JSON (col "), std::string::npos) << *w.notice;
  const std::vector<std::string> after = lines(readFile(w.jsonl_path));
  const std::vector<std::string> before = lines(w.jsonl);
  ASSERT_EQ(after.size(), 6u);
  for (const std::size_t i : {0u, 3u, 4u, 5u}) EXPECT_EQ(after[i], before[i]) << "kept as is";
  EXPECT_EQ(withoutWallTime(readFile(w.jsonl_path)), withoutWallTime(w.jsonl)) << "in run order";
  EXPECT_EQ(lines(readFile(w.csv_path)).size(), 7u);
}

TEST(BatchResume, GivenATruncatedLastRecordWhenResumedThenDroppedAndRunAgain) {
  const Written w = writeWhole("resume_cut");
  const std::size_t last = w.jsonl.rfind('\n', w.jsonl.size() - 2) + 1;
  { std::ofstream(w.jsonl_path, std::ios::binary) << w.jsonl.substr(0, last + 300); }
  const BatchResult r = runBatch(w.sweep, w.options);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.resumed, 5);
  EXPECT_EQ(r.done, 6);
  EXPECT_NE(w.notice->find("dropped line 6: cut short by a kill"), std::string::npos) << *w.notice;
  const std::string after = readFile(w.jsonl_path);
  EXPECT_EQ(after.substr(0, last), w.jsonl.substr(0, last)) << "the 5 whole records kept as is";
  EXPECT_EQ(withoutWallTime(after), withoutWallTime(w.jsonl));
}

TEST(BatchResume, GivenTheCsvDeletedWhenResumedThenRegeneratedFromTheRecordsAndNothingRun) {
  const Written w = writeWhole("resume_no_csv");
  std::filesystem::remove(w.csv_path);
  const BatchResult r = runBatch(w.sweep, w.options);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.resumed, 6);
  EXPECT_EQ(readFile(w.csv_path), w.csv) << "byte for byte: the rows of the records";
  EXPECT_EQ(readFile(w.jsonl_path), w.jsonl);
  EXPECT_NE(w.notice->find("resume_no_csv.csv was missing: regenerated from the kept records"),
            std::string::npos)
      << *w.notice;
}

TEST(BatchResume, GivenTheSweepFileChangedWhenResumedThenRefusedNamingWhatChanged) {
  const Written w = writeWhole("resume_sweep_changed");
  const std::string sweep_path = ::testing::TempDir() + "resume_sweep_changed.yaml";
  // The duration.
  SweepConfig longer = loadOrDie(resumableSweep("resume_sweep_changed", kMission1, "1200"));
  BatchResult r = runBatch(longer, w.options);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("--resume: the sweep changed since the records in " + w.jsonl_path),
            std::string::npos)
      << r.error;
  EXPECT_NE(r.error.find("sweep file " + sweep_path + " changed: sha256 "), std::string::npos)
      << r.error;
  EXPECT_NE(r.error.find("duration_s 600 -> 1200"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("run list changed: 6 runs (sha256 "), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("--resume-changed"), std::string::npos) << r.error;
  EXPECT_EQ(readFile(w.jsonl_path), w.jsonl) << "nothing touched";
  EXPECT_EQ(readFile(w.csv_path), w.csv);
  // The mission file (another one named).
  const std::string copy = ::testing::TempDir() + "resume_sweep_changed_mission.yaml";
  std::filesystem::copy_file(kMission1, copy, std::filesystem::copy_options::overwrite_existing);
  SweepConfig other = loadOrDie(resumableSweep("resume_sweep_changed", copy));
  r = runBatch(other, w.options);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("mission file " + copy + " is new (sha256 "), std::string::npos)
      << r.error;
  EXPECT_NE(r.error.find("mission file " + kMission1 + " is no longer used"), std::string::npos)
      << r.error;
  EXPECT_EQ(readFile(w.jsonl_path), w.jsonl);
  // --resume-changed: the records are kept only where they are still this sweep's runs; at
  // another duration none is, so every run runs again.
  BatchOptions anyway = w.options;
  anyway.resume_changed = true;
  r = runBatch(longer, anyway);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.resumed, 0);
  EXPECT_EQ(r.done, 6);
  EXPECT_NE(w.notice->find("dropped line 1: duration_s is 600, this sweep's run has 1200"),
            std::string::npos)
      << *w.notice;
  for (const std::string& line : lines(readFile(w.jsonl_path))) {
    EXPECT_NE(line.find("\"duration_s\": 1200, "), std::string::npos) << line;
  }
}

TEST(BatchResume, GivenTheMissionFileEditedWhenResumedThenRefusedNamingItsOldAndNewHashes) {
  const std::string mission = ::testing::TempDir() + "resume_mission_edited_mission.yaml";
  std::filesystem::copy_file(kMission1, mission, std::filesystem::copy_options::overwrite_existing);
  const Written w = writeWhole("resume_mission_edited", mission);
  const std::string old_sha = mission::describeInput("mission", mission).sha256;
  { std::ofstream(mission, std::ios::app) << "# edited\n"; }
  const std::string new_sha = mission::describeInput("mission", mission).sha256;
  BatchResult r = runBatch(w.sweep, w.options);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("mission file " + mission + " changed: sha256 " + old_sha.substr(0, 12) +
                         " -> " + new_sha.substr(0, 12)),
            std::string::npos)
      << r.error;
  EXPECT_EQ(r.error.find("run list changed"), std::string::npos) << "the runs are the same";
  EXPECT_EQ(readFile(w.jsonl_path), w.jsonl);
  // Kept all the same when asked, and the fingerprint file says which runs the old file made.
  BatchOptions anyway = w.options;
  anyway.resume_changed = true;
  r = runBatch(w.sweep, anyway);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.resumed, 6);
  EXPECT_EQ(readFile(w.jsonl_path), w.jsonl);
  FingerprintFile file;
  std::string error;
  ASSERT_TRUE(readFingerprintFile(fingerprintPath(outputStem(w.options.out_dir, w.sweep, 1, 1)),
                                  &file, &error))
      << error;
  ASSERT_EQ(file.earlier.size(), 1u);
  EXPECT_EQ(file.earlier[0].run_indexes, (std::vector<std::int64_t>{0, 1, 2, 3, 4, 5}));
  bool had_old = false;
  for (const mission::InputFile& in : file.earlier[0].fingerprint.inputs) {
    had_old = had_old || (in.path == mission && in.sha256 == old_sha);
  }
  EXPECT_TRUE(had_old);
  // From then on the records are of the current fingerprint: a plain --resume goes on.
  r = runBatch(w.sweep, w.options);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.resumed, 6);
}

TEST(BatchResume, GivenAnotherBuildOrNoFingerprintWhenResumedThenRefused) {
  const Written w = writeWhole("resume_build");
  const std::string fp = fingerprintPath(outputStem(w.options.out_dir, w.sweep, 1, 1));
  std::string text = readFile(fp);
  const std::string version = mission::buildVersion();
  const std::size_t at = text.find("\"build_version\": \"" + version + "\"");
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, 18 + version.size() + 1, "\"build_version\": \"0.0.1+gfeedbeef\"");
  { std::ofstream(fp) << text; }
  BatchResult r = runBatch(w.sweep, w.options);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("build version 0.0.1+gfeedbeef -> " + version), std::string::npos)
      << r.error;
  std::filesystem::remove(fp);
  r = runBatch(w.sweep, w.options);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("no fingerprint of the records"), std::string::npos) << r.error;
  EXPECT_EQ(readFile(w.jsonl_path), w.jsonl);
}

TEST(BatchLock, GivenABatchWritingWhenASecondStartsOnTheSameFilesThenItFailsAtOnceNamingThePid) {
  std::string text = tinySweep("locked");
  text.replace(text.find("count: 1"), 8, "count: 50");  // 100 runs: far more than the test needs
  const SweepConfig sweep = loadOrDie(writeTemp("locked.yaml", text));
  std::atomic<bool> stop{false};
  std::atomic<bool> started{false};
  BatchOptions first;
  first.jobs = 1;
  first.out_dir = ::testing::TempDir() + "batch_locked";
  first.progress_interval_s = 0.01;
  first.progress = [&started](int, int, int, double) { started.store(true); };
  first.stop = &stop;
  BatchResult first_result;
  std::thread running([&] { first_result = runBatch(sweep, first); });
  while (!started.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));

  BatchOptions second;
  second.jobs = 1;
  second.out_dir = first.out_dir;
  for (const bool resume : {false, true}) {
    second.resume = resume;
    const BatchResult r = runBatch(sweep, second);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.error,
              "output folder " + first.out_dir + " is in use: another trench_finder_batch (pid " +
                  std::to_string(::getpid()) + ") is writing locked.* there (lock " +
                  first.out_dir + "/locked.lock); wait for it to end or give another --out");
    EXPECT_EQ(r.done, 0);
  }
  // Another shard has its own files: it may run into the same folder at once.
  BatchOptions shard = second;
  shard.resume = false;
  shard.shard_k = 100;
  shard.shard_n = 100;
  const BatchResult s = runBatch(sweep, shard);
  EXPECT_TRUE(s.ok()) << s.error;
  stop.store(true);
  running.join();
  ASSERT_TRUE(first_result.ok()) << first_result.error;
  EXPECT_TRUE(first_result.interrupted);
  // Every line whole and the run its place says: nothing interleaved.
  const std::vector<std::string> l = lines(readFile(first_result.jsonl_path));
  ASSERT_EQ(l.size(), static_cast<std::size_t>(first_result.done));
  for (std::size_t i = 0; i < l.size(); ++i) {
    EXPECT_EQ(l[i].rfind("{\"run_index\": " + std::to_string(i) + ", ", 0), 0u) << l[i];
  }
  // The lock went with the batch: the next one resumes.
  second.resume = true;
  second.progress = [&stop](int, int, int, double) { stop.store(true); };
  stop.store(false);
  second.stop = &stop;
  const BatchResult after = runBatch(sweep, second);
  EXPECT_TRUE(after.ok()) << after.error;
  EXPECT_GE(after.resumed, first_result.done);
}

}  // namespace
}  // namespace trench_finder::eval
