// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/eval/run_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace trench_finder::eval {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A run record line in the batch contract's schema.
std::string runLine(int index, const std::string& behavior, double first_detection_s,
                    const std::string& t80, const std::string& coverage_over_time,
                    double duration_s = 36000.0) {
  return "{\"run_index\": " + std::to_string(index) + ", \"run_id\": \"basin/" + behavior +
         "/start" + std::to_string(index) +
         "/seed1\", \"sweep\": \"main\", \"world\": \"basin\", \"mission_file\": "
         "\"config/missions/mission1.yaml\", \"axes\": {\"behavior\": \"" +
         behavior +
         "\"}, \"overrides\": {}, \"seed\": 1, \"start_index\": " + std::to_string(index) +
         ", \"start\": {\"north_m\": 800, \"east_m\": 700, \"compass_heading_deg\": 90}, "
         "\"start_distance_to_contour_m\": 120.5, \"duration_s\": " +
         std::to_string(duration_s) +
         ", \"contour_coverage\": 0.85, \"feature_precision\": 1, \"time_on_target\": 0.4, "
         "\"path_length_m\": 36000, \"revisit_ratio\": 1.2, \"time_to_first_detection_s\": " +
         std::to_string(first_detection_s) +
         ", \"nav_error_final_m\": 0, \"nav_error_max_m\": null, \"grounded\": false, "
         "\"sim_time_s\": 36000, \"wall_time_s\": 1.5, \"real_time_factor\": 24000, "
         "\"contour_cells\": 232, \"contour_cells_mapped\": 197, \"feature_cells\": 200, "
         "\"visited_cells\": 900, \"contour_length_m\": 2260.9, \"adaptive_behavior\": "
         "\"trench_finder\", \"features_lost\": 0, \"turns\": 3, \"state_transitions\": 40, "
         "\"time_to_coverage_s\": {\"0.5\": 7200, \"0.8\": " +
         t80 + ", \"0.9\": null}, \"coverage_over_time\": " + coverage_over_time +
         ", \"error\": null}";
}

RunRecord parseRun(const std::string& line) {
  mission::Json v;
  std::string e;
  EXPECT_TRUE(mission::parseJson(line, &v, &e)) << e;
  RunRecord r;
  EXPECT_TRUE(runFromJson(v, &r, &e)) << e;
  return r;
}

TEST(RunFromJson, GivenAContractLineWhenReadThenEveryFieldIsKept) {
  const RunRecord r =
      parseRun(runLine(3, "sclc", 250.5, "14400", "[[0, 0], [0.1, 0.05], [4, 0.81], [10, 0.85]]"));
  EXPECT_EQ(r.run_index, 3);
  EXPECT_EQ(r.run_id, "basin/sclc/start3/seed1");
  EXPECT_EQ(r.sweep, "main");
  EXPECT_EQ(r.world, "basin");
  ASSERT_EQ(r.axes.size(), 1u);
  EXPECT_EQ(r.axes[0], (std::pair<std::string, std::string>{"behavior", "sclc"}));
  EXPECT_EQ(r.seed, 1u);
  EXPECT_DOUBLE_EQ(r.start_north_m, 800.0);
  EXPECT_DOUBLE_EQ(r.start_distance_to_contour_m, 120.5);
  EXPECT_DOUBLE_EQ(r.metrics.time_to_first_detection_s, 250.5);
  EXPECT_TRUE(std::isnan(r.metrics.nav_error_max_m));  // null -> NaN
  EXPECT_EQ(r.metrics.contour_cells, 232);
  EXPECT_EQ(r.turns, 3);
  ASSERT_EQ(r.time_to_coverage_s.size(), 3u);
  EXPECT_DOUBLE_EQ(r.time_to_coverage_s[1].first, 0.8);
  EXPECT_DOUBLE_EQ(r.time_to_coverage_s[1].second, 14400.0);
  EXPECT_TRUE(std::isinf(r.time_to_coverage_s[2].second));  // null -> never
  ASSERT_EQ(r.metrics.coverage_over_time.size(), 4u);
  EXPECT_DOUBLE_EQ(r.metrics.coverage_over_time[2].t_h, 4.0);
  EXPECT_DOUBLE_EQ(r.metrics.coverage_over_time[2].contour_coverage, 0.81);
  EXPECT_TRUE(r.ok());
}

