// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/sensor_processor.h"

#include <algorithm>
#include <cmath>

#include "checkpoint_fields.h"

namespace trench_finder::core {

SensorProcessor::SensorProcessor(const SensorConfig& sensor,
                                 const DetectionConfig& detection) noexcept
    : sensor_(sensor),
      detection_(detection),
      filter_(sensor.filter_window_samples),
      filter_x_(sensor.filter_window_samples),
      filter_y_(sensor.filter_window_samples),
      filter_dr_x_(sensor.filter_window_samples),
      filter_dr_y_(sensor.filter_window_samples),
      detector_(detection),
      max_gap_(Duration::fromSeconds(sensor.max_sample_gap_s)),
      hist_spacing_m_(detection.gradient_baseline_m /
                      (0.5 * static_cast<double>(kGradientHistory))) {}

void SensorProcessor::reset() noexcept {
  board_ = Blackboard{};
  has_navigation_ = false;
  has_altimeter_ = false;
  last_nav_stamp_ = Time{};
  last_alt_stamp_ = Time{};
  path_m_ = 0.0;
  last_path_point_ = Point2(0.0, 0.0);
  has_path_point_ = false;
  jump_count_ = 0;
  dr_position_m_ = Point2(0.0, 0.0);
  restart();
}

void SensorProcessor::restart() noexcept {
  filter_.reset();
  filter_x_.reset();
  filter_y_.reset();
  filter_dr_x_.reset();
  filter_dr_y_.reset();
  detector_.reset();
  hist_count_ = 0;
  hist_head_ = 0;
  gate_count_ = 0;
  gate_head_ = 0;
  board_.filter_ready = false;
  board_.in_feature = false;
  board_.side = 0;
}

bool SensorProcessor::navigationJump(const NavigationSample& sample) noexcept {
  const double gate = sensor_.nav_jump_gate_m;
  if (!(gate > 0.0) || !has_navigation_) return false;
  const Point2& p = sample.pose.position_m;
  const double speed = std::max(std::fabs(sample.speed_mps), std::fabs(board_.speed_mps));
  const double dt_s = std::max(0.0, (sample.stamp - last_nav_stamp_).seconds());
  if ((p - dr_position_m_).norm() <= gate + speed * dt_s) {
    jump_count_ = 0;
    return false;
  }
  // A jump: one of a run when it agrees with the previous jumped sample.
  const double since_s = std::max(0.0, (sample.stamp - jump_last_stamp_).seconds());
  const bool agrees = jump_count_ > 0 && (p - jump_last_).norm() <= gate + speed * since_s;
  jump_count_ = agrees ? jump_count_ + 1 : 1;
  jump_last_ = p;
  jump_last_stamp_ = sample.stamp;
  if (jump_count_ < std::max(1, sensor_.nav_jump_confirm_samples)) return true;
  // Confirmed (a fix): accepted; what was sensed in the old frame is not mixed with the new.
  jump_count_ = 0;
  ++board_.navigation_fixes;
  board_.position_correction_m = Point2(0.0, 0.0);  // a fix is the truth: no drift yet
  restart();
  has_path_point_ = false;
  return false;
}

bool SensorProcessor::outlierGate(double altitude_m) noexcept {
  if (!(sensor_.outlier_gate_m > 0.0)) return false;
  const int window = std::clamp(sensor_.outlier_window_samples, 3, kMaxOutlierWindow);
  gate_window_[static_cast<std::size_t>(gate_head_)] = altitude_m;
  gate_head_ = (gate_head_ + 1) % window;
  gate_count_ = std::min(gate_count_ + 1, window);
  if (gate_count_ < 3) return false;  // no median to judge by yet
  std::array<double, kMaxOutlierWindow> sorted{};
  std::copy_n(gate_window_.begin(), gate_count_, sorted.begin());
  const auto end = sorted.begin() + gate_count_;
  const auto mid = sorted.begin() + gate_count_ / 2;
  std::nth_element(sorted.begin(), mid, end);
  double median = *mid;
  if (gate_count_ % 2 == 0) median = 0.5 * (median + *std::max_element(sorted.begin(), mid));
  return std::fabs(altitude_m - median) > sensor_.outlier_gate_m;
}

bool SensorProcessor::addNavigation(const NavigationSample& sample) noexcept {
  const Point2& p = sample.pose.position_m;
  if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(sample.pose.heading_rad) ||
      !std::isfinite(sample.vehicle_depth_m) || !std::isfinite(sample.speed_mps)) {
    ++board_.rejected.not_finite;
    return false;
  }
  if (std::fabs(p.x()) > kMaxNavigationCoordinateM ||
      std::fabs(p.y()) > kMaxNavigationCoordinateM ||
      std::fabs(sample.vehicle_depth_m) > kMaxNavigationCoordinateM ||
      std::fabs(sample.speed_mps) > kMaxNavigationSpeedMps) {
    ++board_.rejected.out_of_range;
    return false;
  }
  if (has_navigation_ && sample.stamp < last_nav_stamp_) {
    ++board_.rejected.time_backwards;
    return false;
  }
  if (navigationJump(sample)) {
    ++board_.rejected.nav_jump;
    return false;
  }
  has_navigation_ = true;
  last_nav_stamp_ = sample.stamp;
  dr_position_m_ = p;
  const Point2 corrected = p + board_.position_correction_m;
  if (has_path_point_) path_m_ += (corrected - last_path_point_).norm();
  last_path_point_ = corrected;
  has_path_point_ = true;

  board_.navigation_valid = true;
  board_.pose = sample.pose;
  board_.pose.position_m = corrected;
  board_.vehicle_depth_m = sample.vehicle_depth_m;
  board_.speed_mps = sample.speed_mps;
  return true;
}

