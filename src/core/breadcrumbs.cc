// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/breadcrumbs.h"

#include <algorithm>
#include <cmath>

#include "checkpoint_fields.h"

namespace trench_finder::core {

Breadcrumbs::Breadcrumbs(int capacity, double spacing_m)
    : ring_(static_cast<std::size_t>(std::max(capacity, 1))),
      spacing_m_(std::isfinite(spacing_m) && spacing_m > 0.0 ? spacing_m : 0.0) {}

bool Breadcrumbs::record(const Point2& position_m, double bottom_depth_m) noexcept {
  if (!std::isfinite(position_m.x()) || !std::isfinite(position_m.y()) ||
      !std::isfinite(bottom_depth_m)) {
    return false;
  }
  if (count_ > 0 && (position_m - at(newestSeq()).position_m).norm() < spacing_m_) return false;
  ring_[static_cast<std::size_t>(next_seq_ % ring_.size())] =
      Breadcrumb{position_m, bottom_depth_m};
  ++next_seq_;
  count_ = std::min(count_ + 1, capacity());
  return true;
}

void Breadcrumbs::clear() noexcept { count_ = 0; }

bool Breadcrumbs::findDeep(std::uint64_t from_seq, double min_bottom_depth_m,
                           std::uint64_t* seq) const noexcept {
  if (count_ == 0) return false;
  std::uint64_t s = std::min(from_seq, newestSeq());
  const std::uint64_t oldest = oldestSeq();
  if (s < oldest) return false;
  for (;; --s) {
    if (at(s).bottom_depth_m >= min_bottom_depth_m) {
      *seq = s;
      return true;
    }
    if (s == oldest) return false;
  }
}

std::uint64_t Breadcrumbs::deepest(std::uint64_t from_seq) const noexcept {
  const std::uint64_t oldest = oldestSeq();
  std::uint64_t s = std::max(std::min(from_seq, newestSeq()), oldest);
  std::uint64_t best = s;
  for (; s > oldest; --s) {
    if (at(s - 1).bottom_depth_m > at(best).bottom_depth_m) best = s - 1;
  }
  return best;
}

void Breadcrumbs::checkpoint(CheckpointArchive& a) noexcept {
  a.field(ring_);
  a.bounded(count_, 0, static_cast<int>(ring_.size()));
  a.field(next_seq_);
}

}  // namespace trench_finder::core
