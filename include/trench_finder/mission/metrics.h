// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Mission metrics (the keys of metrics.json; definitions in docs/METRICS.md).
#pragma once

#include <string>
#include <vector>

#include "trench_finder/mission/mission_record.h"

namespace trench_finder::mission {

struct Metrics {
  double contour_coverage =
      0.0;  ///< true contour cells in the zone held by the true-position feature map
  double feature_precision =
      0.0;                      ///< behavior feature cells within one cell of a true contour cell
  double time_on_target = 0.0;  ///< fraction of mission time truly within one cell of the contour
  double path_length_m = 0.0;   ///< true path over ground
  double revisit_ratio = 0.0;   ///< cell entries / distinct cells entered (1 = no revisits)
  double time_to_first_detection_s = -1.0;  ///< -1: never
  double nav_error_final_m = 0.0;
  double nav_error_max_m = 0.0;
  /// The same for the position the behavior used: the navigation's corrected by the drift
  /// estimate (drift.enabled; equal to nav_error_* without it).
  double corrected_nav_error_final_m = 0.0;
  double corrected_nav_error_max_m = 0.0;
  /// The drift estimator's last estimate (drift.enabled; drift_enabled false and zeros
  /// without): the current in the navigation's frame, East and North [m/s], its standard
  /// deviation along the weakest direction, and the directions it corrected (0-2).
  bool drift_enabled = false;
  double drift_current_east_mps = 0.0;
  double drift_current_north_mps = 0.0;
  double drift_sigma_mps = 0.0;
  int drift_observable_directions = 0;
  /// Times the behavior's maps were rebuilt under a new estimate (drift.map_history_records).
  int drift_map_rebuilds = 0;
  bool grounded = false;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double real_time_factor = 0.0;
  // Supporting figures.
  int contour_cells = 0;  ///< true contour cells inside the zone
  int contour_cells_mapped = 0;
  /// True contour cells in which the true track crossed the target level: what a detector
  /// that fires only on true crossings could map along this path (the path's limit; near
  /// misses seen through noise can map a few cells more, docs/METRICS.md).
  int contour_cells_crossed = 0;
  double contour_crossed = 0.0;  ///< contour_cells_crossed / contour_cells
  int feature_cells = 0;
  /// The behavior's own feature map as it stands at the end (where it believes the features
  /// are, in its navigation frame; drift estimation moves it): its cells within one cell of a
  /// true contour cell over all its cells, and the true contour cells it holds over all.
  double map_precision = 0.0;
  double map_contour_coverage = 0.0;
  int visited_cells = 0;
  double contour_length_m = 0.0;  ///< true target contour inside the zone
  /// First time [s] contour_coverage reached kTrackedCoverage (0.9); -1: never.
  double time_to_90pct_s = -1.0;
  /// True contour cells mapped per hour from the first detection to time_to_90pct_s (the
  /// mission end when never reached); -1: never detected; NaN: the two times coincide.
  double tracking_rate_cells_per_h = -1.0;
  std::vector<CoverageAt> coverage_over_time;
};

}  // namespace trench_finder::mission

#include <cstdint>

#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/grid_geometry.h"

namespace trench_finder::mission {

/// The coverage at which tracking counts as done (time_to_90pct_s, tracking_rate_cells_per_h).
constexpr double kTrackedCoverage = 0.9;

/// Accumulates the metrics over a mission, tick by tick, against the true
/// contour cells of the behavior's map grid. See docs/METRICS.md.
class MetricsAccumulator {
 public:
  /// `contour_cells`: row-major over `geometry`, 1 = the true contour passes through the cell.
  MetricsAccumulator(const core::GridGeometry& geometry, std::vector<std::uint8_t> contour_cells);

  /// Once per tick, with the true and estimated positions and the tick length.
  /// `believed_m`: the estimate corrected for the drift (estimate_m without drift estimation).
  void onTick(double t_s, const core::Point2& truth_m, const core::Point2& estimate_m,
              const core::Point2& believed_m, double dt_s);
  /// A detection, placed where the vehicle truly was.
  void onDetection(double t_s, const core::Point2& true_point_m);
  /// Once per tick, the true bottom depth under the true position (NaN over land): a change
  /// of side of `level_m` between two ticks is a true crossing, placed by linear
  /// interpolation, and marks its cell crossed.
  void onTrueDepth(const core::Point2& truth_m, double bottom_depth_m, double level_m);
  void onGrounded() { grounded_ = true; }

  /// Fraction of true contour cells held by the true-position feature map so far.
  [[nodiscard]] double coverage() const;
  /// Fills every field but wall_time_s / real_time_factor. `behavior_feature_cells` and
  /// `visited_cells` come from the behavior's own maps.
  [[nodiscard]] Metrics finish(int behavior_feature_cells, int visited_cells) const;
  /// map_precision and map_contour_coverage of `*m` from the behavior's own feature layer
  /// (FeatureMaps::featureLayer(), the same grid), as it stands: in its navigation frame.
  void judgeBehaviorMap(const std::vector<std::uint8_t>& behavior_features, Metrics* m) const;

  [[nodiscard]] const std::vector<std::uint8_t>& trueFeatureCells() const { return features_; }
  [[nodiscard]] const std::vector<std::uint8_t>& contourCells() const { return contour_; }
  /// 1 = a true contour cell the true track crossed the level in (onTrueDepth).
  [[nodiscard]] const std::vector<std::uint8_t>& crossedCells() const { return crossed_; }
  /// The accumulators (mission_checkpoint.h); the geometry and the contour cells, fixed at
  /// construction, are not saved.
  void checkpoint(core::CheckpointArchive& a) noexcept;

 private:
  core::GridGeometry geometry_;
  std::vector<std::uint8_t> contour_;
  std::vector<std::uint8_t> near_contour_;  // contour dilated by one cell (Chebyshev)
  std::vector<std::uint8_t> features_;      // true-position feature cells
  std::vector<std::uint8_t> entered_;
  std::vector<std::uint8_t> crossed_;  // true contour cells the true track crossed the level in
  int contour_count_ = 0;
  int contour_crossed_ = 0;
  bool has_depth_ = false;
  double last_depth_m_ = 0.0;
  core::Point2 last_depth_point_{0.0, 0.0};
  int contour_mapped_ = 0;
  double sim_time_s_ = 0.0;
  double on_target_s_ = 0.0;
  double path_m_ = 0.0;
  bool has_last_ = false;
  core::Point2 last_truth_{0.0, 0.0};
  int last_cell_ = -1;
  std::int64_t entries_ = 0;
  std::int64_t distinct_ = 0;
  double first_detection_s_ = -1.0;
  double tracked_s_ = -1.0;  // when coverage first reached kTrackedCoverage
  int tracked_cells_ = 0;    // contour_mapped_ then
  double nav_error_final_m_ = 0.0;
  double nav_error_max_m_ = 0.0;
  double corrected_nav_error_final_m_ = 0.0;
  double corrected_nav_error_max_m_ = 0.0;
  bool grounded_ = false;
};

}  // namespace trench_finder::mission
