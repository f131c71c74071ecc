// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/drift_estimator.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>

namespace trench_finder::core {
namespace {

constexpr double kTruncateM = 1.0;       // [m] a crossover's disagreement counts at most this
constexpr double kCoarseStepMps = 0.02;  // the global search's grid
constexpr double kFineStepMps = 0.004;   // ... and its refinement around the best
constexpr int kLocalHalf = 3;            // the local fit's grid: 7 x 7 trials
constexpr int kLocalSide = 2 * kLocalHalf + 1;
constexpr auto kLocalTrials =
    static_cast<std::size_t>(kLocalSide) * static_cast<std::size_t>(kLocalSide);

std::size_t localIndex(int ix, int iy) {
  return static_cast<std::size_t>(iy + kLocalHalf) * static_cast<std::size_t>(kLocalSide) +
         static_cast<std::size_t>(ix + kLocalHalf);
}
constexpr double kMinLocalStepMps = 0.0005;
constexpr double kMaxLocalStepMps = 0.004;
constexpr double kMaxLocalShiftM =
    30.0;  // [m] the local grid's edge moves the oldest samples this far
// The lock: the best cost at most this share of the typical one, and below it by at least
// kMinContrastM2 (a flat bottom agrees under every current).
constexpr double kLockRatio = 0.5;
constexpr double kMinContrastM2 = 0.01;
constexpr double kMinRiseOverScatter = 4.0;  // a curvature must rise this far above the jitter

std::size_t nextPowerOfTwo(std::size_t n) {
  std::size_t p = 1;
  while (p < n) p <<= 1U;
  return p;
}

}  // namespace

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
  const int g =
      2 * static_cast<int>(std::floor(std::max(config.max_current_mps, 0.0) / kCoarseStepMps)) + 1;
  trials_.assign(static_cast<std::size_t>(g) * static_cast<std::size_t>(g), Trial{});
  costs_.assign(trials_.size(), 0.0);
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
  store(s);
}

void DriftEstimator::store(const Sample& s) noexcept {
  if (count_ >= static_cast<int>(samples_.size())) decimate();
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

void DriftEstimator::buildIndex(const Point2& c) noexcept {
  std::fill(heads_.begin(), heads_.end(), -1);
  const double cell = cellSize_m();
  for (int i = 1; i < count_; ++i) {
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

bool DriftEstimator::judge(const Point2& c, Trial* out) noexcept {
  buildIndex(c);
  const double cell = cellSize_m();
  const auto min_sep_ns = static_cast<std::int64_t>(config_.min_separation_s * 1e9);
  const double sin_min = std::sin(config_.min_crossing_rad);
  double sum = 0.0;
  int n = 0;
  for (int i = 1; i < count_; ++i) {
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
          if (a1.t_ns - b1.t_ns < min_sep_ns) continue;  // each pair once, passes apart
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
        }
      }
    }
  }
  out->current = c;
  out->crossovers = n;
  out->cost = n > 0 ? sum / n : 0.0;
  return n >= config_.min_crossovers;
}

