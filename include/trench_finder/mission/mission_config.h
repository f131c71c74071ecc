// Copyright 2026 trench_finder developers. Apache-2.0.
//
// A mission file: the world, the behavior configuration (a trench_finder
// YAML file plus overrides), the start pose, the duration, the vehicle,
// navigation errors, currents, the altimeter and the outputs. Layout and
// every key: docs/MISSIONS.md. Positions are written in the paper's
// notation {north_m, east_m}; headings as compass degrees (clockwise from
// North); both are converted to the core frame with core/frames.h.
//
// Unknown keys, wrong types and bad values are errors naming the file, the
// line and the key. Single keys can be overridden from the command line
// (`--set key.path=value`, the value parsed as YAML) before validation.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "trench_finder/core/config.h"
#include "trench_finder/mission/provenance.h"
#include "trench_finder/sim/altimeter_model.h"
#include "trench_finder/sim/current_field.h"
#include "trench_finder/sim/fault_injector.h"
#include "trench_finder/sim/navigation_model.h"
#include "trench_finder/sim/procedural_world.h"
#include "trench_finder/sim/vehicle_model.h"

namespace trench_finder::mission {

struct WorldConfig {
  enum class Type { kCharlesBasin, kGrid, kAsc, kRaster, kProcedural };
  Type type = Type::kCharlesBasin;
  /// kGrid: the sidecar .yaml; kAsc: the .asc file; kRaster: any file GDAL reads (resolved)
  std::string path;
  bool lower_left_origin = true;
  bool elevation = false;  ///< kAsc, kRaster: the values are elevations (depth = -value)
  std::string variable;    ///< kRaster: the subdataset (netCDF / HDF5 variable) to load
  /// kProcedural: the generator's seed and parameters (sim/procedural_world.h); level_m is
  /// the world's `level_m` key, else output.target_level_m.
  std::uint64_t seed = 1;
  sim::ProceduralWorldParams procedural;
};

struct OutputConfig {
  double record_interval_s = 1.0;  ///< track.csv row spacing
  std::vector<double> coverage_times_h{1.0, 2.0, 3.0, 5.0};
  double target_level_m = 7.0;  ///< the true contour the metrics judge against
  /// When set, only the contour loop passing nearest this point is the target (a mission
  /// about one feature); otherwise every contour in the zone.
  std::optional<core::Point2> target_near_m;
};

/// A mission file, read and checked (loadMission()): the world, the behavior's configuration,
/// the start, the vehicle, the sensors and the outputs. (A spec, not a config: the behavior's
/// own `mission:` section is core::MissionConfig, behavior.mission here.)
struct MissionSpec {
  std::string name;
  std::string description;
  std::string source_path;  ///< the mission file
  WorldConfig world;
  core::TrenchFinderConfig behavior;
  std::string behavior_source;  ///< the behavior config file used
  core::Pose2 start;            ///< core frame
  double duration_s = 18000.0;
  std::uint64_t seed = 1;
  sim::VehicleParams vehicle;
  sim::NavigationParams navigation;
  sim::CurrentParams current;
  sim::AltimeterParams altimeter;
  sim::FaultParams faults;  ///< injected faults (robustness studies); none by default
  OutputConfig output;
  /// The files read, each with its SHA-256 as loadMission() read it (provenance.h): the
  /// mission file, the behavior config file, the world's file. The outputs name them.
  std::vector<InputFile> inputs;
};

struct MissionLoadResult {
  MissionSpec config;
  std::vector<std::string> errors;  ///< "file:line:column: key: message"
  [[nodiscard]] bool ok() const { return errors.empty(); }
};

/// The files a world reads: a grid's sidecar and the raster files it names (those present), an
/// .asc or a raster file; none for the built-in and generated worlds. Never throws (a sidecar
/// that cannot be read names itself only: its loader reports why).
[[nodiscard]] std::vector<std::string> worldFiles(const WorldConfig& world);

/// `overrides`: ("duration_s", "3600"), ("behavior.overrides.search.mode", "lawnmower"), ...
[[nodiscard]] MissionLoadResult loadMission(
    const std::string& path,
    const std::vector<std::pair<std::string, std::string>>& overrides = {});

}  // namespace trench_finder::mission
