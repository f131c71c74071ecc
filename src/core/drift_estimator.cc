// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/drift_estimator.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>

namespace trench_finder::core {
namespace {

constexpr double kTruncateM = 1.0;      // [m] a crossover's disagreement counts at most this
constexpr double kMinStepMps = 0.0005;  // the search's finest grid step
// [m] one fit moves the oldest samples this far at most
constexpr double kMaxLocalShiftM = 30.0;
// The lock: the best cost at most this share of the typical one, and below it by at least
// kMinContrastM2 (a flat bottom agrees under every current).
constexpr double kLockRatio = 0.5;
constexpr double kMinContrastM2 = 0.01;
// Neighbouring crossovers share the bottom's interpolation error: their information is
// counted this many times less (a covariance this much wider than independent ones give).
constexpr double kCorrelatedCrossovers = 4.0;
// The probe of a direction: crossovers at the lag the fit's crossovers span moved this far
// along it must raise the cost by this share of the cost at the estimate (or of
// kMinProbeRiseM2, whichever is larger). Measured: along a straight trench's axis 0.1-0.16,
// across or on a rolling bottom 1-50.
constexpr double kProbeShiftM = 10.0;
constexpr double kProbeRise = 0.5;
constexpr double kMinProbeRiseM2 = 0.0001;
// The span of lags spread evenly from zero, in units of their rms (sqrt(3)).
constexpr double kLagsSpanPerRms = 1.7320508075688772;
// At the right current two passes disagree by about the bottom's roughness at the sample
// spacing (interpolation along the segments, the altimeter's noise after filtering); a fit
// disagreeing by more than this many times that is not a fit (a trial current that folds
// the track, or crossings that agree by chance, disagree by 5-10 times).
constexpr double kResidualOverRoughness = 4.0;
constexpr double kMinResidualM = 0.05;
// Local fits in a row seeing fewer directions than the estimate before the estimate gives way
// (half an hour at the default update_interval_s): long enough to hold a direction while the
// track has turned away from the slopes that showed it (Mission 3 as printed: 0.42 of the
// contour against 0.32 with 5; never giving way, 0.59), short enough to undo a direction the
// first fits saw by chance (a straight trench's axis: 16 such fits, then 55 that see one).
constexpr int kMaxWeakFits = 15;
// Fits a lock must pass before a lost lock holds its correction (10 min at the default
// update_interval_s).
constexpr int kMinFitsToHold = 5;
// A fit's crossovers must span lags (standard deviation at least this share of the mean) and
// not disagree more at the longer ones (growth over one standard deviation at most this much
// of the mean cost): measured on folds of the zig-zag (spread 0.1, growth 3.7) against the
// right current (spread 0.3-0.6, growth -0.5 to 0.6).
constexpr double kMinLagSpread = 0.2;
constexpr double kMaxLagGrowth = 1.5;
// A search's work per update(): trials of about this many stored samples in all (one trial
// of a full default store, about 1 ms on x86), at least one.
constexpr int kSearchVisitsPerUpdate = 8192;
constexpr int kRefineTrials = 81;  // a refinement level's 9 x 9 grid
// No current refuses a lock that does not explain its crossovers much better than no current
// explains its own, once no current has this many (fewer than min_crossovers included).
constexpr int kMinRivalCrossovers = 2;
// A recheck's minimum no worse than the lock, on this many times its crossovers, replaces it.
constexpr int kSupportRatio = 4;
// Two minima closer than this many of the last refinement's steps are one.
constexpr double kResolvedSteps = 12.0;

std::size_t nextPowerOfTwo(std::size_t n) {
  std::size_t p = 1;
  while (p < n) p <<= 1U;
  return p;
}

}  // namespace

bool DriftEstimator::Trial::lagConsistent() const noexcept {
  return lag_spread >= kMinLagSpread && lag_growth <= kMaxLagGrowth;
}

double DriftEstimate::sigmaMax_mps() const noexcept {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(covariance, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(0.0, eig.eigenvalues()(1)));
}

void DriftEstimator::init(const DriftConfig& config, Time start) {
  config_ = config;
  const auto n = static_cast<std::size_t>(std::max(config.max_samples, 16));
  samples_.assign(n, Sample{});
  heads_.assign(nextPowerOfTwo(2 * n), -1);
  next_.assign(n, -1);
  const int g = 2 * std::max(config.search_half_steps, 1) + 1;
  costs_.assign(static_cast<std::size_t>(g) * static_cast<std::size_t>(g), 0.0);
  anchors_.assign(n, 0);
  reset(start);
}

void DriftEstimator::reset(Time start) noexcept {
  count_ = 0;
  path_m_ = 0.0;
  path_at_store_m_ = 0.0;
  has_last_ = false;
  epoch_start_ns_ = start.nanoseconds();
  last_update_ns_ = start.nanoseconds();
  has_search_ = false;
  last_search_ns_ = 0;
  typical_cost_ = 0.0;
  rough_sum_m2_ = 0.0;
  rough_count_ = 0;
  weak_fits_ = 0;
  lock_fits_ = 0;
  has_confirmed_ = false;
  confirmed_ = DriftEstimate{};
  search_ = Search{};
  anchor_count_ = 0;
  dr_progress_m_ = 0.0;
  estimate_ = DriftEstimate{};
  estimate_.covariance =
      Eigen::Matrix2d::Identity() * (config_.prior_sigma_mps * config_.prior_sigma_mps);
}

void DriftEstimator::resetEpoch(Time t) noexcept {
  epoch_start_ns_ = t.nanoseconds();
  has_last_ = false;  // the position jumped: no segment across it
}

void DriftEstimator::addSample(Time stamp, const Point2& dr_position_m,
                               double bottom_depth_m) noexcept {
  if (samples_.empty() || !std::isfinite(dr_position_m.x()) || !std::isfinite(dr_position_m.y()) ||
      !std::isfinite(bottom_depth_m)) {
    return;
  }
  const bool joins = has_last_;
  if (has_last_) path_m_ += (dr_position_m - last_position_m_).norm();
  has_last_ = true;
  last_position_m_ = dr_position_m;
  const bool joined_store =
      joins && count_ > 0 && samples_[static_cast<std::size_t>(count_ - 1)].path_m <= path_m_;
  if (joined_store && path_m_ - path_at_store_m_ < config_.sample_spacing_m) return;
  path_at_store_m_ = path_m_;
  Sample s;
  s.t_ns = stamp.nanoseconds();
  s.tau_s = Duration::fromNanoseconds(Duration::saturatingSub(s.t_ns, epoch_start_ns_)).seconds();
  s.dr_m = dr_position_m;
  s.z_m = bottom_depth_m;
  s.path_m = path_m_;
  s.joins = joined_store;
  // The slope over the last slope_window_m of path, from the store's newest samples.
  for (int k = count_ - 1; k >= 0 && s.joins; --k) {
    const Sample& back = samples_[static_cast<std::size_t>(k)];
    const double along = s.path_m - back.path_m;
    if (along >= config_.slope_window_m) {
      s.slope = (s.z_m - back.z_m) / along;
      break;
    }
    if (!back.joins) break;
  }
  if (s.joins && count_ >= 2 && samples_[static_cast<std::size_t>(count_ - 1)].joins) {
    const double r = samples_[static_cast<std::size_t>(count_ - 1)].z_m -
                     0.5 * (samples_[static_cast<std::size_t>(count_ - 2)].z_m + s.z_m);
    rough_sum_m2_ += r * r;
    ++rough_count_;
  }
  store(s);
}

double DriftEstimator::maxResidual_m() const noexcept {
  const double rough =
      rough_count_ > 0 ? std::sqrt(rough_sum_m2_ / static_cast<double>(rough_count_)) : 0.0;
  return std::max(kMinResidualM, kResidualOverRoughness * rough);
}

void DriftEstimator::store(const Sample& s) noexcept {
  if (count_ >= static_cast<int>(samples_.size())) {
    decimate();
    // A search under way indexes the store as it was: it starts again at the next update.
    if (search_.phase != Search::Phase::kIdle) {
      search_.phase = Search::Phase::kIdle;
      has_search_ = false;
    }
  }
  samples_[static_cast<std::size_t>(count_)] = s;
  ++count_;
}

void DriftEstimator::decimate() noexcept {
  // Every other sample: the store keeps the whole mission at half the density (the oldest
  // samples carry the most drift). A kept sample joins its predecessor when both it and the
  // dropped one between them did.
  int w = 0;
  for (int r = 0; r < count_; r += 2) {
    Sample s = samples_[static_cast<std::size_t>(r)];
    if (r > 0) s.joins = s.joins && samples_[static_cast<std::size_t>(r - 1)].joins;
    samples_[static_cast<std::size_t>(w++)] = s;
  }
  count_ = w;
}

std::size_t DriftEstimator::bucket(std::int64_t ix, std::int64_t iy) const noexcept {
  const auto ux = static_cast<std::uint64_t>(ix);
  const auto uy = static_cast<std::uint64_t>(iy);
  const std::uint64_t h = (ux * 0x9E3779B97F4A7C15ULL) ^ (uy * 0xC2B2AE3D27D4EB4FULL);
  return static_cast<std::size_t>((h ^ (h >> 29U)) & (heads_.size() - 1));
}

void DriftEstimator::buildIndex(const Point2& c, int count) noexcept {
  std::fill(heads_.begin(), heads_.end(), -1);
  const double cell = cellSize_m();
  for (int i = 1; i < count; ++i) {
    const Sample& b = samples_[static_cast<std::size_t>(i)];
    if (!b.joins) continue;
    const Point2 m =
        0.5 * (corrected(b, c) + corrected(samples_[static_cast<std::size_t>(i - 1)], c));
    const std::size_t k = bucket(static_cast<std::int64_t>(std::floor(m.x() / cell)),
                                 static_cast<std::int64_t>(std::floor(m.y() / cell)));
    next_[static_cast<std::size_t>(i)] = heads_[k];
    heads_[k] = i;
  }
}

bool DriftEstimator::judge(const Point2& c, int count, Trial* out, double max_lag_s,
                           bool with_jacobian) noexcept {
  out->normal.setZero();
  out->gradient.setZero();
  out->jacobian_terms = 0;
  out->jacobian_sq = 0.0;
  count = std::min(count, count_);
  buildIndex(c, count);
  const double cell = cellSize_m();
  const auto min_sep_ns = static_cast<std::int64_t>(config_.min_separation_s * 1e9);
  const auto max_lag_ns = static_cast<std::int64_t>(std::min(max_lag_s, 1e9) * 1e9);
  const double sin_min = std::sin(config_.min_crossing_rad);
  double sum = 0.0;
  int n = 0;
  double lag_sum = 0.0;  // [s] lag statistics: sums of the lag, its square, and lag x e^2
  double lag_sq = 0.0;
  double lag_cost = 0.0;
  for (int i = 1; i < count; ++i) {
    const Sample& a1 = samples_[static_cast<std::size_t>(i)];
    if (!a1.joins) continue;
    const Sample& a0 = samples_[static_cast<std::size_t>(i - 1)];
    const Point2 p = corrected(a0, c);
    const Point2 r = corrected(a1, c) - p;
    const Point2 m = p + 0.5 * r;
    const auto cx = static_cast<std::int64_t>(std::floor(m.x() / cell));
    const auto cy = static_cast<std::int64_t>(std::floor(m.y() / cell));
    const bool a_slopes = std::fabs(a1.slope) >= config_.min_slope;
    for (std::int64_t dy = -1; dy <= 1; ++dy) {
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        for (std::int32_t j = heads_[bucket(cx + dx, cy + dy)]; j >= 0;
             j = next_[static_cast<std::size_t>(j)]) {
          const Sample& b1 = samples_[static_cast<std::size_t>(j)];
          const std::int64_t lag_ns = a1.t_ns - b1.t_ns;
          if (lag_ns < min_sep_ns || lag_ns > max_lag_ns) continue;  // each pair once
          if (!a_slopes && !(std::fabs(b1.slope) >= config_.min_slope)) continue;
          const Sample& b0 = samples_[static_cast<std::size_t>(j - 1)];
          const Point2 q = corrected(b0, c);
          const Point2 s = corrected(b1, c) - q;
          const double den = r.x() * s.y() - r.y() * s.x();
          if (!(std::fabs(den) > sin_min * r.norm() * s.norm())) continue;  // near parallel
          const Point2 d = q - p;
          const double u = (d.x() * s.y() - d.y() * s.x()) / den;
          const double v = (d.x() * r.y() - d.y() * r.x()) / den;
          if (u < 0.0 || u > 1.0 || v < 0.0 || v > 1.0) continue;
          const double za = a0.z_m + u * (a1.z_m - a0.z_m);
          const double zb = b0.z_m + v * (b1.z_m - b0.z_m);
          const double e = std::min(std::fabs(za - zb), kTruncateM);
          sum += e * e;
          ++n;
          if (with_jacobian && std::fabs(za - zb) < kTruncateM) {
            // The bottom's gradient from the two along-track slopes (directions r and s).
            const double la = r.norm();
            const double lb = s.norm();
            Eigen::Matrix2d dirs;
            dirs << r.x() / la, r.y() / la, s.x() / lb, s.y() / lb;
            // Slopes below min_slope are the noise of a level pass: zero (else they would
            // lend information to a direction the bottom does not constrain).
            auto level = [this](double slope) {
              return std::fabs(slope) < config_.min_slope ? 0.0 : slope;
            };
            const Eigen::Vector2d slopes(level((a1.z_m - a0.z_m) / la),
                                         level((b1.z_m - b0.z_m) / lb));
            const Eigen::Vector2d g = dirs.inverse() * slopes;
            const double tau_a = a0.tau_s + u * (a1.tau_s - a0.tau_s);
            const double tau_b = b0.tau_s + v * (b1.tau_s - b0.tau_s);
            const Eigen::Vector2d jac = g * (tau_a - tau_b);
            if (jac.allFinite()) {
              out->normal += jac * jac.transpose();
              out->gradient += jac * (za - zb);
              out->jacobian_terms += 1;
              out->jacobian_sq += (za - zb) * (za - zb);
            }
          }
          const double lag_s = 1e-9 * static_cast<double>(lag_ns);
          lag_sum += lag_s;
          lag_sq += lag_s * lag_s;
          lag_cost += lag_s * e * e;
        }
      }
    }
  }
  out->current = c;
  out->crossovers = n;
  out->cost = n > 0 ? sum / n : 0.0;
  out->lag_spread = 0.0;
  out->lag_growth = 0.0;
  if (n >= 2) {
    const double mean = lag_sum / n;
    const double var = std::max(0.0, lag_sq / n - mean * mean);
    const double sd = std::sqrt(var);
    out->lag_spread = mean > 0.0 ? sd / mean : 0.0;
    out->lag_rms_s = std::sqrt(lag_sq / n);
    const double cov = lag_cost / n - mean * out->cost;
    // Relative to the cost, or to a centimetre's disagreement on a noise-free bottom.
    if (var > 0.0) out->lag_growth = (cov / var) * sd / std::max(out->cost, kMinProbeRiseM2);
  }
  return n >= config_.min_crossovers;
}

