// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/mission_config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "trench_finder/config/config_yaml.h"
#include "trench_finder/config/input_file.h"
#include "trench_finder/config/mission_behavior.h"
#include "trench_finder/config/yaml_schema.h"
#include "trench_finder/core/frames.h"
#include "trench_finder/mission/output_writers.h"

namespace trench_finder::mission {
namespace {

namespace fs = std::filesystem;

constexpr double kDegToRad = core::kPi / 180.0;

using config::schema::boolean;
using config::schema::Context;
using config::schema::custom;
using config::schema::integer;
using config::schema::Key;
using config::schema::number;
using config::schema::section;
using config::schema::text;
using config::schema::unsigned64;

// A pose in the paper's notation: {north_m, east_m, compass_heading_deg}, both positions
// required when the map is given.
struct PoseNE {
  double north = 0.0;
  double east = 0.0;
  double compass_deg = 0.0;
};

Key poseSection(std::string name, PoseNE* p) {
  return section(std::move(name),
                 {
                     number("north_m", &p->north).within(-1e7, 1e7).unit("m").doc("north"),
                     number("east_m", &p->east).within(-1e7, 1e7).unit("m").doc("east"),
                     number("compass_heading_deg", &p->compass_deg)
                         .within(-360.0, 360.0)
                         .unit("deg")
                         .doc("heading, clockwise from North"),
                 })
      .requireAll({"north_m", "east_m"}, "needs both north_m and east_m");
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

// What the schema reads before the cross-field rules of loadMission().
struct Scratch {
  std::string world_type = "charles_basin";
  std::string world_path;
  std::string world_origin = "lower_left";
  std::string world_values = "depth";
  config::MissionBehaviorSection behavior;
  PoseNE start;
  bool fixes_enabled = false;
  double heading_bias_deg = 0.0;
  double heading_noise_deg = 0.0;
  double current_north = 0.0;
  double current_east = 0.0;
  double gyre_north = 0.0;
  double gyre_east = 0.0;
  double beam_half_angle_deg = 0.0;
  std::vector<double> coverage_times_h;
  PoseNE target_near;
};

// Every key of a mission file, declared once (type, range, unit); bound to `m` and `s`.
Key missionSchema(MissionSpec* m, Scratch* s) {
  sim::ProceduralWorldParams& p = m->world.procedural;
  sim::VehicleParams& v = m->vehicle;
  sim::NavigationParams& n = m->navigation;
  return section(
      "",
      {
          text("name", &m->name).doc("the mission's name (default: the file's stem)"),
          text("description", &m->description),
          config::missionDurationSchema(&m->duration_s),
          unsigned64("seed", &m->seed).doc("the run's random seed"),
          section("world",
                  {
                      text("type", &s->world_type),
                      text("path", &s->world_path),
                      text("origin", &s->world_origin),
                      text("values", &s->world_values),
                      boolean("elevation", &m->world.elevation),
                      text("variable", &m->world.variable),
                      unsigned64("seed", &m->world.seed),
                      number("level_m", &p.level_m).within(0.1, 1e4).unit("m"),
                      number("floor_depth_min_m", &p.floor_depth_min_m).within(0.0, 1e4),
                      number("floor_depth_max_m", &p.floor_depth_max_m).within(0.0, 1e4),
                      number("floor_clearance_m", &p.floor_clearance_m).within(0.0, 1e4),
                      integer("trench_count_min", &p.trench_count_min).within(0, 8),
                      integer("trench_count_max", &p.trench_count_max).within(0, 8),
                      number("trench_width_min_m", &p.trench_width_min_m).within(1.0, 1e4),
                      number("trench_width_max_m", &p.trench_width_max_m).within(1.0, 1e4),
                      number("trench_length_min_m", &p.trench_length_min_m).within(1.0, 1e5),
                      number("trench_length_max_m", &p.trench_length_max_m).within(1.0, 1e5),
                      boolean("coasts", &p.coasts),
                      boolean("islands", &p.islands),
                  }),
          config::missionBehaviorSchema(&s->behavior),
          poseSection("start", &s->start),
          section("vehicle",
                  {
                      number("min_speed_mps", &v.min_speed_mps).within(0.0, 10.0),
                      number("max_speed_mps", &v.max_speed_mps).within(0.01, 10.0),
                      number("turning_radius_m", &v.turning_radius_m).within(0.1, 1000.0),
                      number("speed_time_constant_s", &v.speed_time_constant_s).within(0.01, 600.0),
                      number("yaw_time_constant_s", &v.yaw_time_constant_s).within(0.01, 600.0),
                      number("heading_gain_per_s", &v.heading_gain_per_s).within(0.01, 100.0),
                      number("depth_rate_mps", &v.depth_rate_mps).within(0.0, 10.0),
                  }),
          section(
              "navigation",
              {
                  number("heading_bias_deg", &s->heading_bias_deg).within(-180.0, 180.0),
                  number("heading_noise_deg", &s->heading_noise_deg).within(0.0, 90.0),
                  number("speed_bias_mps", &n.speed_bias_mps).within(-5.0, 5.0),
                  number("speed_noise_mps", &n.speed_noise_mps).within(0.0, 5.0),
                  number("depth_noise_m", &n.depth_noise_m).within(0.0, 10.0),
                  section("fixes",
                          {
                              boolean("enabled", &s->fixes_enabled),
                              number("interval_s", &n.fix_interval_s).within(0.1, 86400.0),
                              number("noise_m", &n.fix_noise_m).within(0.0, 1000.0),
                              number("miss_probability", &n.fix_miss_probability).within(0.0, 1.0),
                              number("outlier_probability", &n.fix_outlier_probability)
                                  .within(0.0, 1.0),
                              number("outlier_scale_m", &n.fix_outlier_scale_m).within(0.0, 1e5),
                              number("gate_m", &n.fix_gate_m).within(0.0, 1e5),
                          }),
              }),
          section("current",
                  {
                      number("north_mps", &s->current_north).within(-10.0, 10.0),
                      number("east_mps", &s->current_east).within(-10.0, 10.0),
                      number("shear_east_per_north_per_s", &m->current.shear_east_per_north_per_s)
                          .within(-1.0, 1.0),
                      number("shear_reference_north_m", &m->current.shear_reference_north_m)
                          .within(-1e7, 1e7),
                      section("gyre",
                              {
                                  number("centre_north_m", &s->gyre_north).within(-1e7, 1e7),
                                  number("centre_east_m", &s->gyre_east).within(-1e7, 1e7),
                                  number("radius_m", &m->current.gyre_radius_m).within(0.0, 1e6),
                                  number("peak_speed_mps", &m->current.gyre_peak_speed_mps)
                                      .within(-10.0, 10.0),
                              }),
                  }),
          section(
              "altimeter",
              {
                  number("sample_rate_hz", &m->altimeter.sample_rate_hz).within(0.01, 100.0),
                  number("beam_half_angle_deg", &s->beam_half_angle_deg).within(0.0, 45.0),
                  number("noise_sigma_m", &m->altimeter.noise_sigma_m).within(0.0, 10.0),
                  number("dropout_probability", &m->altimeter.dropout_probability).within(0.0, 1.0),
                  number("outlier_probability", &m->altimeter.outlier_probability).within(0.0, 1.0),
                  number("max_range_m", &m->altimeter.max_range_m).within(0.1, 1000.0),
                  integer("footprint_rings", &m->altimeter.footprint_rings).within(0, 8),
              }),
          section("faults",
                  {
                      number("altimeter_nan_probability", &m->faults.altimeter_nan_probability)
                          .within(0.0, 1.0)
                          .doc("per altimeter sample: flagged valid with a NaN range"),
                      number("nav_jump_probability", &m->faults.nav_jump_probability)
                          .within(0.0, 1.0)
                          .doc("per navigation sample: the position reported nav_jump_m off"),
                      number("nav_jump_m", &m->faults.nav_jump_m).within(0.0, 1e5).unit("m"),
                      number("nav_stuck_probability", &m->faults.nav_stuck_probability)
                          .within(0.0, 1.0)
                          .doc("per navigation sample: the output frozen for nav_stuck_s"),
                      number("nav_stuck_s", &m->faults.nav_stuck_s).within(0.0, 3600.0).unit("s"),
                      number("tick_miss_probability", &m->faults.tick_miss_probability)
                          .within(0.0, 1.0)
                          .doc("per control tick: the behavior does not run"),
                      number("tick_late_probability", &m->faults.tick_late_probability)
                          .within(0.0, 1.0)
                          .doc("per control tick: its samples arrive one tick late"),
                  }),
          section(
              "output",
              {
                  number("record_interval_s", &m->output.record_interval_s).within(0.01, 3600.0),
                  number("target_level_m", &m->output.target_level_m).within(-1e4, 1e4),
                  custom("coverage_times_h",
                         [s](Context& ctx, const YAML::Node& times, const std::string& key,
                             const YAML::Mark& mark) {
                           if (!times.IsSequence()) {
                             ctx.error(mark, key, "must be a list of hours");
                             return false;
                           }
                           bool ok = true;
                           s->coverage_times_h.clear();
                           for (const auto& t : times) {
                             double h = 0.0;
                             Context quiet(ctx.source());
                             if (!config::schema::readNumber(quiet, t, key, t.Mark(), &h) ||
                                 !(h > 0.0)) {
                               ctx.error(t.Mark(), key,
                                         "entries must be positive numbers of hours");
                               ok = false;
                             } else if (!s->coverage_times_h.empty() &&
                                        !(h > s->coverage_times_h.back())) {
                               // Each time labels one column of the coverage table.
                               ctx.error(t.Mark(), key,
                                         "entries must increase (each once): " +
                                             formatString("%g h", h) + " after " +
                                             formatString("%g h", s->coverage_times_h.back()));
                               ok = false;
                             } else {
                               s->coverage_times_h.push_back(h);
                             }
                           }
                           return ok;
                         }),
                  poseSection("target_near", &s->target_near),
              }),
      });
}

// A node given (not absent, not null). Safe on the invalid node of a missing key.
bool given(const YAML::Node& n) { return n.IsDefined() && !n.IsNull(); }

}  // namespace

std::vector<std::string> worldFiles(const WorldConfig& world) {
  using Type = WorldConfig::Type;
  if (world.type == Type::kCharlesBasin || world.type == Type::kProcedural) return {};
  std::vector<std::string> files{world.path};
  std::error_code ec;
  if (world.type != Type::kGrid || !fs::is_regular_file(world.path, ec)) return files;
  try {
    const YAML::Node sidecar = YAML::LoadFile(world.path);
    const YAML::Node named = sidecar["files"];
    if (!named.IsMap()) return files;
    for (const char* key : {"float32_tiff", "uint16_png"}) {
      if (!named[key].IsScalar()) continue;
      const fs::path p = fs::path(world.path).parent_path() / named[key].as<std::string>();
      if (fs::is_regular_file(p, ec)) files.push_back(p.lexically_normal().string());
    }
  } catch (const std::exception&) {  // the world's loader reports it when the world is loaded
  }
  return files;
}

MissionLoadResult loadMission(const std::string& path,
                              const std::vector<std::pair<std::string, std::string>>& overrides) {
  MissionLoadResult result;
  MissionSpec& m = result.config;
  m.source_path = path;

  YAML::Node root;
  {
    std::string error;
    if (!config::loadYamlMapFile(path, "mission file", &root, &error)) {
      result.errors.push_back(error);
      return result;
    }
  }
  for (const auto& [key, value] : overrides) {
    std::string error;
    if (!config::applyYamlOverride(root, key, value, "--set", &error)) {
      result.errors.push_back(error);
    }
  }
  if (!result.errors.empty()) return result;

  Context ctx(path);
  ctx.setTopLevelName("(root)");
  for (const auto& [key, value] : overrides)
    ctx.addOrigin(key, "--set " + key + "=" + value, false);
  const std::vector<config::ValueOrigin> behavior_origins =
      config::behaviorOverrideOrigins(overrides, "--set");

  Scratch s;
  s.start.compass_deg = core::compassFromYaw(m.start.heading_rad) / kDegToRad;
  s.beam_half_angle_deg = m.altimeter.beam_half_angle_rad / kDegToRad;
  s.coverage_times_h = m.output.coverage_times_h;
  {
    const Key keys = missionSchema(&m, &s);
    (void)config::schema::check(keys, root, "", &ctx);
  }
  // An error at a key: at its line (or its section's) in the file, or at its --set argument.
  auto fail = [&ctx](const std::string& key, const std::string& message) {
    ctx.error(ctx.markFor(key), key, message);
  };
  if (m.name.empty()) m.name = fs::path(path).stem().string();

  const YAML::Node& croot = root;  // (const: lookups must not add keys)

  // World.
  {
    const std::string& type = s.world_type;
    if (type != "procedural") {
      for (const char* key : kProceduralKeys) {
        const std::string k = std::string("world.") + key;
        if (ctx.has(k)) fail(k, "only with type: procedural");
      }
    }
    // The value convention: asc and raster files (a sidecar's values are depth).
    if (ctx.has("world.values")) {
      const std::string& values = s.world_values;
      if (values != "depth" && values != "elevation") {
        fail("world.values", "'" + values + "' is not one of depth, elevation");
      } else if (ctx.has("world.elevation") && m.world.elevation != (values == "elevation")) {
        fail("world.elevation", "contradicts values: " + values);
      } else {
        m.world.elevation = values == "elevation";
      }
    }
    if (type != "asc" && type != "raster") {
      for (const char* key : {"values", "elevation"}) {
        const std::string k = std::string("world.") + key;
        if (ctx.has(k)) fail(k, "only with type: asc or raster");
      }
    }
    if (type != "raster" && ctx.has("world.variable")) {
      fail("world.variable", "only with type: raster");
    }
    if (type == "procedural") {
      m.world.type = WorldConfig::Type::kProcedural;
      if (ctx.has("world.path")) fail("world.path", "not used by a procedural world");
    } else if (type == "charles_basin") {
      m.world.type = WorldConfig::Type::kCharlesBasin;
      if (ctx.has("world.path")) fail("world.path", "not used by the charles_basin world");
    } else if (type == "grid" || type == "asc" || type == "raster") {
      m.world.type = type == "grid"  ? WorldConfig::Type::kGrid
                     : type == "asc" ? WorldConfig::Type::kAsc
                                     : WorldConfig::Type::kRaster;
      if (s.world_path.empty()) {
        fail("world.path", "a " + type + " world needs a path");
      } else {
        m.world.path = config::resolvePathBeside(s.world_path, path);
        // Not fs::exists, which throws on a path it cannot examine (a component too long).
        bool missing = false;
        const std::string problem = config::inputFileProblem(m.world.path, &missing);
        if (missing) {
          fail("world.path", "no such file: " + s.world_path);
        } else if (!problem.empty()) {
          fail("world.path", problem);
        }
      }
    } else {
      fail("world.type",
           "'" + type + "' is not one of charles_basin, grid, asc, raster, procedural");
    }
    if (s.world_origin == "lower_left" || s.world_origin == "native") {
      m.world.lower_left_origin = s.world_origin == "lower_left";
    } else {
      fail("world.origin", "'" + s.world_origin + "' is not one of lower_left, native");
    }
  }

  // Behavior: a trench_finder config file plus overrides.
  {
    const config::LoadResult loaded =
        config::loadMissionBehaviorConfig(s.behavior, path, behavior_origins, &m.behavior_source);
    for (const auto& e : loaded.errors) ctx.raw(e);
    m.behavior = loaded.config;
  }

  // Start pose.
  m.start.position_m = m.behavior.mission.search_origin_m;
  if (given(croot["start"]) && croot["start"].IsMap()) {
    m.start.position_m = core::fromNorthEast(s.start.north, s.start.east);
    m.start.heading_rad = core::yawFromCompass(s.start.compass_deg * kDegToRad);
  }

  // Vehicle.
  if (m.vehicle.min_speed_mps > m.vehicle.max_speed_mps) {
    fail("vehicle.min_speed_mps", "is above max_speed_mps");
  }
  m.vehicle.cruise_speed_mps = m.behavior.mission.cruise_speed_mps;

  // Navigation.
  m.navigation.heading_bias_rad = s.heading_bias_deg * kDegToRad;
  m.navigation.heading_noise_rad = s.heading_noise_deg * kDegToRad;
  {
    const YAML::Node nav = croot["navigation"];
    const bool fixes = given(nav) && nav.IsMap() && given(nav["fixes"]) && nav["fixes"].IsMap();
    if (fixes) m.navigation.fixes_enabled = true;
    if (ctx.has("navigation.fixes.enabled")) m.navigation.fixes_enabled = s.fixes_enabled;
  }

  // Currents (unsensed).
  m.current.constant_mps = core::fromNorthEast(s.current_north, s.current_east);
  m.current.gyre_centre_m = core::fromNorthEast(s.gyre_north, s.gyre_east);

  // Altimeter.
  m.altimeter.beam_half_angle_rad = s.beam_half_angle_deg * kDegToRad;

  // Outputs.
  m.output.coverage_times_h = s.coverage_times_h;
  {
    const YAML::Node out = croot["output"];
    if (given(out) && out.IsMap() && given(out["target_near"]) && out["target_near"].IsMap()) {
      m.output.target_near_m = core::fromNorthEast(s.target_near.north, s.target_near.east);
    }
  }
  // The behavior's detection threshold is the target by default.
  if (!ctx.has("output.target_level_m")) m.output.target_level_m = m.behavior.detection.threshold;
  // A procedural world is built around the target level unless it names its own.
  if (m.world.type == WorldConfig::Type::kProcedural) {
    if (!ctx.has("world.level_m")) m.world.procedural.level_m = m.output.target_level_m;
    const std::string problem = sim::checkProceduralWorldParams(m.world.procedural);
    if (!problem.empty()) {
      const std::string key = problem.substr(0, problem.find(':'));
      std::ostringstream message;
      message << problem.substr(std::min(problem.size(), key.size() + 2));
      if (key == "level_m" && !ctx.has("world.level_m")) {
        message << " (level_m is output.target_level_m's " << m.world.procedural.level_m << " m)";
      }
      fail("world." + key, message.str());
    }
  }

  result.errors = ctx.errors();
  if (result.ok()) {
    m.inputs.push_back(describeInput("mission", path));
    if (!m.behavior_source.empty()) {
      m.inputs.push_back(describeInput("behavior config", m.behavior_source));
    }
    for (const std::string& file : worldFiles(m.world)) {
      m.inputs.push_back(describeInput("world", file));
    }
  }
  return result;
}

}  // namespace trench_finder::mission
