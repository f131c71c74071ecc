// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Safety behavior: operating region, a hard box around the search zone
// (the zone inflated by region_margin_m). Outside it, head for the zone
// centre; release once back inside the box by half the margin (hysteresis).
// It outranks trench_finder, whose own boundary state (a soft limit at the
// zone edge) normally acts first. Real-time safe.
#pragma once

#include "trench_finder/core/behavior.h"
#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/config.h"

namespace trench_finder::core {

class OperatingRegionBehavior final : public Behavior {
 public:
  OperatingRegionBehavior(const SafetyConfig& safety, const MissionConfig& mission) noexcept
      : zone_(mission.zone),
        outer_(mission.zone.inflated(safety.region_margin_m)),
        release_(mission.zone.inflated(0.5 * safety.region_margin_m)),
        speed_mps_(mission.cruise_speed_mps),
        depth_m_(mission.vehicle_depth_m) {}

  [[nodiscard]] const char* name() const noexcept override { return "operating_region"; }
  std::optional<Command> tick(const Blackboard& board) noexcept override;

  [[nodiscard]] bool engaged() const noexcept { return engaged_; }
  [[nodiscard]] const Box2& box() const noexcept { return outer_; }

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  Box2 zone_;
  Box2 outer_;
  Box2 release_;
  double speed_mps_;
  double depth_m_;
  bool engaged_ = false;
};

}  // namespace trench_finder::core
