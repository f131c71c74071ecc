// Copyright 2026 trench_finder developers. Apache-2.0.
//
// An online estimate of the unsensed drift of dead reckoning from the vehicle's own data,
// with no prior map (issue 14): where the corrected track crosses itself, the bottom must
// read the same depth.
//
// Model. Dead reckoning integrates the water-relative velocity and is blind to the current
// c, so the true position drifts from the estimate as
//     truth(t) = dr(t) + c * tau(t),      tau = t - (the start, or the last navigation reset)
// (a constant current; a heading bias or a speed bias rotate and scale the dead-reckoned map
// about its start, which the map's own consistency cannot see: they are left to acoustic
// fixes). Samples of the filtered bottom depth z at dead-reckoned positions are kept in a
// bounded store. Two samples i, j taken at least min_separation_s apart whose corrected
// positions q = dr + c_hat * tau lie within pair_radius_m of one another, on tracks that cross
// at an angle, read the same bottom up to its slope:
//     z_i - z_j = g . (truth_i - truth_j) = g . (q_i - q_j) + (tau_i - tau_j) g . (c - c_hat)
// where g, the bottom gradient there, comes from the along-track slopes of the two crossing
// tracks (two directions, two slopes). Each pair is one linear equation in c - c_hat.
//
// Fit. First a coarse search: the current on a grid over +/- max_current_mps whose corrected
// samples agree best (mean truncated |z_i - z_j| over close pairs); then, at every update,
// a Gauss-Newton step on the pairs with Huber weights and a Gaussian prior, relinearised at
// the new estimate (pairs whose offset uncertainty sigma * |tau_i - tau_j| exceeds
// linear_length_m are left out until the estimate is good enough for them). The estimate is
// observable when the posterior standard deviation along its weakest direction is at most
// observable_sigma_mps. Each direction of the covariance is judged on its own: a flat bottom
// (no slope) makes none observable and offset_m() stays zero; one sloping one way only (a
// straight trench) makes the across-slope component observable and corrects only that.
//
// Status (issue 14, first part): tested on synthetic missions (test/core/drift_estimator_test.cc:
// a rolling bottom gives the current within 0.002 m/s and removes the drift; a flat bottom
// and a straight trench's axis are judged unobservable and left alone). Not yet wired into
// the BehaviorStack. Replayed offline on mission3_weak_current's Charles basin track, the
// coarse search still falls into wrong matches along the main trench's axis, which the
// residual test then refuses: no correction, no harm, no gain yet. Measured offline on that
// track (seed 1): its drift is exactly current (0.0110, 0.0040) m/s plus a similarity
// (scale 5.2 %, rotation 1.1 deg) about the start; the close-pair cost is blurred by the
// slope inside the pair radius (0.31 m at the true current, 0.30 at zero), while a crossover
// cost (the depths interpolated at the exact intersection of the two corrected track
// segments) has a clear minimum (0.13 m at the true current against 0.23 at zero and 0.72
// typical), about +/-0.005 m/s wide after 8 h: the next step is crossovers, a global search
// early (a wide basin) and a local search around the estimate after.
//
// Real-time: init() allocates the store; addSample(), resetEpoch() and update() allocate
// nothing and throw nothing. update() does its work only when due (update_interval_s):
// O(samples) per Gauss-Newton step and O(grid x search_subsample) for the coarse search,
// which runs until the estimate is observable.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "trench_finder/core/geometry.h"
#include "trench_finder/core/time.h"

namespace trench_finder::core {

struct DriftConfig {
  double sample_spacing_m = 5.0;     ///< [m] path between stored samples
  int max_samples = 8192;            ///< the store; when full, every other sample is dropped
  double slope_window_m = 10.0;      ///< [m] along-track slope over this much straight path
  double pair_radius_m = 8.0;        ///< [m] corrected positions this close make a pair
  double min_separation_s = 120.0;   ///< [s] pairs only between passes this far apart
  double min_crossing_rad = 0.3;     ///< tracks crossing at less than this [rad] give no gradient
  double min_slope = 0.003;          ///< [m/m] flatter pairs carry no information
  double depth_sigma_m = 0.05;       ///< [m] one sample's bottom depth (filtered altitude)
  double update_interval_s = 60.0;   ///< [s] between fits
  double search_interval_s = 600.0;  ///< [s] between coarse searches (until observable)
  double prior_sigma_mps = 0.3;      ///< [m/s] prior on each current component
  double max_current_mps = 0.3;      ///< [m/s] coarse search over +/- this per axis
  double linear_length_m = 25.0;     ///< [m] largest offset uncertainty a pair may carry
  double observable_sigma_mps = 0.004;  ///< [m/s] posterior sigma that makes it observable
  int search_subsample = 1024;          ///< samples the coarse search uses (at most)
  int max_pairs = 8192;                 ///< pairs one fit uses (at most)
  double huber_k = 1.5;                 ///< Huber threshold [sigma]
};

/// What the estimator believes (DriftEstimator::estimate()).
struct DriftEstimate {
  Point2 current_mps{0.0, 0.0};  ///< the unsensed current: truth - dead reckoning grows at this
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  ///< [m^2/s^2]
  bool observable = false;        ///< the weakest direction's sigma <= observable_sigma_mps
  int observable_directions = 0;  ///< 0, 1 (a bottom sloping one way) or 2
  /// Projection onto the observable directions (offsets use only these components).
  Eigen::Matrix2d observable_projection = Eigen::Matrix2d::Zero();
  bool searched = false;        ///< the coarse search has run (the estimate is not the prior)
  int pairs = 0;                ///< pairs in the last fit
  double rms_residual_m = 0.0;  ///< of the last fit's pairs
  std::uint64_t updates = 0;    ///< fits made
  [[nodiscard]] double sigmaMax_mps() const noexcept;  ///< along the weakest direction
};

class DriftEstimator {
 public:
  /// Allocates the store (config.max_samples) and the pair buffers; the epoch starts at `start`.
  void init(const DriftConfig& config, Time start);
  /// Clears the samples and the estimate; the epoch starts at `start`.
  void reset(Time start) noexcept;

