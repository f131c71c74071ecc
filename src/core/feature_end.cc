// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/feature_end.h"

#include <algorithm>
#include <cmath>

namespace trench_finder::core {

void FeatureEndFinder::init(const GridGeometry& geometry) {
  geometry_ = geometry;
  tried_.assign(static_cast<std::size_t>(geometry.cellCount()), 0);
}

void FeatureEndFinder::clear() noexcept { std::fill(tried_.begin(), tried_.end(), 0); }

bool FeatureEndFinder::tried(const Cell& c) const noexcept {
  return geometry_.contains(c) && tried_[static_cast<std::size_t>(geometry_.index(c))] != 0;
}

void FeatureEndFinder::markTried(const Cell& c) noexcept {
  const int r = kFeatureEndTriedRadiusCells;
  for (int dr = -r; dr <= r; ++dr) {
    for (int dc = -r; dc <= r; ++dc) {
      const Cell n{c.col + dc, c.row + dr};
      if (geometry_.contains(n)) tried_[static_cast<std::size_t>(geometry_.index(n))] = 1;
    }
  }
}

bool FeatureEndFinder::isEnd(const FeatureMaps& maps, const Cell& c,
                             Point2* outward) const noexcept {
  if (!maps.feature(c)) return false;
  const int r = kFeatureEndRadiusCells;
  double sx = 0.0;
  double sy = 0.0;
  int count = 0;
  for (int dr = -r; dr <= r; ++dr) {
    for (int dc = -r; dc <= r; ++dc) {
      if ((dr == 0 && dc == 0) || !maps.feature(Cell{c.col + dc, c.row + dr})) continue;
      const double len = std::hypot(static_cast<double>(dc), static_cast<double>(dr));
      sx += static_cast<double>(dc) / len;
      sy += static_cast<double>(dr) / len;
      ++count;
    }
  }
  if (count == 0) return false;
  const double norm = std::hypot(sx, sy);
  if (norm < kFeatureEndOneSidedness * static_cast<double>(count)) return false;
  // Rows run south to north and columns west to east (GridGeometry), so the
  // cell offsets are East/North components already.
  if (outward != nullptr) *outward = Point2(-sx / norm, -sy / norm);
  return true;
}

bool FeatureEndFinder::find(const FeatureMaps& maps, const Point2& from_m, double lead_m,
                            FeatureEnd* out) const noexcept {
  const GridGeometry& g = maps.geometry();
  if (g.cols() != geometry_.cols() || g.rows() != geometry_.rows() || maps.featureCount() == 0) {
    return false;
  }
  const std::vector<std::uint8_t>& features = maps.featureLayer();
  bool found = false;
  double best_d2 = 0.0;
  FeatureEnd best;
  for (int i = 0; i < g.cellCount(); ++i) {
    if (features[static_cast<std::size_t>(i)] == 0 || tried_[static_cast<std::size_t>(i)] != 0) {
      continue;
    }
    const Cell c = g.cellOf(i);
    Point2 outward;
    if (!isEnd(maps, c, &outward)) continue;
    const Point2 centre = g.cellCentre(c);
    const double d2 = (centre - from_m).squaredNorm();
    if (found && d2 >= best_d2) continue;  // ties keep the lowest index
    found = true;
    best_d2 = d2;
    best.cell = c;
    best.outward = outward;
    best.restart_m = centre + lead_m * outward;
  }
  if (!found) return false;
  const Box2& z = g.zone();
  best.restart_m.x() = std::clamp(best.restart_m.x(), z.west_m, z.east_m);
  best.restart_m.y() = std::clamp(best.restart_m.y(), z.south_m, z.north_m);
  *out = best;
  return true;
}

void FeatureEndFinder::checkpoint(CheckpointArchive& a) noexcept { a.field(tried_); }

}  // namespace trench_finder::core