TEST(RunFromJson, GivenAnErrorRunWhenReadThenMetricsMayBeAbsent) {
  const RunRecord r = parseRun(
      "{\"run_index\": 0, \"run_id\": \"basin/tf/start0/seed1\", \"sweep\": \"main\", \"world\": "
      "\"basin\", \"axes\": {\"behavior\": \"trench_finder\"}, \"seed\": 1, \"error\": \"start on "
      "land\"}");
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error, "start on land");
  EXPECT_TRUE(r.metrics.coverage_over_time.empty());
}

TEST(RunFromJson, GivenWrongTypesOrMissingKeysWhenReadThenErrorNamesTheKey) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{\"run_index\": 1.5}", "key 'run_index': expected an integer"},
      {"{\"run_index\": 1, \"run_id\": \"x\", \"sweep\": \"m\", \"world\": \"w\", \"axes\": "
       "[], \"seed\": 1, \"error\": null}",
       "key 'axes': expected an object"},
      {"{\"run_index\": 1, \"run_id\": \"x\", \"sweep\": \"m\", \"world\": \"w\", \"axes\": "
       "{}, \"seed\": 1, \"error\": null}",
       "key 'contour_coverage': missing"},
      {"{\"run_index\": 1, \"run_id\": \"x\", \"sweep\": \"m\", \"world\": \"w\", \"axes\": "
       "{}, \"seed\": 1}",
       "key 'error': missing"},
      {"[1]", "must be a JSON object"},
  };
  for (const auto& [text, expected] : cases) {
    mission::Json v;
    std::string e;
    ASSERT_TRUE(mission::parseJson(text, &v, &e)) << text;
    RunRecord r;
    EXPECT_FALSE(runFromJson(v, &r, &e)) << text;
    EXPECT_NE(e.find(expected), std::string::npos) << text << " -> " << e;
  }
  // coverage_over_time must be [t, c] pairs in time order.
  std::string bad = runLine(0, "trench_finder", 10.0, "null", "[[0, 0], [2, 0.5], [1, 0.6]]");
  mission::Json v;
  std::string e;
  ASSERT_TRUE(mission::parseJson(bad, &v, &e));
  RunRecord r;
  EXPECT_FALSE(runFromJson(v, &r, &e));
  EXPECT_NE(e.find("times go backwards"), std::string::npos) << e;
}

// A record as the batch writes it, every kind of value set.
RunRecord sampleRecord() {
  RunRecord r;
  r.run_index = 7;
  r.run_id = "basin/sclc/start2/seed3";
  r.sweep = "main";
  r.world = "basin";
  r.mission_file = "config/missions/mission1.yaml";
  r.axes = {{"behavior", "sclc"}, {"noise", "high"}};
  r.overrides = {{"behavior.overrides.adaptive.kind", "sclc"}, {"a.b", "1"}, {"a.b", "2"}};
  r.seed = 3;
  r.start_index = 2;
  r.start_north_m = 812.3456789012345;
  r.start_east_m = -0.1;
  r.start_compass_heading_deg = 359.99999999;
  r.start_distance_to_contour_m = kNaN;
  r.duration_s = 36000.0;
  r.metrics.contour_coverage = 0.8125;
  r.metrics.path_length_m = 24512.345;
  r.metrics.time_to_first_detection_s = 250.5;
  r.metrics.nav_error_max_m = kNaN;
  r.metrics.grounded = true;
  r.metrics.sim_time_s = 36000.0;
  r.metrics.contour_cells = 232;
  r.metrics.contour_cells_crossed = 200;
  r.metrics.contour_crossed = 200.0 / 232.0;
  r.metrics.coverage_over_time = {{0.0, 0.0}, {0.1, kNaN}, {10.0, 0.85}};
  r.adaptive_behavior = "sclc_baseline";
  r.features_lost = 2;
  r.turns = 3;
  r.state_transitions = 40;
  r.time_to_coverage_s = {{0.5, 7200.0}, {0.8, 14400.0}, {0.9, kInf}};
  return r;
}

