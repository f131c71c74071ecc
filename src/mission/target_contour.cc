// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/target_contour.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trench_finder::mission {
namespace {

double segmentDistance(const core::Point2& p, const core::Point2& a, const core::Point2& b) {
  const core::Point2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

}  // namespace

std::vector<sim::Polyline> selectTarget(const std::vector<sim::Polyline>& lines,
                                        const std::optional<core::Point2>& near_m) {
  if (!near_m || lines.empty()) return lines;
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const sim::Polyline& l = lines[i];
    for (std::size_t k = 0; k < l.size(); ++k) {
      const double d =
          k + 1 < l.size() ? segmentDistance(*near_m, l[k], l[k + 1]) : (*near_m - l[k]).norm();
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
  }
  return {lines[best]};
}

std::vector<std::uint8_t> targetCells(const std::vector<sim::Polyline>& lines,
                                      const core::GridGeometry& geometry) {
  std::vector<std::uint8_t> cells(static_cast<std::size_t>(geometry.cellCount()), 0);
  const double c = geometry.cellSize_m();
  const double half = 0.5 * c;
  const core::Box2& zone = geometry.zone();
  for (const sim::Polyline& l : lines) {
    for (std::size_t k = 0; k + 1 < l.size(); ++k) {
      const core::Point2& a = l[k];
      const core::Point2& b = l[k + 1];
      const int c0 =
          static_cast<int>(std::floor((std::min(a.x(), b.x()) - half - zone.west_m) / c));
      const int c1 =
          static_cast<int>(std::floor((std::max(a.x(), b.x()) + half - zone.west_m) / c));
      const int r0 =
          static_cast<int>(std::floor((std::min(a.y(), b.y()) - half - zone.south_m) / c));
      const int r1 =
          static_cast<int>(std::floor((std::max(a.y(), b.y()) + half - zone.south_m) / c));
      for (int row = std::max(r0, 0); row <= std::min(r1, geometry.rows() - 1); ++row) {
        for (int col = std::max(c0, 0); col <= std::min(c1, geometry.cols() - 1); ++col) {
          const core::Cell cell{col, row};
          const core::Point2 centre = geometry.cellCentre(cell);
          if (!zone.contains(centre)) continue;
          if (segmentDistance(centre, a, b) <= half) {
            cells[static_cast<std::size_t>(geometry.index(cell))] = 1;
          }
        }
      }
    }
  }
  return cells;
}

double lengthInside(const std::vector<sim::Polyline>& lines, const core::Box2& zone) {
  double total = 0.0;
  for (const sim::Polyline& l : lines) {
    for (std::size_t i = 1; i < l.size(); ++i) {
      if (zone.contains(0.5 * (l[i - 1] + l[i]))) total += (l[i] - l[i - 1]).norm();
    }
  }
  return total;
}

}  // namespace trench_finder::mission
