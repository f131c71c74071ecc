// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The vehicle's navigation system as the behavior sees it (paper Sec. VI):
// dead reckoning from a compass and a water-speed sensor, integrating
// (speed + bias + noise) along (true heading + bias + noise), blind to
// currents; optional acoustic (LBL-style) position fixes every
// fix_interval_s with missed pings, outliers and noise, accepted only when
// the innovation passes a gate (outlier rejection, Vaganay et al. 1996),
// after which the estimate jumps to the fix. Seeded.
//
// Each update(), from the TRUE state (after the vehicle has moved):
//   heading_m = psi + heading_bias + N(0, heading_noise)
//   speed_m   = u (through the water) + speed_bias + N(0, speed_noise)
//   estimate.position += speed_m * dt * (cos, sin)(heading_m); estimate.heading = heading_m
// The current is not in the estimate: the vehicle cannot sense it, so an
// unsensed current c drifts the estimate by c * t.
// Fixes (fixes_enabled, 0 < fix_interval_s < 1e9): due every fix_interval_s of
// mission time after reset() (exact, in integer ns; one fix per update at
// most, missed intervals are skipped). A fix is missed with
// fix_miss_probability; otherwise fix = true position + N(0, fix_noise) per
// axis, plus, with fix_outlier_probability, a uniform offset in
// +/- fix_outlier_scale_m per axis. It is accepted (estimate.position = fix)
// when |fix - estimate| <= fix_gate_m, else rejected.
// LIMITATION: the gate is centred on the estimate, so once the dead-reckoning
// error exceeds fix_gate_m (a gate too tight for the fix noise plus the drift
// between fixes, or a long run of misses/rejections in a current) every good
// fix is rejected too and the filter loses lock for good; the estimate then
// drifts like pure dead reckoning. Likewise an outlier that lands inside
// the gate moves the estimate up to fix_gate_m off the truth, and the next
// good fixes may then fall outside it. Choose fix_gate_m well above
// 3 * fix_noise_m * sqrt(2) + (max unsensed current [m/s]) * fix_interval_s.
// Random stream: Random(seed, kRandomStream), draws in the order heading,
// speed, [fix: miss, x, y, outlier, (offset x, y)], depth.
// Real-time safe: update() and reset() are allocation-free and noexcept.
#pragma once

#include <cstdint>

#include "trench_finder/core/samples.h"
#include "trench_finder/sim/sim_random.h"
#include "trench_finder/sim/vehicle_model.h"

namespace trench_finder::sim {

struct NavigationParams {
  double heading_bias_rad = 0.0;   ///< compass bias (Mission 3: -1.1 deg)
  double speed_bias_mps = 0.0;     ///< speed-sensor bias (Mission 3: -0.05 m/s)
  double heading_noise_rad = 0.0;  ///< white noise per sample (1 sigma)
  double speed_noise_mps = 0.0;    ///< white noise per sample (1 sigma)
  double depth_noise_m = 0.0;      ///< depth sensor noise (1 sigma)
  bool fixes_enabled = false;
  double fix_interval_s = 10.0;
  double fix_noise_m = 1.0;  ///< 1 sigma per axis
  double fix_miss_probability = 0.0;
  double fix_outlier_probability = 0.0;
  double fix_outlier_scale_m = 100.0;  ///< outliers: uniform offset within +/- this
  double fix_gate_m = 20.0;            ///< innovations larger than this are rejected
};

struct NavigationCounters {
  std::uint64_t fixes_accepted = 0;
  std::uint64_t fixes_missed = 0;
  std::uint64_t fixes_rejected = 0;  ///< by the gate (outliers caught)
  std::uint64_t outliers_injected = 0;
};

class NavigationModel {
 public:
  /// The Random stream id of this model (with the mission seed).
  static constexpr std::uint64_t kRandomStream = 0x6E6176;  // "nav"

  NavigationModel(const NavigationParams& params, std::uint64_t seed) noexcept;
  /// Starts the estimate at the true state (launch point known), zeroes the
  /// counters; the first fix is due at now + fix_interval_s.
  void reset(const VehicleState& truth, core::Time now) noexcept;
  /// Advances dead reckoning by dt_s from the true state; returns the sample the vehicle reports:
  /// stamp = now, pose = the estimate, vehicle_depth_m = true depth + N(0, depth_noise),
  /// speed_mps = the measured speed. Without a prior reset() the first call resets at
  /// (truth, now - dt_s) first. A negative or non-finite dt_s counts as 0.
  core::NavigationSample update(const VehicleState& truth, core::Time now, double dt_s) noexcept;
  [[nodiscard]] const core::Pose2& estimate() const noexcept { return estimate_; }
  [[nodiscard]] const NavigationCounters& counters() const noexcept { return counters_; }
  /// The mutable state: the random stream, the estimate, the fix clock, the counters
  /// (sim_checkpoint.h).
  void checkpoint(core::CheckpointArchive& a) noexcept;

 private:
  NavigationParams p_;
  Random rng_;
  core::Pose2 estimate_;
  bool started_ = false;
  core::Time next_fix_;
  NavigationCounters counters_;
};

}  // namespace trench_finder::sim
