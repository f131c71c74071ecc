// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Faults injected into what the behavior receives, for robustness studies (docs/RESULTS.md,
// config/sweeps/faults.yaml): beyond the altimeter's own dropouts and outliers
// (altimeter_model.h) and the navigation's drift (navigation_model.h),
//  - altimeter NaN: a sample flagged valid whose range is NaN (a driver's bad reading);
//  - navigation jumps: one sample's position reported `nav_jump_m` off in a random direction;
//  - navigation stuck: the navigation output frozen (pose and stamp: time stops) for
//    `nav_stuck_s`;
//  - missed ticks: the behavior does not run at a control tick (its last command holds);
//  - late ticks: a step's samples reach the behavior one tick late, with their own stamps.
// Each is a probability per sample or per tick, drawn from its own random stream of the
// mission's seed: with every probability 0 nothing is drawn and the mission is unchanged.
//
// Real-time safe: allocation-free and noexcept after construction.
#pragma once

#include <cstdint>

#include "trench_finder/core/geometry.h"
#include "trench_finder/core/samples.h"
#include "trench_finder/sim/sim_random.h"

namespace trench_finder::sim {

struct FaultParams {
  double altimeter_nan_probability = 0.0;  ///< per altimeter sample
  double nav_jump_probability = 0.0;       ///< per navigation sample
  double nav_jump_m = 50.0;                ///< [m] size of a jump
  double nav_stuck_probability = 0.0;      ///< per navigation sample: a freeze begins
  double nav_stuck_s = 5.0;                ///< [s] length of a freeze
  double tick_miss_probability = 0.0;      ///< per control tick
  double tick_late_probability = 0.0;      ///< per control tick
  [[nodiscard]] bool any() const noexcept {
    return altimeter_nan_probability > 0.0 || nav_jump_probability > 0.0 ||
           nav_stuck_probability > 0.0 || tick_miss_probability > 0.0 ||
           tick_late_probability > 0.0;
  }
};

struct FaultCounters {
  std::uint64_t altimeter_nan = 0;
  std::uint64_t nav_jumps = 0;
  std::uint64_t nav_freezes = 0;
  std::uint64_t nav_frozen_samples = 0;
  std::uint64_t ticks_missed = 0;
  std::uint64_t ticks_late = 0;
};

class FaultInjector {
 public:
  FaultInjector(const FaultParams& params, std::uint64_t seed) noexcept;

  /// A navigation sample as the behavior will receive it (jumped, or frozen at an earlier
  /// sample).
  void onNavigation(core::NavigationSample* nav) noexcept;
  /// An altimeter sample as the behavior will receive it.
  void onAltimeter(core::AltimeterSample* sample) noexcept;
  /// At a control tick: the behavior does not run.
  [[nodiscard]] bool missTick() noexcept;
  /// At a control tick: this step's samples are delivered at the next tick.
  [[nodiscard]] bool lateTick() noexcept;

  [[nodiscard]] const FaultCounters& counters() const noexcept { return counters_; }
  [[nodiscard]] const FaultParams& params() const noexcept { return p_; }
  /// The mutable state: the random stream, the counters, a freeze in progress
  /// (sim_checkpoint.h).
  void checkpoint(core::CheckpointArchive& a) noexcept;

 private:
  [[nodiscard]] bool draw(double probability) noexcept;

  FaultParams p_;
  Random rng_;
  FaultCounters counters_;
  bool frozen_ = false;
  core::NavigationSample frozen_sample_;
  core::Time frozen_until_;
};

}  // namespace trench_finder::sim
