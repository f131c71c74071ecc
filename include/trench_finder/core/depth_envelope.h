// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Depth envelope (beyond the paper, whose vehicle ran at one depth): a limit
// on the commanded depth of whatever behavior wins the arbitration, so that
// over shoaling ground the vehicle rises to keep its altitude instead of
// being turned away by the minimum-altitude reflex. The limit L follows
//
//   target = bottom_depth_m - safety.min_altitude_m - kDepthEnvelopeMarginM
//
// clamped to [safety.min_vehicle_depth_m, mission.vehicle_depth_m], and the
// command's depth becomes min(command depth, L) (a shallower command, e.g. the
// mission timer's surfacing, is left alone). bottom_depth_m is the
// blackboard's filtered altitude + vehicle depth, used only while
// altitude_valid; without a valid altitude L is held.
//
// Smoothness (the filtered altitude carries noise, the vehicle moves depth at
// a limited rate), per accepted tick of length dt, with `raw` the target
// before clamping (so that a bottom hovering about the depth where the
// envelope starts to act does not step L across that edge), then L clamped:
//  - rise: raw < L: L moves up towards raw, at most kDepthEnvelopeRiseRateMps * dt;
//  - descend: raw > L + kDepthEnvelopeHysteresisM: L moves down towards
//    raw - kDepthEnvelopeHysteresisM, at most kDepthEnvelopeDescentRateMps * dt;
//  - otherwise L holds.
// So L is monotone while the bottom shoals or deepens and only reverses when
// the bottom changes by more than the hysteresis band: noise much smaller
// than that band cannot make it chatter. Over a flat bottom it settles
// between target - hysteresis and target (shallower, i.e. safer), see
// settledLimitOver_m(). In deep water L is the operating depth and the
// command passes through unchanged.
//
// Disabled (safety.depth_envelope false): update() does nothing, L is the
// operating depth and apply() returns the command bit for bit.
//
// Setup: the constructor. Real-time: everything else (no allocation, no
// lock, no exception).
#pragma once

#include <cstdint>

#include "trench_finder/core/blackboard.h"
#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/command.h"
#include "trench_finder/core/config.h"

namespace trench_finder::core {

/// [m] the envelope keeps this much altitude above safety.min_altitude_m
constexpr double kDepthEnvelopeMarginM = 0.25;
/// [m] a deepening bottom lowers the limit only once the target is this far below it: more
/// than the peak-to-peak noise of the filtered altitude (8 sigma of 0.017 m for a 3-ping
/// window over 0.03 m pings is 0.14 m)
constexpr double kDepthEnvelopeHysteresisM = 0.2;
/// [m/s] fastest rise of the limit (the simulated vehicle's vertical speed, 0.3 m/s)
constexpr double kDepthEnvelopeRiseRateMps = 0.3;
/// [m/s] fastest descent of the limit
constexpr double kDepthEnvelopeDescentRateMps = 0.1;

class DepthEnvelope {
 public:
  DepthEnvelope(const SafetyConfig& safety, const MissionConfig& mission) noexcept;

  /// Moves the limit for the tick at board.now (call once per accepted tick,
  /// with increasing times; a time that does not advance moves nothing).
  void update(const Blackboard& board) noexcept;
  /// `command` with its depth limited to depthLimit_m() (unchanged when disabled).
  [[nodiscard]] Command apply(const Command& command) const noexcept;

  [[nodiscard]] bool enabled() const noexcept { return enabled_; }
  /// [m] the current limit; the operating depth while the bottom is deep enough or when disabled.
  [[nodiscard]] double depthLimit_m() const noexcept { return limit_m_; }
  /// True when the limit is shallower than the operating depth.
  [[nodiscard]] bool limiting() const noexcept { return limit_m_ < operating_depth_m_; }
  /// Updates (ticks) on which the limit was shallower than the operating depth.
  [[nodiscard]] std::uint64_t limitedTicks() const noexcept { return limited_ticks_; }
  /// [m] the limit's target over a bottom at `bottom_depth_m`, clamped to the depth range.
  [[nodiscard]] double target_m(double bottom_depth_m) const noexcept;
  /// [m] the shallowest limit the envelope settles at over a flat bottom at
  /// `bottom_depth_m` (raw target - hysteresis, clamped): with the vehicle at
  /// any settled depth the altitude is at most bottom_depth_m minus this.
  [[nodiscard]] double settledLimitOver_m(double bottom_depth_m) const noexcept;

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  bool enabled_;
  double operating_depth_m_;
  double min_depth_m_;
  double min_altitude_m_;
  double limit_m_;
  bool has_time_ = false;
  Time last_time_;
  std::uint64_t limited_ticks_ = 0;
};

}  // namespace trench_finder::core
