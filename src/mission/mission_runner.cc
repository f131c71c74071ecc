// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/mission_runner.h"

#include <chrono>
#include <cmath>
#include <limits>

#include "trench_finder/mission/target_contour.h"
#include "trench_finder/sim/altimeter_model.h"
#include "trench_finder/sim/charles_basin.h"
#include "trench_finder/sim/contour.h"
#include "trench_finder/sim/current_field.h"
#include "trench_finder/sim/navigation_model.h"
#include "trench_finder/sim/vehicle_model.h"

namespace trench_finder::mission {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Independent random streams per model (see sim_random.h).
constexpr std::uint64_t kStreamNavigation = 1;
constexpr std::uint64_t kStreamAltimeter = 2;

std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t stream) {
  return seed * 0x9E3779B97F4A7C15ULL + stream;
}

}  // namespace

bool loadWorld(const WorldConfig& world, sim::Bathymetry* out, std::string* error) {
  sim::BathymetryLoadOptions options;
  options.origin = world.lower_left_origin ? sim::BathymetryLoadOptions::Origin::kLowerLeft
                                           : sim::BathymetryLoadOptions::Origin::kNative;
  switch (world.type) {
    case WorldConfig::Type::kCharlesBasin:
      *out = sim::makeCharlesBasin();
      return true;
    case WorldConfig::Type::kGrid:
      return sim::Bathymetry::loadSidecar(world.path, options, out, error);
    case WorldConfig::Type::kAsc:
      return sim::Bathymetry::loadAsc(world.path, options, world.asc_elevation, out, error);
  }
  *error = "unknown world type";
  return false;
}

MissionRunner::MissionRunner(const MissionConfig& config, const sim::Bathymetry& world)
    : config_(config), world_(world) {
  // The mission duration is the battery budget: it sets the mission timer.
  config_.behavior.safety.mission_time_limit_s = config_.duration_s;
  stack_ = std::make_unique<core::BehaviorStack>(config_.behavior);
}

