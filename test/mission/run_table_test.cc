// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/run_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "support/scratch_dir.h"

namespace trench_finder::mission {
namespace {

const std::string kScratchRoot = test::scratchRoot("tf_runtable_");
[[maybe_unused]] ::testing::Environment* const kScratchCleanup =
    ::testing::AddGlobalTestEnvironment(new test::ScratchCleanup(kScratchRoot));
std::string scratchDir() { return test::scratchDirIn(kScratchRoot); }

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
  Json v;
  std::string e;
  EXPECT_TRUE(parseJson(line, &v, &e)) << e;
  RunRecord r;
  EXPECT_TRUE(runFromJson(v, &r, &e)) << e;
  return r;
}

RunRecord runWithCoverage(std::vector<std::pair<double, double>> samples, double duration_s,
                          double first_detection_s = 100.0, bool grounded = false) {
  RunRecord r;
  r.duration_s = duration_s;
  r.metrics.time_to_first_detection_s = first_detection_s;
  r.metrics.grounded = grounded;
  for (const auto& [t, c] : samples) r.metrics.coverage_over_time.push_back({t, c});
  return r;
}

// ---------------------------------------------------------------------------
// Quantiles.
// ---------------------------------------------------------------------------

TEST(Quantile, GivenOddCountWhenQuartilesThenType7Values) {
  // 1..5: h = 4p -> Q1 = x[1] = 2, median = x[2] = 3, Q3 = x[3] = 4.
  const Quartiles q = quartiles({5.0, 1.0, 4.0, 2.0, 3.0});
  EXPECT_EQ(q.n, 5);
  EXPECT_DOUBLE_EQ(q.q1, 2.0);
  EXPECT_DOUBLE_EQ(q.median, 3.0);
  EXPECT_DOUBLE_EQ(q.q3, 4.0);
}

TEST(Quantile, GivenEvenCountWhenQuartilesThenInterpolated) {
  // 1..4: h = 3p -> Q1 at 0.75 = 1.75, median at 1.5 = 2.5, Q3 at 2.25 = 3.25.
  const Quartiles q = quartiles({4.0, 3.0, 2.0, 1.0});
  EXPECT_EQ(q.n, 4);
  EXPECT_DOUBLE_EQ(q.q1, 1.75);
  EXPECT_DOUBLE_EQ(q.median, 2.5);
  EXPECT_DOUBLE_EQ(q.q3, 3.25);
}

TEST(Quantile, GivenOneValueWhenQuartilesThenAllEqualIt) {
  const Quartiles q = quartiles({7.5});
  EXPECT_EQ(q.n, 1);
  EXPECT_DOUBLE_EQ(q.q1, 7.5);
  EXPECT_DOUBLE_EQ(q.median, 7.5);
  EXPECT_DOUBLE_EQ(q.q3, 7.5);
}

TEST(Quantile, GivenEmptyOrAllNaNWhenQuartilesThenNaNAndZeroCount) {
  const Quartiles empty = quartiles({});
  EXPECT_EQ(empty.n, 0);
  EXPECT_TRUE(std::isnan(empty.median));
  const Quartiles nans = quartiles({kNaN, kNaN});
  EXPECT_EQ(nans.n, 0);
  EXPECT_TRUE(std::isnan(nans.q1));
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
}

TEST(Quantile, GivenNaNAmongValuesWhenMedianThenNaNDropped) {
  const Quartiles q = quartiles({1.0, kNaN, 3.0});
  EXPECT_EQ(q.n, 2);
  EXPECT_DOUBLE_EQ(q.median, 2.0);
}

TEST(Quantile, GivenInfinityWhenInterpolationTouchesItThenInfinityElseFinite) {
  // {1, 2, inf, inf}: median at h = 1.5 between 2 and inf -> inf; Q1 at 0.75 -> 1.75.
  const Quartiles q = quartiles({kInf, 1.0, kInf, 2.0});
  EXPECT_DOUBLE_EQ(q.q1, 1.75);
  EXPECT_TRUE(std::isinf(q.median));
  EXPECT_TRUE(std::isinf(q.q3));
  // {1, 2, inf}: the median lands exactly on 2 (no weight on inf).
  EXPECT_DOUBLE_EQ(quantile({1.0, 2.0, kInf}, 0.5), 2.0);
}

TEST(Quantile, GivenProbabilityOutsideUnitIntervalWhenQuantileThenNaN) {
  EXPECT_TRUE(std::isnan(quantile({1.0, 2.0}, 1.5)));
  EXPECT_TRUE(std::isnan(quantile({1.0, 2.0}, kNaN)));
  EXPECT_DOUBLE_EQ(quantile({1.0, 2.0}, 1.0), 2.0);
  EXPECT_DOUBLE_EQ(quantile({1.0, 2.0}, 0.0), 1.0);
}

// ---------------------------------------------------------------------------
// Time to coverage, coverage at a time, success.
// ---------------------------------------------------------------------------

TEST(TimeToCoverage, GivenRunsThatNeverReachWhenStatsThenCountedAsNeverInTheMedian) {
  std::vector<RunRecord> runs(4);
  runs[0].time_to_coverage_s = {{0.8, 3600.0}};
  runs[1].time_to_coverage_s = {{0.8, 7200.0}};
  runs[2].time_to_coverage_s = {{0.8, kInf}};
  runs[3].time_to_coverage_s = {{0.8, kInf}};
  const TimeToStats s = timeToCoverage(allRuns(runs), 0.8);
  EXPECT_EQ(s.runs, 4);
  EXPECT_EQ(s.reached, 2);
  EXPECT_TRUE(std::isinf(s.quartiles_s.median));  // half never: the median is not reached
  EXPECT_DOUBLE_EQ(s.quartiles_s.q1, 3600.0 + 0.75 * 3600.0);
  // Three of four reached: the median is finite.
  runs[2].time_to_coverage_s = {{0.8, 10800.0}};
  const TimeToStats t = timeToCoverage(allRuns(runs), 0.8);
  EXPECT_EQ(t.reached, 3);
  EXPECT_DOUBLE_EQ(t.quartiles_s.median, 9000.0);
  EXPECT_TRUE(std::isinf(t.quartiles_s.q3));
}

TEST(TimeToCoverage, GivenNoRecordedLevelWhenAskedThenComputedFromTheSamples) {
  const RunRecord r = runWithCoverage({{0.0, 0.0}, {1.0, 0.4}, {2.0, 0.85}}, 7200.0);
  EXPECT_DOUBLE_EQ(r.timeToCoverage_s(0.8), 7200.0);
  EXPECT_TRUE(std::isinf(r.timeToCoverage_s(0.9)));
  EXPECT_DOUBLE_EQ(r.timeToCoverage_s(0.4), 3600.0);
}

TEST(TimeToCoverage, GivenDetectionTimesWhenAfterDetectionThenMeasuredFromEachDetection) {
  std::vector<RunRecord> runs(4);
  runs[0].metrics.time_to_first_detection_s = 1000.0;
  runs[0].time_to_coverage_s = {{0.8, 4600.0}};      // 3600 s after its detection
  runs[1].metrics.time_to_first_detection_s = -1.0;  // never detected: left out
  runs[1].time_to_coverage_s = {{0.8, kInf}};
  runs[2].metrics.time_to_first_detection_s = 2000.0;
  runs[2].time_to_coverage_s = {{0.8, kInf}};
  runs[3].metrics.time_to_first_detection_s = 500.0;
  runs[3].time_to_coverage_s = {{0.8, 7700.0}};  // 7200 s after
  const TimeToStats s = timeToCoverageAfterDetection(allRuns(runs), 0.8);
  EXPECT_EQ(s.runs, 3);
  EXPECT_EQ(s.reached, 2);
  // {3600, 7200, inf}: Q1 = 5400, median = 7200, Q3 = inf.
  EXPECT_DOUBLE_EQ(s.quartiles_s.q1, 5400.0);
  EXPECT_DOUBLE_EQ(s.quartiles_s.median, 7200.0);
  EXPECT_TRUE(std::isinf(s.quartiles_s.q3));
}

TEST(CoverageAt, GivenSamplesWhenBetweenThemThenTheLastAtOrBefore) {
  const RunRecord r = runWithCoverage({{0.0, 0.0}, {1.0, 0.3}, {2.0, 0.5}}, 7200.0);
  EXPECT_DOUBLE_EQ(r.coverageAt(0.5), 0.0);
  EXPECT_DOUBLE_EQ(r.coverageAt(1.0), 0.3);
  EXPECT_DOUBLE_EQ(r.coverageAt(1.99), 0.3);
  EXPECT_DOUBLE_EQ(r.coverageAt(2.0), 0.5);
}

TEST(CoverageAt, GivenTimeBeyondTheDurationWhenAskedThenNaNUnlessGrounded) {
  const RunRecord short_run = runWithCoverage({{0.0, 0.0}, {2.0, 0.5}}, 7200.0);
  EXPECT_TRUE(std::isnan(short_run.coverageAt(5.0)));
  // Grounded after 1 h of a 10 h mission: its coverage is final from then on.
  const RunRecord grounded = runWithCoverage({{0.0, 0.0}, {1.0, 0.2}}, 36000.0, 100.0, true);
  EXPECT_DOUBLE_EQ(grounded.coverageAt(5.0), 0.2);
  RunRecord failed = runWithCoverage({{0.0, 0.0}, {1.0, 0.2}}, 36000.0);
  failed.error = "bad start";
  EXPECT_TRUE(std::isnan(failed.coverageAt(0.5)));
}

TEST(TrackingSuccess, GivenCoverageReachedWithinEightHoursOfDetectionThenSuccess) {
  RunRecord r;
  r.duration_s = 36000.0;
  r.metrics.time_to_first_detection_s = 3600.0;
  r.time_to_coverage_s = {{0.8, 3600.0 + 8 * 3600.0}};  // exactly 8 h later
  EXPECT_TRUE(trackingSuccess(r));
  r.time_to_coverage_s = {{0.8, 3600.0 + 8 * 3600.0 + 60.0}};  // a minute late
  EXPECT_FALSE(trackingSuccess(r));
  EXPECT_FALSE(trackingCensored(r));  // it had the full 8 h (10 h mission)
  r.metrics.time_to_first_detection_s = -1.0;
  r.time_to_coverage_s = {{0.8, 3600.0}};
  EXPECT_FALSE(trackingSuccess(r));  // no detection, no tracking
}

TEST(TrackingSuccess, GivenMissionEndingTooSoonAfterDetectionThenCensoredFailure) {
  RunRecord r;
  r.duration_s = 18000.0;  // 5 h mission, detection at 1 h: only 4 h to track
  r.metrics.time_to_first_detection_s = 3600.0;
  r.time_to_coverage_s = {{0.8, kInf}};
  EXPECT_FALSE(trackingSuccess(r));
  EXPECT_TRUE(trackingCensored(r));
}

TEST(SuccessRate, GivenMixedRunsWhenRatesThenCountsIncludeErrors) {
  std::vector<RunRecord> runs(4);
  for (RunRecord& r : runs) r.duration_s = 36000.0;
  runs[0].metrics.time_to_first_detection_s = 10.0;
  runs[0].time_to_coverage_s = {{0.8, 3600.0}};
  runs[1].metrics.time_to_first_detection_s = 10.0;
  runs[1].time_to_coverage_s = {{0.8, kInf}};
  runs[2].metrics.time_to_first_detection_s = -1.0;
  runs[3].error = "world load failure";
  const Rate tracking = trackingSuccessRate(allRuns(runs));
  EXPECT_EQ(tracking.successes, 1);
  EXPECT_EQ(tracking.total, 4);
  EXPECT_DOUBLE_EQ(tracking.value(), 0.25);
  const Rate search = searchSuccessRate(allRuns(runs));
  EXPECT_EQ(search.successes, 2);
  EXPECT_TRUE(std::isnan(Rate{}.value()));
}

TEST(CoverageCurve, GivenRunsOfDifferentLengthWhenCurveThenCountsShrinkPastTheShortOne) {
  std::vector<RunRecord> runs;
  runs.push_back(runWithCoverage({{0.0, 0.0}, {1.0, 0.2}, {2.0, 0.4}}, 7200.0));
  runs.push_back(runWithCoverage({{0.0, 0.0}, {1.0, 0.4}}, 3600.0));
  const QuantileCurve c = coverageCurve(allRuns(runs), timeGrid(2.0, 1.0));
  ASSERT_EQ(c.t_h.size(), 3u);
  EXPECT_EQ(c.n[1], 2);
  EXPECT_DOUBLE_EQ(c.median[1], 0.3);
  EXPECT_EQ(c.n[2], 1);
  EXPECT_DOUBLE_EQ(c.median[2], 0.4);
  // After detection (at 100 s): +1 h is 1.03 h, past the 1 h run's end (left out) and
  // between the long run's samples (its 1 h sample).
  const QuantileCurve a = coverageCurveAfterDetection(allRuns(runs), {0.5, 1.0});
  EXPECT_EQ(a.n[0], 2);
  EXPECT_EQ(a.n[1], 1);
  EXPECT_DOUBLE_EQ(a.median[1], 0.2);
}

TEST(TimeGrid, GivenBadInputWhenGridThenEmptyAndLongGridsCapped) {
  EXPECT_TRUE(timeGrid(-1.0, 0.1).empty());
  EXPECT_TRUE(timeGrid(1.0, 0.0).empty());
  EXPECT_TRUE(timeGrid(kNaN, 0.1).empty());
  EXPECT_EQ(timeGrid(1.0, 0.1).size(), 11u);
  EXPECT_LE(timeGrid(1.0e6, 0.1).size(), 2001u);
}

// ---------------------------------------------------------------------------
// Grouping.
// ---------------------------------------------------------------------------

TEST(GroupBy, GivenRunsWhenGroupedThenFirstAppearanceOrderAndEmptyInputEmpty) {
  std::vector<RunRecord> runs(5);
  const char* behaviors[] = {"sclc", "trench_finder", "sclc", "reactive", "trench_finder"};
  for (int i = 0; i < 5; ++i) runs[static_cast<std::size_t>(i)].axes = {{"behavior", behaviors[i]}};
  const auto groups = groupBy(allRuns(runs), [](const RunRecord& r) { return r.behavior(); });
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].key, "sclc");
  EXPECT_EQ(groups[0].runs.size(), 2u);
  EXPECT_EQ(groups[1].key, "trench_finder");
  EXPECT_EQ(groups[2].key, "reactive");
  EXPECT_TRUE(groupBy({}, [](const RunRecord& r) { return r.world; }).empty());
  // An empty group's statistics are empty, not an error.
  const RunSet none = filterRuns(allRuns(runs), [](const RunRecord&) { return false; });
  EXPECT_EQ(coverageQuartilesAt(none, 1.0).n, 0);
  EXPECT_EQ(timeToCoverage(none, 0.8).runs, 0);
  EXPECT_EQ(trackingSuccessRate(none).total, 0);
}

