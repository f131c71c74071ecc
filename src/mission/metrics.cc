// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace trench_finder::mission {

MetricsAccumulator::MetricsAccumulator(const core::GridGeometry& geometry,
                                       std::vector<std::uint8_t> contour_cells)
    : geometry_(geometry), contour_(std::move(contour_cells)) {
  const int n = geometry_.cellCount();
  contour_.resize(static_cast<std::size_t>(n), 0);
  near_contour_.assign(static_cast<std::size_t>(n), 0);
  features_.assign(static_cast<std::size_t>(n), 0);
  entered_.assign(static_cast<std::size_t>(n), 0);
  crossed_.assign(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    if (contour_[static_cast<std::size_t>(i)] == 0) continue;
    ++contour_count_;
    const core::Cell c = geometry_.cellOf(i);
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const core::Cell d{c.col + dc, c.row + dr};
        if (geometry_.contains(d)) near_contour_[static_cast<std::size_t>(geometry_.index(d))] = 1;
      }
    }
  }
}

void MetricsAccumulator::onTick(double t_s, const core::Point2& truth_m,
                                const core::Point2& estimate_m, const core::Point2& believed_m,
                                double dt_s) {
  sim_time_s_ = t_s;
  if (has_last_) path_m_ += (truth_m - last_truth_).norm();
  has_last_ = true;
  last_truth_ = truth_m;
  const double err = (truth_m - estimate_m).norm();
  nav_error_final_m_ = err;
  nav_error_max_m_ = std::max(nav_error_max_m_, err);
  const double corrected_err = (truth_m - believed_m).norm();
  corrected_nav_error_final_m_ = corrected_err;
  corrected_nav_error_max_m_ = std::max(corrected_nav_error_max_m_, corrected_err);
  core::Cell c;
  if (geometry_.cellAt(truth_m, &c) && geometry_.zone().contains(truth_m)) {
    const int i = geometry_.index(c);
    if (near_contour_[static_cast<std::size_t>(i)] != 0) on_target_s_ += dt_s;
    if (i != last_cell_) {
      ++entries_;
      if (entered_[static_cast<std::size_t>(i)] == 0) {
        entered_[static_cast<std::size_t>(i)] = 1;
        ++distinct_;
      }
      last_cell_ = i;
    }
  } else {
    last_cell_ = -1;
  }
}

void MetricsAccumulator::onDetection(double t_s, const core::Point2& true_point_m) {
  if (first_detection_s_ < 0.0) first_detection_s_ = t_s;
  core::Cell c;
  if (!geometry_.cellAt(true_point_m, &c) || !geometry_.zone().contains(true_point_m)) return;
  const auto i = static_cast<std::size_t>(geometry_.index(c));
  if (features_[i] != 0) return;
  features_[i] = 1;
  if (contour_[i] == 0) return;
  ++contour_mapped_;
  if (tracked_s_ < 0.0 && coverage() >= kTrackedCoverage) {
    tracked_s_ = t_s;
    tracked_cells_ = contour_mapped_;
  }
}

void MetricsAccumulator::onTrueDepth(const core::Point2& truth_m, double bottom_depth_m,
                                     double level_m) {
  if (!std::isfinite(bottom_depth_m) || !std::isfinite(level_m)) {
    has_depth_ = false;
    return;
  }
  const double side = bottom_depth_m - level_m;
  if (has_depth_ && ((last_depth_m_ < 0.0) != (side < 0.0))) {
    const double f = last_depth_m_ / (last_depth_m_ - side);
    const core::Point2 p = last_depth_point_ + f * (truth_m - last_depth_point_);
    core::Cell c;
    if (geometry_.cellAt(p, &c) && geometry_.zone().contains(p)) {
      const auto i = static_cast<std::size_t>(geometry_.index(c));
      if (contour_[i] != 0 && crossed_[i] == 0) {
        crossed_[i] = 1;
        ++contour_crossed_;
      }
    }
  }
  has_depth_ = true;
  last_depth_m_ = side;
  last_depth_point_ = truth_m;
}

