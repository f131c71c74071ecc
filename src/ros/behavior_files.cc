// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/ros/behavior_files.h"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "trench_finder/config/config_yaml.h"
#include "trench_finder/config/mission_behavior.h"
#include "trench_finder/config/yaml_schema.h"

namespace trench_finder::ros1 {
namespace {

namespace fs = std::filesystem;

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

  // The mission loader's declarations of duration_s and behavior (config/mission_behavior.h);
  // the other keys (world, start, vehicle, ...) are the simulator's, checked by its loader.
  config::schema::Context ctx(path);
  ctx.setTopLevelName("(root)");
  for (const auto& [key, value] : overrides) {
    ctx.addOrigin(key, "overrides: " + key + "=" + value, false);
  }
  double duration_s = out->duration_s;
  config::MissionBehaviorSection section;
  const config::schema::Key keys =
      config::schema::section(
          "", {config::missionDurationSchema(&duration_s), config::missionBehaviorSchema(&section)})
          .anyKey([](config::schema::Context& /*ctx*/, const YAML::Node& /*value*/,
                     const std::string& /*key*/, const YAML::Mark& /*mark*/) { return true; });
  (void)config::schema::check(keys, root, "", &ctx);
  for (const std::string& e : ctx.errors()) errors->push_back(e);
  if (errors->size() != before) return false;
  out->duration_s = duration_s;

  const config::LoadResult loaded = config::loadMissionBehaviorConfig(
      section, path, config::behaviorOverrideOrigins(overrides, "overrides:"),
      &out->behavior_source);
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
