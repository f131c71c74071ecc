// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/drift_estimator.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace trench_finder::core {
namespace {

constexpr int kRecent = 32;          // stored samples kept for the along-track slope
constexpr int kMinSearchPairs = 20;  // fewer close pairs: a candidate current is not judged
constexpr double kTruncateM = 1.0;   // [m] depth disagreement counted at most this much
constexpr double kCoarseStepMps = 0.02;
constexpr double kFineStepMps = 0.004;
constexpr int kIrlsIterations = 3;
constexpr double kMinPairShare = 0.25;  // of the most pairs a coarse candidate finds
// A fit whose residuals exceed this many times the pairs' noise is not believed: the
// estimate is wrong (a false match) and the coarse search runs again.
constexpr double kMaxResidualRatio = 3.0;
// A direction is observable only if the pairs' gradients point along it too: the minor share
// of sum(u u^T) over the pairs' unit gradients u must reach this (a straight trench's
// gradients all point across it: its along-axis share is the slopes' noise, whose spurious
// information would otherwise make the axis look observable).
constexpr double kMinGradientSpread = 0.05;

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
  recent_.assign(kRecent, Sample{});
  heads_.assign(nextPowerOfTwo(2 * n), -1);
  next_.assign(n, -1);
  pairs_.assign(static_cast<std::size_t>(std::max(config.max_pairs, 1)), Pair{});
  const int g =
      2 * static_cast<int>(std::floor(std::max(config.max_current_mps, 0.0) / kCoarseStepMps)) + 1;
  costs_.assign(static_cast<std::size_t>(g) * static_cast<std::size_t>(g), 0.0);
  candidates_.assign(costs_.size(), Candidate{});
  reset(start);
}

void DriftEstimator::reset(Time start) noexcept {
  count_ = 0;
  recent_count_ = 0;
  recent_head_ = 0;
  path_m_ = 0.0;
  path_at_store_m_ = 0.0;
  has_last_ = false;
  epoch_start_ns_ = start.nanoseconds();
  last_update_ns_ = start.nanoseconds();
  has_update_ = false;
  has_search_ = false;
  last_search_ns_ = 0;
  estimate_ = DriftEstimate{};
  const double p = config_.prior_sigma_mps * config_.prior_sigma_mps;
  estimate_.covariance = Eigen::Matrix2d::Identity() * p;
  gate_cov_ = estimate_.covariance;
}

void DriftEstimator::resetEpoch(Time t) noexcept {
  epoch_start_ns_ = t.nanoseconds();
  has_last_ = false;  // the position jumped: no slope across it
  recent_count_ = 0;
}

void DriftEstimator::addSample(Time stamp, const Point2& dr_position_m,
                               double bottom_depth_m) noexcept {
  if (samples_.empty() || !std::isfinite(dr_position_m.x()) || !std::isfinite(dr_position_m.y()) ||
      !std::isfinite(bottom_depth_m)) {
    return;
  }
  if (has_last_) path_m_ += (dr_position_m - last_position_m_).norm();
  const bool first = !has_last_;
  has_last_ = true;
  last_position_m_ = dr_position_m;
  if (!first && path_m_ - path_at_store_m_ < config_.sample_spacing_m) return;
  path_at_store_m_ = path_m_;
  Sample s;
  s.t_ns = stamp.nanoseconds();
  s.tau_s = Duration::fromNanoseconds(Duration::saturatingSub(s.t_ns, epoch_start_ns_)).seconds();
  s.dr_m = dr_position_m;
  s.z_m = bottom_depth_m;
  s.path_m = path_m_;
  // The slope over the last slope_window_m of straight path, from the recent ring.
  for (int age = 1; age <= recent_count_; ++age) {
    const int k = (recent_head_ - age + 2 * kRecent) % kRecent;
    const Sample& back = recent_[static_cast<std::size_t>(k)];
    const double along = s.path_m - back.path_m;
    if (along < config_.slope_window_m) continue;
    const Point2 d = s.dr_m - back.dr_m;
    const double chord = d.norm();
    if (chord >= 0.9 * along && chord > 0.0) {
      s.has_slope = true;
      s.slope = (s.z_m - back.z_m) / chord;
      s.dir = d / chord;
    }
    break;
  }
  recent_[static_cast<std::size_t>(recent_head_)] = s;
  recent_head_ = (recent_head_ + 1) % kRecent;
  recent_count_ = std::min(recent_count_ + 1, kRecent);
  store(s);
}

void DriftEstimator::store(const Sample& s) noexcept {
  if (count_ >= static_cast<int>(samples_.size())) decimate();
  samples_[static_cast<std::size_t>(count_)] = s;
  ++count_;
}