void MetricsAccumulator::judgeBehaviorMap(const std::vector<std::uint8_t>& behavior_features,
                                          Metrics* m) const {
  const std::size_t n = std::min(behavior_features.size(), contour_.size());
  int features = 0;
  int near = 0;
  int on_contour = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (behavior_features[i] == 0) continue;
    ++features;
    if (near_contour_[i] != 0) ++near;
    if (contour_[i] != 0) ++on_contour;
  }
  m->map_precision = features > 0 ? static_cast<double>(near) / features : 0.0;
  m->map_contour_coverage =
      contour_count_ > 0 ? static_cast<double>(on_contour) / contour_count_ : 0.0;
}

double MetricsAccumulator::coverage() const {
  return contour_count_ > 0 ? static_cast<double>(contour_mapped_) / contour_count_ : 0.0;
}

Metrics MetricsAccumulator::finish(int behavior_feature_cells, int visited_cells) const {
  Metrics m;
  m.contour_coverage = coverage();
  int features = 0;
  int near = 0;
  for (std::size_t i = 0; i < features_.size(); ++i) {
    if (features_[i] == 0) continue;
    ++features;
    if (near_contour_[i] != 0) ++near;
  }
  m.feature_precision = features > 0 ? static_cast<double>(near) / features : 0.0;
  m.time_on_target = sim_time_s_ > 0.0 ? on_target_s_ / sim_time_s_ : 0.0;
  m.path_length_m = path_m_;
  m.revisit_ratio =
      distinct_ > 0 ? static_cast<double>(entries_) / static_cast<double>(distinct_) : 0.0;
  m.time_to_first_detection_s = first_detection_s_;
  m.time_to_90pct_s = tracked_s_;
  if (first_detection_s_ >= 0.0) {
    const double end_s = tracked_s_ >= 0.0 ? tracked_s_ : sim_time_s_;
    const int cells = tracked_s_ >= 0.0 ? tracked_cells_ : contour_mapped_;
    const double hours = (end_s - first_detection_s_) / 3600.0;
    m.tracking_rate_cells_per_h =
        hours > 0.0 ? cells / hours : std::numeric_limits<double>::quiet_NaN();
  }
  m.nav_error_final_m = nav_error_final_m_;
  m.nav_error_max_m = nav_error_max_m_;
  m.corrected_nav_error_final_m = corrected_nav_error_final_m_;
  m.corrected_nav_error_max_m = corrected_nav_error_max_m_;
  m.grounded = grounded_;
  m.sim_time_s = sim_time_s_;
  m.contour_cells = contour_count_;
  m.contour_cells_mapped = contour_mapped_;
  m.contour_cells_crossed = contour_crossed_;
  m.contour_crossed =
      contour_count_ > 0 ? static_cast<double>(contour_crossed_) / contour_count_ : 0.0;
  m.feature_cells = behavior_feature_cells;
  m.visited_cells = visited_cells;
  return m;
}

void MetricsAccumulator::checkpoint(core::CheckpointArchive& a) noexcept {
  a.field(features_);
  a.field(entered_);
  a.field(crossed_);
  a.field(contour_crossed_);
  a.field(has_depth_);
  a.field(last_depth_m_);
  a.field(last_depth_point_);
  a.field(contour_mapped_);
  a.field(sim_time_s_);
  a.field(on_target_s_);
  a.field(path_m_);
  a.field(has_last_);
  a.field(last_truth_);
  a.field(last_cell_);
  a.field(entries_);
  a.field(distinct_);
  a.field(first_detection_s_);
  a.field(tracked_s_);
  a.field(tracked_cells_);
  a.field(nav_error_final_m_);
  a.field(nav_error_max_m_);
  a.field(corrected_nav_error_final_m_);
  a.field(corrected_nav_error_max_m_);
  a.field(grounded_);
}

}  // namespace trench_finder::mission
