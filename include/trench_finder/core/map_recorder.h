// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The map keeping of every adaptive behavior (trench_finder's step 1 of a
// tick and the baselines'), one code so that their visitation and feature
// maps are comparable: every valid sensed point of the blackboard marks its
// cell visited; every detection marks its cell visited and a feature. Only
// cells of the zone's grid are mapped (GridGeometry::cellAt). The baselines
// record the maps but do not plan with them; trench_finder plans with them
// and hears of each change through a MapListener (its candidate list, its
// tracker), in this order for each detection in the grid: onVisited (if the
// cell was not visited), onFeature (if it was not a feature), onDetection.
//
// init() or the constructor allocates (setup); update() is real-time safe.
#pragma once

#include "trench_finder/core/blackboard.h"
#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/grid_geometry.h"
#include "trench_finder/core/grid_map.h"
#include "trench_finder/core/map_history.h"

namespace trench_finder::core {

/// What one blackboard changed.
struct MapUpdate {
  int detections = 0;                 ///< detections on the board this tick (mapped or not)
  int new_features = 0;               ///< cells that became feature cells
  Point2 last_detection_m{0.0, 0.0};  ///< the latest detection's point, when detections > 0
  bool last_detection_in_zone = false;
};

/// What a planner hears of one update() (every call in the tick, before update() returns).
class MapListener {
 public:
  virtual ~MapListener() = default;
  /// `cell` became visited.
  virtual void onVisited(const Cell& cell) noexcept = 0;
  /// `cell` became a feature cell, by detection `d`.
  virtual void onFeature(const Cell& cell, const Detection& d) noexcept = 0;
  /// Detection `d` of `board`, in the grid (after its onVisited and onFeature, if any).
  virtual void onDetection(const Detection& d, const Blackboard& board) noexcept = 0;

 protected:
  MapListener() = default;
  MapListener(const MapListener&) = default;
  MapListener& operator=(const MapListener&) = default;
  MapListener(MapListener&&) = default;
  MapListener& operator=(MapListener&&) = default;
};

class MapRecorder {
 public:
  MapRecorder() = default;
  /// Setup, as init().
  MapRecorder(const Box2& zone, double cell_size_m) { init(zone, cell_size_m); }
  /// Setup: a grid of `cell_size_m` cells over `zone`, both maps empty.
  void init(const Box2& zone, double cell_size_m);
  /// Records the sensed points and detections of `board`, telling `listener` (if any) of
  /// each change.
  MapUpdate update(const Blackboard& board, MapListener* listener = nullptr) noexcept;

  /// Drift estimation (issue 14): both maps built again from `history`, each record placed
  /// at its dead-reckoned point plus `drift_rate_mps` times its tau (DriftEstimator's
  /// offsetAt_m). No listener hears of it: a planner rebuilds what it derives from the maps.
  /// O(records + visits); no allocation.
  void rebuild(const MapHistory& history, const Point2& drift_rate_mps) noexcept;

  [[nodiscard]] const FeatureMaps& maps() const noexcept { return maps_; }
  [[nodiscard]] const GridGeometry& geometry() const noexcept { return geometry_; }

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  GridGeometry geometry_;
  FeatureMaps maps_;
};

}  // namespace trench_finder::core
