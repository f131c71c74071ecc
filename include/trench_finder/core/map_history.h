// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The map's history under drift estimation (issue 14): what the visitation and feature maps
// were built from, kept in the dead-reckoned frame with each record's time since its
// navigation epoch, so that a new drift estimate can move every cell mapped before it
// (MapRecorder::rebuild). Without it a correction only places new samples right; the cells
// mapped under the old estimate stay where it put them, smearing the feature map and sending
// the planner to candidates around features that are not there.
//
// Records: every detection; and the valid sensed points, one record per visit_spacing_m of
// dead-reckoned track (a record counts the sensed points it stands for, so a rebuilt map's
// visit counts are the original ones, placed at the record's point). The store is fixed at
// init(); when it is full the visit records are thinned (each pair of consecutive visit
// records becomes one, and the spacing doubles: a cell crossed only at a corner may then be
// forgotten by a rebuild and become a candidate again). Detections are never thinned; when
// the store holds nothing but detections a new record is dropped and counted, and the
// history is no longer complete(): a rebuild would then lose mapped cells, so none is made.
//
// init() allocates; everything else is real-time safe (no allocation, lock or exception).
#pragma once

#include <cstdint>
#include <vector>

#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/geometry.h"

namespace trench_finder::core {

/// Largest store drift.map_history_records may ask for (32 B a record: 128 MiB).
constexpr int kMaxMapHistoryRecords = 1 << 22;

struct MapHistoryRecord {
  double tau_s = 0.0;        ///< time since its navigation epoch started [s]
  Point2 dr_m{0.0, 0.0};     ///< the dead-reckoned (uncorrected) position [m]
  std::uint16_t visits = 0;  ///< sensed points it stands for (saturates at 65535)
  bool detection = false;    ///< a feature detection (visits == 1)
  void checkpoint(CheckpointArchive& a) noexcept;
};

class MapHistory {
 public:
  /// Setup: a store of `capacity` records (0: records nothing, never complete()), visit
  /// records every `visit_spacing_m` of track (non-positive: one per sensed point).
  void init(int capacity, double visit_spacing_m);
  /// Forgets every record (the capacity and the initial spacing stay).
  void clear() noexcept;

  /// A valid sensed point at dead-reckoned `dr_m`, `tau_s` into its epoch. It joins the
  /// newest visit record when that is within the spacing and of the same epoch (tau does not
  /// go back). Non-finite input is ignored.
  void addVisit(double tau_s, const Point2& dr_m) noexcept;
  /// A detection at dead-reckoned `dr_m`. Non-finite input is ignored.
  void addDetection(double tau_s, const Point2& dr_m) noexcept;

  [[nodiscard]] int size() const noexcept { return count_; }
  [[nodiscard]] int capacity() const noexcept { return static_cast<int>(records_.size()); }
  /// Record i, 0 <= i < size(), oldest first.
  [[nodiscard]] const MapHistoryRecord& at(int i) const noexcept {
    return records_[static_cast<std::size_t>(i)];
  }
  /// Every sensed point and detection since clear() is in the store (thinned or not).
  [[nodiscard]] bool complete() const noexcept { return capacity() > 0 && dropped_ == 0; }
  /// Records that found the store full of detections.
  [[nodiscard]] std::uint64_t dropped() const noexcept { return dropped_; }
  /// Times the visit records were thinned.
  [[nodiscard]] int thinnings() const noexcept { return thinnings_; }
  [[nodiscard]] double visitSpacing_m() const noexcept { return spacing_m_; }
  /// The largest tau_s of any record (0 when empty): a drift rate that changes by v moves
  /// no record by more than |v| times this.
  [[nodiscard]] double maxTau_s() const noexcept { return max_tau_s_; }

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  bool push(const MapHistoryRecord& r) noexcept;
  void thin() noexcept;

  std::vector<MapHistoryRecord> records_;
  int count_ = 0;
  double initial_spacing_m_ = 0.0;
  double spacing_m_ = 0.0;
  int last_visit_ = -1;  ///< the newest visit record, -1: none to join
  double max_tau_s_ = 0.0;
  std::uint64_t dropped_ = 0;
  int thinnings_ = 0;
};

}  // namespace trench_finder::core
