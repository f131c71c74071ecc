// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/mission_config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "trench_finder/config/config_yaml.h"
#include "trench_finder/core/frames.h"

namespace trench_finder::mission {
namespace {

namespace fs = std::filesystem;

constexpr double kDegToRad = core::kPi / 180.0;

// Reads one YAML map with strict key checking; every problem lands in `errors`.
class Section {
 public:
  Section(const YAML::Node& node, std::string path, std::string file,
          std::vector<std::string>* errors)
      : node_(node), path_(std::move(path)), file_(std::move(file)), errors_(errors) {
    if (node_ && !node_.IsNull() && !node_.IsMap()) {
      error(node_, "", "must be a map");
      valid_ = false;
    }
  }

  [[nodiscard]] bool present() const { return valid_ && node_ && !node_.IsNull(); }

  /// Call after reading the section: every key that no reader asked for is
  /// reported as unknown (the readers below record the keys they accept).
  void checkUnknown() const {
    if (!present()) return;
    for (const auto& kv : node_) {
      const std::string key = kv.first.as<std::string>("");
      if (known_.count(key) == 0) {
        std::string list;
        for (const auto& a : known_) list += (list.empty() ? "" : ", ") + a;
        error(kv.first, key, "unknown key (allowed: " + list + ")");
      }
    }
  }

  void number(const std::string& key, double* out, double min, double max) {
    known_.insert(key);
    if (!present() || !node_[key]) return;
    const YAML::Node v = node_[key];
    double value = 0.0;
    if (!v.IsScalar() || !YAML::convert<double>::decode(v, value) || v.Tag() == "!") {
      error(v, key, "must be a number");
      return;
    }
    if (!std::isfinite(value) || value < min || value > max) {
      std::ostringstream m;
      m << "value " << v.Scalar() << " is outside [" << min << ", " << max << "]";
      error(v, key, m.str());
      return;
    }
    *out = value;
  }

  void integer(const std::string& key, std::uint64_t* out) {
    known_.insert(key);
    if (!present() || !node_[key]) return;
    const YAML::Node v = node_[key];
    std::uint64_t value = 0;
    if (!v.IsScalar() || !YAML::convert<std::uint64_t>::decode(v, value)) {
      error(v, key, "must be a non-negative integer");
      return;
    }
    *out = value;
  }

  void boolean(const std::string& key, bool* out) {
    known_.insert(key);
    if (!present() || !node_[key]) return;
    const YAML::Node v = node_[key];
    bool value = false;
    if (!v.IsScalar() || !YAML::convert<bool>::decode(v, value)) {
      error(v, key, "must be true or false");
      return;
    }
    *out = value;
  }

  void string(const std::string& key, std::string* out) {
    known_.insert(key);
    if (!present() || !node_[key]) return;
    const YAML::Node v = node_[key];
    if (!v.IsScalar()) {
      error(v, key, "must be a string");
      return;
    }
    *out = v.Scalar();
  }

  [[nodiscard]] Section child(const std::string& key) const {
    known_.insert(key);
    return Section(present() ? node_[key] : YAML::Node(), dotted(key), file_, errors_);
  }
  /// The key's node; undefined (false) when the key or this section is absent (a
  /// default-constructed YAML::Node is a defined null, true).
  [[nodiscard]] YAML::Node node(const std::string& key) const {
    known_.insert(key);
    return present() ? node_[key] : YAML::Node(YAML::NodeType::Undefined);
  }
  [[nodiscard]] const YAML::Node& self() const { return node_; }

  void error(const YAML::Node& at, const std::string& key, const std::string& message) const {
    std::ostringstream m;
    m << file_;
    if (at && !at.Mark().is_null()) m << ":" << at.Mark().line + 1 << ":" << at.Mark().column + 1;
    m << ": " << dotted(key) << ": " << message;
    errors_->push_back(m.str());
  }
  [[nodiscard]] std::string dotted(const std::string& key) const {
    if (key.empty()) return path_.empty() ? "(root)" : path_;
    return path_.empty() ? key : path_ + "." + key;
  }

