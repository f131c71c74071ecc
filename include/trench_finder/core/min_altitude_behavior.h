// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Safety behavior: minimum altitude (shallow water, banks). When the
// filtered altitude falls below min_altitude_m it turns the vehicle away:
// it latches the reciprocal of the heading at the moment of triggering
// (the vehicle came from deeper water) and holds it until the altitude is
// back above min_altitude_release_m AND the heading has been held for
// turn_away_hold_s. The latched heading must lead to deeper water: if,
// kTurnSettleS after latching, the bottom is shallower than at the latch by
// kShallowerMarginM, or there is no valid return (too shallow to measure),
// the heading turns a further 90 degrees and is latched again (in a narrow
// bay the reciprocal can lead into shallower water). Inactive otherwise.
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
};

}  // namespace trench_finder::core
