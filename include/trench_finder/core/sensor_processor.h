// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Sensor processing outside the behaviors (paper Sec. III-B): validates raw
// altimeter and navigation samples, filters the altitude with a moving
// window, forms the measured bottom depth (filtered altitude + latest
// vehicle depth), the detector signal (that depth, or its slope along the
// path over gradient_baseline_m), runs the FeatureDetector, and publishes the
// result to the blackboard once per tick.
//
// Rejection (counted in RejectCounters, the add function returns false; a
// rejected sample never reaches the filter, the gradient history or the maps):
//  - navigation: non-finite x, y, heading, depth or speed -> not_finite; |x|, |y| or
//    |depth| beyond kMaxNavigationCoordinateM (10 000 km) or |speed| beyond
//    kMaxNavigationSpeedMps -> out_of_range (finite but absurd: no map or plan is made
//    from it); with sensor.nav_jump_gate_m > 0, a position farther than the gate plus
//    speed x elapsed time from the last accepted one -> nav_jump, unless it is the
//    nav_jump_confirm_samples-th in a row of samples that agree with one another (a
//    position fix or a reset of the navigation): that one is accepted and the
//    filter, the gradient history and the detector restart (their samples were
//    placed in the old frame);
//    stamp older than the last accepted navigation stamp -> time_backwards
//    (an equal stamp is accepted).
//  - altimeter, checked in this order: valid == false -> dropout; non-finite
//    altitude -> not_finite; altitude outside [min_valid_altitude_m,
//    max_valid_altitude_m] -> out_of_range; stamp older than the last
//    accepted altimeter stamp -> time_backwards (equal accepted); no
//    navigation estimate yet -> no_navigation; with sensor.outlier_gate_m > 0, an
//    altitude farther than the gate from the median of the last
//    outlier_window_samples altitudes that got this far (it and earlier outliers
//    included) -> outlier. An isolated spike (a false return) is thus dropped,
//    while a true step of the bottom (a cliff) is accepted once it makes the
//    majority of the window (after (window - 1) / 2 samples): the gate cannot lock
//    out a new depth.
//
// Restart: when the time between two accepted altimeter samples exceeds
// max_sample_gap_s, the filter, the gradient history and the detector are
// reset before the new sample is used. After a (re)start, samples are
// filtered but produce no SensedPoint and no detection until the window is
// full (filter_ready), so an unsettled filter never reaches the maps.
//
// Signals:
//  - kScalar: signal = bottom depth [m, positive down].
//  - kGradient: signal = (depth_now - depth_then) / (s_now - s_then) [m/m],
//    where s is the along-path distance accumulated from successive accepted
//    navigation positions and "then" is the newest stored sample at least
//    gradient_baseline_m behind. POSITIVE = GETTING DEEPER along the path;
//    the slope is signed, so a CONTOUR/REGION threshold of +0.05 sees only
//    descending slopes (use a negative threshold, REGION kBelow, or a RANGE
//    for ascending ones). Until the path since the (re)start covers the
//    baseline there is no signal and no SensedPoint. The history is
//    decimated to one entry per baseline / (kGradientHistory / 2) of path,
//    so it spans the baseline at any speed, including a stationary vehicle.
//
// Every SensedPoint is placed at the mean of the navigation positions at
// which the samples in the filter window were accepted (the latest position
// at each sample): a moving average of depths taken along the path is the
// depth at the window's mean position, so placing it at the newest position
// would put every point, and every detection, half the window's path late
// (0.4 m at 5 samples, 5 Hz and 1 m/s; enough to move a contour crossing near
// a cell edge into the next map cell). The point is appended to the per-tick
// list and fed to the detector; detections are appended to theirs. A full list drops the event and
// counts rejected.overflow (the detector still sees every point).
//
// publish(now, out) copies the accumulated board with `now`, in_feature /
// side of the detector, and altitude_valid = an accepted altimeter sample
// within max_sample_gap_s of `now` (either direction); then it clears the
// per-tick lists. RejectCounters and accepted_samples (accepted altimeter
// samples) are cumulative since construction or reset().
//
// The constructor takes the config (setup); every other member is real-time safe.
#pragma once