double DriftEstimator::span_s() const noexcept {
  if (count_ < 2) return 0.0;
  return samples_[static_cast<std::size_t>(count_ - 1)].tau_s - samples_[0].tau_s;
}

double DriftEstimator::progressRatio(const Point2& c) const noexcept {
  if (anchor_count_ < 2 || !(dr_progress_m_ > 0.0)) return 1.0;
  double corrected_m = 0.0;
  for (int k = 1; k < anchor_count_; ++k) {
    const Sample& a = samples_[static_cast<std::size_t>(anchors_[static_cast<std::size_t>(k - 1)])];
    const Sample& b = samples_[static_cast<std::size_t>(anchors_[static_cast<std::size_t>(k)])];
    if (b.tau_s < a.tau_s) continue;  // an epoch between them
    corrected_m += (corrected(b, c) - corrected(a, c)).norm();
  }
  return corrected_m / dr_progress_m_;
}

void DriftEstimator::startSearch() noexcept {
  estimate_.searches += 1;
  Search& z = search_;
  z = Search{};
  z.count = count_;
  // The windows of net progress (progressRatio), from the store as it is now.
  anchor_count_ = 0;
  dr_progress_m_ = 0.0;
  for (int i = 0; i < count_; ++i) {
    const Sample& s = samples_[static_cast<std::size_t>(i)];
    if (anchor_count_ > 0) {
      const Sample& last =
          samples_[static_cast<std::size_t>(anchors_[static_cast<std::size_t>(anchor_count_ - 1)])];
      if (s.tau_s >= last.tau_s && s.tau_s - last.tau_s < config_.progress_window_s) continue;
      if (s.tau_s >= last.tau_s) dr_progress_m_ += (s.dr_m - last.dr_m).norm();
    }
    anchors_[static_cast<std::size_t>(anchor_count_++)] = i;
  }
  // The grid covers +/- max_current_mps in search_half_steps steps. Its step resolves the
  // cost's basin only over pairs of passes at most basin_m / step apart: the coarse grid
  // judges those (a lag window); each refinement doubles the window and halves the step
  // around the best so far (a continuation), until the window holds the whole span.
  // Where no pair of passes lies within the window (the track has not come back that soon),
  // the window doubles and the step halves: the grid then covers a smaller range (a strong
  // current is found only where the track revisits itself soon enough to tell).
  z.span_s = std::max(span_s(), 1.0);
  const int half = std::max(config_.search_half_steps, 1);
  const double range = std::max(config_.max_current_mps, 0.0);
  z.step = std::max(range / half, kMinStepMps);
  z.window_s = config_.basin_m / z.step;
  z.n = coarseHalf(z.step);
  z.phase = Search::Phase::kCoarse;
}

