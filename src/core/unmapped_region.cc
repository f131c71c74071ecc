// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/unmapped_region.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace trench_finder::core {
namespace {

// Squared distance [cells^2] standing for "infinitely far": large enough that no real squared
// distance reaches it, small enough that differences of such values stay finite.
constexpr double kFar = 1e20;

/// Felzenszwalb & Huttenlocher's 1-D squared distance transform of the sampled function
/// f[0..n) (lower envelope of the parabolas (q - p)^2 + f[p]); writes d[0..n).
/// v needs n entries, z needs n + 1. f[0] must be finite (callers put an obstacle there).
void distanceTransform1d(const double* f, int n, double* d, int* v, double* z) noexcept {
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    const double fq = f[q] + static_cast<double>(q) * static_cast<double>(q);
    double s = 0.0;
    while (true) {
      const int p = v[k];
      s = (fq - (f[p] + static_cast<double>(p) * static_cast<double>(p))) /
          (2.0 * static_cast<double>(q - p));
      if (s > z[k] || k == 0) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < static_cast<double>(q)) ++k;
    const double dq = static_cast<double>(q - v[k]);
    d[q] = dq * dq + f[v[k]];
  }
}

}  // namespace

void UnmappedRegionFinder::init(const GridGeometry& geometry) {
  geometry_ = geometry;
  const auto n = static_cast<std::size_t>(geometry.cellCount());
  covered_.assign(n, 0);
  dist_.assign(n, 0.0);
  // One line of the grid plus the mapped ring cell at each end.
  const auto line = static_cast<std::size_t>(std::max(geometry.cols(), geometry.rows()) + 2);
  tmp_.assign(line, 0.0);
  line_out_.assign(line, 0.0);
  v_.assign(line, 0);
  z_.assign(line + 1, 0.0);
}

void UnmappedRegionFinder::clear() noexcept {
  std::fill(covered_.begin(), covered_.end(), std::uint8_t{0});
}

void UnmappedRegionFinder::markCovered(const Point2& centre_m, double radius_m) noexcept {
  if (!std::isfinite(centre_m.x()) || !std::isfinite(centre_m.y()) || !(radius_m >= 0.0)) return;
  const int cols = geometry_.cols();
  const int rows = geometry_.rows();
  if (cols <= 0 || rows <= 0) return;
  const double cell = geometry_.cellSize_m();
  const Box2& zone = geometry_.zone();
  // Bounding box of the disc in cells, clamped to the grid before any cast to int.
  const double c_lo = std::max(0.0, std::floor((centre_m.x() - radius_m - zone.west_m) / cell));
  const double c_hi = std::min(static_cast<double>(cols - 1),
                               std::floor((centre_m.x() + radius_m - zone.west_m) / cell));
  const double r_lo = std::max(0.0, std::floor((centre_m.y() - radius_m - zone.south_m) / cell));
  const double r_hi = std::min(static_cast<double>(rows - 1),
                               std::floor((centre_m.y() + radius_m - zone.south_m) / cell));
  if (!(c_lo <= c_hi) || !(r_lo <= r_hi)) return;
  const double r2 = radius_m * radius_m;
  for (int row = static_cast<int>(r_lo); row <= static_cast<int>(r_hi); ++row) {
    for (int col = static_cast<int>(c_lo); col <= static_cast<int>(c_hi); ++col) {
      const Cell c{col, row};
      if ((geometry_.cellCentre(c) - centre_m).squaredNorm() <= r2) {
        covered_[static_cast<std::size_t>(geometry_.index(c))] = 1;
      }
    }
  }
}

bool UnmappedRegionFinder::covered(const Cell& c) const noexcept {
  return geometry_.contains(c) && covered_[static_cast<std::size_t>(geometry_.index(c))] != 0;
}

