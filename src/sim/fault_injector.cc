// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/sim/fault_injector.h"

#include <cmath>
#include <limits>

#include "trench_finder/sim/sim_checkpoint.h"

namespace trench_finder::sim {

FaultInjector::FaultInjector(const FaultParams& params, std::uint64_t seed) noexcept
    : p_(params), rng_(seed) {}

bool FaultInjector::draw(double probability) noexcept {
  return probability > 0.0 && rng_.bernoulli(probability);
}

void FaultInjector::onNavigation(core::NavigationSample* nav) noexcept {
  if (frozen_) {
    if (nav->stamp < frozen_until_) {
      *nav = frozen_sample_;
      ++counters_.nav_frozen_samples;
      return;
    }
    frozen_ = false;
  }
  if (draw(p_.nav_stuck_probability)) {
    frozen_ = true;
    frozen_sample_ = *nav;
    frozen_until_ = nav->stamp + core::Duration::fromSeconds(p_.nav_stuck_s);
    ++counters_.nav_freezes;
    return;
  }
  if (draw(p_.nav_jump_probability)) {
    const double bearing = rng_.uniform(-core::kPi, core::kPi);
    nav->pose.position_m += core::Point2(std::cos(bearing), std::sin(bearing)) * p_.nav_jump_m;
    ++counters_.nav_jumps;
  }
}

void FaultInjector::onAltimeter(core::AltimeterSample* sample) noexcept {
  if (draw(p_.altimeter_nan_probability)) {
    sample->altitude_m = std::numeric_limits<double>::quiet_NaN();
    sample->valid = true;
    ++counters_.altimeter_nan;
  }
}

bool FaultInjector::missTick() noexcept {
  const bool miss = draw(p_.tick_miss_probability);
  if (miss) ++counters_.ticks_missed;
  return miss;
}

bool FaultInjector::lateTick() noexcept {
  const bool late = draw(p_.tick_late_probability);
  if (late) ++counters_.ticks_late;
  return late;
}

void FaultInjector::checkpoint(core::CheckpointArchive& a) noexcept {
  a.field(rng_);
  a.field(counters_);
  a.field(frozen_);
  checkpointSample(a, frozen_sample_);
  a.field(frozen_until_);
}

}  // namespace trench_finder::sim