int DriftEstimator::coarseHalf(double step) const noexcept {
  const double range = std::max(config_.max_current_mps, 0.0);
  return std::min(std::max(config_.search_half_steps, 1),
                  static_cast<int>(std::floor(range / step + 1e-9)));
}

bool DriftEstimator::stepSearch(int trials) noexcept {
  Search& z = search_;
  while (z.phase != Search::Phase::kIdle && trials > 0) {
    if (z.phase == Search::Phase::kCoarse) {
      const int width = 2 * z.n + 1;
      if (z.next < width * width) {
        const int iy = z.next / width - z.n;
        const int ix = z.next % width - z.n;
        ++z.next;
        const Point2 c(ix * z.step, iy * z.step);
        if (progressRatio(c) < config_.min_progress_ratio) continue;
        --trials;
        Trial t;
        if (!judge(c, z.count, &t, z.window_s)) continue;
        costs_[static_cast<std::size_t>(z.judged++)] = t.cost;
        // One on the grid's edge is not believed (the current is beyond the search, or the
        // track is smeared into crossings that agree by chance).
        const double edge = (z.n - 0.5) * z.step;
        if (std::fabs(c.x()) > edge || std::fabs(c.y()) > edge) continue;
        if (!z.has_best || t.cost < z.best.cost) {
          z.best = t;
          z.has_best = true;
        }
        continue;
      }
      if (!(z.has_best && z.judged >= 9)) {
        if (z.window_s >= z.span_s || z.step <= kMinStepMps) {
          z.phase = Search::Phase::kIdle;  // nothing to lock
          return true;
        }
        z.window_s *= 2.0;
        z.step *= 0.5;
        z.n = coarseHalf(z.step);
        z.next = 0;
        z.judged = 0;
        z.has_best = false;
        continue;
      }
      const auto mid = costs_.begin() + static_cast<std::ptrdiff_t>(z.judged / 2);
      std::nth_element(costs_.begin(), mid, costs_.begin() + static_cast<std::ptrdiff_t>(z.judged));
      z.typical = *mid;
      z.found = z.best;
      z.phase = Search::Phase::kRefine;
      nextLevel();
      continue;
    }
    // The continuation, then a last refinement over every pair at a quarter step: 9 x 9
    // trials around the best so far at each level.
    if (z.next < kRefineTrials) {
      const int iy = z.next / 9 - 4;
      const int ix = z.next % 9 - 4;
      ++z.next;
      const Point2 c = z.centre + Point2(ix * z.step, iy * z.step);
      if (progressRatio(c) < config_.min_progress_ratio) continue;
      --trials;
      Trial t;
      if (!judge(c, z.count, &t, z.window_s)) continue;
      z.level_sum += t.cost;
      ++z.level_n;
      if (!z.has_best || t.cost < z.best.cost) {
        z.best = t;
        z.has_best = true;
      }
      continue;
    }
    if (!z.has_best) {
      z.phase = Search::Phase::kIdle;  // the wider window found too few crossovers: nothing to lock
      return true;
    }
    z.found = z.best;
    // What "typical" means for the last refinement: at least that grid's mean cost when the
    // grid (4 quarter steps each way) is narrower than the basin's width at the whole span.
    if (z.last && z.level_n > 0 && z.step * 4.0 * 4.0 < 2.0 * config_.basin_m / z.span_s) {
      z.typical = std::max(z.typical, z.level_sum / z.level_n);
    }
    if (!z.last) {
      nextLevel();
      continue;
    }
    z.phase = Search::Phase::kIdle;
    finishSearch();
    return true;
  }
  return false;
}

