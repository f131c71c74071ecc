// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The run records of batch sweeps (the JSONL files trench_finder_batch writes,
// <out>/<sweep>[.shard-k-of-N].jsonl, one JSON object a line; the keys are
// listed in docs/RESULTS.md, "Inputs") and the statistics the results report
// (results_report.h) is made of.
//
// JSON: nlohmann-json (json.h); a record is written by to_json and read by
// from_json (RunRecord), one object a line. Numbers the schema writes as null
// (NaN) read as NaN; a time to a coverage level written as null reads as +inf
// (never) and is written back as null.
//
// Statistics:
//  - quantile(p): linear interpolation between order statistics, Hyndman & Fan
//    type 7 (the R / NumPy default): h = (n - 1) p, Q = x[floor h] +
//    (h - floor h) (x[floor h + 1] - x[floor h]) on the sorted values. The
//    median is quantile(0.5), the quartiles Q1 = quantile(0.25) and Q3 =
//    quantile(0.75); IQR = [Q1, Q3]. NaN values are dropped; +inf ("never")
//    is kept and sorts last, and an interpolation that touches +inf with a
//    non-zero weight is +inf (a quartile that "was never reached").
//  - time to a coverage level: a run that never reached it counts as +inf, so
//    the median over all runs says "not reached" when fewer than half did.
//  - coverage at a time: the last coverage_over_time sample at or before it;
//    a run that ended early by grounding keeps its final coverage; a run whose
//    commanded duration is shorter than the time has no value (NaN, dropped).
//
// Nothing here throws but from_json (JsonRecordError, as nlohmann's convention
// has it); errors come back as text ("file:line[:col]: message").
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "trench_finder/mission/json.h"
#include "trench_finder/mission/metrics.h"

namespace trench_finder::mission {

// ---------------------------------------------------------------------------
// Run records.
// ---------------------------------------------------------------------------

/// One line of runs.jsonl.
struct RunRecord {
  std::string source;  ///< "file:line" it was read from (not written)
  std::int64_t run_index = -1;
  std::string run_id;
  std::string sweep;
  std::string world;
  std::string mission_file;
  std::vector<std::pair<std::string, std::string>> axes;       ///< axis name -> value, file order
  std::vector<std::pair<std::string, std::string>> overrides;  ///< --set key -> value
  std::uint64_t seed = 0;
  std::int64_t start_index = -1;
  /// The start pose; NaN: none (the run could not draw one; no "start" written).
  double start_north_m = std::numeric_limits<double>::quiet_NaN();
  double start_east_m = std::numeric_limits<double>::quiet_NaN();
  double start_compass_heading_deg = std::numeric_limits<double>::quiet_NaN();
  double start_distance_to_contour_m = std::numeric_limits<double>::quiet_NaN();
  double duration_s = std::numeric_limits<double>::quiet_NaN();
  /// The metrics (metrics.json keys). time_to_first_detection_s < 0 or NaN: never.
  Metrics metrics;
  std::string adaptive_behavior;
  std::int64_t features_lost = 0;
  std::int64_t turns = 0;
  std::int64_t state_transitions = 0;
  /// (level, first time [s] coverage reached it; +inf: never), in file order.
  std::vector<std::pair<double, double>> time_to_coverage_s;
  /// Non-empty: the run could not run (metrics absent).
  std::string error;