TEST(RunJsonLine, GivenARecordWhenWrittenThenTheContractBytes) {
  RunRecord r = sampleRecord();
  r.metrics.coverage_over_time = {{0.0, 0.0}, {10.0, 0.85}};
  const std::string line = runJsonLine(r);
  EXPECT_EQ(line.rfind(
                "{\"run_index\": 7, \"run_id\": \"basin/sclc/start2/seed3\", \"sweep\": \"main\", "
                "\"world\": \"basin\", \"mission_file\": \"config/missions/mission1.yaml\", "
                "\"axes\": {\"behavior\": \"sclc\", \"noise\": \"high\"}, \"overrides\": "
                "{\"behavior.overrides.adaptive.kind\": \"sclc\", \"a.b\": \"1\", \"a.b\": \"2\"}, "
                "\"seed\": 3, \"start_index\": 2, \"start\": {\"north_m\": 812.3456789012345, "
                "\"east_m\": -0.1, \"compass_heading_deg\": 359.99999999}, "
                "\"start_distance_to_contour_m\": null, \"duration_s\": 36000, "
                "\"contour_coverage\": 0.8125, ",
                0),
            0u)
      << line;
  EXPECT_NE(line.find("\"path_length_m\": 24512.3, "), std::string::npos) << line;
  EXPECT_NE(line.find("\"nav_error_max_m\": null, \"grounded\": true, "), std::string::npos);
  EXPECT_NE(line.find("\"contour_cells\": 232, "), std::string::npos);
  EXPECT_NE(line.find("\"contour_crossed\": 0.862069, "), std::string::npos) << line;
  const std::size_t tail = line.find("\"adaptive_behavior\"");
  ASSERT_NE(tail, std::string::npos);
  EXPECT_EQ(line.substr(tail),
            "\"adaptive_behavior\": \"sclc_baseline\", \"features_lost\": 2, \"turns\": 3, "
            "\"state_transitions\": 40, \"time_to_coverage_s\": {\"0.5\": 7200, \"0.8\": 14400, "
            "\"0.9\": null}, \"coverage_over_time\": [[0, 0], [10, 0.85]], \"error\": null}");
  EXPECT_EQ(line.find('\n'), std::string::npos);
}

TEST(RunJsonLine, GivenAFailedRunWhenWrittenThenNoMetricsAndTheError) {
  RunRecord r = sampleRecord();
  r.start_north_m = kNaN;  // no start drawn
  r.error = "world basin: no \"start\"";
  EXPECT_EQ(runJsonLine(r),
            "{\"run_index\": 7, \"run_id\": \"basin/sclc/start2/seed3\", \"sweep\": \"main\", "
            "\"world\": \"basin\", \"mission_file\": \"config/missions/mission1.yaml\", "
            "\"axes\": {\"behavior\": \"sclc\", \"noise\": \"high\"}, \"overrides\": "
            "{\"behavior.overrides.adaptive.kind\": \"sclc\", \"a.b\": \"1\", \"a.b\": \"2\"}, "
            "\"seed\": 3, \"start_index\": 2, \"duration_s\": 36000, "
            "\"error\": \"world basin: no \\\"start\\\"\"}");
}

