// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/grid_geometry.h"

#include <algorithm>
#include <cmath>

namespace trench_finder::core {
namespace {

// [cells] Slack when counting cells: an extent that is a whole number of cells up to
// floating-point noise (1800 m / 10 m) gives exactly that many cells, not one more.
constexpr double kCellCountEpsilon = 1e-6;
// Upper bound on cells per axis so that cols * rows always fits an int.
constexpr double kMaxCellsPerAxis = 46340.0;

int cellsAlong(double extent_m, double cell_size_m) noexcept {
  const double n = std::ceil(extent_m / cell_size_m - kCellCountEpsilon);
  if (!(n >= 1.0)) return 1;  // also catches NaN
  return static_cast<int>(std::min(n, kMaxCellsPerAxis));
}

}  // namespace

GridGeometry::GridGeometry(const Box2& zone, double cell_size_m) noexcept : zone_(zone) {
  const bool zone_ok = std::isfinite(zone.west_m) && std::isfinite(zone.south_m) &&
                       std::isfinite(zone.east_m) && std::isfinite(zone.north_m) &&
                       zone.west_m < zone.east_m && zone.south_m < zone.north_m;
  const bool cell_ok = std::isfinite(cell_size_m) && cell_size_m > 0.0;
  if (!zone_ok || !cell_ok) {
    // Invalid input (validate.h rejects it first): an empty grid on which every query fails.
    if (cell_ok) cell_size_m_ = cell_size_m;
    return;
  }
  cell_size_m_ = cell_size_m;
  cols_ = cellsAlong(zone.width_m(), cell_size_m);
  rows_ = cellsAlong(zone.height_m(), cell_size_m);
}

bool GridGeometry::cellAt(const Point2& p, Cell* out) const noexcept {
  if (out == nullptr || cols_ <= 0 || rows_ <= 0) return false;
  if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return false;
  // The grid ends at the farther of the zone edge and the last cell's edge.
  const double east =
      std::max(zone_.east_m, zone_.west_m + static_cast<double>(cols_) * cell_size_m_);
  const double north =
      std::max(zone_.north_m, zone_.south_m + static_cast<double>(rows_) * cell_size_m_);
  if (p.x() < zone_.west_m || p.x() > east || p.y() < zone_.south_m || p.y() > north) {
    return false;
  }
  const double fc = std::floor((p.x() - zone_.west_m) / cell_size_m_);
  const double fr = std::floor((p.y() - zone_.south_m) / cell_size_m_);
  // Points on the east/north edge belong to the last column/row.
  out->col = std::min(static_cast<int>(fc), cols_ - 1);
  out->row = std::min(static_cast<int>(fr), rows_ - 1);
  return true;
}

Point2 GridGeometry::cellCentre(const Cell& c) const noexcept {
  return {zone_.west_m + (static_cast<double>(c.col) + 0.5) * cell_size_m_,
          zone_.south_m + (static_cast<double>(c.row) + 0.5) * cell_size_m_};
}

}  // namespace trench_finder::core
