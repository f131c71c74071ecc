// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/sim/altimeter_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trench_finder::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Nearest bottom (min of depth - vehicle depth) over the centre and `rings`
// rings of 6k points inside the footprint; NaN when no sample has data.
double nearestBottom(const Bathymetry& bottom, const VehicleState& truth, int rings,
                     double tan_half_angle) noexcept {
  const core::Point2& centre = truth.pose.position_m;
  const double vehicle_depth = truth.depth_m;
  double best = kNaN;
  auto consider = [&best, vehicle_depth](double depth) noexcept {
    const double range = depth - vehicle_depth;
    if (std::isfinite(range) && !(best <= range)) best = range;  // !(<=): replaces NaN
  };
  const double centre_depth = bottom.depth(centre);
  consider(centre_depth);
  const double h0 = centre_depth - vehicle_depth;
  const double footprint = std::isfinite(h0) ? std::max(h0, 0.0) * tan_half_angle : 0.0;
  if (rings <= 0 || !(footprint > 0.0)) return best;
  for (int k = 1; k <= rings; ++k) {
    const double radius = footprint * static_cast<double>(k) / static_cast<double>(rings);
    const int n = 6 * k;
    const double step = core::kTwoPi / static_cast<double>(n);
    const double c = std::cos(step);
    const double s = std::sin(step);
    // Walk the ring by rotation (two multiplications per point, no trig);
    // the drift over at most 96 steps is ~1e-14.
    double ux = 1.0;
    double uy = 0.0;
    for (int j = 0; j < n; ++j) {
      consider(bottom.depth(centre + core::Point2{radius * ux, radius * uy}));
      const double nx = c * ux - s * uy;
      uy = s * ux + c * uy;
      ux = nx;
    }
  }
  return best;
}

}  // namespace

AltimeterModel::AltimeterModel(const AltimeterParams& params, std::uint64_t seed) noexcept
    : p_(params),
      rings_(std::clamp(params.footprint_rings, 0, kMaxFootprintRings)),
      tan_half_angle_(std::isfinite(params.beam_half_angle_rad)
                          ? std::tan(std::clamp(std::fabs(params.beam_half_angle_rad), 0.0, 1.5))
                          : 0.0),
      rng_(seed, kRandomStream) {}

core::Time AltimeterModel::sampleTime(std::int64_t k) const noexcept {
  return start_ + core::Duration::fromSeconds(static_cast<double>(k) / p_.sample_rate_hz);
}

bool AltimeterModel::due(core::Time now) noexcept {
  // Rates below 1e-9 Hz (or non-finite) never sample: keeps the ns conversion defined.
  if (!(p_.sample_rate_hz > 1e-9) || !std::isfinite(p_.sample_rate_hz)) return false;
  if (!started_) {
    started_ = true;
    start_ = now;
    next_k_ = 1;
    return true;
  }
  if (now < sampleTime(next_k_)) return false;
  // Due: the next sample time is the first one strictly after now.
  std::int64_t k =
      static_cast<std::int64_t>(std::floor((now - start_).seconds() * p_.sample_rate_hz)) + 1;
  k = std::max(k, next_k_ + 1);
  while (k > next_k_ + 1 && sampleTime(k - 1) > now) --k;
  while (sampleTime(k) <= now) ++k;
  next_k_ = k;
  return true;
}

double AltimeterModel::asReported(double range_m) noexcept {
  return static_cast<double>(static_cast<float>(range_m));
}

core::AltimeterSample AltimeterModel::measure(const Bathymetry& bottom, const VehicleState& truth,
                                              core::Time now) noexcept {
  ++counters_.samples;
  core::AltimeterSample sample;
  sample.stamp = now;
  const double range = nearestBottom(bottom, truth, rings_, tan_half_angle_);
  if (std::isnan(range)) {
    ++counters_.no_bottom;
    sample.valid = false;
    sample.altitude_m = kNaN;
    return sample;
  }
  if (!(range <= p_.max_range_m)) {
    ++counters_.out_of_range;
    sample.valid = false;
    sample.altitude_m = kNaN;
    return sample;
  }
  if (rng_.bernoulli(p_.dropout_probability)) {
    ++counters_.dropouts;
    sample.valid = false;
    sample.altitude_m = kNaN;
    return sample;
  }
  if (rng_.bernoulli(p_.outlier_probability)) {
    ++counters_.outliers;
    sample.altitude_m = asReported(rng_.uniform(0.0, p_.max_range_m));
    return sample;
  }
  sample.altitude_m = asReported(range + rng_.gaussian(p_.noise_sigma_m));
  return sample;
}

double AltimeterModel::trueRange(const Bathymetry& bottom,
                                 const VehicleState& truth) const noexcept {
  return nearestBottom(bottom, truth, rings_, tan_half_angle_);
}

void AltimeterModel::checkpoint(core::CheckpointArchive& a) noexcept {
  a.field(rng_);
  a.field(started_);
  a.field(start_);
  a.field(next_k_);
  a.field(counters_);
}

}  // namespace trench_finder::sim
