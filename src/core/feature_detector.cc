// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/feature_detector.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "checkpoint_fields.h"

namespace trench_finder::core {
namespace {

bool isFinite(const SensedPoint& p) noexcept {
  return std::isfinite(p.signal) && std::isfinite(p.position_m.x()) &&
         std::isfinite(p.position_m.y());
}

}  // namespace

FeatureDetector::FeatureDetector(const DetectionConfig& config) noexcept : config_(config) {}

void FeatureDetector::reset() noexcept {
  in_feature_ = false;
  side_ = 0;
  has_previous_ = false;
  previous_ = SensedPoint{};
  crossed_[0] = crossed_[1] = false;
}

bool FeatureDetector::update(const SensedPoint& sample, Detection* out) noexcept {
  if (!isFinite(sample)) return false;

  const double s = sample.signal;
  const double thr = config_.threshold;
  const double band = config_.dead_band;

  // Side of the threshold, with hysteresis (kept in every mode).
  const int old_side = side_;
  if (s > thr + band) {
    side_ = 1;
  } else if (s < thr - band) {
    side_ = -1;
  }

  bool detected = false;
  Detection d;
  d.stamp = sample.stamp;
  d.position_m = sample.position_m;
  d.signal = s;

  switch (config_.mode) {
    case FeatureMode::kContour: {
      in_feature_ = std::fabs(s - thr) <= band;
      // Where the signal passed the threshold itself on this segment
      // (samples at or above the threshold count as above).
      if (has_previous_ && (previous_.signal >= thr) != (s >= thr)) {
        const double ds = s - previous_.signal;
        const double t = std::clamp((thr - previous_.signal) / ds, 0.0, 1.0);
        const Point2 p = previous_.position_m + t * (sample.position_m - previous_.position_m);
        const double dt_ns = static_cast<double>((sample.stamp - previous_.stamp).nanoseconds());
        const Time stamp =
            previous_.stamp +
            Duration::fromNanoseconds(static_cast<std::int64_t>(std::llround(t * dt_ns)));
        const std::size_t k = ds > 0.0 ? 1 : 0;  // rising | falling
        if (!crossed_[k]) {
          crossed_[k] = true;
          first_cross_[k] = SensedPoint{stamp, p, thr, thr};
        }
        last_cross_[k] = SensedPoint{stamp, p, thr, thr};
      }
      if (old_side != 0 && side_ != old_side && has_previous_) {
        detected = true;
        const std::size_t k = side_ > 0 ? 1 : 0;
        if (crossed_[k]) {
          const SensedPoint& f = first_cross_[k];
          d.position_m = 0.5 * (f.position_m + last_cross_[k].position_m);
          d.stamp = f.stamp +
                    Duration::fromNanoseconds((last_cross_[k].stamp - f.stamp).nanoseconds() / 2);
        }
      }
      // Outside the band the side is confirmed: earlier crossings are settled.
      if (std::fabs(s - thr) > band) crossed_[0] = crossed_[1] = false;
      break;
    }
    case FeatureMode::kRange: {
      if (in_feature_) {
        if (s < config_.range_min - band || s > config_.range_max + band) in_feature_ = false;
      } else if (s >= config_.range_min && s <= config_.range_max) {
        in_feature_ = true;
      }
      detected = in_feature_;
      break;
    }
    case FeatureMode::kRegion: {
      const bool above = config_.region_side == RegionSide::kAbove;
      const bool enter = above ? s > thr + band : s < thr - band;
      const bool leave = above ? s < thr - band : s > thr + band;
      if (in_feature_) {
        if (leave) in_feature_ = false;
      } else if (enter) {
        in_feature_ = true;
      }
      detected = in_feature_;
      break;
    }
  }

  previous_ = sample;
  has_previous_ = true;
  if (detected && out != nullptr) *out = d;
  return detected;
}

void FeatureDetector::checkpoint(CheckpointArchive& a) noexcept {
  a.field(in_feature_);
  a.field(side_);
  a.field(has_previous_);
  a.field(previous_);
  a.field(crossed_);
  a.field(first_cross_);
  a.field(last_cross_);
}

}  // namespace trench_finder::core
