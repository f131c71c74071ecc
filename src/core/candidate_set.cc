// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/candidate_set.h"

#include <algorithm>

namespace trench_finder::core {

void CandidateSet::init(const GridGeometry& geometry, int adjacency_radius_cells) {
  geometry_ = geometry;
  // A radius past the grid's size adds nothing; the cap also keeps the loops' bounds in int.
  radius_ = std::clamp(adjacency_radius_cells, 0, std::max(geometry.cols(), geometry.rows()));
  const auto n = static_cast<std::size_t>(geometry.cellCount());
  list_.assign(n, -1);
  position_.assign(n, -1);
  abandoned_.assign(n, 0);
  count_ = 0;
  ++version_;
}

void CandidateSet::clear() noexcept {
  for (std::size_t i = 0; i < count_; ++i) position_[static_cast<std::size_t>(list_[i])] = -1;
  count_ = 0;
  std::fill(abandoned_.begin(), abandoned_.end(), std::uint8_t{0});
  ++version_;
}

void CandidateSet::add(int index) noexcept {
  const auto i = static_cast<std::size_t>(index);
  if (position_[i] >= 0 || abandoned_[i] != 0) return;
  list_[count_] = index;
  position_[i] = static_cast<int>(count_);
  ++count_;
  ++version_;
}

void CandidateSet::removeIndex(int index) noexcept {
  const auto i = static_cast<std::size_t>(index);
  const int pos = position_[i];
  if (pos < 0) return;
  // Swap with the last entry: O(1), the list order is not meaningful.
  const int last = list_[count_ - 1];
  list_[static_cast<std::size_t>(pos)] = last;
  position_[static_cast<std::size_t>(last)] = pos;
  position_[i] = -1;
  --count_;
  ++version_;
}

void CandidateSet::onVisited(const Cell& c) noexcept {
  if (geometry_.contains(c)) removeIndex(geometry_.index(c));
}

void CandidateSet::onFeature(const FeatureMaps& maps, const Cell& c) noexcept {
  if (!geometry_.contains(c)) return;
  removeIndex(geometry_.index(c));  // a feature cell is visited
  const int row_lo = std::max(0, c.row - radius_);
  const int row_hi = std::min(geometry_.rows() - 1, c.row + radius_);
  const int col_lo = std::max(0, c.col - radius_);
  const int col_hi = std::min(geometry_.cols() - 1, c.col + radius_);
  for (int row = row_lo; row <= row_hi; ++row) {
    for (int col = col_lo; col <= col_hi; ++col) {
      const Cell n{col, row};
      if (!maps.visited(n)) add(geometry_.index(n));
    }
  }
}

void CandidateSet::remove(const Cell& c) noexcept {
  if (!geometry_.contains(c)) return;
  const int index = geometry_.index(c);
  if (position_[static_cast<std::size_t>(index)] < 0) return;
  abandoned_[static_cast<std::size_t>(index)] = 1;
  removeIndex(index);
}

void CandidateSet::rebuild(const FeatureMaps& maps) noexcept {
  for (std::size_t i = 0; i < count_; ++i) position_[static_cast<std::size_t>(list_[i])] = -1;
  count_ = 0;
  ++version_;
  const int cols = geometry_.cols();
  const int rows = geometry_.rows();
  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < cols; ++col) {
      const Cell f{col, row};
      if (maps.feature(f)) onFeature(maps, f);
    }
  }
}

bool CandidateSet::contains(const Cell& c) const noexcept {
  return geometry_.contains(c) && position_[static_cast<std::size_t>(geometry_.index(c))] >= 0;
}

void CandidateSet::checkpoint(CheckpointArchive& a) noexcept {
  a.field(list_);
  a.field(position_);
  a.field(abandoned_);
  a.bounded(count_, std::size_t{0}, list_.size());
  a.field(version_);
}

}  // namespace trench_finder::core
