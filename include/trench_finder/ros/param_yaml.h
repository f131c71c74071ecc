// Copyright 2026 trench_finder developers. Apache-2.0.
//
// ROS parameters (XmlRpc values) as YAML, so that a node's private
// parameters go through the same loader and validation as the YAML files of
// the headless runner (config/config_yaml.h), with the same messages.
#pragma once

#include <xmlrpcpp/XmlRpcValue.h>
#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "trench_finder/config/mission_behavior.h"

namespace trench_finder::ros1 {

/// The YAML form of an XmlRpc value (structs as maps, arrays as sequences, scalars as
/// text; doubles with 17 significant digits so that they read back exactly).
[[nodiscard]] YAML::Node toYaml(const XmlRpc::XmlRpcValue& value);

/// Copies every key of an overlay into a base, recursively for maps (the overlay wins): the
/// config layer's (mission_behavior.h), as the mission files' overrides are merged.
using config::mergeYaml;

/// The leaves of a YAML map as ("a.b.c", "value as YAML text") pairs, in key order.
[[nodiscard]] std::vector<std::pair<std::string, std::string>> flattenYaml(
    const YAML::Node& node, const std::string& prefix = "");

/// An `overrides` parameter as a list of "key.path=value" strings. Accepts a list of strings
/// (rosparam, roslaunch), or one string: a YAML flow list "[a=1, b.c=2]" (what rosrun's
/// `_overrides:=...` gives roscpp, which does not parse lists) or "a=1; b.c=2".
/// False with `*error` for anything else.
[[nodiscard]] bool readOverrideList(const YAML::Node& node, std::vector<std::string>* out,
                                    std::string* error);

/// The `overrides` parameter of `params` (readOverrideList) as (key.path, value) pairs, the
/// mission loader's overrides; each bad item adds "<ns>/overrides: ..." to `*errors`.
void readOverrides(const YAML::Node& params, const std::string& ns,
                   std::vector<std::pair<std::string, std::string>>* out,
                   std::vector<std::string>* errors);

/// Every parameter under the namespace `ns` (e.g. a node's private namespace) as one YAML
/// map; an empty map when there is none.
[[nodiscard]] YAML::Node parametersUnder(const std::string& ns);

/// Reads `params[key]` into `*out` when present (absent: `*out` keeps its default), with the
/// strict types of the YAML schema layer (config/yaml_schema.h), as every YAML key here: a
/// plain number, an integer, `true`/`false`, or any scalar for a string. A value of the wrong
/// type adds "<ns>/<key>: expected a number, got 'x'" (etc.) to `*errors` and returns false.
bool readParam(const YAML::Node& params, const std::string& ns, const std::string& key, double* out,
               std::vector<std::string>* errors);
bool readParam(const YAML::Node& params, const std::string& ns, const std::string& key, int* out,
               std::vector<std::string>* errors);
bool readParam(const YAML::Node& params, const std::string& ns, const std::string& key, bool* out,
               std::vector<std::string>* errors);
bool readParam(const YAML::Node& params, const std::string& ns, const std::string& key,
               std::string* out, std::vector<std::string>* errors);

/// `node` without the top-level keys in `drop` (node-only parameters).
[[nodiscard]] YAML::Node withoutKeys(const YAML::Node& node, const std::set<std::string>& drop);

}  // namespace trench_finder::ros1
