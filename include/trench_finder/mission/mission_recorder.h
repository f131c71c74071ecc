// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Records a mission step by step, for the outputs and the metrics
// (docs/METRICS.md): the track, the events, the detections placed where the
// vehicle truly was, the depth samples, coverage over time. It needs the
// plant's step (truth and what the behavior saw) and a BehaviorTick (what the
// behavior reported for that step), so the same recorder serves the headless
// runner (the stack in-process) and the ROS simulator node (the behavior's
// messages).
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "trench_finder/core/arbiter.h"
#include "trench_finder/core/behavior_stack.h"
#include "trench_finder/core/blackboard.h"
#include "trench_finder/core/grid_geometry.h"
#include "trench_finder/mission/metrics.h"
#include "trench_finder/mission/mission_config.h"
#include "trench_finder/mission/mission_plant.h"
#include "trench_finder/mission/mission_record.h"
#include "trench_finder/mission/record_stream.h"
#include "trench_finder/sim/bathymetry.h"
#include "trench_finder/sim/contour.h"
#include "trench_finder/sim/fault_injector.h"

namespace trench_finder::mission {

/// What the behavior reported for one control step.
struct BehaviorTick {
  std::string state;  ///< trench_finder state name
  bool has_waypoint = false;
  core::Point2 waypoint_m{0.0, 0.0};
  std::string winner;    ///< winning behavior ("" if none)
  std::string adaptive;  ///< the behavior in the adaptive slot (a safety event is any other)
  /// State changes since the previous record, each "from -> to: reason" (at most one per
  /// control tick; several when a free-running ROS simulator records a slower step).
  std::vector<std::string> transitions;
  bool filter_ready = false;
  double bottom_depth_m = 0.0;    ///< filtered bottom depth (valid when filter_ready)
  bool mission_complete = false;  ///< the mission timer has expired
  /// trench_finder has searched every unmapped region and holds at the zone centre (its
  /// search phase "exhausted"; BehaviorState.search_phase over ROS).
  bool zone_exhausted = false;
  const core::Detection* detections = nullptr;  ///< new detections this step
  int detection_count = 0;
  const core::SensedPoint* sensed = nullptr;  ///< valid filtered samples this step
  int sensed_count = 0;
  /// The drift correction in force (BehaviorStack::positionCorrection_m(); drift.enabled):
  /// the behavior's positions (detections, sensed points) = the navigation's + this.
  core::Point2 position_correction_m{0.0, 0.0};
  /// The drift estimate (drift.enabled; nullptr without): events when it locks, switches or
  /// changes its observable directions, and its last value in metrics.json.
  const core::DriftEstimate* drift = nullptr;
  /// Times the behavior's maps were rebuilt under a new estimate (BehaviorStack::mapRebuilds).
  std::uint64_t map_rebuilds = 0;
};

/// `*out` from an in-process stack after tick() returned `result` (reuses out's strings).
void fillBehaviorTick(const core::BehaviorStack& stack, const core::ArbiterResult& result,
                      BehaviorTick* out);

struct MissionResult {
  MissionRecord record;
  Metrics metrics;
  std::vector<std::uint8_t> true_contour_cells;  ///< over the behavior's map grid
  std::vector<std::uint8_t> true_feature_cells;  ///< detections placed at the true positions
  std::vector<std::uint8_t> true_crossed_cells;  ///< contour cells the true track crossed
  std::vector<sim::Polyline> target_contour;     ///< the true contour judged (output.target_near)
  double zone_coverage = 0.0;                    ///< coverage of every contour in the zone
  double zone_exhausted_s = -1.0;                ///< when the zone was exhausted (-1: never)
  double zone_contour_length_m = 0.0;
  std::vector<CoverageAt> zone_coverage_over_time;
  bool ok = false;
  /// track.csv and events.csv were streamed (MissionRecorder::streamTo()): they are written;
  /// record.track is then empty, record.events / record.detections hold the recent ones
  /// only (record.path has the figures' positions either way). stream_error: why a streamed file is
  /// incomplete.
  bool streamed = false;
  std::string stream_error;
  sim::FaultCounters faults;  ///< the faults injected (the mission's faults: section)
  bool interrupted =
      false;  ///< stopped before its end (markInterrupted): outputs hold the part run
  std::string error;
  /// Resumed from a checkpoint (MissionRunner::restore): its file and mission time (-1: not
  /// resumed); metrics.json's "resumed_from".
  std::string resumed_from;
  double resumed_from_s = -1.0;
};

class MissionRecorder {
 public:
  /// `geometry`: the behavior's map grid (the metrics judge on it).
  MissionRecorder(const MissionSpec& config, const sim::Bathymetry& world,
                  const core::GridGeometry& geometry);