void UnmappedRegionFinder::transform(const std::vector<std::uint16_t>& visits,
                                     bool edge_is_mapped) noexcept {
  const int cols = geometry_.cols();
  const int rows = geometry_.rows();
  const double ring = edge_is_mapped ? 0.0 : kFar;
  double* f = tmp_.data();
  double* d = line_out_.data();
  // Pass 1, along each row: positions 0 and cols + 1 are the ring outside the grid.
  for (int row = 0; row < rows; ++row) {
    const std::size_t base = static_cast<std::size_t>(row) * static_cast<std::size_t>(cols);
    f[0] = ring;
    for (int col = 0; col < cols; ++col) {
      const std::size_t i = base + static_cast<std::size_t>(col);
      f[col + 1] = (visits[i] != 0 || covered_[i] != 0) ? 0.0 : kFar;
    }
    f[cols + 1] = ring;
    distanceTransform1d(f, cols + 2, d, v_.data(), z_.data());
    for (int col = 0; col < cols; ++col) dist_[base + static_cast<std::size_t>(col)] = d[col + 1];
  }
  // Pass 2, along each column, again with the ring at both ends.
  for (int col = 0; col < cols; ++col) {
    f[0] = ring;
    for (int row = 0; row < rows; ++row) {
      f[row + 1] = dist_[static_cast<std::size_t>(row) * static_cast<std::size_t>(cols) +
                         static_cast<std::size_t>(col)];
    }
    f[rows + 1] = ring;
    distanceTransform1d(f, rows + 2, d, v_.data(), z_.data());
    for (int row = 0; row < rows; ++row) {
      dist_[static_cast<std::size_t>(row) * static_cast<std::size_t>(cols) +
            static_cast<std::size_t>(col)] = d[row + 1];
    }
  }
}

int UnmappedRegionFinder::farthest(double* best_d2) const noexcept {
  // The farthest free cell; ties to the cell nearest the grid centre, then the lowest index.
  const int cols = geometry_.cols();
  const int rows = geometry_.rows();
  int best = -1;
  double d2_best = 0.0;
  std::int64_t best_centre2 = 0;
  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < cols; ++col) {
      const std::size_t i = static_cast<std::size_t>(row) * static_cast<std::size_t>(cols) +
                            static_cast<std::size_t>(col);
      const double d2 = dist_[i];
      if (!(d2 > 0.0)) continue;  // mapped or covered
      // Squared distance to the grid centre in half cells: exact and symmetric.
      const std::int64_t dx = 2 * static_cast<std::int64_t>(col) + 1 - cols;
      const std::int64_t dy = 2 * static_cast<std::int64_t>(row) + 1 - rows;
      const std::int64_t centre2 = dx * dx + dy * dy;
      if (best < 0 || d2 > d2_best || (d2 == d2_best && centre2 < best_centre2)) {
        best = static_cast<int>(i);
        d2_best = d2;
        best_centre2 = centre2;
      }
    }
  }
  *best_d2 = d2_best;
  return best;
}

bool UnmappedRegionFinder::find(const FeatureMaps& maps, double min_radius_m,
                                UnmappedRegion* out) noexcept {
  const int cols = geometry_.cols();
  const int rows = geometry_.rows();
  if (out == nullptr || cols <= 0 || rows <= 0) return false;
  const auto n = static_cast<std::size_t>(geometry_.cellCount());
  if (maps.geometry().cols() != cols || maps.geometry().rows() != rows ||
      maps.visitLayer().size() != n || covered_.size() != n) {
    return false;  // maps of another grid (or init() not called)
  }
  const double cell = geometry_.cellSize_m();
  double d2 = 0.0;
  transform(maps.visitLayer(), /*edge_is_mapped=*/true);
  int best = farthest(&d2);
  double radius_m = best >= 0 ? std::sqrt(d2) * cell : 0.0;
  if (best < 0 || !(radius_m >= min_radius_m)) {
    // No disc inside the zone is wide enough. A strip along the zone edge may still lie far
    // from every track (the edge is not a track: nothing passed within half a lap of it), so
    // measure the distance to visited and covered cells only; the pattern there is clipped
    // to the zone. The largest such distance is at most the zone's diagonal.
    transform(maps.visitLayer(), /*edge_is_mapped=*/false);
    best = farthest(&d2);
    if (best < 0) return false;
    const Box2& zone = geometry_.zone();
    radius_m = std::min(std::sqrt(d2) * cell, std::hypot(zone.width_m(), zone.height_m()));
    if (!(radius_m >= min_radius_m)) return false;
  }
  out->centre_cell = geometry_.cellOf(best);
  out->centre_m = geometry_.cellCentre(out->centre_cell);
  out->radius_m = radius_m;
  return true;
}

void UnmappedRegionFinder::checkpoint(CheckpointArchive& a) noexcept {
  // dist_, tmp_, line_out_, v_ and z_ are work buffers, rewritten by every search.
  a.field(covered_);
}

}  // namespace trench_finder::core