void DriftEstimator::nextLevel() noexcept {
  Search& z = search_;
  z.last = z.window_s >= z.span_s;
  if (z.last) {
    z.step *= 0.25;
    z.window_s = 1e300;
  } else {
    z.step *= 0.5;
    z.window_s *= 2.0;
  }
  z.centre = z.found.current;
  z.next = 0;
  z.has_best = false;
  z.level_sum = 0.0;
  z.level_n = 0;
}

void DriftEstimator::finishSearch() noexcept {
  const Search& z = search_;
  const Trial& found = z.found;
  const double typical = z.typical;
  if (!(found.cost <= kLockRatio * typical && typical - found.cost >= kMinContrastM2)) return;
  if (!found.lagConsistent() || std::sqrt(found.cost) > maxResidual_m()) return;
  // The refinement can walk past the grid's range; a minimum there is beyond what the
  // search covers (Mission 3 as printed on the basin, start 8: a recheck moved a right lock,
  // 0.105 m/s E, to 0.32 m/s N, on 53 crossovers, and the vehicle left the zone).
  const double range = std::max(config_.max_current_mps, 0.0);
  if (std::fabs(found.current.x()) > range || std::fabs(found.current.y()) > range) return;
  // No current is the other hypothesis: the minimum must explain the crossovers much better
  // than it (a chance alignment of a few passes under perfect navigation locked at 0.09 m/s
  // in both directions on Merimbula, start 9 of the drift sweep, and grounded the vehicle).
  // That holds where the uncorrected track crosses itself too seldom to judge a current
  // (spirals, a contour followed one way): its few crossings still speak, and a minimum must
  // agree much better than they do (under perfect navigation, basin start 0: 4 crossings
  // agreeing to 0.03 m refuse a fold at 0.21 m/s, 41 crossings agreeing to 0.14 m; start 5:
  // 6 agreeing to 0.014 m refuse one at 0.027 m/s, 21 agreeing to 0.017 m). A minimum at no
  // current itself is nothing to lock, but a recheck may move a false lock there.
  const double resolved = kResolvedSteps * z.step;
  const bool at_zero = found.current.norm() <= resolved;
  Trial none;
  if (!at_zero) {
    static_cast<void>(judge(Point2(0.0, 0.0), z.count, &none));  // judged or not: its crossings
    if (none.crossovers >= kMinRivalCrossovers && !(found.cost <= kLockRatio * none.cost)) return;
  } else if (!estimate_.locked) {
    return;
  }
  typical_cost_ = typical;
  if (estimate_.locked) {
    // A recheck: the lock moves only to a minimum far from it that is much better than the
    // estimate is now: half its cost, or no worse on many times its crossovers (a fold of the
    // track locked before it crossed itself, 23 crossings agreeing to 0.02 m at 0.23 m/s, and
    // held against no current agreeing as well on 584 and then 14,000: Mission 3's biases
    // without a current on the basin, drift sweep start 6, 0.11 of the contour against 0.81).
    Trial held;
    if ((found.current - estimate_.current_mps).norm() <= resolved) return;  // not far
    const bool better =
        !judge(estimate_.current_mps, z.count, &held) || found.cost <= kLockRatio * held.cost ||
        (found.cost <= held.cost && found.crossovers >= kSupportRatio * held.crossovers);
    if (!better) return;
    estimate_.switches += 1;
    if (at_zero) {
      // No current explains the crossings better: the lock and its correction are dropped
      // (a lock at zero would only add fits and map rebuilds of a few metres).
      estimate_.locked = false;
      estimate_.current_mps = Point2(0.0, 0.0);
      estimate_.covariance = Eigen::Matrix2d::Identity() * (z.step * z.step);
      clearObservability();
      has_confirmed_ = false;
      lock_fits_ = 0;
      weak_fits_ = 0;
      return;
    }
  }
  if (!estimate_.locked) lock_fits_ = 0;
  estimate_.locked = true;
  estimate_.current_mps = found.current;
  estimate_.covariance = Eigen::Matrix2d::Identity() * (z.step * z.step);
}

