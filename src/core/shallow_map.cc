// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/shallow_map.h"

#include <algorithm>
#include <cmath>

namespace trench_finder::core {

ShallowMap::ShallowMap(const GridGeometry& geometry)
    : geometry_(geometry), cells_(static_cast<std::size_t>(geometry.cellCount()), 0) {}

void ShallowMap::clear() noexcept {
  std::fill(cells_.begin(), cells_.end(), std::uint8_t{0});
  count_ = 0;
}

int ShallowMap::mark(const Point2& p, int radius_cells) noexcept {
  Cell centre;
  if (!geometry_.cellAt(p, &centre)) return 0;
  const int r = std::clamp(radius_cells, 0, 3);
  int added = 0;
  for (int row = centre.row - r; row <= centre.row + r; ++row) {
    for (int col = centre.col - r; col <= centre.col + r; ++col) {
      const Cell c{col, row};
      if (!geometry_.contains(c)) continue;
      std::uint8_t& v = cells_[static_cast<std::size_t>(geometry_.index(c))];
      if (v == 0) {
        v = 1;
        ++added;
      }
    }
  }
  count_ += added;
  return added;
}

bool ShallowMap::shallow(const Point2& p) const noexcept {
  Cell c;
  return geometry_.cellAt(p, &c) && cells_[static_cast<std::size_t>(geometry_.index(c))] != 0;
}

bool ShallowMap::blocked(const Point2& from, const Point2& to) const noexcept {
  if (count_ == 0) return false;
  if (!from.allFinite() || !to.allFinite()) return false;
  if (shallow(to)) return true;
  const Point2 d = to - from;
  const double length_m = d.norm();
  const double step_m = 0.5 * geometry_.cellSize_m();
  if (!(step_m > 0.0) || !(length_m > 0.0)) return false;
  const int samples = std::min(kMaxLegSamples, static_cast<int>(std::ceil(length_m / step_m)));
  // The shallow cells the leg starts in are the ones the vehicle is leaving: only a shallow
  // cell after water blocks the leg.
  bool in_water = false;
  for (int i = 0; i <= samples; ++i) {
    const double s = std::min(length_m, i * step_m);
    if (!shallow(from + (s / length_m) * d)) {
      in_water = true;
    } else if (in_water) {
      return true;
    }
  }
  return false;
}

void ShallowMap::checkpoint(CheckpointArchive& a) noexcept {
  a.field(cells_);
  a.bounded(count_, 0, static_cast<int>(cells_.size()));
}

}  // namespace trench_finder::core