TEST(RunRecord, GivenNoBehaviorAxisWhenBehaviorThenFromAdaptiveBehaviorName) {
  RunRecord r;
  r.adaptive_behavior = "reactive_baseline";
  EXPECT_EQ(r.behavior(), "reactive");
  r.adaptive_behavior = "sclc_baseline";
  EXPECT_EQ(r.behavior(), "sclc");
  r.adaptive_behavior = "lawnmower_survey";
  EXPECT_EQ(r.behavior(), "lawnmower");
  r.adaptive_behavior.clear();
  EXPECT_EQ(r.behavior(), "unknown");
  r.axes = {{"behavior", "trench_finder"}};
  EXPECT_EQ(r.behavior(), "trench_finder");
}

// ---------------------------------------------------------------------------
// JSON and the JSONL reader.
// ---------------------------------------------------------------------------

TEST(ParseJson, GivenNestedValuesAndEscapesWhenParsedThenValuesKeptInFileOrder) {
  Json v;
  std::string e;
  ASSERT_TRUE(parseJson(
      R"( {"z": 0, "a": [1, -2.5e1, true, null], "s": "x\"\\\n\u00e9\ud83d\ude00", "o": {}} )", &v,
      &e))
      << e;
  ASSERT_TRUE(v.is_object());
  EXPECT_EQ(v.begin().key(), "z") << "ordered_json keeps the file's order";
  const Json& a = v["a"];
  ASSERT_EQ(a.size(), 4u);
  EXPECT_DOUBLE_EQ(a[1].get<double>(), -25.0);
  EXPECT_TRUE(a[0].is_number_integer());
  EXPECT_FALSE(a[1].is_number_integer());
  EXPECT_TRUE(a[2].get<bool>());
  EXPECT_TRUE(a[3].is_null());
  EXPECT_EQ(v["s"].get<std::string>(), "x\"\\\n\xc3\xa9\xf0\x9f\x98\x80");
  EXPECT_FALSE(v.contains("missing"));
}

