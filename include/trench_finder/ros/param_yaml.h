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

namespace trench_finder::ros1 {

/// The YAML form of an XmlRpc value (structs as maps, arrays as sequences, scalars as
/// text; doubles with 17 significant digits so that they read back exactly).
[[nodiscard]] YAML::Node toYaml(const XmlRpc::XmlRpcValue& value);

/// Copies every key of `overlay` into `base`, recursively for maps (overlay wins).
void mergeYaml(YAML::Node base, const YAML::Node& overlay);

/// The leaves of a YAML map as ("a.b.c", "value as YAML text") pairs, in key order.
[[nodiscard]] std::vector<std::pair<std::string, std::string>> flattenYaml(
    const YAML::Node& node, const std::string& prefix = "");

/// An `overrides` parameter as a list of "key.path=value" strings. Accepts a list of strings
/// (rosparam, roslaunch), or one string: a YAML flow list "[a=1, b.c=2]" (what rosrun's
/// `_overrides:=...` gives roscpp, which does not parse lists) or "a=1; b.c=2".
/// False with `*error` for anything else.
[[nodiscard]] bool readOverrideList(const YAML::Node& node, std::vector<std::string>* out,
                                    std::string* error);

/// `node` without the top-level keys in `drop` (node-only parameters).
[[nodiscard]] YAML::Node withoutKeys(const YAML::Node& node, const std::set<std::string>& drop);

}  // namespace trench_finder::ros1