TEST(RunRecordJson, GivenARecordWhenWrittenAndReadBackThenTheSameRecordAndBytes) {
  const RunRecord r = sampleRecord();
  const std::string line = runJsonLine(r);
  mission::Json j;
  std::string e;
  ASSERT_TRUE(mission::parseJson(line, &j, &e)) << e;
  RunRecord back;
  ASSERT_TRUE(runFromJson(j, &back, &e)) << e;
  EXPECT_EQ(back.run_index, r.run_index);
  EXPECT_EQ(back.run_id, r.run_id);
  EXPECT_EQ(back.axes, r.axes);
  EXPECT_EQ(back.overrides.back(), (std::pair<std::string, std::string>{"a.b", "2"}))
      << "a repeated override reads as its last value";
  EXPECT_EQ(back.seed, r.seed);
  EXPECT_EQ(back.start_north_m, r.start_north_m) << "the start reads back exactly";
  EXPECT_EQ(back.start_east_m, r.start_east_m);
  EXPECT_EQ(back.start_compass_heading_deg, r.start_compass_heading_deg);
  EXPECT_TRUE(std::isnan(back.start_distance_to_contour_m));
  EXPECT_EQ(back.metrics.contour_cells_crossed, 200);
  EXPECT_TRUE(back.metrics.grounded);
  EXPECT_TRUE(std::isnan(back.metrics.nav_error_max_m));
  ASSERT_EQ(back.metrics.coverage_over_time.size(), 3u);
  EXPECT_TRUE(std::isnan(back.metrics.coverage_over_time[1].contour_coverage));
  EXPECT_EQ(back.time_to_coverage_s, r.time_to_coverage_s);
  EXPECT_EQ(back.adaptive_behavior, r.adaptive_behavior);
  EXPECT_EQ(back.state_transitions, 40);
  // The record read back writes the same bytes (apart from the duplicate override).
  RunRecord once_more = back;
  once_more.overrides = r.overrides;
  EXPECT_EQ(runJsonLine(once_more), line);
  // from_json through nlohmann's own get<>() as well.
  EXPECT_EQ(j.get<RunRecord>().run_id, r.run_id);
}

TEST(RunRecordJson, GivenAnOlderRecordWithoutTheKeysAddedSinceWhenReadThenDefaults) {
  // Before mission_file, overrides, start_index, contour_cells_crossed / contour_crossed,
  // time_to_90pct_s and tracking_rate_cells_per_h were written.
  const RunRecord r = parseRun(
      "{\"run_index\": 0, \"run_id\": \"b/tf/s0/seed1\", \"sweep\": \"main\", \"world\": "
      "\"b\", \"axes\": {\"behavior\": \"trench_finder\", \"speed\": 1.5}, \"seed\": 1, "
      "\"contour_coverage\": 0.5, \"time_to_first_detection_s\": -1, \"coverage_over_time\": "
      "[[0, 0], [1, 0.5]], \"error\": null}");
  EXPECT_TRUE(r.ok());
  ASSERT_EQ(r.axes.size(), 2u);
  EXPECT_EQ(r.axes[1], (std::pair<std::string, std::string>{"speed", "1.5"}));
  EXPECT_EQ(r.metrics.contour_cells_crossed, 0);
  EXPECT_DOUBLE_EQ(r.metrics.time_to_90pct_s, -1.0);
  EXPECT_TRUE(std::isnan(r.start_north_m));
  EXPECT_DOUBLE_EQ(r.metrics.time_to_first_detection_s, -1.0);  // never detected
}

TEST(RunRecordJson, GivenAWrongTypeWhenReadThroughGetThenJsonRecordErrorNamesTheKey) {
  mission::Json j;
  std::string e;
  ASSERT_TRUE(mission::parseJson("{\"run_index\": \"one\"}", &j, &e)) << e;
  try {
    (void)j.get<RunRecord>();
    FAIL() << "no exception";
  } catch (const mission::JsonRecordError& error) {
    EXPECT_STREQ(error.what(), "key 'run_index': expected an integer");
  }
}

// strictRunFromJson of `line` with `from` replaced by `to`: "" when it reads, else the error.
std::string strictError(std::string line, const std::string& from, const std::string& to) {
  if (!from.empty()) {
    const std::size_t at = line.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) line.replace(at, from.size(), to);
  }
  mission::Json j;
  std::string e;
  if (!mission::parseJson(line, &j, &e)) return "not JSON: " + e;
  RunRecord r;
  return strictRunFromJson(j, &r, &e) ? std::string() : e;
}