void DriftEstimator::decimate() noexcept {
  // Every other sample: the store keeps the whole mission at half the density (the oldest
  // samples carry the most drift).
  int w = 0;
  for (int r = 0; r < count_; r += 2)
    samples_[static_cast<std::size_t>(w++)] = samples_[static_cast<std::size_t>(r)];
  count_ = w;
}

std::size_t DriftEstimator::bucket(std::int64_t ix, std::int64_t iy) const noexcept {
  const auto ux = static_cast<std::uint64_t>(ix);
  const auto uy = static_cast<std::uint64_t>(iy);
  const std::uint64_t h = (ux * 0x9E3779B97F4A7C15ULL) ^ (uy * 0xC2B2AE3D27D4EB4FULL);
  return static_cast<std::size_t>((h ^ (h >> 29U)) & (heads_.size() - 1));
}

void DriftEstimator::buildIndex(const Point2& c, int stride) noexcept {
  std::fill(heads_.begin(), heads_.end(), -1);
  const double r = config_.pair_radius_m;
  for (int i = 0; i < count_; i += stride) {
    const Point2 q = corrected(samples_[static_cast<std::size_t>(i)], c);
    const std::size_t b = bucket(static_cast<std::int64_t>(std::floor(q.x() / r)),
                                 static_cast<std::int64_t>(std::floor(q.y() / r)));
    next_[static_cast<std::size_t>(i)] = heads_[b];
    heads_[b] = i;
  }
}

bool DriftEstimator::agreement(const Point2& c, int stride, double* cost, int* pairs) noexcept {
  buildIndex(c, stride);
  const double r = config_.pair_radius_m;
  const double r2 = r * r;
  const auto min_sep_ns = static_cast<std::int64_t>(config_.min_separation_s * 1e9);
  double sum = 0.0;
  int n = 0;
  // Only samples on a slope judge: on flat ground every current agrees.
  const double min_slope = std::max(
      config_.min_slope, 3.0 * config_.depth_sigma_m * std::sqrt(2.0) / config_.slope_window_m);
  for (int i = 0; i < count_; i += stride) {
    const Sample& si = samples_[static_cast<std::size_t>(i)];
    if (!si.has_slope || !(std::fabs(si.slope) >= min_slope)) continue;
    const Point2 qi = corrected(si, c);
    const auto cx = static_cast<std::int64_t>(std::floor(qi.x() / r));
    const auto cy = static_cast<std::int64_t>(std::floor(qi.y() / r));
    for (std::int64_t dy = -1; dy <= 1; ++dy) {
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        for (std::int32_t j = heads_[bucket(cx + dx, cy + dy)]; j >= 0;
             j = next_[static_cast<std::size_t>(j)]) {
          const Sample& sj = samples_[static_cast<std::size_t>(j)];
          if (si.t_ns - sj.t_ns < min_sep_ns) continue;  // each pair once, passes apart
          if ((corrected(sj, c) - qi).squaredNorm() > r2) continue;
          sum += std::min(std::fabs(si.z_m - sj.z_m), kTruncateM);
          ++n;
        }
      }
    }
  }
  *pairs = n;
  if (n < kMinSearchPairs) return false;
  *cost = sum / n;
  return true;
}