MissionResult MissionRunner::run(const std::function<void(double)>& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  MissionResult result;
  MissionRecord& rec = result.record;
  // Whichever behavior holds the adaptive slot (trench_finder or a baseline).
  const core::AdaptiveBehavior& adaptive = stack_->adaptive();
  const std::string adaptive_name = adaptive.name();
  const core::GridGeometry& geometry = adaptive.adaptiveMaps().geometry();
  const double level = config_.output.target_level_m;

  const std::vector<sim::Polyline> all_lines = sim::contourLines(world_, level);
  result.target_contour = selectTarget(all_lines, config_.output.target_near_m);
  MetricsAccumulator metrics(geometry, targetCells(result.target_contour, geometry));
  MetricsAccumulator zone_metrics(geometry, targetCells(all_lines, geometry));
  result.true_contour_cells = metrics.contourCells();

  sim::VehicleState truth;
  truth.pose = config_.start;
  truth.speed_mps = 0.0;
  truth.depth_m = config_.behavior.mission.vehicle_depth_m;
  sim::NavigationModel nav(config_.navigation, streamSeed(config_.seed, kStreamNavigation));
  sim::AltimeterModel altimeter(config_.altimeter, streamSeed(config_.seed, kStreamAltimeter));
  const sim::CurrentField current(config_.current);

  const core::Duration period = stack_->period();
  const double dt_s = period.seconds();
  const auto ticks = static_cast<std::int64_t>(std::floor(config_.duration_s / dt_s + 1e-9));
  nav.reset(truth, core::Time());

  core::Command command{truth.pose.heading_rad, 0.0, truth.depth_m};
  double next_record_s = 0.0;
  std::size_t next_coverage = 0;
  std::int64_t next_progress = 0;
  const std::int64_t progress_step = std::max<std::int64_t>(1, ticks / 100);
  std::string last_winner;
  double last_altitude = kNaN;

  for (std::int64_t k = 1; k <= ticks; ++k) {
    const core::Time now = core::Time::fromNanoseconds(period.nanoseconds() * k);
    const double t_s = now.seconds();

    truth = sim::propagate(truth, command, current.velocity(truth.pose.position_m), config_.vehicle,
                           dt_s);
    const core::NavigationSample nav_sample = nav.update(truth, now, dt_s);
    (void)stack_->addNavigation(nav_sample);
    if (altimeter.due(now)) {
      const core::AltimeterSample a = altimeter.measure(world_, truth, now);
      last_altitude = a.valid ? a.altitude_m : kNaN;
      (void)stack_->addAltimeter(a);
    }
    const core::ArbiterResult r = stack_->tick(now);
    if (r.has_command) command = r.command;
    const core::Blackboard& board = stack_->blackboard();

    // Detections: the mapped point, and where the vehicle truly was (the
    // estimated point moved by the navigation error of this moment).
    const core::Point2 nav_offset = truth.pose.position_m - nav_sample.pose.position_m;
    for (int i = 0; i < board.detection_count; ++i) {
      const core::Detection& d = board.detections[static_cast<std::size_t>(i)];
      const core::Point2 true_point = d.position_m + nav_offset;
      rec.detections.push_back({t_s, d.position_m, true_point, d.signal});
      metrics.onDetection(t_s, true_point);
      zone_metrics.onDetection(t_s, true_point);
    }
    for (int i = 0; i < board.sensed_count; ++i) {
      const core::SensedPoint& s = board.sensed[static_cast<std::size_t>(i)];
      rec.depth_samples.push_back({s.position_m, s.bottom_depth_m});
    }
    metrics.onTick(t_s, truth.pose.position_m, nav_sample.pose.position_m, dt_s);

    // Events.
    if (adaptive.adaptiveTransitioned()) {
      const core::AdaptiveTransition tr = adaptive.adaptiveTransition();
      rec.events.push_back({t_s, "state", std::string(tr.from) + " -> " + tr.to + ": " + tr.reason,
                            truth.pose.position_m, nav_sample.pose.position_m});
    }
    const std::string winner = r.winner_name;
    if (winner != last_winner) {
      if (winner != adaptive_name && !winner.empty()) {
        rec.events.push_back({t_s, "safety", winner + " took control", truth.pose.position_m,
                              nav_sample.pose.position_m});
      } else if (!last_winner.empty() && last_winner != adaptive_name) {
        rec.events.push_back({t_s, "safety", last_winner + " released", truth.pose.position_m,
                              nav_sample.pose.position_m});
      }
      last_winner = winner;
    }

    // Grounding: over land, or the bottom above the vehicle.
    const double bottom = world_.depth(truth.pose.position_m);
    const double true_altitude = bottom - truth.depth_m;
    const bool grounded = !std::isfinite(bottom) || true_altitude <= 0.0;

    if (t_s + 1e-9 >= next_record_s || grounded || k == ticks) {
      TrackSample s;
      s.t_s = t_s;
      s.truth = truth.pose;
      s.estimate = nav_sample.pose;
      s.speed_mps = truth.speed_mps;
      s.true_altitude_m = std::isfinite(bottom) ? true_altitude : kNaN;
      s.measured_altitude_m = last_altitude;
      s.measured_depth_m = board.filter_ready ? board.bottom_depth_m : kNaN;
      const core::AdaptiveStatus status = adaptive.adaptiveStatus();
      s.state = status.state;
      s.has_waypoint = status.has_target;
      s.waypoint_m = status.target_m;
      s.winner = winner;
      rec.track.push_back(std::move(s));
      next_record_s += config_.output.record_interval_s;
    }
    while (next_coverage < config_.output.coverage_times_h.size() &&
           t_s + 1e-9 >= config_.output.coverage_times_h[next_coverage] * 3600.0) {
      rec.coverage_over_time.push_back(
          {config_.output.coverage_times_h[next_coverage], metrics.coverage()});
      result.zone_coverage_over_time.push_back(
          {config_.output.coverage_times_h[next_coverage], zone_metrics.coverage()});
      ++next_coverage;
    }
    if (grounded) {
      metrics.onGrounded();
      rec.events.push_back({t_s, "grounded",
                            std::isfinite(bottom) ? "the bottom is above the vehicle"
                                                  : "the vehicle reached land (no data)",
                            truth.pose.position_m, nav_sample.pose.position_m});
      break;
    }
    if (stack_->missionTimer().expired()) {
      rec.events.push_back(
          {t_s, "end", "mission timer expired", truth.pose.position_m, nav_sample.pose.position_m});
      break;
    }
    if (progress && k >= next_progress) {
      progress(static_cast<double>(k) / static_cast<double>(ticks));
      next_progress += progress_step;
    }
  }
  if (progress) progress(1.0);

  result.metrics = metrics.finish(adaptive.adaptiveMaps().featureCount(),
                                  adaptive.adaptiveMaps().visitedCount());
  result.metrics.contour_length_m =
      lengthInside(result.target_contour, config_.behavior.mission.zone);
  result.zone_coverage = zone_metrics.coverage();
  result.zone_contour_length_m = lengthInside(all_lines, config_.behavior.mission.zone);
  result.metrics.coverage_over_time = rec.coverage_over_time;
  result.true_feature_cells = metrics.trueFeatureCells();
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.metrics.wall_time_s = wall_s;
  result.metrics.real_time_factor = wall_s > 0.0 ? result.metrics.sim_time_s / wall_s : 0.0;
  result.ok = true;
  return result;
}

}  // namespace trench_finder::mission