 private:
  YAML::Node node_;
  std::string path_;
  std::string file_;
  std::vector<std::string>* errors_;
  bool valid_ = true;
  mutable std::set<std::string> known_;  // keys some reader accepted
};

// Deep-merges `over` into `base` (maps merge key by key, anything else replaces).
void merge(YAML::Node base, const YAML::Node& over) {
  if (!over.IsMap() || !base.IsMap()) return;
  for (const auto& kv : over) {
    const std::string key = kv.first.as<std::string>("");
    if (kv.second.IsMap() && base[key] && base[key].IsMap()) {
      merge(base[key], kv.second);
    } else {
      base[key] = kv.second;
    }
  }
}

void readPoseNE(Section s, core::Pose2* pose) {
  if (!s.present()) return;
  double north = pose->position_m.y();
  double east = pose->position_m.x();
  double compass_deg = core::compassFromYaw(pose->heading_rad) / kDegToRad;
  if (!s.node("north_m") || !s.node("east_m")) {
    s.error(s.self(), "", "needs both north_m and east_m");
  }
  s.number("north_m", &north, -1e7, 1e7);
  s.number("east_m", &east, -1e7, 1e7);
  s.number("compass_heading_deg", &compass_deg, -360.0, 360.0);
  s.checkUnknown();
  pose->position_m = core::fromNorthEast(north, east);
  pose->heading_rad = core::yawFromCompass(compass_deg * kDegToRad);
}

// The world keys of a procedural world (sim::ProceduralWorldParams; docs/MISSIONS.md).
constexpr const char* kProceduralKeys[] = {"seed",
                                           "level_m",
                                           "floor_depth_min_m",
                                           "floor_depth_max_m",
                                           "floor_clearance_m",
                                           "trench_count_min",
                                           "trench_count_max",
                                           "trench_width_min_m",
                                           "trench_width_max_m",
                                           "trench_length_min_m",
                                           "trench_length_max_m",
                                           "coasts",
                                           "islands"};

void count(Section* s, const char* key, int* out, int max) {
  double v = *out;
  s->number(key, &v, 0.0, max);
  if (s->node(key) && v != std::floor(v)) {
    s->error(s->node(key), key, "must be a whole number");
    return;
  }
  *out = static_cast<int>(v);
}

void readProceduralKeys(Section* w, WorldConfig* world) {
  sim::ProceduralWorldParams& p = world->procedural;
  w->integer("seed", &world->seed);
  w->number("level_m", &p.level_m, 0.1, 1e4);
  w->number("floor_depth_min_m", &p.floor_depth_min_m, 0.0, 1e4);
  w->number("floor_depth_max_m", &p.floor_depth_max_m, 0.0, 1e4);
  w->number("floor_clearance_m", &p.floor_clearance_m, 0.0, 1e4);
  count(w, "trench_count_min", &p.trench_count_min, 8);
  count(w, "trench_count_max", &p.trench_count_max, 8);
  w->number("trench_width_min_m", &p.trench_width_min_m, 1.0, 1e4);
  w->number("trench_width_max_m", &p.trench_width_max_m, 1.0, 1e4);
  w->number("trench_length_min_m", &p.trench_length_min_m, 1.0, 1e5);
  w->number("trench_length_max_m", &p.trench_length_max_m, 1.0, 1e5);
  w->boolean("coasts", &p.coasts);
  w->boolean("islands", &p.islands);
}

}  // namespace

MissionLoadResult loadMission(const std::string& path,
                              const std::vector<std::pair<std::string, std::string>>& overrides) {
  MissionLoadResult result;
  MissionConfig& m = result.config;
  std::vector<std::string>& errors = result.errors;
  m.source_path = path;

  YAML::Node root;
  {
    std::string error;
    if (!config::loadYamlMapFile(path, "mission file", &root, &error)) {
      errors.push_back(error);
      return result;
    }
  }
  for (const auto& [key, value] : overrides) {
    std::string error;
    if (!config::applyYamlOverride(root, key, value, "--set", &error)) errors.push_back(error);
  }
  if (!errors.empty()) return result;

  Section top(root, "", path, &errors);
  top.string("name", &m.name);
  if (m.name.empty()) m.name = fs::path(path).stem().string();
  top.string("description", &m.description);
  top.number("duration_s", &m.duration_s, 1.0, 30.0 * 86400.0);
  top.integer("seed", &m.seed);

  // World.
  {
    Section w = top.child("world");
    std::string type = "charles_basin";
    std::string file;
    std::string origin = "lower_left";
    std::string values = "depth";
    w.string("type", &type);
    w.string("path", &file);
    w.string("origin", &origin);
    w.string("values", &values);
    w.boolean("elevation", &m.world.elevation);
    w.string("variable", &m.world.variable);
    readProceduralKeys(&w, &m.world);
    w.checkUnknown();
    if (type != "procedural") {
      for (const char* key : kProceduralKeys) {
        if (w.node(key)) w.error(w.node(key), key, "only with type: procedural");
      }
    }
    // The value convention: asc and raster files (a sidecar's values are depth).
    if (w.node("values")) {
      if (values != "depth" && values != "elevation") {
        w.error(w.node("values"), "values", "'" + values + "' is not one of depth, elevation");
      } else if (w.node("elevation") && m.world.elevation != (values == "elevation")) {
        w.error(w.node("elevation"), "elevation", "contradicts values: " + values);
      } else {
        m.world.elevation = values == "elevation";
      }
    }
    if (type != "asc" && type != "raster") {
      for (const char* key : {"values", "elevation"}) {
        if (w.node(key)) w.error(w.node(key), key, "only with type: asc or raster");
      }
    }
    if (type != "raster" && w.node("variable")) {
      w.error(w.node("variable"), "variable", "only with type: raster");
    }
    if (type == "procedural") {
      m.world.type = WorldConfig::Type::kProcedural;
      if (w.node("path")) w.error(w.node("path"), "path", "not used by a procedural world");
    } else if (type == "charles_basin") {
      m.world.type = WorldConfig::Type::kCharlesBasin;
    } else if (type == "grid" || type == "asc" || type == "raster") {
      m.world.type = type == "grid"  ? WorldConfig::Type::kGrid
                     : type == "asc" ? WorldConfig::Type::kAsc
                                     : WorldConfig::Type::kRaster;
      if (file.empty()) {
        w.error(w.self(), "path", "a " + type + " world needs a path");
      } else {
        m.world.path = config::resolvePathBeside(file, path);
        if (!fs::exists(m.world.path)) w.error(w.node("path"), "path", "no such file: " + file);
      }
    } else {
      w.error(w.node("type"), "type",
              "'" + type + "' is not one of charles_basin, grid, asc, raster, procedural");
    }
    if (origin == "lower_left" || origin == "native") {
      m.world.lower_left_origin = origin == "lower_left";
    } else {
      w.error(w.node("origin"), "origin", "'" + origin + "' is not one of lower_left, native");
    }
  }

  // Behavior: a trench_finder config file plus overrides.
  {
    Section b = top.child("behavior");
    std::string config_file = "config/trench_finder.yaml";
    b.string("config", &config_file);
    const YAML::Node over = b.node("overrides");
    b.checkUnknown();
    m.behavior_source = config::resolvePathBeside(config_file, path);
    YAML::Node behavior_root;
    try {
      behavior_root = YAML::LoadFile(m.behavior_source);
    } catch (const YAML::Exception& e) {
      errors.push_back(m.behavior_source + ": cannot read behavior config: " + e.msg);
    }
    if (behavior_root.IsDefined()) {
      if (behavior_root.IsNull()) behavior_root = YAML::Node(YAML::NodeType::Map);
      if (over && !over.IsNull()) {
        if (!over.IsMap()) {
          b.error(over, "overrides", "must be a map");
        } else {
          merge(behavior_root, over);
        }
      }
      const config::LoadResult loaded = config::loadConfigNode(
          behavior_root, m.behavior_source + " (with overrides from " + path + ")");
      for (const auto& e : loaded.errors) errors.push_back(e);
      m.behavior = loaded.config;
    }
  }

  // Start pose.
  m.start.position_m = m.behavior.mission.search_origin_m;
  readPoseNE(top.child("start"), &m.start);

  // Vehicle.
  {
    Section v = top.child("vehicle");
    v.number("min_speed_mps", &m.vehicle.min_speed_mps, 0.0, 10.0);
    v.number("max_speed_mps", &m.vehicle.max_speed_mps, 0.01, 10.0);
    v.number("turning_radius_m", &m.vehicle.turning_radius_m, 0.1, 1000.0);
    v.number("speed_time_constant_s", &m.vehicle.speed_time_constant_s, 0.01, 600.0);
    v.number("yaw_time_constant_s", &m.vehicle.yaw_time_constant_s, 0.01, 600.0);
    v.number("heading_gain_per_s", &m.vehicle.heading_gain_per_s, 0.01, 100.0);
    v.number("depth_rate_mps", &m.vehicle.depth_rate_mps, 0.0, 10.0);
    v.checkUnknown();
    if (m.vehicle.min_speed_mps > m.vehicle.max_speed_mps) {
      v.error(v.node("min_speed_mps"), "min_speed_mps", "is above max_speed_mps");
    }
    m.vehicle.cruise_speed_mps = m.behavior.mission.cruise_speed_mps;
  }

  // Navigation.
  {
    Section n = top.child("navigation");
    double heading_bias_deg = 0.0;
    double heading_noise_deg = 0.0;
    n.number("heading_bias_deg", &heading_bias_deg, -180.0, 180.0);
    n.number("heading_noise_deg", &heading_noise_deg, 0.0, 90.0);
    n.number("speed_bias_mps", &m.navigation.speed_bias_mps, -5.0, 5.0);
    n.number("speed_noise_mps", &m.navigation.speed_noise_mps, 0.0, 5.0);
    n.number("depth_noise_m", &m.navigation.depth_noise_m, 0.0, 10.0);
    m.navigation.heading_bias_rad = heading_bias_deg * kDegToRad;
    m.navigation.heading_noise_rad = heading_noise_deg * kDegToRad;
    Section f = n.child("fixes");
    if (f.present()) m.navigation.fixes_enabled = true;
    f.boolean("enabled", &m.navigation.fixes_enabled);
    f.number("interval_s", &m.navigation.fix_interval_s, 0.1, 86400.0);
    f.number("noise_m", &m.navigation.fix_noise_m, 0.0, 1000.0);
    f.number("miss_probability", &m.navigation.fix_miss_probability, 0.0, 1.0);
    f.number("outlier_probability", &m.navigation.fix_outlier_probability, 0.0, 1.0);
    f.number("outlier_scale_m", &m.navigation.fix_outlier_scale_m, 0.0, 1e5);
    f.number("gate_m", &m.navigation.fix_gate_m, 0.0, 1e5);
    f.checkUnknown();
    n.checkUnknown();
  }

  // Currents (unsensed).
  {
    Section c = top.child("current");
    double north = 0.0;
    double east = 0.0;
    c.number("north_mps", &north, -10.0, 10.0);
    c.number("east_mps", &east, -10.0, 10.0);
    m.current.constant_mps = core::fromNorthEast(north, east);
    c.number("shear_east_per_north_per_s", &m.current.shear_east_per_north_per_s, -1.0, 1.0);
    c.number("shear_reference_north_m", &m.current.shear_reference_north_m, -1e7, 1e7);
    Section g = c.child("gyre");
    double gn = 0.0;
    double ge = 0.0;
    g.number("centre_north_m", &gn, -1e7, 1e7);
    g.number("centre_east_m", &ge, -1e7, 1e7);
    m.current.gyre_centre_m = core::fromNorthEast(gn, ge);
    g.number("radius_m", &m.current.gyre_radius_m, 0.0, 1e6);
    g.number("peak_speed_mps", &m.current.gyre_peak_speed_mps, -10.0, 10.0);
    g.checkUnknown();
    c.checkUnknown();
  }

  // Altimeter.
  {
    Section a = top.child("altimeter");
    double half_angle_deg = m.altimeter.beam_half_angle_rad / kDegToRad;
    a.number("sample_rate_hz", &m.altimeter.sample_rate_hz, 0.01, 100.0);
    a.number("beam_half_angle_deg", &half_angle_deg, 0.0, 45.0);
    a.number("noise_sigma_m", &m.altimeter.noise_sigma_m, 0.0, 10.0);
    a.number("dropout_probability", &m.altimeter.dropout_probability, 0.0, 1.0);
    a.number("outlier_probability", &m.altimeter.outlier_probability, 0.0, 1.0);
    a.number("max_range_m", &m.altimeter.max_range_m, 0.1, 1000.0);
    double rings = m.altimeter.footprint_rings;
    a.number("footprint_rings", &rings, 0.0, 8.0);
    m.altimeter.footprint_rings = static_cast<int>(rings);
    m.altimeter.beam_half_angle_rad = half_angle_deg * kDegToRad;
    a.checkUnknown();
  }

  // Outputs.
  {
    Section o = top.child("output");
    o.number("record_interval_s", &m.output.record_interval_s, 0.01, 3600.0);
    o.number("target_level_m", &m.output.target_level_m, -1e4, 1e4);
    const YAML::Node times = o.node("coverage_times_h");
    if (times) {
      if (!times.IsSequence()) {
        o.error(times, "coverage_times_h", "must be a list of hours");
      } else {
        m.output.coverage_times_h.clear();
        for (const auto& t : times) {
          double h = 0.0;
          if (!t.IsScalar() || !YAML::convert<double>::decode(t, h) || !(h > 0.0)) {
            o.error(t, "coverage_times_h", "entries must be positive numbers of hours");
          } else {
            m.output.coverage_times_h.push_back(h);
          }
        }
      }
    }
    Section near = o.child("target_near");
    if (near.present()) {
      core::Pose2 p;
      readPoseNE(near, &p);
      m.output.target_near_m = p.position_m;
    }
    o.checkUnknown();
  }
  // The behavior's detection threshold is the target by default.
  if (!top.node("output") || !top.child("output").node("target_level_m")) {
    m.output.target_level_m = m.behavior.detection.threshold;
  }
  // A procedural world is built around the target level unless it names its own.
  if (m.world.type == WorldConfig::Type::kProcedural) {
    Section w = top.child("world");
    if (!w.node("level_m")) m.world.procedural.level_m = m.output.target_level_m;
    const std::string problem = sim::checkProceduralWorldParams(m.world.procedural);
    if (!problem.empty()) {
      const std::string key = problem.substr(0, problem.find(':'));
      const YAML::Node at = w.node(key);
      std::ostringstream message;
      message << problem.substr(std::min(problem.size(), key.size() + 2));
      if (key == "level_m" && !at) {
        message << " (level_m is output.target_level_m's " << m.world.procedural.level_m << " m)";
      }
      w.error(at ? at : w.self(), key, message.str());
    }
  }

  top.checkUnknown();
  return result;
}

}  // namespace trench_finder::mission
