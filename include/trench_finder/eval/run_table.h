// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The run records of batch sweeps (the JSONL files trench_finder_batch writes,
// <out>/<sweep>[.shard-k-of-N].jsonl, one JSON object a line; the keys are
// listed in docs/SWEEPS.md). The sweep analysis that reads them (statistics,
// the paper's claims, docs/RESULTS.md) is Python: scripts/results/.
//
// JSON: nlohmann-json (mission/json.h); a record is written by to_json and read by
// from_json (RunRecord), one object a line. Numbers the schema writes as null
// (NaN) read as NaN; a time to a coverage level written as null reads as +inf
// (never) and is written back as null.
//
// Nothing here throws but from_json (JsonRecordError, as nlohmann's convention
// has it); runFromJson returns the error as text.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "trench_finder/mission/json.h"
#include "trench_finder/mission/metrics.h"

namespace trench_finder::eval {

// ---------------------------------------------------------------------------
// Run records.
// ---------------------------------------------------------------------------

/// The coverage levels of a record's time_to_coverage_s, in order (keys "0.5", "0.8", "0.9").
inline constexpr std::array<double, 3> kCoverageLevels{0.5, 0.8, 0.9};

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
  mission::Metrics metrics;
  std::string adaptive_behavior;
  std::int64_t features_lost = 0;
  std::int64_t turns = 0;
  std::int64_t state_transitions = 0;
  /// (level, first time [s] coverage reached it; +inf: never), in file order.
  std::vector<std::pair<double, double>> time_to_coverage_s;
  /// Non-empty: the run could not run (metrics absent).
  std::string error;

  [[nodiscard]] bool ok() const { return error.empty(); }
};

/// The record as one JSON object with the keys of docs/SWEEPS.md in order: run_index,
/// run_id, sweep, world, mission_file, axes, overrides, seed, start_index, [start,
/// start_distance_to_contour_m,] duration_s, then either the metrics (metricEntries()),
/// adaptive_behavior, features_lost, turns, state_transitions, time_to_coverage_s,
/// coverage_over_time ([t_h, coverage] pairs) and "error": null, or "error": "<why>".
void to_json(mission::Json& j, const RunRecord& run);
/// Reads what to_json writes, and the records of older versions (keys added since are
/// optional). Throws JsonRecordError naming the key (a missing required key, a wrong type).
void from_json(const mission::Json& j, RunRecord& run);
/// from_json without exceptions: false with `*error` naming the key and what was wrong.
[[nodiscard]] bool runFromJson(const mission::Json& value, RunRecord* out, std::string* error);
/// Checks `value` against the record schema the batch writes (docs/SWEEPS.md), strictly:
/// every key to_json writes for such a record present, in its order, with its type, and no
/// other key; then reads it (from_json's value checks too). False with `*error` naming the
/// key and what is wrong ("key 'turns' missing", "key 'seed': expected an unsigned integer,
/// got a string", "unknown key 'x'"). Never throws.
[[nodiscard]] bool strictRunFromJson(const mission::Json& value, RunRecord* out,
                                     std::string* error);
/// The record as one line of a run record file (dumpJson: ", " and ": " separators, numbers
/// "%.6g" but the start's, written exactly; no newline).
[[nodiscard]] std::string runJsonLine(const RunRecord& run);

}  // namespace trench_finder::eval
