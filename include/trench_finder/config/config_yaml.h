// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Loading a TrenchFinderConfig from an already-parsed YAML node, so that a
// larger file (e.g. a mission file) can embed a `trench_finder:` section:
//
//   YAML::Node mission = YAML::LoadFile(path);
//   LoadResult r = loadConfigNode(mission["trench_finder"], path);
//
// Same rules and messages as config_loader.h. Marks (line:column) come from
// the node, so messages point into the embedding file. Keys are reported
// relative to the node ("detection.threshold", not
// "trench_finder.detection.threshold"). A null node (an empty section) gives
// the defaults; an undefined node (the section is absent) is an error.
// Setup only; never throws.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "trench_finder/config/config_loader.h"
#include "trench_finder/config/yaml_schema.h"

namespace trench_finder::config {

/// Parses the YAML file `path` into `*out`: false with `*error` = "<path>: cannot open file"
/// or "<path>:<line>:<column>: YAML syntax error: ..." (the messages of every loader here:
/// behavior configs, mission files, sweep files). Never throws.
[[nodiscard]] bool loadYamlFile(const std::string& path, YAML::Node* out, std::string* error);

/// loadYamlFile() of a file whose top level must be a map: also false with
/// `*error` = "<path>: a <what> must be a YAML map" (e.g. what = "mission file").
[[nodiscard]] bool loadYamlMapFile(const std::string& path, const std::string& what,
                                   YAML::Node* out, std::string* error);

/// Sets `value` (YAML text) at the dotted key `dotted` of `root`, creating maps on the way
/// (a command line's --set, a node's override list). False with `*error` =
/// "<prefix> <dotted>=<value>: value is not valid YAML: ...", "<prefix> <dotted>: empty key
/// segment", "<prefix> <dotted>: '<segment>' is not a map" or "<prefix> needs key=value".
[[nodiscard]] bool applyYamlOverride(YAML::Node root, const std::string& dotted,
                                     const std::string& value, const std::string& prefix,
                                     std::string* error);

/// A path written in the file `file`: absolute as written; else beside `file`, in the
/// working folder or in the source tree the build came from, the first that exists (so a
/// checkout's edited config/trench_finder.yaml wins over the build's); else beside `file`
/// (the error that follows then names it). Never throws.
[[nodiscard]] std::string resolvePathBeside(const std::string& written, const std::string& file);

/// Values of the node that came from elsewhere than `source_name` (schema::Context::addOrigin):
/// the dotted key (relative to the node), the label written instead of the file name, and
/// whether the value's marks point into that label (a file) or not (a --set argument).
struct ValueOrigin {
  std::string key;
  std::string label;
  bool with_marks = false;
  /// Where the key was written in `label` (null: the node's own marks).
  YAML::Mark mark = YAML::Mark::null_mark();
};

/// Reads the config from `node`; `source_name` stands for the file name in messages, except
/// for keys at or under an `origins` key.
[[nodiscard]] LoadResult loadConfigNode(const YAML::Node& node, const std::string& source_name,
                                        const std::vector<ValueOrigin>& origins = {});

/// The declaration of every behavior-config key (yaml_schema.h), bound to `*bind` (its values
/// now are the documented defaults).
[[nodiscard]] schema::Key behaviorConfigSchema(core::TrenchFinderConfig* bind);

/// The Markdown key table of the section `name` ("arbiter", "planner", ...) of docs/CONFIG.md,
/// from behaviorConfigSchema(); false for an unknown section.
[[nodiscard]] bool behaviorConfigDocTable(const std::string& name, std::string* table);

}  // namespace trench_finder::config
