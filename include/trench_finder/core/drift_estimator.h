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
// fixes). Samples of the filtered bottom depth at dead-reckoned positions are kept in a
// bounded store; consecutive samples make track segments.
//
// Crossovers (the marine geophysicist's crossover analysis). Under a trial current c the
// corrected track q = dr + c * tau crosses itself; at each crossing of two segments taken at
// least min_separation_s apart, the depths interpolated along each segment at the exact
// intersection must agree. The cost of c is the mean of the squared disagreements
// (truncated at 1 m), over the crossovers where the bottom slopes (on flat ground every
// current agrees).
//
// Search. A global grid over +/- max_current_mps judges only pairs of passes at most
// basin_m / step apart in time (a current c moves passes dt apart by c * dt, so the cost's
// basin is about basin_m / dt wide: the lag window keeps it wider than the grid step); a
// continuation then doubles the window and halves the step around the best, until the window
// holds every pair. The result locks when its cost stands well below the typical one, its
// rms disagreement is within kResidualOverRoughness of the bottom's own roughness at the
// sample spacing (second differences of the stored depths), and its crossovers are
// consistent over lags (they spread over lags and do not disagree more at the longer ones: a
// current that cancels the zig-zag's progress over one period folds the track onto itself,
// and its crossings agree at that lag only). No current is the rival hypothesis: a minimum
// must explain its crossovers at least twice as well as no current explains its own, once no
// current has a few (a track that seldom crosses itself, spirals or a contour followed one
// way, is otherwise folded by a trial current into crossings that agree by chance); a
// minimum at no current is nothing to lock. Searches repeat every search_interval_s until a
// lock, then every recheck_interval_s; a recheck moves the lock to a far minimum that is
// much better than the estimate (half its cost, or no worse on four times its crossovers),
// and drops the lock and its correction when that minimum is no current.
//
// Fit. Each update is one Gauss-Newton step on the crossovers' disagreements r = z_a - z_b:
// r ~ g^T (tau_a - tau_b) e for an error e of the current, g the bottom's gradient at the
// crossing (solved from the two segments' along-track slopes; level slopes count as zero).
// The normal matrix's eigen-decomposition gives the information per direction (counted
// kCorrelatedCrossovers times less, the crossovers sharing interpolation error); a direction
// is observable when its standard deviation is at most observable_sigma_mps and the cost
// itself rises when the oldest samples move kProbeShiftM along it (a linearised gradient can
// lend information the cost does not see). A flat bottom makes none observable and
// offset_m() stays zero; a bottom sloping one way only (a straight trench) makes the
// across-slope component observable and corrects only that. A fit seeing fewer directions
// than the estimate has keeps the estimate (kMaxWeakFits times in a row at most); the lock is
// dropped when the minimum stops standing out or fitting, and the searches resume: a lock
// the fits confirmed a while holds its estimate and correction until a search locks again, a
// younger one is dropped.
//
// Status (issue 14): wired into the BehaviorStack (drift.enabled, off by default: see
// docs/CONFIG.md). Synthetic missions (test/core/drift_estimator_test.cc): on a rolling
// bottom the current within 0.002 m/s (4 seeds) and the drift removed; the printed 0.11 m/s
// found; no current reported as none; a flat bottom and a straight trench's axis judged
// unobservable and left alone. Closed loop (mission_runner_test): Mission 3 with the weak
// current finds (0.0105, 0.0036) m/s against the track's (0.0110, 0.0040) in both
// directions, the corrected position within half the navigation's error; the stack then
// rebuilds the maps from their history (map_history.h), so that the cells mapped before a
// correction move with it (BehaviorStack::mapRebuilds). Over 10 random
// starts per world (config/sweeps/drift.yaml; figures in docs/CONFIG.md "drift"), as printed
// (0.11 m/s): (0.1046, 0.0018) m/s on 16 of 20 starts (the true current turned by the heading
// bias and scaled by the speed bias, which rotate and scale the whole track about its start
// and so are invisible to crossovers), median coverage 0.00 -> 0.77 (basin) and 0.11 -> 0.79
// (Merimbula); with perfect navigation 19 of 20 runs as with the estimator off.
//
// Real-time: init() allocates the store and the search grids; addSample(), resetEpoch() and
// update() allocate nothing and throw nothing. A trial current costs O(samples). A global
// search (up to (2 search_half_steps + 1)^2 trials plus 81 per continuation level: about
// 2,900, until locked and at each recheck) is spread over update() calls, about one full
// store's worth of trials per call (the search judges the store as it was when it started).
// Otherwise update() works only when due (update_interval_s): one Gauss-Newton fit, about
// 7 trials.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/config.h"
#include "trench_finder/core/geometry.h"
#include "trench_finder/core/time.h"

