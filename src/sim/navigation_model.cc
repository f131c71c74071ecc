// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/sim/navigation_model.h"

#include <cmath>

namespace trench_finder::sim {
namespace {

// Fix intervals beyond ~30 years (or non-finite) mean no fixes: keeps the ns conversion defined.
bool usableInterval(double interval_s) noexcept { return interval_s > 0.0 && interval_s < 1e9; }

}  // namespace

NavigationModel::NavigationModel(const NavigationParams& params, std::uint64_t seed) noexcept
    : p_(params), rng_(seed, kRandomStream) {}

void NavigationModel::reset(const VehicleState& truth, core::Time now) noexcept {
  estimate_ = truth.pose;
  estimate_.heading_rad = core::wrapAngle(estimate_.heading_rad);
  counters_ = NavigationCounters{};
  next_fix_ = now + core::Duration::fromSeconds(
                        usableInterval(p_.fix_interval_s) ? p_.fix_interval_s : 0.0);
  started_ = true;
}

core::NavigationSample NavigationModel::update(const VehicleState& truth, core::Time now,
                                               double dt_s) noexcept {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) dt_s = 0.0;
  if (!started_) reset(truth, now - core::Duration::fromSeconds(dt_s));

  // Dead reckoning.
  const double heading_m =
      truth.pose.heading_rad + p_.heading_bias_rad + rng_.gaussian(p_.heading_noise_rad);
  const double speed_m = truth.speed_mps + p_.speed_bias_mps + rng_.gaussian(p_.speed_noise_mps);
  estimate_.position_m += speed_m * dt_s * core::Point2{std::cos(heading_m), std::sin(heading_m)};
  estimate_.heading_rad = core::wrapAngle(heading_m);

  // Acoustic fixes.
  if (p_.fixes_enabled && usableInterval(p_.fix_interval_s) && now >= next_fix_) {
    const core::Duration interval = core::Duration::fromSeconds(p_.fix_interval_s);
    if (interval > core::Duration()) {
      // Next due time strictly after now (skipping intervals a long step jumped over).
      const std::int64_t behind = (now - next_fix_).nanoseconds() / interval.nanoseconds();
      next_fix_ = next_fix_ + interval * (behind + 1);
    } else {
      next_fix_ = now;  // an interval below 1 ns: a fix every update
    }
    if (rng_.bernoulli(p_.fix_miss_probability)) {
      ++counters_.fixes_missed;
    } else {
      core::Point2 fix = truth.pose.position_m;
      fix.x() += rng_.gaussian(p_.fix_noise_m);
      fix.y() += rng_.gaussian(p_.fix_noise_m);
      if (rng_.bernoulli(p_.fix_outlier_probability)) {
        fix.x() += rng_.uniform(-p_.fix_outlier_scale_m, p_.fix_outlier_scale_m);
        fix.y() += rng_.uniform(-p_.fix_outlier_scale_m, p_.fix_outlier_scale_m);
        ++counters_.outliers_injected;
      }
      if ((fix - estimate_.position_m).norm() <= p_.fix_gate_m) {
        estimate_.position_m = fix;
        ++counters_.fixes_accepted;
      } else {
        ++counters_.fixes_rejected;
      }
    }
  }

  core::NavigationSample sample;
  sample.stamp = now;
  sample.pose = estimate_;
  sample.vehicle_depth_m = truth.depth_m + rng_.gaussian(p_.depth_noise_m);
  sample.speed_mps = speed_m;
  return sample;
}

void NavigationModel::checkpoint(core::CheckpointArchive& a) noexcept {
  a.field(rng_);
  a.field(estimate_);
  a.field(started_);
  a.field(next_fix_);
  a.field(counters_);
}

}  // namespace trench_finder::sim
