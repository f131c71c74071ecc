// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/ros/behavior_files.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "trench_finder/config/config_yaml.h"
#include "trench_finder/ros/param_yaml.h"

namespace trench_finder::ros1 {
namespace {

namespace fs = std::filesystem;

std::string at(const std::string& file, const YAML::Node& node, const std::string& key) {
  std::ostringstream m;
  m << file;
  if (node && !node.Mark().is_null())
    m << ":" << node.Mark().line + 1 << ":" << node.Mark().column + 1;
  m << ": " << key << ": ";
  return m.str();
}

// "-0" written "0", as the mission writers do.
std::string compactNumber(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.10g", v);
  return std::string(text) == "-0" ? "0" : text;
}

bool writeMapCsv(const std::string& path, const core::FeatureMaps& maps, bool visits,
                 std::string* error) {
  const core::GridGeometry& g = maps.geometry();
  const auto cells = static_cast<std::size_t>(g.cellCount());
  if (maps.visitLayer().size() < cells || maps.featureLayer().size() < cells) {
    *error = "cannot write '" + path + "': map layer smaller than its geometry";
    return false;
  }
  std::string out =
      "# rows=" + std::to_string(g.rows()) + " cols=" + std::to_string(g.cols()) +
      " cell_size_m=" + compactNumber(g.cellSize_m()) +
      " west_m=" + compactNumber(g.zone().west_m) + " south_m=" + compactNumber(g.zone().south_m) +
      " layer=" + (visits ? "visits" : "features") + " order=north_row_first,west_col_first\n";
  for (int row = g.rows() - 1; row >= 0; --row) {
    for (int col = 0; col < g.cols(); ++col) {
      const auto i = static_cast<std::size_t>(g.index(core::Cell{col, row}));
      const unsigned v = visits ? maps.visitLayer()[i] : (maps.featureLayer()[i] != 0 ? 1U : 0U);
      out += (col > 0 ? "," : "") + std::to_string(v);
    }
    out += '\n';
  }
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << out;
  f.close();
  if (!f) {
    *error = "cannot write '" + path + "'";
    return false;
  }
  return true;
}

}  // namespace

bool loadMissionBehavior(const std::string& path,
                         const std::vector<std::pair<std::string, std::string>>& overrides,
                         MissionBehavior* out, std::vector<std::string>* errors) {
  const std::size_t before = errors->size();
  YAML::Node root;
  std::string error;
  if (!config::loadYamlMapFile(path, "mission file", &root, &error)) {
    errors->push_back(error);
    return false;
  }
  for (const auto& [key, value] : overrides) {
    if (!config::applyYamlOverride(root, key, value, "overrides:", &error))
      errors->push_back(error);
  }
  if (errors->size() != before) return false;

  // duration_s: the mission timer, within the mission loader's range.
  const YAML::Node duration = root["duration_s"];
  if (duration) {
    double v = 0.0;
    if (!duration.IsScalar() || !YAML::convert<double>::decode(duration, v) ||
        duration.Tag() == "!") {
      errors->push_back(at(path, duration, "duration_s") + "must be a number");
    } else if (!std::isfinite(v) || v < 1.0 || v > 30.0 * 86400.0) {
      errors->push_back(at(path, duration, "duration_s") + "value " + duration.Scalar() +
                        " is outside [1, 2.592e+06]");
    } else {
      out->duration_s = v;
    }
  }

  // behavior: {config: FILE, overrides: {...}}.
  std::string config_file = "config/trench_finder.yaml";
  YAML::Node over;
  const YAML::Node b = root["behavior"];
  if (b && !b.IsNull() && !b.IsMap()) {
    errors->push_back(at(path, b, "behavior") + "must be a map");
  } else if (b && b.IsMap()) {
    for (const auto& kv : b) {
      const std::string key = kv.first.as<std::string>("");
      if (key == "config" && kv.second.IsScalar()) {
        config_file = kv.second.Scalar();
      } else if (key == "config") {
        errors->push_back(at(path, kv.second, "behavior.config") + "must be a string");
      } else if (key == "overrides") {
        over = kv.second;
        if (!over.IsNull() && !over.IsMap()) {
          errors->push_back(at(path, over, "behavior.overrides") + "must be a map");
        }
      } else {
        errors->push_back(at(path, kv.first, "behavior." + key) +
                          "unknown key (allowed: config, overrides)");
      }
    }
  }
  out->behavior_source = config::resolvePathBeside(config_file, path);
  YAML::Node behavior_root;
  try {
    behavior_root = YAML::LoadFile(out->behavior_source);
  } catch (const YAML::Exception& e) {
    errors->push_back(out->behavior_source + ": cannot read behavior config: " + e.msg);
    return false;
  }
  if (behavior_root.IsNull()) behavior_root = YAML::Node(YAML::NodeType::Map);
  if (over && over.IsMap()) mergeYaml(behavior_root, over);
  const config::LoadResult loaded = config::loadConfigNode(
      behavior_root, out->behavior_source + " (with overrides from " + path + ")");
  for (const std::string& e : loaded.errors) errors->push_back(e);
  out->config = loaded.config;
  // As the headless runner: the mission duration is the battery budget.
  out->config.safety.mission_time_limit_s = out->duration_s;
  return errors->size() == before;
}

bool writeBehaviorMaps(const std::string& dir, const core::FeatureMaps& maps, std::string* error) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    *error = "cannot create " + dir + ": " + ec.message();
    return false;
  }
  const bool features = writeMapCsv(dir + "/feature_map.csv", maps, false, error);
  const bool visits = writeMapCsv(dir + "/visitation_map.csv", maps, true, error);
  return features && visits;
}

}  // namespace trench_finder::ros1