TEST(ParseJson, GivenMalformedTextWhenParsedThenErrorNamesTheColumn) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{\"a\": 1,}", "col 9: "},
      {"{\"a\": NaN}", "col 7: "},
      {"[1, 2", "end of input"},
      {"{\"a\" 1}", "col 6: "},
      {"\"abc", "col 5: "},
      {"01", "col 2: "},
      {"{\"a\": 1} x", "col 10: "},
      {"\"\\ud800\"", "surrogate"},
      {"", "end of input"},
      {"tru", "col 4: "},
      {"1.", "col 3: "},
  };
  for (const auto& [text, expected] : cases) {
    Json v;
    std::string e;
    EXPECT_FALSE(parseJson(text, &v, &e)) << text;
    EXPECT_NE(e.find(expected), std::string::npos) << text << " -> " << e;
    EXPECT_EQ(e.find("[json.exception"), std::string::npos) << "the library's prefix is cut: " << e;
  }
}

TEST(RunFromJson, GivenAContractLineWhenReadThenEveryFieldIsKept) {
  const RunRecord r =
      parseRun(runLine(3, "sclc", 250.5, "14400", "[[0, 0], [0.1, 0.05], [4, 0.81], [10, 0.85]]"));
  EXPECT_EQ(r.run_index, 3);
  EXPECT_EQ(r.run_id, "basin/sclc/start3/seed1");
  EXPECT_EQ(r.sweep, "main");
  EXPECT_EQ(r.world, "basin");
  EXPECT_EQ(r.behavior(), "sclc");
  EXPECT_EQ(r.seed, 1u);
  EXPECT_DOUBLE_EQ(r.start_north_m, 800.0);
  EXPECT_DOUBLE_EQ(r.start_distance_to_contour_m, 120.5);
  EXPECT_DOUBLE_EQ(r.metrics.time_to_first_detection_s, 250.5);
  EXPECT_TRUE(std::isnan(r.metrics.nav_error_max_m));  // null -> NaN
  EXPECT_EQ(r.metrics.contour_cells, 232);
  EXPECT_EQ(r.turns, 3);
  EXPECT_DOUBLE_EQ(r.timeToCoverage_s(0.8), 14400.0);
  EXPECT_TRUE(std::isinf(r.timeToCoverage_s(0.9)));  // null -> never
  ASSERT_EQ(r.metrics.coverage_over_time.size(), 4u);
  EXPECT_DOUBLE_EQ(r.coverageAt(5.0), 0.81);
  EXPECT_TRUE(r.ok());
}