void DriftEstimator::globalSearch() noexcept {
  estimate_.searches += 1;
  const int n =
      static_cast<int>(std::floor(std::max(config_.max_current_mps, 0.0) / kCoarseStepMps));
  std::size_t judged = 0;
  for (int iy = -n; iy <= n; ++iy) {
    for (int ix = -n; ix <= n; ++ix) {
      if (judged >= trials_.size()) break;
      Trial& t = trials_[judged];
      if (judge(Point2(ix * kCoarseStepMps, iy * kCoarseStepMps), &t)) {
        ++judged;
      }
    }
  }
  // The best trial; one on the grid's edge is not believed (the current is beyond the
  // search, or the track is smeared into crossings that agree by chance).
  const double edge = n * kCoarseStepMps - 0.5 * kCoarseStepMps;
  const Trial* best = nullptr;
  std::size_t eligible = 0;
  for (std::size_t i = 0; i < judged; ++i) {
    const Trial& t = trials_[i];
    costs_[eligible++] = t.cost;
    if (std::fabs(t.current.x()) > edge || std::fabs(t.current.y()) > edge) continue;
    if (best == nullptr || t.cost < best->cost) best = &t;
  }
  const int min_n = config_.min_crossovers;
  if (best == nullptr || eligible < 9) return;
  const auto mid = costs_.begin() + static_cast<std::ptrdiff_t>(eligible / 2);
  std::nth_element(costs_.begin(), mid, costs_.begin() + static_cast<std::ptrdiff_t>(eligible));
  const double typical = *mid;
  Trial found = *best;
  const int f = static_cast<int>(std::round(kCoarseStepMps / kFineStepMps));
  for (int iy = -f; iy <= f; ++iy) {
    for (int ix = -f; ix <= f; ++ix) {
      Trial t;
      if (judge(best->current + Point2(ix * kFineStepMps, iy * kFineStepMps), &t) &&
          t.crossovers >= min_n && t.cost < found.cost) {
        found = t;
      }
    }
  }
  if (!(found.cost <= kLockRatio * typical && typical - found.cost >= kMinContrastM2)) return;
  typical_cost_ = typical;
  estimate_.locked = true;
  local_step_mps_ = kFineStepMps;
  estimate_.current_mps = found.current;
  estimate_.covariance = Eigen::Matrix2d::Identity() * (kFineStepMps * kFineStepMps);
}