void DriftEstimator::localFit() noexcept {
  estimate_.updates += 1;
  const Point2 centre = estimate_.current_mps;
  Trial at;
  const bool judged = judge(centre, count_, &at, 1e300, true);
  if (!judged || at.jacobian_terms < config_.min_crossovers ||
      !(at.cost <= kLockRatio * typical_cost_ && typical_cost_ - at.cost >= kMinContrastM2) ||
      std::sqrt(at.cost) > maxResidual_m() || !at.lagConsistent()) {
    // The minimum no longer stands out (or no longer fits): the lock is lost and the
    // searches resume (every search_interval_s). A lock the fits confirmed for
    // kMinFitsToHold updates keeps its estimate and correction until a search locks again (a
    // current does not stop because one fit lost it; dropping the correction would move the
    // believed position back by the whole drift); a younger one is dropped (a false lock
    // dies within a few fits: Mission 3's weak current, (0.23, 0.05) m/s, lost after 2),
    // giving back the last confirmed estimate if there was one (a new lock replaced a held
    // one and did not last: Mission 3 as printed on the basin, from one of the random starts,
    // dropped a correction of about 1 km that way and grounded).
    estimate_.locked = false;
    weak_fits_ = 0;
    if (lock_fits_ < kMinFitsToHold) {
      if (has_confirmed_) {
        estimate_.current_mps = confirmed_.current_mps;
        estimate_.covariance = confirmed_.covariance;
        estimate_.observable_directions = confirmed_.observable_directions;
        estimate_.observable = confirmed_.observable;
        estimate_.observable_projection = confirmed_.observable_projection;
      } else {
        clearObservability();
      }
    }
    lock_fits_ = 0;
    return;
  }
  lock_fits_ = std::min(lock_fits_ + 1, kMinFitsToHold);
  // Gauss-Newton on the crossovers' disagreements: the step, the information and the
  // observable directions from the normal matrix's eigen-decomposition (a direction the
  // bottom does not constrain, along a straight trench or on flat ground, has no information
  // and takes no step).
  const double sigma2 = std::max(at.jacobian_sq / at.jacobian_terms, 1e-6);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(at.normal);
  const double prior_var = config_.prior_sigma_mps * config_.prior_sigma_mps;
  const double limit = config_.observable_sigma_mps * config_.observable_sigma_mps;
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  Eigen::Matrix2d projection = Eigen::Matrix2d::Zero();
  Eigen::Vector2d step = Eigen::Vector2d::Zero();
  int directions = 0;
  // The probe's shift is kProbeShiftM at the lag the crossovers span (sqrt(3) times their rms
  // lag: the whole span when the lags spread evenly over it; a few minutes when the crossings
  // are all of passes close in time, as where the vehicle bounces along a bank).
  const double probe = kProbeShiftM / std::max(kLagsSpanPerRms * at.lag_rms_s, 1.0);
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector2d v = eig.eigenvectors().col(k);
    const double normal_k = eig.eigenvalues()(k);
    const double info = normal_k / (sigma2 * kCorrelatedCrossovers);
    // The linearisation can lend information to a direction the cost does not see (a
    // gradient solved from two nearly parallel noisy slopes): the cost itself must rise when
    // the oldest samples move kProbeShiftM along it, both ways.
    bool informed = info > 1.0 / prior_var;
    if (informed) {
      Trial plus;
      Trial minus;
      const Point2 d(v.x() * probe, v.y() * probe);
      const bool seen = judge(centre + d, count_, &plus) && judge(centre - d, count_, &minus);
      const double floor = std::max(at.cost, kMinProbeRiseM2);
      informed = seen && std::min(plus.cost, minus.cost) - at.cost >= kProbeRise * floor;
    }
    const double var = informed ? 1.0 / info : prior_var;
    cov += var * v * v.transpose();
    if (var <= limit) {
      projection += v * v.transpose();
      ++directions;
    }
    if (informed) step += v * (v.dot(at.gradient) / normal_k);
  }
  // At most kMaxLocalShiftM of movement for the oldest samples per fit, and only if the
  // cost does not rise (halved twice, else no step).
  const double tau_span = std::max(span_s(), 1.0);
  const double most = kMaxLocalShiftM / tau_span;
  if (step.norm() > most) step *= most / step.norm();
  Point2 next = centre;
  for (int h = 0; h < 3; ++h) {
    Trial t;
    const Point2 trial = centre + Point2(step.x(), step.y());
    if (trial.allFinite() && judge(trial, count_, &t) && t.cost <= at.cost) {
      next = trial;
      break;
    }
    step *= 0.5;
  }
  estimate_.crossovers = at.crossovers;
  estimate_.rms_residual_m = std::sqrt(at.cost);
  if (directions < estimate_.observable_directions && weak_fits_ < kMaxWeakFits) {
    // Fewer directions than the estimate has: one fit does not undo it; the estimate stays,
    // moving only within the directions it has.
    ++weak_fits_;
    estimate_.current_mps += estimate_.observable_projection * (next - centre);
    finishFit();
    return;
  }
  weak_fits_ = 0;
  estimate_.current_mps = next;
  estimate_.covariance = cov;
  estimate_.observable_projection = projection;
  estimate_.observable_directions = directions;
  estimate_.observable = directions == 2;
  finishFit();
}

