// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The batch runner: runs the missions of a sweep (sweep_config.h), or one
// shard of it, on J threads, and writes one JSON line per run and an
// aggregate CSV (docs/SWEEPS.md has the schema: the contract with the
// results generator).
//
// Each run: mission::loadMission(base file, the world's overrides (world_seeds: world.seed) +
// the run's overrides + duration_s + output.coverage_times_h + seed + start [+ the search
// origin at the start])
// -> the world (each world loaded once, shared read-only by every thread:
// sim::Bathymetry's queries are const and touch no mutable state) ->
// MissionRunner::run -> the metrics and productsOf(stack).
//
// Random starts (starts.mode random): per world, from sim::Random(starts.seed,
// world index): each try draws east in [zone west, east), north in [zone south,
// north) and a compass heading in [0, 360); a try is kept when the true depth
// there is a number >= starts.min_depth_m (and, when asked, its distance to the base
// mission's true target contour is in [starts.min_contour_distance_m,
// starts.max_contour_distance_m]). Start i is the i-th kept try, so a
// sweep with fewer starts draws a prefix of the same poses. The zone is the base
// mission's (behavior.mission.zone, without the axis overrides). More than
// kMaxStartTries tries for one start is an error for every run of that world.
//
// Determinism: the output files hold the runs in run_index order whatever the
// threads' finishing order; the same sweep and shard give byte-identical files
// except the values of wall_time_s and real_time_factor.
//
// Not real-time code: everything here allocates and may block.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "trench_finder/core/geometry.h"
#include "trench_finder/eval/run_table.h"
#include "trench_finder/eval/sweep_config.h"
#include "trench_finder/mission/metrics.h"
#include "trench_finder/mission/mission_config.h"
#include "trench_finder/sim/bathymetry.h"
#include "trench_finder/sim/contour.h"

namespace trench_finder::eval {

constexpr int kMaxStartTries = 10000;  ///< tries per random start before giving up

/// A start pose in the paper's notation.
struct StartPose {
  double north_m = 0.0;
  double east_m = 0.0;
  double compass_heading_deg = 90.0;
};

/// The random starts of one world (see above). With starts.min/max_contour_distance_m, a
/// try is also kept only when its distance to `target_contour` (the base mission's true
/// target contour) is within them. False with `*error` when a start needs more than
/// kMaxStartTries tries (or the zone is empty, or a distance is asked and there is no contour).
[[nodiscard]] bool drawRandomStarts(const core::Box2& zone, const sim::Bathymetry& world,
                                    const SweepStarts& starts, int world_index,
                                    std::vector<StartPose>* out, std::string* error,
                                    const std::vector<sim::Polyline>& target_contour = {});

/// Shortest distance [m] from `p` to the polylines; NaN when there are none.
[[nodiscard]] double distanceToLines(const core::Point2& p,
                                     const std::vector<sim::Polyline>& lines);

/// What one run gave (or why it could not run).
struct RunOutcome {
  SweepRun run;
  std::optional<StartPose> start;            ///< absent when no start could be drawn
  double start_distance_to_contour_m = 0.0;  ///< NaN: no target contour (or no start)
  std::optional<mission::Metrics> metrics;   ///< absent on error
  // From productsOf(stack), valid with metrics:
  std::string adaptive_behavior;
  std::int64_t features_lost = 0;
  std::int64_t turns = 0;
  std::int64_t state_transitions = 0;
  std::string error;  ///< empty: the run ran
};

/// The outcome as the run record the results read back (run_table.h; times to a coverage
/// level from coverage_over_time, +inf: never).
[[nodiscard]] RunRecord runRecord(const SweepConfig& sweep, const RunOutcome& outcome);
/// runJsonLine(runRecord(...)): one JSON line (no newline) with the keys of docs/SWEEPS.md
/// in order.
[[nodiscard]] std::string jsonLine(const SweepConfig& sweep, const RunOutcome& outcome);
/// The CSV header and one row (no newline) for `sweep`'s axes.
[[nodiscard]] std::string csvHeader(const SweepConfig& sweep);
[[nodiscard]] std::string csvRow(const SweepConfig& sweep, const RunOutcome& outcome);
/// The row of a run record (csvRow(sweep, outcome) is this of runRecord(sweep, outcome); the
/// record read back from its JSON line gives the same row).
[[nodiscard]] std::string csvRow(const SweepConfig& sweep, const RunRecord& record);

/// The output file stem: <out>/<sweep name>[.shard-k-of-N].
[[nodiscard]] std::string outputStem(const std::string& out_dir, const SweepConfig& sweep,
                                     int shard_k, int shard_n);

struct BatchOptions {
  int jobs = 0;  ///< threads; <= 0: std::thread::hardware_concurrency() (at least 1)
  int shard_k = 1;
  int shard_n = 1;
  std::string out_dir = "out/sweeps";
  /// Called from the calling thread about every `progress_interval_s` and at the end with
  /// (runs done, runs in the shard, runs failed, fraction of the shard's simulated time done).
  std::function<void(int, int, int, double)> progress;
  double progress_interval_s = 0.5;
  /// When it becomes true (e.g. from a signal handler) no further run starts; the runs under
  /// way finish and are written, then runBatch returns with BatchResult::interrupted.
  const std::atomic<bool>* stop = nullptr;
  /// Keep the runs the record file (.jsonl) already holds (a batch stopped by a signal, or
  /// killed) and run only the rest: the files end as an uninterrupted batch writes them (wall
  /// times aside). Each line is read in full and checked (record_files.h: scanRecords); a
  /// line that fails (cut by a kill, corrupt, not a run of this shard) is dropped and its run
  /// run again. The CSV is rebuilt from the kept records. The records' fingerprint
  /// (sweep_fingerprint.h, <stem>.fingerprint.json) must equal this sweep's, else the batch
  /// refuses (BatchResult::error names every change) and nothing is run or written.
  bool resume = false;
  /// resume, and keep the records even when the fingerprint changed: the fingerprint file then
  /// lists the earlier fingerprints and the runs each made. A record that is not its run of
  /// this sweep (run id, duration, overrides, ...) is still dropped and run again.
  bool resume_changed = false;
  /// Called from the calling thread with what --resume found (records kept, dropped and why)
  /// before any run starts; one message, lines separated by '\n'.
  std::function<void(const std::string&)> notice;
};

struct BatchResult {
  int runs = 0;
  int failed = 0;  ///< runs whose line carries an "error"
  int grounded = 0;
  int done = 0;              ///< runs that ran and were written (== runs unless interrupted)
  int resumed = 0;           ///< of those, kept from the files (BatchOptions::resume)
  bool interrupted = false;  ///< BatchOptions::stop ended the batch early
  double wall_s = 0.0;
  int jobs = 1;
  std::string jsonl_path;
  std::string csv_path;
  std::string error;  ///< the batch could not run (e.g. the output folder); nothing ran
  [[nodiscard]] bool ok() const { return error.empty(); }
};

/// Runs shard options.shard_k of options.shard_n of `sweep` and writes
/// outputStem(...).jsonl and .csv (each line written as soon as every earlier run is done,
/// with one write and fdatasync per batch of whole lines) and .fingerprint.json, holding
/// the lock outputStem(...).lock (output_lock.h) all along: a second batch on the same files
/// fails at once.
[[nodiscard]] BatchResult runBatch(const SweepConfig& sweep, const BatchOptions& options);

/// The one-line summary printed at the end.
[[nodiscard]] std::string batchSummary(const SweepConfig& sweep, const BatchOptions& options,
                                       const BatchResult& result);

}  // namespace trench_finder::eval