void DriftEstimator::localFit() noexcept {
  // No wider than moves the oldest samples kMaxLocalShiftM (beyond, the depths no longer
  // correlate and the cost saturates).
  const double tau_span =
      count_ > 0 ? std::fabs(samples_[static_cast<std::size_t>(count_ - 1)].tau_s) : 0.0;
  const double widest = std::clamp(kMaxLocalShiftM / std::max(tau_span * kLocalHalf, 1.0),
                                   kMinLocalStepMps, kMaxLocalStepMps);
  const double step = std::min(local_step_mps_, widest);
  const Point2 centre = estimate_.current_mps;
  // Least squares for cost = a + b.x + x^T H x / 2 over the grid (x = trial - centre, in
  // steps), 6 unknowns: a, bx, by, hxx, hxy, hyy.
  Eigen::Matrix<double, 6, 6> ata = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> atb = Eigen::Matrix<double, 6, 1>::Zero();
  Trial best;
  bool has_best = false;
  int judged = 0;
  Trial at_centre;
  bool has_centre = false;
  std::array<bool, kLocalTrials> judged_at{};
  std::array<double, kLocalTrials> cost_at{};
  for (int iy = -kLocalHalf; iy <= kLocalHalf; ++iy) {
    for (int ix = -kLocalHalf; ix <= kLocalHalf; ++ix) {
      Trial t;
      if (!judge(centre + Point2(ix * step, iy * step), &t)) continue;
      const std::size_t at = localIndex(ix, iy);
      judged_at[at] = true;
      cost_at[at] = t.cost;
      if (ix == 0 && iy == 0) {
        at_centre = t;
        has_centre = true;
      }
      if (!has_best || t.cost < best.cost) {
        best = t;
        has_best = true;
      }
      const double x = ix;
      const double y = iy;
      Eigen::Matrix<double, 6, 1> row;
      row << 1.0, x, y, 0.5 * x * x, x * y, 0.5 * y * y;
      ata += row * row.transpose();
      atb += row * t.cost;
      ++judged;
    }
  }
  estimate_.updates += 1;
  if (!has_best || !has_centre || judged < 12 ||
      !(best.cost <= kLockRatio * typical_cost_ && typical_cost_ - best.cost >= kMinContrastM2)) {
    // The minimum no longer stands out: the lock is lost, nothing is corrected.
    estimate_.locked = false;
    estimate_.observable_directions = 0;
    estimate_.observable = false;
    estimate_.observable_projection.setZero();
    return;
  }
  const Eigen::Matrix<double, 6, 1> q = ata.colPivHouseholderQr().solve(atb);
  // The fit's own scatter: a curvature that does not rise above it over the grid is noise
  // (a trial current moves which crossings exist, so the cost jitters even where the bottom
  // says nothing, as along a straight trench).
  double scatter = 0.0;
  for (int iy = -kLocalHalf; iy <= kLocalHalf; ++iy) {
    for (int ix = -kLocalHalf; ix <= kLocalHalf; ++ix) {
      const std::size_t at = localIndex(ix, iy);
      if (!judged_at[at]) continue;
      const double x = ix;
      const double y = iy;
      const double fit =
          q(0) + q(1) * x + q(2) * y + 0.5 * q(3) * x * x + q(4) * x * y + 0.5 * q(5) * y * y;
      scatter += (cost_at[at] - fit) * (cost_at[at] - fit);
    }
  }
  scatter = std::sqrt(scatter / judged);
  Eigen::Matrix2d h;  // per step^2
  h << q(3), q(4), q(4), q(5);
  const Eigen::Vector2d g(q(1), q(2));
  // Laplace: information = N * H / (2 sigma^2), H per (m/s)^2.
  const double sigma2 = std::max(at_centre.cost, 1e-6);
  const Eigen::Matrix2d info =
      (static_cast<double>(at_centre.crossovers) / (2.0 * sigma2)) * h / (step * step);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(info);
  const double prior_var = config_.prior_sigma_mps * config_.prior_sigma_mps;
  const double limit = config_.observable_sigma_mps * config_.observable_sigma_mps;
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  Eigen::Matrix2d projection = Eigen::Matrix2d::Zero();
  Eigen::Vector2d move = Eigen::Vector2d::Zero();  // [steps]
  int directions = 0;
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector2d v = eig.eigenvectors().col(k);
    const double lambda = eig.eigenvalues()(k);
    // The rise of the cost over the grid's half-width along v, in cost units (h per step^2).
    const double rise = 0.5 * v.dot(h * v) * kLocalHalf * kLocalHalf;
    const bool curved = rise >= kMinRiseOverScatter * scatter;
    const double var = curved && lambda > 1.0 / prior_var ? 1.0 / lambda : prior_var;
    cov += var * v * v.transpose();
    if (var <= limit) {
      projection += v * v.transpose();
      ++directions;
    }
    // The quadratic's minimum along this direction (curved up), within the grid.
    const double hk = v.dot(h * v);
    if (curved && hk > 0.0)
      move += std::clamp(-v.dot(g) / hk, -1.0 * kLocalHalf, 1.0 * kLocalHalf) * v;
  }
  Point2 next = centre + Point2(move.x(), move.y()) * step;
  if (directions == 0 || !next.allFinite()) next = best.current;
  // The next grid: wider while a direction is not curved above the jitter, else about twice
  // the estimate's uncertainty.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> spread(cov, Eigen::EigenvaluesOnly);
  local_step_mps_ = directions < 2 ? std::min(2.0 * step, widest)
                                   : std::clamp(2.0 * std::sqrt(spread.eigenvalues()(1)),
                                                kMinLocalStepMps, kMaxLocalStepMps);
  estimate_.current_mps = next;
  estimate_.covariance = cov;
  estimate_.observable_projection = projection;
  estimate_.observable_directions = directions;
  estimate_.observable = directions == 2;
  estimate_.crossovers = at_centre.crossovers;
  estimate_.rms_residual_m = std::sqrt(at_centre.cost);
}

bool DriftEstimator::update(Time now) noexcept {
  if (samples_.empty()) return false;
  const std::int64_t t = now.nanoseconds();
  const auto interval_ns = static_cast<std::int64_t>(config_.update_interval_s * 1e9);
  if (t - last_update_ns_ < interval_ns) return false;
  last_update_ns_ = t;
  if (!estimate_.locked) {
    const auto search_ns = static_cast<std::int64_t>(config_.search_interval_s * 1e9);
    if (has_search_ && t - last_search_ns_ < search_ns) return true;
    has_search_ = true;
    last_search_ns_ = t;
    globalSearch();
    if (!estimate_.locked) return true;
  }
  localFit();
  return true;
}

Point2 DriftEstimator::offsetAt_m(double tau_s) const noexcept {
  return estimate_.observable_projection * estimate_.current_mps * tau_s;
}

Point2 DriftEstimator::offset_m(Time t) const noexcept {
  return offsetAt_m(
      Duration::fromNanoseconds(Duration::saturatingSub(t.nanoseconds(), epoch_start_ns_))
          .seconds());
}

}  // namespace trench_finder::core