#include <array>

#include "trench_finder/core/blackboard.h"
#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/config.h"
#include "trench_finder/core/feature_detector.h"
#include "trench_finder/core/moving_average.h"
#include "trench_finder/core/samples.h"

namespace trench_finder::core {

/// [m] Navigation coordinates (and depth) beyond this are absurd: rejected.
constexpr double kMaxNavigationCoordinateM = 1e7;
/// [m/s] Navigation speeds beyond this are absurd: rejected.
constexpr double kMaxNavigationSpeedMps = 100.0;

class SensorProcessor {
 public:
  SensorProcessor(const SensorConfig& sensor, const DetectionConfig& detection) noexcept;
  /// Back to the just-constructed state (counters included).
  void reset() noexcept;

  /// Returns false when the sample was rejected (and counted). The jump gate judges the
  /// position as given; the pose the behaviors see is it plus the position correction.
  bool addNavigation(const NavigationSample& sample) noexcept;
  /// The drift correction (drift_estimator.h) added to every navigation position from the
  /// next sample on; SensedPoint::dr_position_m keeps the uncorrected one.
  void setPositionCorrection(const Point2& correction_m) noexcept {
    board_.position_correction_m = correction_m;
  }
  /// Returns false when the sample was rejected (and counted). The sample is
  /// taken at the latest navigation estimate (the SensedPoint is placed at the
  /// filter window's mean of those positions).
  bool addAltimeter(const AltimeterSample& sample) noexcept;

  /// Writes the snapshot for the tick at `now` and clears the per-tick event
  /// lists for the next tick. With a null `out` nothing happens.
  void publish(Time now, Blackboard* out) noexcept;

  [[nodiscard]] const RejectCounters& rejected() const noexcept { return board_.rejected; }
  [[nodiscard]] std::uint64_t navigationFixes() const noexcept { return board_.navigation_fixes; }

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  void restart() noexcept;  // filter, detector and gradient history
  /// The navigation jump gate: true when `sample` is an unconfirmed jump (to reject).
  bool navigationJump(const NavigationSample& sample) noexcept;
  /// The outlier gate: records `altitude_m` and returns true when it is an outlier.
  bool outlierGate(double altitude_m) noexcept;
  /// Updates the gradient history; true and `*signal` set when a slope exists.
  bool gradientSignal(double bottom_depth_m, double* signal) noexcept;

  SensorConfig sensor_;
  DetectionConfig detection_;
  MovingAverage filter_;
  MovingAverage filter_x_;  // positions of the samples in the altitude window
  MovingAverage filter_y_;
  MovingAverage filter_dr_x_;  // the same, uncorrected
  MovingAverage filter_dr_y_;
  Point2 dr_position_m_{0.0, 0.0};  // the latest accepted navigation position, uncorrected
  FeatureDetector detector_;
  Duration max_gap_;
  double hist_spacing_m_ = 0.0;  // [m] minimum path between stored gradient samples
  Blackboard board_;             // accumulates events between publish() calls
  bool has_navigation_ = false;
  bool has_altimeter_ = false;
  Time last_nav_stamp_;
  Time last_alt_stamp_;
  // Along-path history for the gradient signal: (path distance, depth).
  static constexpr int kGradientHistory = 256;
  std::array<double, kGradientHistory> hist_s_{};
  std::array<double, kGradientHistory> hist_depth_{};
  // The navigation jump gate: the run of jumped samples that agree with one another.
  int jump_count_ = 0;
  Point2 jump_last_{0.0, 0.0};
  Time jump_last_stamp_;
  // The outlier gate's window of recent altitudes (a ring).
  std::array<double, kMaxOutlierWindow> gate_window_{};
  int gate_count_ = 0;
  int gate_head_ = 0;
  int hist_count_ = 0;
  int hist_head_ = 0;
  double path_m_ = 0.0;
  Point2 last_path_point_{0.0, 0.0};
  bool has_path_point_ = false;
};

}  // namespace trench_finder::core
