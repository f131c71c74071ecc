// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/mission_plant.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "trench_finder/core/depth_envelope.h"
#include "trench_finder/core/frames.h"
#include "trench_finder/sim/sim_checkpoint.h"

namespace trench_finder::mission {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Independent random streams per model (see sim_random.h).
constexpr std::uint64_t kStreamNavigation = 1;
constexpr std::uint64_t kStreamAltimeter = 2;
constexpr std::uint64_t kStreamFaults = 3;

std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t stream) {
  return seed * 0x9E3779B97F4A7C15ULL + stream;
}

}  // namespace

core::NavigationSample behaviorView(const core::NavigationSample& nav) noexcept {
  core::NavigationSample out = nav;
  out.pose.heading_rad = core::yawThroughQuaternion(nav.pose.heading_rad);
  return out;
}

core::Duration controlPeriod(const MissionSpec& config) noexcept {
  const double hz = config.behavior.arbiter.tick_rate_hz;
  return core::Duration::fromSeconds(hz > 0.0 ? 1.0 / hz : 0.1);
}

double startDepth_m(const MissionSpec& config, double bottom_depth_m) {
  const core::MissionConfig& m = config.behavior.mission;
  const core::SafetyConfig& f = config.behavior.safety;
  if (!f.depth_envelope || !std::isfinite(bottom_depth_m)) return m.vehicle_depth_m;
  // The depth the envelope would command here (depth_envelope.h): a start over shallow water
  // begins at it, as a vehicle that dived from the surface would, not aground at the
  // operating depth.
  const double envelope_m = bottom_depth_m - f.min_altitude_m - core::kDepthEnvelopeMarginM;
  return std::clamp(envelope_m, std::min(f.min_vehicle_depth_m, m.vehicle_depth_m),
                    m.vehicle_depth_m);
}

MissionPlant::MissionPlant(const MissionSpec& config, const sim::Bathymetry& world)
    : config_(config),
      world_(world),
      period_(controlPeriod(config)),
      dt_s_(period_.seconds()),
      nav_(config.navigation, streamSeed(config.seed, kStreamNavigation)),
      altimeter_(config.altimeter, streamSeed(config.seed, kStreamAltimeter)),
      faults_(config.faults, streamSeed(config.seed, kStreamFaults)),
      current_(config.current) {
  ticks_ = static_cast<std::int64_t>(std::floor(config_.duration_s / dt_s_ + 1e-9));
  truth_.pose = config_.start;
  truth_.speed_mps = 0.0;
  truth_.depth_m = startDepth_m(config_, world_.depth(truth_.pose.position_m));
  nav_.reset(truth_, core::Time());
  last_.truth = truth_;
  last_.bottom_depth_m = world_.depth(truth_.pose.position_m);
  last_.true_altitude_m = last_.bottom_depth_m - truth_.depth_m;
}

core::Command MissionPlant::initialCommand() const {
  return core::Command{config_.start.heading_rad, 0.0, truth_.depth_m};
}

const PlantStep& MissionPlant::step(const core::Command& command) {
  const std::int64_t k = last_.index + 1;
  const core::Time now = core::Time::fromNanoseconds(period_.nanoseconds() * k);
  truth_ = sim::propagate(truth_, command, current_.velocity(truth_.pose.position_m),
                          config_.vehicle, dt_s_);
  last_.index = k;
  last_.now = now;
  last_.t_s = now.seconds();
  last_.dt_s = dt_s_;
  last_.truth = truth_;
  last_.nav = nav_.update(truth_, now, dt_s_);
  faults_.onNavigation(&last_.nav);
  last_.has_altimeter = altimeter_.due(now);
  if (last_.has_altimeter) {
    last_.altimeter = altimeter_.measure(world_, truth_, now);
    faults_.onAltimeter(&last_.altimeter);
  } else {
    last_.altimeter = core::AltimeterSample{now, kNaN, false};
  }
  const double bottom = world_.depth(truth_.pose.position_m);
  last_.bottom_depth_m = bottom;
  last_.true_altitude_m = std::isfinite(bottom) ? bottom - truth_.depth_m : kNaN;
  last_.grounded = !std::isfinite(bottom) || bottom - truth_.depth_m <= 0.0;
  return last_;
}

void MissionPlant::checkpoint(core::CheckpointArchive& a) noexcept {
  a.field(truth_);
  a.field(nav_);
  a.field(altimeter_);
  a.field(faults_);
  a.field(last_.index);
  a.field(last_.now);
  a.field(last_.t_s);
  a.field(last_.dt_s);
  a.field(last_.truth);
  sim::checkpointSample(a, last_.nav);
  a.field(last_.has_altimeter);
  sim::checkpointSample(a, last_.altimeter);
  a.field(last_.bottom_depth_m);
  a.field(last_.true_altitude_m);
  a.field(last_.grounded);
}

}  // namespace trench_finder::mission
