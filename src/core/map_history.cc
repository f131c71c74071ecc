// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/map_history.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trench_finder::core {

void MapHistoryRecord::checkpoint(CheckpointArchive& a) noexcept {
  a.field(tau_s);
  a.field(dr_m);
  a.field(visits);
  a.field(detection);
}

void MapHistory::init(int capacity, double visit_spacing_m) {
  records_.assign(static_cast<std::size_t>(std::clamp(capacity, 0, kMaxMapHistoryRecords)),
                  MapHistoryRecord{});
  initial_spacing_m_ =
      std::isfinite(visit_spacing_m) && visit_spacing_m > 0.0 ? visit_spacing_m : 0.0;
  clear();
}

void MapHistory::clear() noexcept {
  count_ = 0;
  spacing_m_ = initial_spacing_m_;
  last_visit_ = -1;
  max_tau_s_ = 0.0;
  dropped_ = 0;
  thinnings_ = 0;
}

void MapHistory::addVisit(double tau_s, const Point2& dr_m) noexcept {
  if (!std::isfinite(tau_s) || !dr_m.allFinite()) return;
  if (last_visit_ >= 0) {
    MapHistoryRecord& r = records_[static_cast<std::size_t>(last_visit_)];
    if (tau_s >= r.tau_s && (dr_m - r.dr_m).norm() < spacing_m_) {
      if (r.visits < std::numeric_limits<std::uint16_t>::max()) ++r.visits;
      return;
    }
  }
  MapHistoryRecord r;
  r.tau_s = tau_s;
  r.dr_m = dr_m;
  r.visits = 1;
  if (push(r)) last_visit_ = count_ - 1;
}

void MapHistory::addDetection(double tau_s, const Point2& dr_m) noexcept {
  if (!std::isfinite(tau_s) || !dr_m.allFinite()) return;
  MapHistoryRecord r;
  r.tau_s = tau_s;
  r.dr_m = dr_m;
  r.visits = 1;
  r.detection = true;
  (void)push(r);
}

bool MapHistory::push(const MapHistoryRecord& r) noexcept {
  if (count_ >= capacity()) thin();
  if (count_ >= capacity()) {
    ++dropped_;
    return false;
  }
  records_[static_cast<std::size_t>(count_)] = r;
  ++count_;
  max_tau_s_ = std::max(max_tau_s_, r.tau_s);
  return true;
}

void MapHistory::thin() noexcept {
  // Each pair of consecutive visit records (no detection between them) becomes the first,
  // counting both; detections stay, in order.
  int w = 0;
  int r = 0;
  while (r < count_) {
    MapHistoryRecord rec = records_[static_cast<std::size_t>(r)];
    ++r;
    if (!rec.detection && r < count_ && !records_[static_cast<std::size_t>(r)].detection) {
      const int sum = rec.visits + records_[static_cast<std::size_t>(r)].visits;
      rec.visits = static_cast<std::uint16_t>(
          std::min(sum, static_cast<int>(std::numeric_limits<std::uint16_t>::max())));
      ++r;
    }
    records_[static_cast<std::size_t>(w++)] = rec;
  }
  if (w == count_) return;  // nothing to merge: the store holds detections only
  count_ = w;
  spacing_m_ *= 2.0;
  ++thinnings_;
  // The newest visit record may have been merged into its predecessor: join none.
  last_visit_ = -1;
}

void MapHistory::checkpoint(CheckpointArchive& a) noexcept {
  a.field(records_);
  a.bounded(count_, 0, static_cast<int>(records_.size()));
  a.field(spacing_m_);
  a.bounded(last_visit_, -1, static_cast<int>(records_.size()) - 1);
  a.field(max_tau_s_);
  a.field(dropped_);
  a.field(thinnings_);
}

}  // namespace trench_finder::core
