// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Applies the detection rule (paper Appendix: detection type, threshold,
// dead band, contour vs region search) to a stream of filtered signal
// values taken at known positions. The signal is whatever the sensor
// processor feeds: bottom depth [m] (scalar) or the signed along-path depth
// slope [m/m] (gradient, positive = getting deeper); threshold, dead band
// and range bounds are in that same unit.
//
// Side of the threshold (kept in every mode, published for CONTOUR):
// +1 once signal > threshold + dead_band, -1 once signal < threshold -
// dead_band, otherwise unchanged (0 until the first assignment).
//  - CONTOUR: a detection each time the side flips +1 -> -1 or -1 -> +1
//    (the first assignment from 0 is not a crossing). The dead band is
//    hysteresis, so noise inside the band causes no chatter. The reported
//    position (and stamp) is where the signal passed the THRESHOLD itself,
//    not where it left the band: each segment between two samples on which
//    the signal passes the threshold (samples >= threshold count as above)
//    gives a point interpolated linearly to where the signal equals the
//    threshold. A detection reports the midpoint (and mid stamp) of the
//    first and the last such point in the flip's direction since the signal
//    was last outside the band (noise inside the band can pass the
//    threshold several times). Reporting where the signal leaves the band instead would bias
//    every detection by dead_band / slope along the path (metres on a
//    gentle slope: at 0.01 m/m a +-0.02 m band moves it 2 m, enough to put
//    it in the next map cell). If no such point exists the detection is at
//    this sample's position.
//    inFeature() is true while |signal - threshold| <= dead_band.
//  - RANGE: inFeature() turns on when range_min <= signal <= range_max and
//    off only when signal < range_min - dead_band or > range_max +
//    dead_band (hysteresis: once inside, each bound is widened outward by
//    the dead band). Every sample while inside is a detection at the
//    sample's position.
//  - REGION kAbove: on when signal > threshold + dead_band, off when
//    signal < threshold - dead_band; kBelow mirrored. Every sample while
//    inside is a detection at the sample's position.
// Detection::signal is the signal of the sample that triggered it.
// A sample with a non-finite signal or position is ignored: update()
// returns false and the state (including the previous sample) is unchanged.
// Real-time safe.
#pragma once

#include <array>

#include "trench_finder/core/blackboard.h"
#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/config.h"

namespace trench_finder::core {

class FeatureDetector {
 public:
  explicit FeatureDetector(const DetectionConfig& config = {}) noexcept;
  void reset() noexcept;
  /// Feeds one filtered sample. Returns true and fills `out` (if not null) on a detection.
  bool update(const SensedPoint& sample, Detection* out) noexcept;
  [[nodiscard]] bool inFeature() const noexcept { return in_feature_; }
  /// CONTOUR: +1 above threshold + dead band, -1 below threshold - dead band, 0 not yet known.
  [[nodiscard]] int side() const noexcept { return side_; }

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  DetectionConfig config_;
  bool in_feature_ = false;
  int side_ = 0;
  bool has_previous_ = false;
  SensedPoint previous_{};
  // CONTOUR: the first and last threshold passes, [0] falling and [1]
  // rising, since the signal was last outside the band.
  std::array<bool, 2> crossed_{{false, false}};
  std::array<SensedPoint, 2> first_cross_{};
  std::array<SensedPoint, 2> last_cross_{};
};

}  // namespace trench_finder::core
