// Copyright 2026 trench_finder developers. Apache-2.0.
//
// A sweep file (config/sweeps/*.yaml): a set of missions run by the batch
// runner (batch_runner.h). Layout and every key: docs/SWEEPS.md; the
// contract with the results generator: the sweep file, the run list order
// and the shard rule below.
//
//   name: main
//   description: ...
//   missions: {basin: config/missions/mission1.yaml, merimbula: ...}   # world -> base mission
//     # or, for a procedural world, one world per generator seed (named gen.w1 .. gen.w100):
//     # gen: {mission: config/missions/procedural.yaml, world_seeds: {first: 1, count: 100}}
//   duration_s: 36000
//   coverage_step_h: 0.1
//   starts: {mode: random, count: 100, seed: 7, min_depth_m: 3.0}
//   seeds: [1]
//   axes:
//     behavior: {trench_finder: {}, reactive: {behavior.overrides.adaptive.kind: reactive}}
//
// Run list order: for each world (file order), for each start index, for each
// seed (list order), for each axis combination (the cartesian product, the
// first axis varying slowest, values in file order). run_index is the 0-based
// position in that list. Shard k of N (1-based k) holds the runs with
// run_index % N == k - 1.
//
// Loading is strict: unknown keys, wrong types, bad values and duplicate
// names are errors "file:line:col: key: message". Every axis value's override
// keys are checked by loading the mission files with them (mission::loadMission),
// one key at a time (an error names the axis value and the key) and then every
// world x axis combination together (an error names the run); these loads need
// the mission files but not the worlds.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace trench_finder::eval {

using Overrides = std::vector<std::pair<std::string, std::string>>;

struct SweepStarts {
  enum class Mode { kMission, kRandom };
  Mode mode = Mode::kMission;
  int count = 1;             ///< kRandom: starts per world (kMission: always 1)
  std::uint64_t seed = 1;    ///< kRandom: the start poses' random seed
  double min_depth_m = 0.0;  ///< kRandom: reject starts where the true depth is shallower
  /// kRandom: the behavior's search origin is moved to the start (so the search begins
  /// where the vehicle is launched, instead of a transit to the mission's origin).
  bool search_origin_at_start = true;
  /// kRandom: a start is kept only at this distance [m] from the base mission's true target
  /// contour (default: anywhere).
  double min_contour_distance_m = 0.0;
  double max_contour_distance_m = std::numeric_limits<double>::infinity();
  [[nodiscard]] bool constrainsContourDistance() const {
    return min_contour_distance_m > 0.0 || std::isfinite(max_contour_distance_m);
  }
};

struct SweepWorld {
  std::string name;           ///< the key in `missions` (run ids, the JSON "world"); a
                              ///< generated world: "<key>.w<seed>"
  std::string mission_file;   ///< as written in the sweep file (the JSON "mission_file")
  std::string resolved_path;  ///< the file loaded
  /// Mission overrides of this world, applied before the run's (world_seeds: world.seed).
  Overrides overrides;
};

struct SweepAxisValue {
  std::string name;
  Overrides overrides;  ///< (dotted key, YAML value text), file order
};

struct SweepAxis {
  std::string name;
  std::vector<SweepAxisValue> values;
};

struct SweepConfig {
  std::string name;
  std::string description;
  std::string source_path;
  std::vector<SweepWorld> worlds;
  double duration_s = 18000.0;
  double coverage_step_h = 0.1;
  SweepStarts starts;
  std::vector<std::uint64_t> seeds{1};
  std::vector<SweepAxis> axes;
};

struct SweepLoadResult {
  SweepConfig config;
  std::vector<std::string> errors;  ///< "file:line:col: key: message"
  [[nodiscard]] bool ok() const { return errors.empty(); }
};

/// One run of the sweep.
struct SweepRun {
  int run_index = 0;
  std::string run_id;  ///< "<world>/<axis values joined by '/'>/start<i>/seed<s>"
  int world_index = 0;
  int start_index = 0;
  std::uint64_t seed = 1;
  std::vector<int> axis_values;  ///< per axis, the index of its value
  Overrides overrides;           ///< the axis values' overrides, axes in order
};

/// Loads and validates a sweep file. `check_overrides`: also load the mission files
/// with every axis value's overrides (see above); false skips that (e.g. --list).
[[nodiscard]] SweepLoadResult loadSweep(const std::string& path, bool check_overrides = true);

/// The ordered run list (see above). Empty when the sweep has no worlds.
[[nodiscard]] std::vector<SweepRun> expandSweep(const SweepConfig& sweep);

/// The runs of shard k of n (1 <= k <= n), in order; all runs for n == 1. Empty when
/// k or n are out of range.
[[nodiscard]] std::vector<SweepRun> shardOf(const std::vector<SweepRun>& runs, int k, int n);

/// Parses "k/N" (1 <= k <= N, N >= 1). False with `*error` otherwise.
[[nodiscard]] bool parseShard(const std::string& text, int* k, int* n, std::string* error);

/// The coverage sample times [h]: step, 2 step, ... up to the duration (a time within
/// 1e-9 h of the duration counts; the runner adds the end itself).
[[nodiscard]] std::vector<double> coverageTimes_h(double duration_s, double step_h);

/// The overrides of one run for mission::loadMission: the world's overrides, the axis
/// overrides, then duration_s, output.coverage_times_h and seed (the start is added by the
/// batch runner).
[[nodiscard]] Overrides missionOverrides(const SweepConfig& sweep, const SweepRun& run);

/// A number as YAML text that parses back to the same double ("%.17g").
[[nodiscard]] std::string yamlNumber(double value);

}  // namespace trench_finder::eval