void DriftEstimator::clearObservability() noexcept {
  estimate_.observable_directions = 0;
  estimate_.observable = false;
  estimate_.observable_projection.setZero();
}

void DriftEstimator::finishFit() noexcept {
  if (lock_fits_ >= kMinFitsToHold && estimate_.observable_directions > 0) {
    confirmed_ = estimate_;
    has_confirmed_ = true;
  }
}

void DriftEstimator::checkpoint(CheckpointArchive& a) noexcept {
  a.field(samples_);
  a.bounded(count_, 0, static_cast<int>(samples_.size()));
  a.field(path_m_);
  a.field(path_at_store_m_);
  a.field(has_last_);
  a.field(last_position_m_);
  a.field(epoch_start_ns_);
  a.field(last_update_ns_);
  a.field(has_search_);
  a.field(last_search_ns_);
  a.field(typical_cost_);
  a.field(rough_sum_m2_);
  a.field(rough_count_);
  a.bounded(weak_fits_, 0, kMaxWeakFits);
  a.bounded(lock_fits_, 0, kMinFitsToHold);
  a.field(has_confirmed_);
  confirmed_.checkpoint(a);
  // A search under way (it spans updates): where it is, and what it has judged so far.
  // (Bounds from the sizes fixed at init: a verifying pass does not load count_.)
  search_.checkpoint(a, static_cast<int>(costs_.size()), static_cast<int>(samples_.size()));
  a.field(costs_);
  a.field(anchors_);
  a.bounded(anchor_count_, 0, static_cast<int>(anchors_.size()));
  a.field(dr_progress_m_);
  estimate_.checkpoint(a);
}

