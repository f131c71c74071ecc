// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/map_recorder.h"

#include <algorithm>

namespace trench_finder::core {

void MapRecorder::init(const Box2& zone, double cell_size_m) {
  geometry_ = GridGeometry(zone, cell_size_m);
  maps_.init(geometry_);
}

MapUpdate MapRecorder::update(const Blackboard& board, MapListener* listener) noexcept {
  MapUpdate u;
  const int sensed = std::clamp(board.sensed_count, 0, kMaxSensedPerTick);
  for (int i = 0; i < sensed; ++i) {
    Cell c;
    if (geometry_.cellAt(board.sensed[static_cast<std::size_t>(i)].position_m, &c) &&
        maps_.markVisited(c) && listener != nullptr) {
      listener->onVisited(c);
    }
  }
  const int detections = std::clamp(board.detection_count, 0, kMaxDetectionsPerTick);
  for (int i = 0; i < detections; ++i) {
    const Detection& d = board.detections[static_cast<std::size_t>(i)];
    ++u.detections;
    u.last_detection_m = d.position_m;
    u.last_detection_in_zone = geometry_.zone().contains(d.position_m);
    Cell c;
    if (!geometry_.cellAt(d.position_m, &c)) continue;
    if (maps_.markVisited(c) && listener != nullptr) listener->onVisited(c);
    if (maps_.markFeature(c)) {
      ++u.new_features;
      if (listener != nullptr) listener->onFeature(c, d);
    }
    if (listener != nullptr) listener->onDetection(d, board);
  }
  return u;
}

void MapRecorder::rebuild(const MapHistory& history, const Point2& drift_rate_mps) noexcept {
  maps_.clear();
  for (int i = 0; i < history.size(); ++i) {
    const MapHistoryRecord& r = history.at(i);
    Cell c;
    if (!geometry_.cellAt(r.dr_m + drift_rate_mps * r.tau_s, &c)) continue;
    for (int v = 0; v < r.visits; ++v) (void)maps_.markVisited(c);
    if (r.detection) (void)maps_.markFeature(c);
  }
}

void MapRecorder::checkpoint(CheckpointArchive& a) noexcept { maps_.checkpoint(a); }

}  // namespace trench_finder::core