TEST(StrictRunFromJson, GivenWhatTheBatchWritesWhenReadThenAccepted) {
  const RunRecord r = sampleRecord();
  EXPECT_EQ(strictError(runJsonLine(r), "", ""), "");
  RunRecord big_seed = r;
  big_seed.seed = 18446744073709551615u;  // the largest seed a sweep takes
  const std::string line = runJsonLine(big_seed);
  EXPECT_NE(line.find("\"seed\": 18446744073709551615, "), std::string::npos) << line;
  EXPECT_EQ(strictError(line, "", ""), "");
  EXPECT_EQ(parseRun(line).seed, 18446744073709551615u);
  RunRecord failed = r;
  failed.error = "world basin: no start";
  EXPECT_EQ(strictError(runJsonLine(failed), "", ""), "");
  RunRecord no_start = failed;
  no_start.start_north_m = kNaN;
  EXPECT_EQ(strictError(runJsonLine(no_start), "", ""), "");
}

TEST(StrictRunFromJson, GivenAMissingUnknownMistypedOrMovedKeyWhenReadThenTheErrorNamesIt) {
  const std::string line = runJsonLine(sampleRecord());
  EXPECT_EQ(strictError(line, "\"turns\": 3, ", ""), "key 'turns' missing");
  EXPECT_EQ(strictError(line, "\"turns\": 3, ", "\"turns\": \"3\", "),
            "key 'turns': expected an integer, got string");
  EXPECT_EQ(strictError(line, "\"turns\": 3, ", "\"turns\": 3.5, "),
            "key 'turns': expected an integer, got number");
  EXPECT_EQ(strictError(line, "\"turns\": 3, ", "\"turns\": 3, \"tunrs\": 3, "),
            "unknown key 'tunrs'");
  EXPECT_EQ(strictError(line, "\"seed\": 3, ", "\"seed\": -3, "),
            "key 'seed': expected an unsigned integer, got number");
  EXPECT_EQ(strictError(line, "\"contour_coverage\": 0.8125, ", "\"contour_coverage\": true, "),
            "key 'contour_coverage': expected a number or null, got boolean");
  EXPECT_EQ(strictError(line, "\"grounded\": true", "\"grounded\": 1"),
            "key 'grounded': expected true or false, got number");
  EXPECT_EQ(strictError(line, "\"0.9\": null", "\"0.95\": null"),
            "key 'time_to_coverage_s': expected an object of the coverage levels' times (numbers "
            "or null), got object");
  EXPECT_EQ(strictError(line, "[[0, 0], ", "[[0], "),
            "key 'coverage_over_time': expected an array of [t_h, coverage] pairs of numbers, got "
            "array");
  EXPECT_EQ(strictError(line, "\"error\": null}", "\"error\": false}"),
            "key 'error': expected null, got boolean");
  EXPECT_EQ(strictError(line, "\"error\": null}", "\"error\": null, \"extra\": 1}"),
            "unknown key 'extra'");
  EXPECT_EQ(strictError(line, "\"run_index\": 7, \"run_id\": \"basin/sclc/start2/seed3\", ",
                        "\"run_id\": \"basin/sclc/start2/seed3\", \"run_index\": 7, "),
            "key 'run_id' out of order (expected 'run_index' there)");
  EXPECT_EQ(strictError(line, "\"east_m\": -0.1, ", ""),
            "key 'start': expected an object {north_m, east_m, compass_heading_deg} of numbers, "
            "got object");
  EXPECT_EQ(strictError(line, "\"start_distance_to_contour_m\": null, ", ""),
            "key 'start_distance_to_contour_m' missing");
  EXPECT_EQ(strictError("[1, 2]", "", ""), "a run record must be a JSON object");
  // A value the schema allows but from_json does not: its error.
  EXPECT_NE(strictError(line, "[10, 0.85]", "[-10, 0.85]").find("coverage_over_time"),
            std::string::npos);
}

}  // namespace
}  // namespace trench_finder::eval