  [[nodiscard]] bool ok() const { return error.empty(); }
  /// The axis value, or "" when the run has no such axis.
  [[nodiscard]] std::string axis(const std::string& name) const;
  /// The behavior: the "behavior" axis, else adaptive_behavior with the baseline suffixes
  /// dropped ("reactive_baseline" -> "reactive", "sclc_baseline" -> "sclc",
  /// "lawnmower_survey" -> "lawnmower"), else "unknown".
  [[nodiscard]] std::string behavior() const;
  /// Whether the target was ever detected.
  [[nodiscard]] bool detected() const;
  /// Time of the first detection [s]; +inf when never.
  [[nodiscard]] double firstDetection_s() const;
  /// time_to_coverage_s of `level` (0.5, 0.8, 0.9); +inf: never reached; NaN: not recorded
  /// (then computed from coverage_over_time when that has samples).
  [[nodiscard]] double timeToCoverage_s(double level) const;
  /// Coverage at `t_h` (see the file comment); NaN when the run did not last that long.
  [[nodiscard]] double coverageAt(double t_h) const;
};

/// The record as one JSON object with the keys of docs/SWEEPS.md in order: run_index,
/// run_id, sweep, world, mission_file, axes, overrides, seed, start_index, [start,
/// start_distance_to_contour_m,] duration_s, then either the metrics (metricEntries()),
/// adaptive_behavior, features_lost, turns, state_transitions, time_to_coverage_s,
/// coverage_over_time ([t_h, coverage] pairs) and "error": null, or "error": "<why>".
void to_json(Json& j, const RunRecord& run);
/// Reads what to_json writes, and the records of older versions (keys added since are
/// optional). Throws JsonRecordError naming the key (a missing required key, a wrong type).
void from_json(const Json& j, RunRecord& run);
/// from_json without exceptions: false with `*error` naming the key and what was wrong.
[[nodiscard]] bool runFromJson(const Json& value, RunRecord* out, std::string* error);
/// The record as one line of a run record file (dumpJson: ", " and ": " separators, numbers
/// "%.6g" but the start's, written exactly; no newline).
[[nodiscard]] std::string runJsonLine(const RunRecord& run);

/// Appends the records of one JSONL file (blank lines are skipped). Every malformed line
/// adds "path:line[:col]: message" to `*errors` (at most 20, then one "... more" line)
/// and is skipped. False when the file cannot be read or any line was malformed.
[[nodiscard]] bool readRunsJsonl(const std::string& path, std::vector<RunRecord>* out,
                                 std::vector<std::string>* errors);

// ---------------------------------------------------------------------------
// Statistics.
// ---------------------------------------------------------------------------

/// Type-7 quantile of `values` (need not be sorted; NaN dropped). NaN when none is left.
[[nodiscard]] double quantile(std::vector<double> values, double p);

struct Quartiles {
  int n = 0;  ///< values used (NaN dropped)
  double q1 = std::numeric_limits<double>::quiet_NaN();
  double median = std::numeric_limits<double>::quiet_NaN();
  double q3 = std::numeric_limits<double>::quiet_NaN();
};
[[nodiscard]] Quartiles quartiles(std::vector<double> values);

struct Rate {
  int successes = 0;
  int total = 0;
  /// successes / total; NaN when total is 0.
  [[nodiscard]] double value() const {
    return total > 0 ? static_cast<double>(successes) / total
                     : std::numeric_limits<double>::quiet_NaN();
  }
};

/// Times to one coverage level over a set of runs.
struct TimeToStats {
  Quartiles quartiles_s;  ///< over every run, never = +inf
  int reached = 0;
  int runs = 0;
};

// Success definitions of the report.
constexpr double kTrackingCoverage = 0.8;       ///< coverage that counts as mapped
constexpr double kTrackingWindow_s = 8 * 3600;  ///< ... within this time after the first detection

/// Tracking success: coverage reached kTrackingCoverage within kTrackingWindow_s after the
/// first detection. Runs with an error never succeed.
[[nodiscard]] bool trackingSuccess(const RunRecord& run);
/// Whether the run had less than kTrackingWindow_s after its first detection and did not
/// succeed (the window was cut short by the mission's end; counted as a failure).
[[nodiscard]] bool trackingCensored(const RunRecord& run);

using RunSet = std::vector<const RunRecord*>;

[[nodiscard]] Rate trackingSuccessRate(const RunSet& runs);
/// Search success: any detection.
[[nodiscard]] Rate searchSuccessRate(const RunSet& runs);
[[nodiscard]] TimeToStats timeToCoverage(const RunSet& runs, double level);
/// Time from the first detection to `level` (runs with a detection only; never = +inf).
[[nodiscard]] TimeToStats timeToCoverageAfterDetection(const RunSet& runs, double level);
/// Quartiles of one scalar over the runs without error.
[[nodiscard]] Quartiles metricQuartiles(const RunSet& runs,
                                        const std::function<double(const RunRecord&)>& metric);
/// Quartiles of coverageAt(t_h) over the runs without error.
[[nodiscard]] Quartiles coverageQuartilesAt(const RunSet& runs, double t_h);
/// Quartiles of the coverage `dt_h` after each run's first detection (detected runs only).
[[nodiscard]] Quartiles coverageAfterDetection(const RunSet& runs, double dt_h);

/// Median and quartiles of a quantity over a grid of times.
struct QuantileCurve {
  std::vector<double> t_h;
  std::vector<double> q1;
  std::vector<double> median;
  std::vector<double> q3;
  std::vector<int> n;
};
/// Coverage vs mission time on `t_h` (coverageQuartilesAt at each point).
[[nodiscard]] QuantileCurve coverageCurve(const RunSet& runs, const std::vector<double>& t_h);
/// Coverage vs time since the first detection (coverageAfterDetection at each point).
[[nodiscard]] QuantileCurve coverageCurveAfterDetection(const RunSet& runs,
                                                        const std::vector<double>& dt_h);
/// 0, step, 2 step, ... up to `end_h` (inclusive within 1e-9; at most 2001 points).
[[nodiscard]] std::vector<double> timeGrid(double end_h, double step_h);

// ---------------------------------------------------------------------------
// Grouping.
// ---------------------------------------------------------------------------

struct RunGroup {
  std::string key;
  RunSet runs;
};

/// Groups by `key(run)`, groups in order of first appearance, runs in input order.
[[nodiscard]] std::vector<RunGroup> groupBy(
    const RunSet& runs, const std::function<std::string(const RunRecord&)>& key);
/// Pointers to every record (for groupBy()).
[[nodiscard]] RunSet allRuns(const std::vector<RunRecord>& runs);
/// The runs of `runs` for which `keep` holds.
[[nodiscard]] RunSet filterRuns(const RunSet& runs,
                                const std::function<bool(const RunRecord&)>& keep);
/// Axis names over the runs, in order of first appearance.
[[nodiscard]] std::vector<std::string> axisNames(const RunSet& runs);

}  // namespace trench_finder::mission