void DriftEstimator::coarseSearch() noexcept {
  const int stride =
      std::max(1, (count_ + config_.search_subsample - 1) / std::max(config_.search_subsample, 1));
  const int n =
      static_cast<int>(std::floor(std::max(config_.max_current_mps, 0.0) / kCoarseStepMps));
  // Every candidate of the grid judged once; the best agreement is then taken among those
  // with at least kMinPairShare of the most pairs any found (a current that scatters the
  // samples so far that few pairs remain must not win on a lucky few).
  int most = 0;
  std::size_t judged = 0;
  for (int iy = -n; iy <= n; ++iy) {
    for (int ix = -n; ix <= n; ++ix) {
      if (judged >= candidates_.size()) break;
      const Point2 c(ix * kCoarseStepMps, iy * kCoarseStepMps);
      Candidate& k = candidates_[judged];
      if (agreement(c, stride, &k.cost, &k.pairs)) {
        k.current = c;
        most = std::max(most, k.pairs);
        ++judged;
      }
    }
  }
  const auto min_pairs = static_cast<int>(std::ceil(kMinPairShare * most));
  std::size_t eligible = 0;
  const Candidate* best = nullptr;
  for (std::size_t i = 0; i < judged; ++i) {
    const Candidate& k = candidates_[i];
    if (k.pairs < min_pairs) continue;
    costs_[eligible++] = k.cost;
    if (best == nullptr || k.cost < best->cost) best = &k;
  }
  if (best == nullptr || eligible < 9) return;
  // The bottom must tell currents apart: the best agreement well below the typical one (a
  // flat bottom agrees under every current).
  const auto mid = costs_.begin() + static_cast<std::ptrdiff_t>(eligible / 2);
  std::nth_element(costs_.begin(), mid, costs_.begin() + static_cast<std::ptrdiff_t>(eligible));
  const double median = *mid;
  double best_cost = best->cost;
  if (!(median - best_cost >= 3.0 * config_.depth_sigma_m && best_cost <= 0.7 * median)) return;
  // Along a valley of equal agreement (a bottom that slopes one way: any current along its
  // contours agrees) the prior decides: the weakest current as good as the best.
  const double margin = std::max(0.1 * (median - best_cost), config_.depth_sigma_m);
  for (std::size_t i = 0; i < judged; ++i) {
    const Candidate& k = candidates_[i];
    if (k.pairs >= min_pairs && k.cost <= best_cost + margin &&
        k.current.squaredNorm() < best->current.squaredNorm()) {
      best = &k;
    }
  }
  best_cost = best->cost;
  const Point2 centre = best->current;
  Point2 found = centre;
  const int f = static_cast<int>(std::round(kCoarseStepMps / kFineStepMps));
  for (int iy = -f; iy <= f; ++iy) {
    for (int ix = -f; ix <= f; ++ix) {
      const Point2 c = centre + Point2(ix * kFineStepMps, iy * kFineStepMps);
      double cost = 0.0;
      int pairs = 0;
      if (agreement(c, stride, &cost, &pairs) && pairs >= min_pairs && cost < best_cost) {
        best_cost = cost;
        found = c;
      }
    }
  }
  estimate_.current_mps = found;
  estimate_.searched = true;
  // The pairs of the refinement are gated by the search's resolution.
  gate_cov_ = Eigen::Matrix2d::Identity() * (kFineStepMps * kFineStepMps);
}

