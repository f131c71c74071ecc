// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/setup_check.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "trench_finder/core/frames.h"
#include "trench_finder/mission/mission_plant.h"
#include "trench_finder/mission/output_writers.h"

namespace trench_finder::mission {
namespace {

// At most this many depth samples over the zone (a lattice at the world's cell size, coarser
// when the zone holds more cells).
constexpr double kMaxZoneSamples = 4.0e6;
// The control period may be at most this fraction of the vehicle's time constants (the
// simulator integrates the first-order responses once per tick, the command held between).
constexpr double kMaxPeriodPerTimeConstant = 0.5;

// "[800 N, 700 E]": a core-frame point in the paper's notation (core/frames.h).
std::string northEast(const core::Point2& p) {
  const Eigen::Vector2d ne = core::toNorthEast(p);
  return formatString("[%.0f N, %.0f E]", ne.x(), ne.y());
}

std::string boxText(const core::Box2& b) {
  return formatString("north %.0f..%.0f m, east %.0f..%.0f m", b.south_m, b.north_m, b.west_m,
                      b.east_m);
}

struct DepthRange {
  double shallowest_m = std::numeric_limits<double>::infinity();
  double deepest_m = -std::numeric_limits<double>::infinity();
  long long valid = 0;
  long long samples = 0;
};

// The depths of the world over `zone`, sampled on a lattice no finer than the world's cells.
DepthRange depthsOver(const sim::Bathymetry& world, const core::Box2& zone) {
  DepthRange r;
  const double area = std::max(zone.width_m(), 0.0) * std::max(zone.north_m - zone.south_m, 0.0);
  double step = world.cellSize_m();
  if (area / (step * step) > kMaxZoneSamples) step = std::sqrt(area / kMaxZoneSamples);
  const long long nx = static_cast<long long>(std::floor(zone.width_m() / step)) + 1;
  const long long ny = static_cast<long long>(std::floor((zone.north_m - zone.south_m) / step)) + 1;
  for (long long j = 0; j < ny; ++j) {
    const double y = std::min(zone.south_m + static_cast<double>(j) * step, zone.north_m);
    for (long long i = 0; i < nx; ++i) {
      const double x = std::min(zone.west_m + static_cast<double>(i) * step, zone.east_m);
      const double d = world.depth({x, y});
      ++r.samples;
      if (!std::isfinite(d)) continue;
      ++r.valid;
      r.shallowest_m = std::min(r.shallowest_m, d);
      r.deepest_m = std::max(r.deepest_m, d);
    }
  }
  return r;
}

void checkStart(const MissionSpec& spec, const sim::Bathymetry& world,
                std::vector<std::string>* problems) {
  const core::Point2& p = spec.start.position_m;
  const std::string where = "start " + northEast(p);
  if (!world.extent().contains(p)) {
    problems->push_back("start: " + where + " is off the world's grid (" + boxText(world.extent()) +
                        ")");
    return;
  }
  const double bottom_m = world.depth(p);
  if (!std::isfinite(bottom_m)) {
    problems->push_back("start: " + where + " is over land or where the world has no data");
    return;
  }
  const double vehicle_m = startDepth_m(spec, bottom_m);
  if (bottom_m - vehicle_m <= 0.0) {
    problems->push_back(
        "start, behavior.mission.vehicle_depth_m: " + where +
        formatString(" is %.2f m deep, not deeper than the vehicle's starting depth %.2f m "
                     "(it would ground at once)",
                     bottom_m, vehicle_m));
  }
}

void checkZone(const MissionSpec& spec, const sim::Bathymetry& world,
               std::vector<std::string>* problems) {
  const core::Box2& zone = spec.behavior.mission.zone;
  const DepthRange r = depthsOver(world, zone);
  if (r.valid == 0) {
    problems->push_back(
        "behavior.mission.zone: the zone (" + boxText(zone) +
        ") does not overlap the world's valid data (grid: " + boxText(world.extent()) + ")");
    return;
  }
  const double level = spec.output.target_level_m;
  if (!(level > r.shallowest_m && level < r.deepest_m)) {
    problems->push_back(
        "output.target_level_m: no " + formatString("%.2f", level) +
        " m contour inside the zone: its water is " +
        formatString("%.2f to %.2f m deep", r.shallowest_m, r.deepest_m) +
        " (the target level defaults to behavior detection.threshold; a contour the mission "
        "cannot meet leaves nothing to judge)");
  }
}

void checkRates(const MissionSpec& spec, std::vector<std::string>* problems) {
  const double tick_hz = spec.behavior.arbiter.tick_rate_hz;
  if (!(tick_hz > 0.0)) return;  // the behavior's schema reports it
  const double dt_s = 1.0 / tick_hz;
  if (spec.altimeter.sample_rate_hz > tick_hz * (1.0 + 1e-9)) {
    problems->push_back("altimeter.sample_rate_hz, behavior.arbiter.tick_rate_hz: " +
                        formatString("the altimeter's %g Hz is above the control rate %g Hz; the "
                                     "simulator samples once per tick at most (lower the sample "
                                     "rate or raise the tick rate)",
                                     spec.altimeter.sample_rate_hz, tick_hz));
  }
  const sim::VehicleParams& v = spec.vehicle;
  const double tau_s = std::min(v.speed_time_constant_s, v.yaw_time_constant_s);
  if (dt_s > kMaxPeriodPerTimeConstant * tau_s * (1.0 + 1e-9)) {
    problems->push_back("behavior.arbiter.tick_rate_hz, vehicle: " +
                        formatString("the control period %g s is more than half the vehicle's "
                                     "shortest time constant %g s (speed_time_constant_s, "
                                     "yaw_time_constant_s): at least %g Hz",
                                     dt_s, tau_s, 1.0 / (kMaxPeriodPerTimeConstant * tau_s)));
  }
  const double cell_m = spec.behavior.mission.cell_size_m;
  if (v.max_speed_mps * dt_s > cell_m) {
    problems->push_back("behavior.arbiter.tick_rate_hz, vehicle.max_speed_mps: " +
                        formatString("at %g m/s the vehicle moves %g m per control period, more "
                                     "than a map cell (%g m): at least %g Hz",
                                     v.max_speed_mps, v.max_speed_mps * dt_s, cell_m,
                                     v.max_speed_mps / cell_m));
  }
}

}  // namespace

std::vector<std::string> checkSetup(const MissionSpec& spec, const sim::Bathymetry& world) {
  std::vector<std::string> problems;
  checkRates(spec, &problems);
  checkStart(spec, world, &problems);
  checkZone(spec, world, &problems);
  return problems;
}

std::string setupError(const MissionSpec& spec, const sim::Bathymetry& world) {
  std::string all;
  for (const std::string& p : checkSetup(spec, world)) all += (all.empty() ? "" : "; ") + p;
  return all;
}

}  // namespace trench_finder::mission
