// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Safety behavior: minimum altitude (shallow water, banks). When the judged
// altitude (below) falls below min_altitude_m it turns the vehicle away:
// it latches the reciprocal of the heading at the moment of triggering
// (the vehicle came from deeper water) and holds it until the altitude is
// back above min_altitude_release_m AND the heading has been held for
// turn_away_hold_s. The latched heading must lead to deeper water: from
// kTurnSettleS after latching on, the heading turns a further 90 degrees and
// is latched again (in a narrow bay the reciprocal can lead into shallower
// water) when
//  (a) the bottom is shallower than at the latch by kShallowerMarginM AND
//      still at its shallowest since the latch (within half that margin): it
//      is still shoaling. A bottom that shoaled while the vehicle turned (the
//      turn carries it a few metres further in) but is getting deeper again
//      is not (a): turning on from there would head back into the bank;
//  (b) the bottom is shallower by kShallowerMarginM than the deepest
//      reading since the turn settled: the heading first led deeper, now
//      shallower (a sill, or a bank met on the new heading); or
//  (c) there is no valid return (too shallow to measure).
// Inactive otherwise.
//
// The judged altitude: without the depth envelope (safety.depth_envelope
// false, the paper's constant depth) the filtered altitude. With it
// (depth_envelope.h) the vehicle rises over shoaling ground, so the reflex
// judges the altitude the vehicle would have at the envelope's shallowest
// depth, bottom_depth_m - safety.min_vehicle_depth_m: it triggers only where
// the vehicle cannot rise any further (the bottom shallower than
// min_vehicle_depth_m + min_altitude_m) and releases where the bottom is
// deeper than min_vehicle_depth_m + min_altitude_release_m; (a) and (b)
// compare bottom depths, which the vehicle's own depth changes do not move.
// Real-time safe.
#pragma once

#include "trench_finder/core/behavior.h"
#include "trench_finder/core/config.h"

namespace trench_finder::core {

constexpr double kTurnSettleS = 20.0;      ///< [s] time for a turn before judging it
constexpr double kShallowerMarginM = 0.1;  ///< [m] shallower than at the latch by this: wrong way

class MinAltitudeBehavior final : public Behavior {
 public:
  MinAltitudeBehavior(const SafetyConfig& safety, const MissionConfig& mission) noexcept
      : safety_(safety), speed_mps_(mission.cruise_speed_mps), depth_m_(mission.vehicle_depth_m) {}

  [[nodiscard]] const char* name() const noexcept override { return "min_altitude"; }
  std::optional<Command> tick(const Blackboard& board) noexcept override;

  [[nodiscard]] bool engaged() const noexcept { return engaged_; }
  [[nodiscard]] std::uint64_t triggerCount() const noexcept { return triggers_; }
  /// Latched headings given up because the bottom kept getting shallower.
  [[nodiscard]] std::uint64_t escalationCount() const noexcept { return escalations_; }
  /// [m] The altitude the reflex judges on `board` (see above); meaningful when altitude_valid.
  [[nodiscard]] double judgedAltitude_m(const Blackboard& board) const noexcept {
    return safety_.depth_envelope ? board.bottom_depth_m - safety_.min_vehicle_depth_m
                                  : board.filtered_altitude_m;
  }

 private:
  SafetyConfig safety_;
  double speed_mps_;
  double depth_m_;
  bool engaged_ = false;
  double heading_rad_ = 0.0;
  Time engaged_at_;
  std::uint64_t triggers_ = 0;
  std::uint64_t escalations_ = 0;
  Time latched_at_;
  double altitude_at_latch_m_ = 0.0;
  double min_since_latch_m_ = 0.0;    ///< shallowest filtered altitude since the latch
  double peak_since_settle_m_ = 0.0;  ///< deepest since the turn settled (valid if has_peak_)
  bool has_peak_ = false;

  void latch(const Blackboard& board) noexcept;
};

}  // namespace trench_finder::core