namespace trench_finder::core {

/// What the estimator believes (DriftEstimator::estimate()).
struct DriftEstimate {
  Point2 current_mps{0.0, 0.0};  ///< the unsensed current: truth - dead reckoning grows at this
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  ///< [m^2/s^2]
  bool locked = false;            ///< the global search found a minimum that stands out
  bool observable = false;        ///< both components observable
  int observable_directions = 0;  ///< 0, 1 (a bottom sloping one way) or 2
  /// Projection onto the observable directions (offsets use only these components).
  Eigen::Matrix2d observable_projection = Eigen::Matrix2d::Zero();
  int crossovers = 0;           ///< at the estimate, in the last fit
  double rms_residual_m = 0.0;  ///< the crossovers' depth disagreement there
  std::uint64_t updates = 0;    ///< local fits made
  std::uint64_t searches = 0;   ///< global searches made
  std::uint64_t switches = 0;   ///< rechecks that moved the lock to a much better minimum
  [[nodiscard]] double sigmaMax_mps() const noexcept;  ///< along the weakest direction
  /// Every member, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;
};

class DriftEstimator {
 public:
  /// Allocates the store (config.max_samples) and the search grids; the epoch starts at `start`.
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
  /// The same for a time `tau_s` since its epoch started.
  [[nodiscard]] Point2 offsetAt_m(double tau_s) const noexcept;
  /// The time since the current epoch started at `t` [s] (0 before it).
  [[nodiscard]] double tau_s(Time t) const noexcept;
  [[nodiscard]] int sampleCount() const noexcept { return count_; }
  /// A global search is under way (it spans update() calls).
  [[nodiscard]] bool searching() const noexcept { return search_.phase != Search::Phase::kIdle; }
  [[nodiscard]] const DriftConfig& config() const noexcept { return config_; }
  /// The epoch's start (init(), reset(), resetEpoch()).
  [[nodiscard]] Time epochStart() const noexcept { return Time::fromNanoseconds(epoch_start_ns_); }

  /// The mutable state, for checkpoints (core/checkpoint.h): the store and the estimate (the
  /// search's scratch is rebuilt by every search).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  struct Sample {
    std::int64_t t_ns = 0;
    double tau_s = 0.0;  ///< time since the sample's epoch started
    Point2 dr_m{0.0, 0.0};
    double z_m = 0.0;
    double path_m = 0.0;  ///< path travelled since reset() when stored
    bool joins = false;   ///< a segment joins it to the previous stored sample
    double slope = 0.0;   ///< along-track slope over the preceding slope_window_m (0: none)
    void checkpoint(CheckpointArchive& a) noexcept {
      a.field(t_ns);
      a.field(tau_s);
      a.field(dr_m);
      a.field(z_m);
      a.field(path_m);
      a.field(joins);
      a.field(slope);
    }
  };
  struct Trial {
    Point2 current{0.0, 0.0};
    double cost = 0.0;  ///< mean truncated squared disagreement [m^2]
    int crossovers = 0;
    double lag_spread = 0.0;  ///< the crossovers' lags: standard deviation over mean
    /// How the disagreement grows with the lag: the regression slope of the squared
    /// disagreement on the lag, times the lags' standard deviation, over the mean cost.
    double lag_growth = 0.0;
    double lag_rms_s = 0.0;  ///< [s] the crossovers' root-mean-square lag
    /// A constant current explains crossings at every lag alike: true when the lags spread
    /// and the disagreement does not grow with them (a trial current that cancels the
    /// track's progress over one lag folds a periodic track onto itself at that lag only).
    [[nodiscard]] bool lagConsistent() const noexcept;
    void checkpoint(CheckpointArchive& a) noexcept;
    /// Gauss-Newton terms (with_jacobian): a crossover's disagreement r = z_a - z_b moves with
    /// an error e of the current as r ~ J e, J = g^T (tau_a - tau_b), g the bottom's gradient
    /// there (from the two segments' slopes); normal = sum J^T J, gradient = sum J^T r.
    Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
    Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
    int jacobian_terms = 0;
    double jacobian_sq = 0.0;  ///< sum of r^2 over those terms [m^2]
  };