void DriftEstimator::Trial::checkpoint(CheckpointArchive& a) noexcept {
  a.field(current);
  a.field(cost);
  a.field(crossovers);
  a.field(lag_spread);
  a.field(lag_growth);
  a.field(lag_rms_s);
  a.raw(normal.data(), sizeof(double) * 4);
  a.raw(gradient.data(), sizeof(double) * 2);
  a.field(jacobian_terms);
  a.field(jacobian_sq);
}

void DriftEstimator::Search::checkpoint(CheckpointArchive& a, int grid, int samples) noexcept {
  a.enumeration(phase, 3);
  a.bounded(count, 0, samples);
  a.field(span_s);
  a.field(step);
  a.field(window_s);
  a.bounded(n, 0, grid);
  a.bounded(next, 0, std::max(grid, kRefineTrials));
  a.bounded(judged, 0, grid);
  a.field(has_best);
  best.checkpoint(a);
  a.field(typical);
  found.checkpoint(a);
  a.field(last);
  a.field(centre);
  a.field(level_sum);
  a.field(level_n);
}

void DriftEstimate::checkpoint(CheckpointArchive& a) noexcept {
  a.field(current_mps);
  a.raw(covariance.data(), sizeof(double) * 4);
  a.field(locked);
  a.field(observable);
  a.bounded(observable_directions, 0, 2);
  a.raw(observable_projection.data(), sizeof(double) * 4);
  a.field(crossovers);
  a.field(rms_residual_m);
  a.field(updates);
  a.field(searches);
  a.field(switches);
}

