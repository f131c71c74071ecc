// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The blackboard of layered control (paper Sec. III-B): the results of
// sensor processing, published once per tick as a read-only snapshot that
// every behavior reads. Fixed-size: copying it allocates nothing.
#pragma once

#include <array>
#include <cstdint>

#include "trench_finder/core/geometry.h"
#include "trench_finder/core/time.h"

namespace trench_finder::core {

constexpr int kMaxSensedPerTick = 32;  ///< valid samples carried per tick (more: counted, dropped)
constexpr int kMaxDetectionsPerTick = 8;  ///< detections carried per tick

/// A valid, filtered sample: where it was taken (estimated) and what it read.
struct SensedPoint {
  Time stamp;
  Point2 position_m{0.0, 0.0};     ///< corrected for the estimated drift (drift_estimator.h)
  double bottom_depth_m = 0.0;     ///< filtered altitude + vehicle depth [m]
  double signal = 0.0;             ///< detector input: bottom depth [m] or along-path slope [m/m]
  Point2 dr_position_m{0.0, 0.0};  ///< position_m as the navigation gave it (uncorrected)
};

/// A feature detection: where the filtered signal met the detection rule.
struct Detection {
  Time stamp;
  Point2 position_m{0.0, 0.0};  ///< [m] for a CONTOUR crossing: interpolated crossing point
  double signal = 0.0;
};

/// Why samples were rejected (cumulative since start).
struct RejectCounters {
  std::uint64_t not_finite = 0;      ///< NaN or infinite altitude / navigation
  std::uint64_t out_of_range = 0;    ///< altitude outside [min_valid, max_valid], absurd navigation
  std::uint64_t dropout = 0;         ///< sensor flagged no return
  std::uint64_t time_backwards = 0;  ///< stamp older than the previous sample of that stream
  std::uint64_t no_navigation = 0;   ///< altimeter sample before any navigation estimate
  std::uint64_t overflow = 0;        ///< more samples in one tick than the blackboard carries
  std::uint64_t nav_jump =
      0;  ///< navigation position jumped (sensor.nav_jump_gate_m), not confirmed
  std::uint64_t outlier = 0;  ///< altitude beyond sensor.outlier_gate_m of the recent median
};

struct Blackboard {
  Time now;
  // Navigation (latest estimate).
  bool navigation_valid = false;
  Pose2 pose;                    ///< estimated pose
  double vehicle_depth_m = 0.0;  ///< [m]
  double speed_mps = 0.0;        ///< [m/s]
  // Altimeter (latest filtered values).
  bool filter_ready = false;         ///< the moving window is full since the last restart
  bool altitude_valid = false;       ///< a valid sample arrived within max_sample_gap_s
  double filtered_altitude_m = 0.0;  ///< [m]
  double bottom_depth_m = 0.0;       ///< [m] filtered altitude + vehicle depth
  double signal = 0.0;               ///< latest detector input
  /// The detector's standing state: inside the feature (RANGE/REGION), or
  /// for CONTOUR which side of the threshold (+1 above, -1 below, 0 unknown).
  bool in_feature = false;
  int side = 0;
  // Events since the previous tick.
  std::array<SensedPoint, kMaxSensedPerTick> sensed{};
  int sensed_count = 0;
  std::array<Detection, kMaxDetectionsPerTick> detections{};
  int detection_count = 0;
  RejectCounters rejected;
  std::uint64_t accepted_samples = 0;
  /// Navigation jumps confirmed as fixes (sensor.nav_jump_confirm_samples): the filters
  /// restarted, and the drift estimate's epoch with them.
  std::uint64_t navigation_fixes = 0;
  /// The drift correction in force: pose = the navigation's position + this [m].
  Point2 position_correction_m{0.0, 0.0};
  // The stack's own state.
  /// The minimum-altitude reflex held control after the previous tick (BehaviorStack sets it;
  /// with safety.shoaling_lookahead_s it can act before the altitude is below the minimum).
  bool min_altitude_engaged = false;
};

}  // namespace trench_finder::core
