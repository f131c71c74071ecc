// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Every output of a mission, written into one folder: track.csv, events.csv,
// feature_map.csv, visitation_map.csv, estimated_contour.geojson, track.png,
// feature_map.png, visitation_map.png, overlay_map.png,
// estimated_contour.png, metrics.json and report.md. The headless runner and
// the ROS simulator node both call writeMissionOutputs(), so a mission gives
// the same files whichever way it ran.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "trench_finder/core/behavior_stack.h"
#include "trench_finder/core/contour_tracker.h"
#include "trench_finder/core/grid_map.h"
#include "trench_finder/mission/mission_config.h"
#include "trench_finder/mission/mission_recorder.h"
#include "trench_finder/mission/output_folder.h"
#include "trench_finder/sim/bathymetry.h"

namespace trench_finder::mission {

/// What the behavior holds at the end of a mission.
struct BehaviorProducts {
  core::FeatureMaps maps;       ///< feature and visitation maps (with visit counts)
  std::vector<int> candidates;  ///< candidate cells left (GridGeometry::index), in list order
  std::string final_state;      ///< state name of the adaptive behavior
  std::int64_t abandoned_candidates = 0;
  std::string adaptive_behavior = "trench_finder";  ///< adaptive.kind's behavior name
  std::int64_t features_lost = 0;                   ///< baselines: follows that lost the feature
  std::int64_t turns = 0;                           ///< baselines: course reversals
  std::int64_t state_transitions = 0;
  /// trench_finder with planner.tracking predictive: the tracker's counters (metrics.json
  /// "tracker", docs/METRICS.md); false elsewhere (the keys are then not written).
  bool has_tracker = false;
  core::ContourTrackerCounters tracker;
  /// trench_finder with safety.learned_shallow: cells learned shallow and pattern stretches
  /// skipped for them (metrics.json "shallow_cells", "shallow_skips"; else not written).
  bool has_learned_shallow = false;
  std::int64_t shallow_cells = 0;
  std::int64_t shallow_skips = 0;
  /// safety.shoaling_lookahead_s > 0: the reflex's triggers and those the anticipation
  /// brought forward (metrics.json "min_altitude_triggers", "min_altitude_anticipated").
  bool has_shoaling_anticipation = false;
  std::int64_t min_altitude_triggers = 0;
  std::int64_t min_altitude_anticipated = 0;
};

/// The products of an in-process stack.
[[nodiscard]] BehaviorProducts productsOf(const core::BehaviorStack& stack);

/// Writes every output into the folder `dir`, atomically (output_folder.h): into a staging
/// folder beside it, moved into place, replacing an earlier run's folder, only when every
/// file was written and flushed. Each writer reports its own error into `*errors` and one
/// failure does not stop the others, so that as much mission data as possible is kept (then
/// in "<dir>.incomplete", `dir` left as it was). Returns the number of failures.
int writeMissionOutputs(const std::string& dir, const MissionSpec& config,
                        const sim::Bathymetry& world, const MissionResult& result,
                        const BehaviorProducts& behavior, std::vector<std::string>* errors);

/// The same into a folder begun before the mission (OutputFolder::begin), whose staging
/// folder the recorder streamed track.csv and events.csv into (MissionResult::streamed:
/// those two are then not written again; a stream error is a failed output).
int writeMissionOutputs(OutputFolder* folder, const MissionSpec& config,
                        const sim::Bathymetry& world, const MissionResult& result,
                        const BehaviorProducts& behavior, std::vector<std::string>* errors);

/// The one-line summary printed at the end of a mission.
[[nodiscard]] std::string summaryLine(const MissionSpec& config, const Metrics& metrics,
                                      bool some_outputs_failed);

}  // namespace trench_finder::mission