bool DriftEstimator::update(Time now) noexcept {
  if (samples_.empty()) return false;
  const std::int64_t t = now.nanoseconds();
  // A search under way advances by a bounded number of trials per call (about
  // kSearchVisitsPerUpdate samples' worth of work); when it ends, a lock is fitted at once.
  const auto budget = [this] {
    return std::max(1, kSearchVisitsPerUpdate / std::max(search_.count, 1));
  };
  if (search_.phase != Search::Phase::kIdle) {
    if (!stepSearch(budget())) return true;
    last_update_ns_ = t;
  } else {
    const auto interval_ns = static_cast<std::int64_t>(config_.update_interval_s * 1e9);
    if (t - last_update_ns_ < interval_ns) return false;
    last_update_ns_ = t;
    const double interval_s =
        estimate_.locked ? config_.recheck_interval_s : config_.search_interval_s;
    if (!has_search_ || t - last_search_ns_ >= static_cast<std::int64_t>(interval_s * 1e9)) {
      has_search_ = true;
      last_search_ns_ = t;
      startSearch();
      if (!stepSearch(budget())) return true;
    }
  }
  if (!estimate_.locked) return true;
  localFit();
  return true;
}

Point2 DriftEstimator::offsetAt_m(double tau_s) const noexcept {
  return estimate_.observable_projection * estimate_.current_mps * tau_s;
}

double DriftEstimator::tau_s(Time t) const noexcept {
  return Duration::fromNanoseconds(Duration::saturatingSub(t.nanoseconds(), epoch_start_ns_))
      .seconds();
}

Point2 DriftEstimator::offset_m(Time t) const noexcept { return offsetAt_m(tau_s(t)); }

}  // namespace trench_finder::core