TEST(RunFromJson, GivenAnErrorRunWhenReadThenMetricsMayBeAbsent) {
  const RunRecord r = parseRun(
      "{\"run_index\": 0, \"run_id\": \"basin/tf/start0/seed1\", \"sweep\": \"main\", \"world\": "
      "\"basin\", \"axes\": {\"behavior\": \"trench_finder\"}, \"seed\": 1, \"error\": \"start on "
      "land\"}");
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error, "start on land");
  EXPECT_FALSE(trackingSuccess(r));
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
    Json v;
    std::string e;
    ASSERT_TRUE(parseJson(text, &v, &e)) << text;
    RunRecord r;
    EXPECT_FALSE(runFromJson(v, &r, &e)) << text;
    EXPECT_NE(e.find(expected), std::string::npos) << text << " -> " << e;
  }
  // coverage_over_time must be [t, c] pairs in time order.
  std::string bad = runLine(0, "trench_finder", 10.0, "null", "[[0, 0], [2, 0.5], [1, 0.6]]");
  Json v;
  std::string e;
  ASSERT_TRUE(parseJson(bad, &v, &e));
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
  Json j;
  std::string e;
  ASSERT_TRUE(parseJson(line, &j, &e)) << e;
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
  EXPECT_EQ(r.axis("speed"), "1.5");
  EXPECT_EQ(r.metrics.contour_cells_crossed, 0);
  EXPECT_DOUBLE_EQ(r.metrics.time_to_90pct_s, -1.0);
  EXPECT_TRUE(std::isnan(r.start_north_m));
  EXPECT_FALSE(r.detected());
}

