// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The keys of a mission file that the behavior reads, declared once for both readers of
// mission files: the mission loader (mission/mission_config.h, which reads every key) and
// the ROS behavior node (ros/behavior_files.h, which links no mission layer and reads only
// these):
//
//   duration_s: 36000                 # the mission timer (the battery budget)
//   behavior:
//     config: ../trench_finder.yaml   # the behavior config file, beside the mission file
//     overrides: {planner: {tracking: predictive}}   # deep-merged into it
//
// An error in an override points at its line in the mission file (or at the command-line
// argument it came from). Setup only; never throws.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <utility>
#include <vector>

#include "trench_finder/config/config_yaml.h"
#include "trench_finder/config/yaml_schema.h"

namespace trench_finder::config {

/// A mission file's `behavior:` section, as written.
struct MissionBehaviorSection {
  std::string config = "config/trench_finder.yaml";  ///< resolved beside the mission file
  YAML::Node overrides{YAML::NodeType::Undefined};   ///< a map, null, or absent
};

/// `duration_s` [s], within [1 s, 30 days], bound to `*bind`.
[[nodiscard]] schema::Key missionDurationSchema(double* bind);
/// The `behavior` section, bound to `*bind`.
[[nodiscard]] schema::Key missionBehaviorSchema(MissionBehaviorSection* bind);

/// Deep-merges `over` into `base`: maps merge key by key, anything else replaces.
void mergeYaml(YAML::Node base, const YAML::Node& over);

/// The origins, relative to the behavior config, of command-line values: each
/// `behavior.overrides[.key]=value` of `overrides` labelled "<label_prefix> key=value".
[[nodiscard]] std::vector<ValueOrigin> behaviorOverrideOrigins(
    const std::vector<std::pair<std::string, std::string>>& overrides,
    const std::string& label_prefix);

/// Reads the behavior config of the mission file `mission_path`: `section.config` resolved
/// beside it (`*source`: the path read), `section.overrides` merged in. Errors of the merged
/// keys point into the mission file, or at `set_origins` (behaviorOverrideOrigins()).
[[nodiscard]] LoadResult loadMissionBehaviorConfig(const MissionBehaviorSection& section,
                                                   const std::string& mission_path,
                                                   const std::vector<ValueOrigin>& set_origins,
                                                   std::string* source);

}  // namespace trench_finder::config
