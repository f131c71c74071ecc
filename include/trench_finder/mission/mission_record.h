// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Everything a headless mission records, for its outputs (CSV, figures,
// GeoJSON, metrics, report). Filled by the mission runner; read by the
// writers. Positions in the core frame (x = East, y = North, metres).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "trench_finder/core/geometry.h"
#include "trench_finder/mission/depth_grid.h"

namespace trench_finder::mission {

/// One row of track.csv, recorded every `record_interval_s` of sim time.
struct TrackSample {
  double t_s = 0.0;
  core::Pose2 truth;                 ///< true pose (ground truth)
  core::Pose2 estimate;              ///< navigation estimate (what the behavior saw)
  double speed_mps = 0.0;            ///< true speed through the water
  double true_altitude_m = 0.0;      ///< true bottom depth - vehicle depth (NaN over land)
  double measured_altitude_m = 0.0;  ///< last altimeter reading (NaN: none / dropout)
  double measured_depth_m = 0.0;     ///< filtered bottom depth on the blackboard (NaN: not ready)
  std::string state;                 ///< trench_finder state name
  bool has_waypoint = false;
  core::Point2 waypoint_m{0.0, 0.0};
  std::string winner;  ///< winning behavior ("" if none)
  /// The position the behavior used: the estimate plus the drift correction in force
  /// (drift.enabled; the estimate's position without drift estimation).
  core::Point2 corrected_m{0.0, 0.0};
};

/// Where the vehicle was and believed it was at one track row: the track figure's data.
struct TrackPoint {
  double t_s = 0.0;
  core::Point2 truth_m{0.0, 0.0};
  core::Point2 estimate_m{0.0, 0.0};
  core::Point2 corrected_m{0.0, 0.0};  ///< TrackSample::corrected_m
};

/// One row of events.csv.
struct MissionEvent {
  double t_s = 0.0;
  std::string kind;    ///< "state", "detection", "new_feature", "safety", "grounded", "end"
  std::string detail;  ///< e.g. "search -> follow: new feature element detected"
  core::Point2 true_position_m{0.0, 0.0};
  core::Point2 estimated_position_m{0.0, 0.0};
};

/// A feature detection with where the vehicle believed and truly was.
struct DetectionRecord {
  double t_s = 0.0;
  core::Point2 estimated_m{0.0, 0.0};  ///< the detection point as the behavior mapped it
  core::Point2 true_m{0.0, 0.0};       ///< the true position of the vehicle at that moment
  double depth_m = 0.0;                ///< filtered measured depth
};

/// One valid altimeter measurement, for the contour estimated from the data (Fig. 27).
struct DepthSample {
  core::Point2 estimated_m{0.0, 0.0};
  double depth_m = 0.0;  ///< measured bottom depth (altitude + vehicle depth)
};

struct CoverageAt {
  double t_h = 0.0;
  double contour_coverage = 0.0;
};

struct MissionRecord {
  /// Every track row; empty when they were streamed to track.csv (MissionRecorder::streamTo()).
  std::vector<TrackSample> track;
  /// The track rows' positions for the figures, bounded: rows 0, s, 2s, ... and the last, s
  /// doubling whenever 65536 are held (every row of an 18 h mission at one row a second).
  std::vector<TrackPoint> path;
  std::vector<MissionEvent> events;
  std::vector<DetectionRecord> detections;
  DepthGrid depths;  ///< the measured depths, binned (the estimated contour's data)
  std::vector<CoverageAt> coverage_over_time;
};

}  // namespace trench_finder::mission