bool SensorProcessor::gradientSignal(double bottom_depth_m, double* signal) noexcept {
  const double baseline = detection_.gradient_baseline_m;
  auto at = [this](int age_index) {  // 0 = oldest
    return static_cast<std::size_t>((hist_head_ - hist_count_ + age_index + 2 * kGradientHistory) %
                                    kGradientHistory);
  };
  // Drop the oldest entries while the next one is still a full baseline behind,
  // so that the oldest entry is the newest one at least `baseline` behind.
  while (hist_count_ >= 2 && path_m_ - hist_s_[at(1)] >= baseline) --hist_count_;

  bool have = false;
  if (hist_count_ > 0) {
    const double ds = path_m_ - hist_s_[at(0)];
    if (ds >= baseline && ds > 0.0) {
      *signal = (bottom_depth_m - hist_depth_[at(0)]) / ds;
      have = true;
    }
  }

  // Store this sample, decimated in path distance so that the history always
  // spans the baseline (even when the vehicle is slow or stationary).
  if (hist_count_ == 0 || path_m_ - hist_s_[at(hist_count_ - 1)] >= hist_spacing_m_) {
    const auto slot = static_cast<std::size_t>(hist_head_);
    hist_s_[slot] = path_m_;
    hist_depth_[slot] = bottom_depth_m;
    hist_head_ = (hist_head_ + 1) % kGradientHistory;
    if (hist_count_ < kGradientHistory) ++hist_count_;  // else the oldest was overwritten
  }
  return have;
}

bool SensorProcessor::addAltimeter(const AltimeterSample& sample) noexcept {
  RejectCounters& rej = board_.rejected;
  if (!sample.valid) {
    ++rej.dropout;
    return false;
  }
  if (!std::isfinite(sample.altitude_m)) {
    ++rej.not_finite;
    return false;
  }
  if (sample.altitude_m < sensor_.min_valid_altitude_m ||
      sample.altitude_m > sensor_.max_valid_altitude_m) {
    ++rej.out_of_range;
    return false;
  }
  if (has_altimeter_ && sample.stamp < last_alt_stamp_) {
    ++rej.time_backwards;
    return false;
  }
  if (!has_navigation_) {
    ++rej.no_navigation;
    return false;
  }
  if (has_altimeter_ && sample.stamp - last_alt_stamp_ > max_gap_) restart();
  if (outlierGate(sample.altitude_m)) {
    ++rej.outlier;
    return false;
  }

  has_altimeter_ = true;
  last_alt_stamp_ = sample.stamp;
  ++board_.accepted_samples;

  const double filtered = filter_.add(sample.altitude_m);
  // The window's mean position: where the mean altitude belongs.
  const Point2 window_centre(filter_x_.add(board_.pose.position_m.x()),
                             filter_y_.add(board_.pose.position_m.y()));
  const Point2 dr_window_centre(filter_dr_x_.add(dr_position_m_.x()),
                                filter_dr_y_.add(dr_position_m_.y()));
  const double bottom = filtered + board_.vehicle_depth_m;
  board_.filtered_altitude_m = filtered;
  board_.bottom_depth_m = bottom;
  board_.filter_ready = filter_.full();
  if (!board_.filter_ready) return true;  // not settled: no sensed point, no detection

  double signal = bottom;
  if (detection_.type == DetectionType::kGradient && !gradientSignal(bottom, &signal)) return true;

  SensedPoint point;
  point.stamp = sample.stamp;
  point.position_m = window_centre;
  point.dr_position_m = dr_window_centre;
  point.bottom_depth_m = bottom;
  point.signal = signal;
  board_.signal = signal;
  if (board_.sensed_count < kMaxSensedPerTick) {
    board_.sensed[static_cast<std::size_t>(board_.sensed_count++)] = point;
  } else {
    ++rej.overflow;
  }

  Detection detection;
  if (detector_.update(point, &detection)) {
    if (board_.detection_count < kMaxDetectionsPerTick) {
      board_.detections[static_cast<std::size_t>(board_.detection_count++)] = detection;
    } else {
      ++rej.overflow;
    }
  }
  board_.in_feature = detector_.inFeature();
  board_.side = detector_.side();
  return true;
}

void SensorProcessor::publish(Time now, Blackboard* out) noexcept {
  if (out == nullptr) return;  // nothing consumed: the events stay for the next call
  *out = board_;
  out->now = now;
  const Duration age = now - last_alt_stamp_;
  out->altitude_valid = has_altimeter_ && age <= max_gap_ && age >= Duration() - max_gap_;
  board_.sensed_count = 0;
  board_.detection_count = 0;
}

void SensorProcessor::checkpoint(CheckpointArchive& a) noexcept {
  filter_.checkpoint(a);
  filter_x_.checkpoint(a);
  filter_y_.checkpoint(a);
  filter_dr_x_.checkpoint(a);
  filter_dr_y_.checkpoint(a);
  a.field(dr_position_m_);
  detector_.checkpoint(a);
  a.field(board_);
  a.field(has_navigation_);
  a.field(has_altimeter_);
  a.field(last_nav_stamp_);
  a.field(last_alt_stamp_);
  a.field(hist_s_);
  a.field(hist_depth_);
  a.field(jump_count_);
  a.field(jump_last_);
  a.field(jump_last_stamp_);
  a.field(gate_window_);
  a.bounded(gate_count_, 0, kMaxOutlierWindow);
  a.bounded(gate_head_, 0, kMaxOutlierWindow - 1);
  a.bounded(hist_count_, 0, kGradientHistory);
  a.bounded(hist_head_, 0, kGradientHistory - 1);
  a.field(path_m_);
  a.field(last_path_point_);
  a.field(has_path_point_);
}

}  // namespace trench_finder::core