  /// A filtered bottom depth at a dead-reckoned position (SensedPoint's position_m and
  /// bottom_depth_m); stored every sample_spacing_m of path. Non-finite values are ignored.
  void addSample(Time stamp, const Point2& dr_position_m, double bottom_depth_m) noexcept;
  /// The navigation was reset (an accepted acoustic fix): its drift starts again from zero.
  void resetEpoch(Time t) noexcept;
  /// Fits when due (update_interval_s since the last fit); true when a fit ran.
  bool update(Time now) noexcept;

  [[nodiscard]] const DriftEstimate& estimate() const noexcept { return estimate_; }
  /// The correction for a dead-reckoned position taken at `t` in the current epoch:
  /// truth ~ dr + offset_m(t), in the observable directions only (zero when none is).
  [[nodiscard]] Point2 offset_m(Time t) const noexcept;
  /// The same for a stored sample's own epoch (tau = its time since its epoch start).
  [[nodiscard]] Point2 offsetAt_m(double tau_s) const noexcept;
  [[nodiscard]] int sampleCount() const noexcept { return count_; }
  [[nodiscard]] const DriftConfig& config() const noexcept { return config_; }

 private:
  struct Sample {
    std::int64_t t_ns = 0;
    double tau_s = 0.0;  ///< time since the sample's epoch started
    Point2 dr_m{0.0, 0.0};
    double z_m = 0.0;
    double path_m = 0.0;  ///< path travelled since reset() when stored
    // Along-track slope over the preceding slope_window_m (valid when has_slope).
    bool has_slope = false;
    double slope = 0.0;
    Point2 dir{1.0, 0.0};
  };
  struct Pair {
    Eigen::RowVector2d h{0.0, 0.0};  ///< (tau_i - tau_j) g
    double y = 0.0;                  ///< z_i - z_j - g . (q_i - q_j), at the linearisation point
  };

  void store(const Sample& s) noexcept;
  void decimate() noexcept;
  void coarseSearch() noexcept;
  /// Mean truncated depth disagreement of the subsample's close pairs under `c`; false
  /// when fewer than a minimum of pairs were found.
  bool agreement(const Point2& c, int stride, double* cost, int* pairs) noexcept;
  void refine() noexcept;
  /// The spatial hash over corrected positions of every `stride`-th sample under `c`.
  void buildIndex(const Point2& c, int stride) noexcept;
  [[nodiscard]] std::size_t bucket(std::int64_t ix, std::int64_t iy) const noexcept;
  [[nodiscard]] Point2 corrected(const Sample& s, const Point2& c) const noexcept {
    return s.dr_m + c * s.tau_s;
  }

  DriftConfig config_;
  std::vector<Sample> samples_;
  int count_ = 0;
  std::vector<Sample> recent_;  ///< ring of the last stored samples, for the slope
  int recent_count_ = 0;
  int recent_head_ = 0;
  double path_m_ = 0.0;  ///< path travelled since reset()
  double path_at_store_m_ = 0.0;
  bool has_last_ = false;
  Point2 last_position_m_{0.0, 0.0};
  std::int64_t epoch_start_ns_ = 0;
  std::int64_t last_update_ns_ = 0;
  bool has_search_ = false;
  std::int64_t last_search_ns_ = 0;
  bool has_update_ = false;
  // The spatial hash: heads_[bucket] -> first sample, next_[sample] -> the next in its bucket.
  std::vector<std::int32_t> heads_;
  std::vector<std::int32_t> next_;
  std::vector<Pair> pairs_;
  std::vector<double> costs_;  ///< the coarse grid's costs (for the contrast test)
  struct Candidate {
    Point2 current{0.0, 0.0};
    double cost = 0.0;
    int pairs = 0;
  };
  std::vector<Candidate> candidates_;  ///< the coarse grid's judged currents
  /// The uncertainty that gates the pairs of a refinement (the search's resolution, then the
  /// fit's covariance).
  Eigen::Matrix2d gate_cov_ = Eigen::Matrix2d::Identity();
  DriftEstimate estimate_;
};

}  // namespace trench_finder::core
