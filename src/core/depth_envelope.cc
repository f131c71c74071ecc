// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/depth_envelope.h"

#include <algorithm>
#include <cmath>

namespace trench_finder::core {

DepthEnvelope::DepthEnvelope(const SafetyConfig& safety, const MissionConfig& mission) noexcept
    : enabled_(safety.depth_envelope),
      operating_depth_m_(mission.vehicle_depth_m),
      min_depth_m_(std::min(safety.min_vehicle_depth_m, mission.vehicle_depth_m)),
      min_altitude_m_(safety.min_altitude_m),
      limit_m_(mission.vehicle_depth_m) {}

double DepthEnvelope::target_m(double bottom_depth_m) const noexcept {
  return std::clamp(bottom_depth_m - min_altitude_m_ - kDepthEnvelopeMarginM, min_depth_m_,
                    operating_depth_m_);
}

double DepthEnvelope::settledLimitOver_m(double bottom_depth_m) const noexcept {
  return std::clamp(
      bottom_depth_m - min_altitude_m_ - kDepthEnvelopeMarginM - kDepthEnvelopeHysteresisM,
      min_depth_m_, operating_depth_m_);
}

void DepthEnvelope::update(const Blackboard& board) noexcept {
  if (!enabled_) return;
  const double dt_s = has_time_ ? (board.now - last_time_).seconds() : 0.0;
  if (has_time_ && dt_s <= 0.0) return;
  has_time_ = true;
  last_time_ = board.now;
  if (board.altitude_valid && std::isfinite(board.bottom_depth_m)) {
    // Unclamped, so that a bottom hovering about the depth where the envelope
    // starts to act cannot make the limit step up and down across that edge.
    const double raw = board.bottom_depth_m - min_altitude_m_ - kDepthEnvelopeMarginM;
    if (raw < limit_m_) {
      limit_m_ = std::max(raw, limit_m_ - kDepthEnvelopeRiseRateMps * dt_s);
    } else if (raw > limit_m_ + kDepthEnvelopeHysteresisM) {
      limit_m_ =
          std::min(raw - kDepthEnvelopeHysteresisM, limit_m_ + kDepthEnvelopeDescentRateMps * dt_s);
    }
    limit_m_ = std::clamp(limit_m_, min_depth_m_, operating_depth_m_);
  }
  if (limiting()) ++limited_ticks_;
}

Command DepthEnvelope::apply(const Command& command) const noexcept {
  if (!enabled_ || !(command.depth_m > limit_m_)) return command;
  Command limited = command;
  limited.depth_m = limit_m_;
  return limited;
}

void DepthEnvelope::checkpoint(CheckpointArchive& a) noexcept {
  a.field(limit_m_);
  a.field(has_time_);
  a.field(last_time_);
  a.field(limited_ticks_);
}

}  // namespace trench_finder::core
