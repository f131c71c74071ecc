// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/config/mission_behavior.h"

namespace trench_finder::config {

schema::Key missionDurationSchema(double* bind) {
  return schema::number("duration_s", bind).within(1.0, 30.0 * 86400.0).unit("s");
}

schema::Key missionBehaviorSchema(MissionBehaviorSection* bind) {
  return schema::section("behavior",
                         {
                             schema::text("config", &bind->config),
                             schema::custom("overrides",
                                            [bind](schema::Context& ctx, const YAML::Node& value,
                                                   const std::string& key, const YAML::Mark& mark) {
                                              if (!value.IsNull() && !value.IsMap()) {
                                                ctx.error(mark, key, "must be a map");
                                                return false;
                                              }
                                              bind->overrides = value;
                                              return true;
                                            }),
                         });
}

void mergeYaml(YAML::Node base, const YAML::Node& over) {
  if (!over.IsMap() || !base.IsMap()) return;
  for (const auto& kv : over) {
    const std::string key = kv.first.as<std::string>("");
    if (kv.second.IsMap() && base[key] && base[key].IsMap()) {
      mergeYaml(base[key], kv.second);
    } else {
      base[key] = kv.second;
    }
  }
}

namespace {

// Where each key of `over` was written (the mission file's marks: mergeYaml() keeps the
// behavior file's key nodes, or makes new ones without a mark). A map merged into a map of
// `base` keeps base's other keys: only its own keys are named.
void overrideKeys(const YAML::Node& base, const YAML::Node& over, const std::string& prefix,
                  const std::string& file, std::vector<ValueOrigin>* out) {
  if (!over.IsMap()) return;
  for (const auto& kv : over) {
    const std::string name = kv.first.as<std::string>("");
    const std::string key = schema::joinKey(prefix, name);
    const YAML::Node below = base.IsMap() ? base[name] : YAML::Node();
    if (kv.second.IsMap() && below.IsDefined() && below.IsMap()) {
      overrideKeys(below, kv.second, key, file, out);
    } else {
      out->push_back({key, file, true, kv.first.Mark()});
    }
  }
}

}  // namespace

std::vector<ValueOrigin> behaviorOverrideOrigins(
    const std::vector<std::pair<std::string, std::string>>& overrides,
    const std::string& label_prefix) {
  std::vector<ValueOrigin> origins;
  const std::string prefix = "behavior.overrides";
  for (const auto& [key, value] : overrides) {
    const std::string label = label_prefix + " " + key + "=" + value;
    if (key == prefix) origins.push_back({"", label, false});
    if (key.compare(0, prefix.size() + 1, prefix + ".") == 0) {
      origins.push_back({key.substr(prefix.size() + 1), label, false});
    }
  }
  return origins;
}

LoadResult loadMissionBehaviorConfig(const MissionBehaviorSection& section,
                                     const std::string& mission_path,
                                     const std::vector<ValueOrigin>& set_origins,
                                     std::string* source) {
  *source = resolvePathBeside(section.config, mission_path);
  YAML::Node root;
  std::string error;
  if (!loadYamlFile(*source, &root, &error)) {
    LoadResult failed;
    failed.errors.push_back(error + " (the behavior config of " + mission_path + ")");
    return failed;
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  std::vector<ValueOrigin> origins;
  const YAML::Node& over = section.overrides;
  if (over.IsDefined() && over.IsMap()) {
    // A key given twice would be merged once (the last): an error at its line instead.
    schema::Context duplicates(mission_path);
    for (const ValueOrigin& o : set_origins) {
      duplicates.addOrigin(o.key, o.label, o.with_marks, o.mark);
    }
    if (!schema::checkUniqueKeys(over, "", &duplicates)) {
      LoadResult failed;
      failed.errors = duplicates.errors();
      return failed;
    }
    // Overridden keys are reported at their line in the mission file.
    overrideKeys(root, over, "", mission_path, &origins);
    mergeYaml(root, over);
  }
  origins.insert(origins.end(), set_origins.begin(), set_origins.end());
  return loadConfigNode(root, *source + " (with overrides from " + mission_path + ")", origins);
}

}  // namespace trench_finder::config