  /// A global search under way: it spans update() calls, judging a bounded number of trial
  /// currents per call over the store as it was when the search started (the first `count`
  /// samples; a decimation of the store restarts it).
  struct Search {
    enum class Phase : std::int32_t { kIdle, kCoarse, kRefine };
    Phase phase = Phase::kIdle;
    int count = 0;          ///< the samples it judges
    double span_s = 1.0;    ///< their span of time
    double step = 0.0;      ///< [m/s] the grid's step
    double window_s = 0.0;  ///< the lag window
    int n = 0;              ///< the coarse grid's half width in steps
    int next = 0;           ///< the next trial of the grid (row-major)
    int judged = 0;         ///< coarse trials judged (their costs in costs_)
    bool has_best = false;  ///< best: of the grid or level so far
    Trial best;
    double typical = 0.0;  ///< the coarse grid's median cost
    Trial found;           ///< the best of the previous level
    bool last = false;     ///< the level is the final refinement
    Point2 centre{0.0, 0.0};
    double level_sum = 0.0;
    int level_n = 0;
    void checkpoint(CheckpointArchive& a, int grid, int samples) noexcept;
  };

  void store(const Sample& s) noexcept;
  void decimate() noexcept;
  /// The cost of a trial current over the crossovers of the store; false when fewer than
  /// min_crossovers were found.
  /// Only pairs of passes at most `max_lag_s` apart are judged (a current c moves them by at
  /// most c x max_lag_s: the cost's basin is about basin_m / max_lag_s wide).
  /// The first `count` samples of the store are judged.
  bool judge(const Point2& c, int count, Trial* out, double max_lag_s = 1e300,
             bool with_jacobian = false) noexcept;
  void startSearch() noexcept;
  /// Judges up to `trials` trial currents of the search under way; true when it ended (with
  /// or without a lock).
  bool stepSearch(int trials) noexcept;
  /// The coarse grid's half width in steps of `step` (search_half_steps at most).
  [[nodiscard]] int coarseHalf(double step) const noexcept;
  void nextLevel() noexcept;
  /// Locks on (or moves the lock to) the search's result when it passes the lock's gates.
  void finishSearch() noexcept;
  /// The corrected track's net progress over progress_window_s windows under `c`, as a share
  /// of the dead-reckoned track's (1 when the track makes no net progress to judge).
  [[nodiscard]] double progressRatio(const Point2& c) const noexcept;
  /// The store's span of time since the epoch started, newest minus oldest [s].
  [[nodiscard]] double span_s() const noexcept;
  void localFit() noexcept;
  /// After a fit that kept the lock: a lock confirmed kMinFitsToHold times is remembered.
  void finishFit() noexcept;
  /// No direction observable: offset_m() is zero.
  void clearObservability() noexcept;
  /// The spatial hash of the segments' midpoints under `c`.
  void buildIndex(const Point2& c, int count) noexcept;
  [[nodiscard]] std::size_t bucket(std::int64_t ix, std::int64_t iy) const noexcept;
  [[nodiscard]] Point2 corrected(const Sample& s, const Point2& c) const noexcept {
    return s.dr_m + c * s.tau_s;
  }
  [[nodiscard]] double cellSize_m() const noexcept { return 2.0 * config_.sample_spacing_m; }

  DriftConfig config_;
  std::vector<Sample> samples_;
  int count_ = 0;
  double path_m_ = 0.0;  ///< path travelled since reset()
  double path_at_store_m_ = 0.0;
  bool has_last_ = false;
  Point2 last_position_m_{0.0, 0.0};
  std::int64_t epoch_start_ns_ = 0;
  std::int64_t last_update_ns_ = 0;
  bool has_search_ = false;
  std::int64_t last_search_ns_ = 0;
  double typical_cost_ = 0.0;  ///< the global search's median cost (what "stands out" means)
  // The bottom's roughness at the sample spacing: the stored depths' second differences.
  double rough_sum_m2_ = 0.0;
  std::int64_t rough_count_ = 0;
  int weak_fits_ = 0;  ///< consecutive local fits that saw fewer directions than the estimate
  int lock_fits_ = 0;  ///< fits the lock passed since it was made (at most kMinFitsToHold)
  /// The latest estimate a lock's fits confirmed (kMinFitsToHold of them): a younger lock
  /// that replaced it and was lost gives it back instead of no correction at all.
  bool has_confirmed_ = false;
  DriftEstimate confirmed_;
  /// [m] the largest rms crossover disagreement a fit may have (from the roughness)
  [[nodiscard]] double maxResidual_m() const noexcept;
  // The spatial hash: heads_[bucket] -> first segment (by its end sample), next_[sample] ->
  // the next in its bucket.
  std::vector<std::int32_t> heads_;
  std::vector<std::int32_t> next_;
  Search search_;
  std::vector<double> costs_;          ///< the coarse grid's judged costs, for the median
  std::vector<std::int32_t> anchors_;  ///< samples progress_window_s apart (progressRatio)
  int anchor_count_ = 0;
  double dr_progress_m_ = 0.0;  ///< the dead-reckoned net progress summed over the windows
  DriftEstimate estimate_;
};

}  // namespace trench_finder::core
