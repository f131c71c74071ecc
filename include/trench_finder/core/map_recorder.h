// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The map keeping of the baselines, done exactly as trench_finder does it
// (trench_finder_behavior.cc, step 1 of a tick), so that the visitation and
// feature maps of every adaptive behavior are comparable: every valid sensed
// point of the blackboard marks its cell visited; every detection marks its
// cell visited and a feature. Only cells of the zone's grid are mapped
// (GridGeometry::cellAt). The baselines record the maps but do not plan
// with them.
//
// init() allocates (setup); update() is real-time safe.
#pragma once

#include "trench_finder/core/blackboard.h"
#include "trench_finder/core/grid_geometry.h"
#include "trench_finder/core/grid_map.h"

namespace trench_finder::core {

/// What one blackboard changed.
struct MapUpdate {
  int detections = 0;                 ///< detections on the board this tick (mapped or not)
  int new_features = 0;               ///< cells that became feature cells
  Point2 last_detection_m{0.0, 0.0};  ///< the latest detection's point, when detections > 0
  bool last_detection_in_zone = false;
};

class MapRecorder {
 public:
  /// Setup: a grid of `cell_size_m` cells over `zone`, both maps empty.
  void init(const Box2& zone, double cell_size_m);
  /// Records the sensed points and detections of `board`.
  MapUpdate update(const Blackboard& board) noexcept;

  [[nodiscard]] const FeatureMaps& maps() const noexcept { return maps_; }
  [[nodiscard]] const GridGeometry& geometry() const noexcept { return geometry_; }

 private:
  GridGeometry geometry_;
  FeatureMaps maps_;
};

}  // namespace trench_finder::core