  /// Records one step. Returns true when the mission ends with it: grounded, the
  /// behavior's mission timer expired, or `last_step`.
  bool record(const PlantStep& step, const BehaviorTick& tick, bool last_step);
  /// The mission was stopped after `step` (SIGINT / SIGTERM in the runner): an "interrupted"
  /// event, and MissionResult::interrupted. Call after record(step, ..., true).
  void markInterrupted(const PlantStep& step);

  /// Streams track.csv and events.csv into `dir` as the mission runs (record_stream.h), so
  /// that memory stays bounded whatever the mission's length: the record then holds no track
  /// rows (record.path, bounded, is kept either way) and only the latest 256 to 512 events
  /// and detections. Call before the first record(). False with `*error` when the files cannot
  /// be created.
  bool streamTo(const std::string& dir, std::string* error);
  /// Resumes a killed run's streamed files in `dir` instead (RecordStream::reopen): each cut
  /// back to its size at the checkpoint the recorder was restored from.
  bool resumeStream(const std::string& dir, std::uint64_t track_bytes, std::uint64_t events_bytes,
                    std::string* error);
  /// Flushes the streamed files to disk and gives their sizes (RecordStream::sync).
  bool syncStream(std::uint64_t* track_bytes, std::uint64_t* events_bytes, std::string* error);
  /// Everything recorded so far (mission_checkpoint.h: part 4): the record's path, recent
  /// events and detections, depth grid and coverage at times, both metrics accumulators, the
  /// next track row's and coverage time's, the flags, the navigation offsets. What the
  /// constructor derives from the mission and the world (the contours, the target cells) is
  /// not saved. Sizes, saves and loads (a load resizes: not real-time); never verifies.
  void checkpoint(core::CheckpointArchive& a);

  /// Coverage of the target contour so far.
  [[nodiscard]] double coverage() const { return metrics_.coverage(); }
  [[nodiscard]] bool grounded() const { return grounded_; }
  [[nodiscard]] double firstDetectionTime_s() const;

  /// Ends the record: the metrics with the behavior's final map counts.
  MissionResult finish(const core::FeatureMaps& behavior_maps, double wall_s);

 private:
  void addEvent(MissionEvent event);
  void addTrack(TrackSample sample);

  MissionSpec config_;
  const sim::Bathymetry& world_;
  MissionResult result_;
  MetricsAccumulator metrics_;
  MetricsAccumulator zone_metrics_;
  std::vector<sim::Polyline> all_lines_;
  double next_record_s_ = 0.0;
  std::size_t next_coverage_ = 0;
  std::string last_winner_;
  double last_altitude_;
  bool grounded_ = false;
  bool timer_expired_ = false;
  bool zone_exhausted_ = false;
  double first_detection_s_ = -1.0;
  /// Recent (stamp, truth - estimate) pairs: detections stamped at an earlier step
  /// (free-running ROS) are placed with the navigation error of their own moment.
  std::deque<std::pair<std::int64_t, core::Point2>> offsets_;
  // The drift estimate as last recorded (its events are its changes).
  bool drift_seen_ = false;
  core::DriftEstimate drift_last_;
  std::uint64_t map_rebuilds_ = 0;
  RecordStream stream_;
  std::int64_t path_rows_ = 0;    ///< track rows recorded
  std::int64_t path_stride_ = 1;  ///< every path_stride_-th row is in record.path
  TrackPoint last_point_;         ///< the latest row's, added at finish() when not in the path
  bool has_last_point_ = false;
};

}  // namespace trench_finder::mission