void DriftEstimator::refine() noexcept {
  const Point2 c0 = estimate_.current_mps;
  buildIndex(c0, 1);
  const double r = config_.pair_radius_m;
  const double r2 = r * r;
  const auto min_sep_ns = static_cast<std::int64_t>(config_.min_separation_s * 1e9);
  const double sin_min = std::sin(config_.min_crossing_rad);
  // One slope's noise: two depths over the slope window.
  const double slope_sigma = config_.depth_sigma_m * std::sqrt(2.0) / config_.slope_window_m;
  int n = 0;
  const int cap = static_cast<int>(pairs_.size());
  Eigen::Matrix2d spread = Eigen::Matrix2d::Zero();
  for (int i = 0; i < count_ && n < cap; ++i) {
    const Sample& si = samples_[static_cast<std::size_t>(i)];
    if (!si.has_slope) continue;
    const Point2 qi = corrected(si, c0);
    const auto cx = static_cast<std::int64_t>(std::floor(qi.x() / r));
    const auto cy = static_cast<std::int64_t>(std::floor(qi.y() / r));
    for (std::int64_t dy = -1; dy <= 1 && n < cap; ++dy) {
      for (std::int64_t dx = -1; dx <= 1 && n < cap; ++dx) {
        for (std::int32_t j = heads_[bucket(cx + dx, cy + dy)]; j >= 0 && n < cap;
             j = next_[static_cast<std::size_t>(j)]) {
          const Sample& sj = samples_[static_cast<std::size_t>(j)];
          if (!sj.has_slope || si.t_ns - sj.t_ns < min_sep_ns) continue;
          const Point2 qj = corrected(sj, c0);
          if ((qj - qi).squaredNorm() > r2) continue;
          const double dtau = si.tau_s - sj.tau_s;
          // The gradient from the two crossing tracks: g . dir_i = slope_i, g . dir_j = slope_j.
          const double det = si.dir.x() * sj.dir.y() - si.dir.y() * sj.dir.x();
          if (std::fabs(det) < sin_min) continue;
          const Point2 g((si.slope * sj.dir.y() - sj.slope * si.dir.y()) / det,
                         (si.dir.x() * sj.slope - sj.dir.x() * si.slope) / det);
          const double slope = g.norm();
          if (!(slope >= config_.min_slope && slope >= 3.0 * slope_sigma / std::fabs(det))) {
            continue;  // flat, or no more than the slopes' noise
          }
          // Linear enough: the offset's uncertainty along the gradient, over the pair's time.
          const Eigen::Vector2d u = g / slope;
          const double along = std::sqrt(std::max(0.0, u.dot(gate_cov_ * u)));
          if (along * std::fabs(dtau) > config_.linear_length_m) continue;
          spread += u * u.transpose();
          Pair& p = pairs_[static_cast<std::size_t>(n++)];
          p.h = dtau * g.transpose();
          p.y = si.z_m - sj.z_m - g.dot(qi - qj);
        }
      }
    }
  }
  estimate_.pairs = n;
  estimate_.updates += 1;
  // Huber-weighted least squares for d = c - c0 with the prior c ~ N(0, prior^2).
  const double sigma = config_.depth_sigma_m * std::sqrt(2.0);
  const double prior_info = 1.0 / (config_.prior_sigma_mps * config_.prior_sigma_mps);
  Eigen::Vector2d d = Eigen::Vector2d::Zero();
  Eigen::Matrix2d info = Eigen::Matrix2d::Identity() * prior_info;
  for (int it = 0; it < kIrlsIterations; ++it) {
    Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
    Eigen::Vector2d b = Eigen::Vector2d::Zero();
    for (int k = 0; k < n; ++k) {
      const Pair& p = pairs_[static_cast<std::size_t>(k)];
      const double e = (p.y - p.h * d) / sigma;
      const double w = std::fabs(e) <= config_.huber_k ? 1.0 : config_.huber_k / std::fabs(e);
      a += (w / (sigma * sigma)) * p.h.transpose() * p.h;
      b += (w / (sigma * sigma)) * p.h.transpose() * p.y;
    }
    // (A + P) d = b - P c0: the prior pulls c = c0 + d towards zero.
    info = a + Eigen::Matrix2d::Identity() * prior_info;
    const Eigen::Vector2d rhs = b - prior_info * Eigen::Vector2d(c0.x(), c0.y());
    d = info.ldlt().solve(rhs);
    if (!d.allFinite()) d.setZero();
  }
  double ss = 0.0;
  for (int k = 0; k < n; ++k) {
    const Pair& p = pairs_[static_cast<std::size_t>(k)];
    const double e = p.y - p.h * d;
    ss += e * e;
  }
  estimate_.rms_residual_m = n > 0 ? std::sqrt(ss / n) : 0.0;
  estimate_.current_mps = c0 + Point2(d.x(), d.y());
  estimate_.covariance = info.inverse();
  if (!estimate_.covariance.allFinite()) {
    estimate_.covariance = Eigen::Matrix2d::Identity() / prior_info;
  }
  estimate_.observable_projection.setZero();
  estimate_.observable_directions = 0;
  const double limit = config_.observable_sigma_mps * config_.observable_sigma_mps;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> shares(spread);
  const double total = shares.eigenvalues().sum();
  if (n > 0 && total > 0.0 && shares.eigenvalues()(0) < kMinGradientSpread * total) {
    // Gradients one way only: at most the direction they span; the other is the prior's.
    const Eigen::Vector2d v = shares.eigenvectors().col(1);
    const Eigen::Vector2d w = shares.eigenvectors().col(0);
    const double var_v = v.dot(estimate_.covariance * v);
    estimate_.covariance = var_v * v * v.transpose() + (w * w.transpose()) / prior_info;
    if (var_v <= limit) {
      estimate_.observable_projection = v * v.transpose();
      estimate_.observable_directions = 1;
    }
  } else {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(estimate_.covariance);
    for (int k = 0; k < 2; ++k) {
      if (eig.eigenvalues()(k) <= limit) {
        const Eigen::Vector2d v = eig.eigenvectors().col(k);
        estimate_.observable_projection += v * v.transpose();
        estimate_.observable_directions += 1;
      }
    }
  }
  if (n == 0 || estimate_.rms_residual_m > kMaxResidualRatio * sigma) {
    // No pairs, or they disagree beyond their noise: nothing is believed.
    estimate_.observable_projection.setZero();
    estimate_.observable_directions = 0;
    estimate_.searched = n > 0 ? false : estimate_.searched;
  }
  estimate_.observable = estimate_.observable_directions == 2;
  gate_cov_ = estimate_.covariance;
}

bool DriftEstimator::update(Time now) noexcept {
  if (samples_.empty()) return false;
  const std::int64_t t = now.nanoseconds();
  const auto interval_ns = static_cast<std::int64_t>(config_.update_interval_s * 1e9);
  if (t - last_update_ns_ < interval_ns) return false;
  last_update_ns_ = t;
  if (estimate_.observable_directions == 0 &&
      (!has_search_ ||
       t - last_search_ns_ >= static_cast<std::int64_t>(config_.search_interval_s * 1e9))) {
    has_search_ = true;
    last_search_ns_ = t;
    coarseSearch();
  }
  if (!estimate_.searched) return true;  // the bottom has not told currents apart yet
  refine();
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