TEST(RunRecordJson, GivenAWrongTypeWhenReadThroughGetThenJsonRecordErrorNamesTheKey) {
  Json j;
  std::string e;
  ASSERT_TRUE(parseJson("{\"run_index\": \"one\"}", &j, &e)) << e;
  try {
    (void)j.get<RunRecord>();
    FAIL() << "no exception";
  } catch (const JsonRecordError& error) {
    EXPECT_STREQ(error.what(), "key 'run_index': expected an integer");
  }
}

TEST(ReadRunsJsonl, GivenGoodAndMalformedLinesWhenReadThenGoodKeptAndErrorsNameTheLine) {
  const std::string path = scratchDir() + "/runs.jsonl";
  {
    std::ofstream f(path);
    f << runLine(0, "trench_finder", 100.0, "7200", "[[0, 0], [2, 0.8]]") << "\n";
    f << "\n";                                                                   // 2: blank
    f << runLine(1, "reactive", 100.0, "null", "[[0, 0], [2, 0.3]]") << "\r\n";  // 3: CRLF
    f << "{\"run_index\": 2, \"run_id\": \"x\",\n";                              // 4: truncated
    f << runLine(3, "sclc", 100.0, "\"soon\"", "[[0, 0]]") << "\n";              // 5: bad type
  }
  std::vector<RunRecord> runs;
  std::vector<std::string> errors;
  EXPECT_FALSE(readRunsJsonl(path, &runs, &errors));
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].source, path + ":1");
  EXPECT_EQ(runs[1].source, path + ":3");
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].rfind(path + ":4:", 0), 0u) << errors[0];
  EXPECT_NE(errors[0].find("unexpected end of input"), std::string::npos) << errors[0];
  EXPECT_EQ(errors[1].rfind(path + ":5: key 'time_to_coverage_s'", 0), 0u) << errors[1];
}

TEST(ReadRunsJsonl, GivenAllGoodLinesWhenReadThenTrueAndNoErrors) {
  const std::string path = scratchDir() + "/good.jsonl";
  {
    std::ofstream f(path);
    for (int i = 0; i < 3; ++i) {
      f << runLine(i, "trench_finder", 100.0, "7200", "[[0, 0], [2, 0.8]]") << "\n";
    }
  }
  std::vector<RunRecord> runs;
  std::vector<std::string> errors;
  EXPECT_TRUE(readRunsJsonl(path, &runs, &errors));
  EXPECT_EQ(runs.size(), 3u);
  EXPECT_TRUE(errors.empty());
}

TEST(ReadRunsJsonl, GivenMissingFileWhenReadThenFalseNamingIt) {
  std::vector<RunRecord> runs;
  std::vector<std::string> errors;
  EXPECT_FALSE(readRunsJsonl("/nonexistent/runs.jsonl", &runs, &errors));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("/nonexistent/runs.jsonl: cannot open"), std::string::npos);
}

}  // namespace
}  // namespace trench_finder::mission
