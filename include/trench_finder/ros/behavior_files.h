// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The files the behavior node reads and writes, with the core and the config
// layer only (no simulator, no mission layer, no OpenCV): the behavior node
// links no mission code (CMakeLists.txt, test ros_behavior_links_core_only).
//
//  - loadMissionBehavior(): the behavior configuration of a mission file
//    (docs/MISSIONS.md), exactly as mission::loadMission() gives it to the
//    headless runner: the `behavior.config` file (resolved as the mission
//    loader resolves it) with `behavior.overrides` merged in, and
//    `duration_s` as the mission timer (safety.mission_time_limit_s). Only
//    those keys are read; the simulator node checks the rest of the file.
//  - writeBehaviorMaps(): feature_map.csv and visitation_map.csv, byte for
//    byte the headless runner's (mission::writeMapCsv); the figures
//    (feature_map.png, ...) come from the simulator node or the headless
//    runner, which have the mission's world to draw them on.
// Both are pinned to the mission layer's results by test/ros/behavior_files_test.cc.
// Setup and shutdown only: everything here allocates.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "trench_finder/core/config.h"
#include "trench_finder/core/grid_map.h"

namespace trench_finder::ros1 {

struct MissionBehavior {
  core::TrenchFinderConfig config;  ///< with safety.mission_time_limit_s = duration_s
  double duration_s = 18000.0;      ///< the mission file's duration_s (mission default)
  std::string behavior_source;      ///< the behavior config file used
};

/// Reads the behavior configuration of the mission file `path`. `overrides` are the mission
/// loader's ("duration_s", "900"), ("behavior.overrides.search.mode", "lawnmower"), ...: each
/// value is parsed as YAML and set at its dotted key before reading; keys outside
/// `duration_s` and `behavior` are left to the simulator. False with one message per problem
/// in `*errors` ("file:line:column: key: message", as the mission loader's).
[[nodiscard]] bool loadMissionBehavior(
    const std::string& path, const std::vector<std::pair<std::string, std::string>>& overrides,
    MissionBehavior* out, std::vector<std::string>* errors);

/// Writes `dir`/feature_map.csv and `dir`/visitation_map.csv (the folder is created if
/// missing). Format: docs/MISSIONS.md (a comment line with size and placement, then the rows
/// north first). False with `*error` naming the path when a file cannot be written.
[[nodiscard]] bool writeBehaviorMaps(const std::string& dir, const core::FeatureMaps& maps,
                                     std::string* error);

}  // namespace trench_finder::ros1
