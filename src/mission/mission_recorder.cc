// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/mission_recorder.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "trench_finder/core/trench_finder_state.h"
#include "trench_finder/mission/mission_checkpoint.h"
#include "trench_finder/mission/output_writers.h"
#include "trench_finder/mission/target_contour.h"

namespace trench_finder::mission {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kOffsetHistory = 4096;  ///< steps of navigation error kept
// Streaming (streamTo()): the track rows kept for the figures (every 2^k-th row, k growing as
// the mission lengthens) and the recent events and detections kept in memory.
constexpr std::size_t kFigureTrackRows = std::size_t{1} << 16;
constexpr std::size_t kRecentEntries = 256;

// Keeps the newest kRecentEntries of `v` once it holds twice as many (amortised O(1)).
template <typename T>
void trimHead(std::vector<T>* v) {
  if (v->size() < 2 * kRecentEntries) return;
  v->erase(v->begin(), v->end() - static_cast<std::ptrdiff_t>(kRecentEntries));
}

void checkpointTrackSample(core::CheckpointArchive& a, TrackSample& s) {
  a.field(s.t_s);
  a.field(s.truth);
  a.field(s.estimate);
  a.field(s.speed_mps);
  a.field(s.true_altitude_m);
  a.field(s.measured_altitude_m);
  a.field(s.measured_depth_m);
  a.field(s.corrected_m);
  checkpointString(a, s.state);
  a.field(s.has_waypoint);
  a.field(s.waypoint_m);
  checkpointString(a, s.winner);
}

void checkpointTrackPoint(core::CheckpointArchive& a, TrackPoint& p) {
  a.field(p.t_s);
  a.field(p.truth_m);
  a.field(p.estimate_m);
  a.field(p.corrected_m);
}

void checkpointEvent(core::CheckpointArchive& a, MissionEvent& e) {
  a.field(e.t_s);
  checkpointString(a, e.kind);
  checkpointString(a, e.detail);
  a.field(e.true_position_m);
  a.field(e.estimated_position_m);
}

void checkpointDetection(core::CheckpointArchive& a, DetectionRecord& d) {
  a.field(d.t_s);
  a.field(d.estimated_m);
  a.field(d.true_m);
  a.field(d.depth_m);
}

void checkpointCoverage(core::CheckpointArchive& a, CoverageAt& c) {
  a.field(c.t_h);
  a.field(c.contour_coverage);
}

}  // namespace

void fillBehaviorTick(const core::BehaviorStack& stack, const core::ArbiterResult& result,
                      BehaviorTick* out) {
  const core::AdaptiveBehavior& adaptive = stack.adaptive();
  const core::Blackboard& board = stack.blackboard();
  const core::AdaptiveStatus status = adaptive.adaptiveStatus();
  out->state = status.state;
  out->has_waypoint = status.has_target;
  out->waypoint_m = status.target_m;
  out->winner = result.winner_name;
  out->adaptive = adaptive.name();
  out->transitions.clear();
  if (adaptive.adaptiveTransitioned()) {
    const core::AdaptiveTransition tr = adaptive.adaptiveTransition();
    out->transitions.push_back(std::string(tr.from) + " -> " + tr.to + ": " + tr.reason);
  }
  out->filter_ready = board.filter_ready;
  out->bottom_depth_m = board.bottom_depth_m;
  out->mission_complete = stack.missionTimer().expired();
  out->zone_exhausted = stack.kind() == core::BehaviorKind::kTrenchFinder &&
                        stack.trenchFinder().status().zone_exhausted;
  out->detections = board.detections.data();
  out->detection_count = board.detection_count;
  out->sensed = board.sensed.data();
  out->sensed_count = board.sensed_count;
  out->position_correction_m = stack.positionCorrection_m();
  out->drift = stack.driftEnabled() ? &stack.drift().estimate() : nullptr;
  out->map_rebuilds = stack.mapRebuilds();
}

MissionRecorder::MissionRecorder(const MissionSpec& config, const sim::Bathymetry& world,
                                 const core::GridGeometry& geometry)
    : config_(config),
      world_(world),
      metrics_(geometry, {}),
      zone_metrics_(geometry, {}),
      last_altitude_(kNaN) {
  const double level = config_.output.target_level_m;
  all_lines_ = sim::contourLines(world_, level);
  result_.target_contour = selectTarget(all_lines_, config_.output.target_near_m);
  metrics_ = MetricsAccumulator(geometry, targetCells(result_.target_contour, geometry));
  zone_metrics_ = MetricsAccumulator(geometry, targetCells(all_lines_, geometry));
  result_.true_contour_cells = metrics_.contourCells();
  result_.record.depths = DepthGrid(geometry);
}

double MissionRecorder::firstDetectionTime_s() const { return first_detection_s_; }

bool MissionRecorder::streamTo(const std::string& dir, std::string* error) {
  return stream_.open(dir, error);
}

bool MissionRecorder::resumeStream(const std::string& dir, std::uint64_t track_bytes,
                                   std::uint64_t events_bytes, std::string* error) {
  return stream_.reopen(dir, track_bytes, events_bytes, error);
}

bool MissionRecorder::syncStream(std::uint64_t* track_bytes, std::uint64_t* events_bytes,
                                 std::string* error) {
  return stream_.sync(track_bytes, events_bytes, error);
}

void MissionRecorder::checkpoint(core::CheckpointArchive& a) {
  MissionRecord& rec = result_.record;
  checkpointSequence(a, rec.track, checkpointTrackSample);
  checkpointSequence(a, rec.path, checkpointTrackPoint);
  checkpointSequence(a, rec.events, checkpointEvent);
  checkpointSequence(a, rec.detections, checkpointDetection);
  a.field(rec.depths);
  checkpointSequence(a, rec.coverage_over_time, checkpointCoverage);
  checkpointSequence(a, result_.zone_coverage_over_time, checkpointCoverage);
  a.field(result_.zone_exhausted_s);
  a.field(result_.interrupted);
  a.field(metrics_);
  a.field(zone_metrics_);
  a.field(next_record_s_);
  auto next_coverage = static_cast<std::uint64_t>(next_coverage_);
  a.field(next_coverage);
  if (a.loading()) next_coverage_ = static_cast<std::size_t>(next_coverage);
  checkpointString(a, last_winner_);
  a.field(last_altitude_);
  a.field(grounded_);
  a.field(timer_expired_);
  a.field(zone_exhausted_);
  a.field(first_detection_s_);
  checkpointSequence(a, offsets_, [](core::CheckpointArchive& ar, auto& o) {
    ar.field(o.first);
    ar.field(o.second);
  });
  a.field(path_rows_);
  a.field(path_stride_);
  a.field(last_point_.t_s);
  a.field(last_point_.truth_m);
  a.field(last_point_.estimate_m);
  a.field(last_point_.corrected_m);
  a.field(has_last_point_);
  a.field(drift_seen_);
  drift_last_.checkpoint(a);
  a.field(map_rebuilds_);
}

void MissionRecorder::addEvent(MissionEvent event) {
  std::vector<MissionEvent>& events = result_.record.events;
  if (stream_.isOpen()) {
    stream_.event(event);
    trimHead(&events);
  }
  events.push_back(std::move(event));
}

void MissionRecorder::addTrack(TrackSample sample) {
  MissionRecord& rec = result_.record;
  TrackPoint point{sample.t_s, sample.truth.position_m, sample.estimate.position_m,
                   sample.corrected_m};
  if (stream_.isOpen()) {
    stream_.track(sample);
  } else {
    rec.track.push_back(std::move(sample));
  }
  // The figures' sample: rows 0, s, 2s, ... (s doubling whenever it fills up), and the last.
  const bool kept = path_rows_ % path_stride_ == 0;
  ++path_rows_;
  last_point_ = point;
  has_last_point_ = !kept;
  if (!kept) return;
  std::vector<TrackPoint>& path = rec.path;
  path.push_back(point);
  if (path.size() < kFigureTrackRows) return;
  has_last_point_ = true;  // an odd index: the halving drops it, but it is the latest row
  std::size_t n = 0;
  for (std::size_t k = 0; k < path.size(); k += 2) path[n++] = path[k];
  path.resize(n);
  path_stride_ *= 2;
}

bool MissionRecorder::record(const PlantStep& step, const BehaviorTick& tick, bool last_step) {
  MissionRecord& rec = result_.record;
  const double t_s = step.t_s;
  const core::Point2& truth_xy = step.truth.pose.position_m;
  const core::Point2& est_xy = step.nav.pose.position_m;
  // Where the behavior believes the vehicle is: the navigation's position corrected for the
  // estimated drift (zero correction without drift estimation).
  const core::Point2 believed_xy = est_xy + tick.position_correction_m;

  // Detections: the mapped point, and where the vehicle truly was (the believed point moved
  // by the error of its moment).
  const core::Point2 nav_offset = truth_xy - believed_xy;
  offsets_.emplace_back(step.now.nanoseconds(), nav_offset);
  if (offsets_.size() > kOffsetHistory) offsets_.pop_front();
  for (int i = 0; i < tick.detection_count; ++i) {
    const core::Detection& d = tick.detections[i];
    core::Point2 offset = nav_offset;
    const std::int64_t stamp = d.stamp.nanoseconds();
    for (auto it = offsets_.rbegin(); it != offsets_.rend(); ++it) {
      if (it->first <= stamp) {
        offset = it->second;
        break;
      }
    }
    const core::Point2 true_point = d.position_m + offset;
    rec.detections.push_back({t_s, d.position_m, true_point, d.signal});
    if (stream_.isOpen()) trimHead(&rec.detections);
    addEvent({t_s, "detection", "filtered signal " + fixedOrEmpty(d.signal, 3), true_point,
              d.position_m});
    metrics_.onDetection(t_s, true_point);
    zone_metrics_.onDetection(t_s, true_point);
    if (first_detection_s_ < 0.0) first_detection_s_ = t_s;
  }
  for (int i = 0; i < tick.sensed_count; ++i) {
    const core::SensedPoint& s = tick.sensed[i];
    rec.depths.add(s.position_m, s.bottom_depth_m);
  }
  if (step.has_altimeter) {
    last_altitude_ = step.altimeter.valid ? step.altimeter.altitude_m : kNaN;
  }
  metrics_.onTick(t_s, truth_xy, est_xy, believed_xy, step.dt_s);
  metrics_.onTrueDepth(truth_xy, step.bottom_depth_m, config_.output.target_level_m);

  // Events.
  if (tick.drift != nullptr) {
    const core::DriftEstimate& d = *tick.drift;
    const bool changed = !drift_seen_ || d.locked != drift_last_.locked ||
                         d.switches != drift_last_.switches ||
                         d.observable_directions != drift_last_.observable_directions;
    if (changed && (drift_seen_ || d.locked)) {
      char detail[200];
      std::snprintf(detail, sizeof detail,
                    "%s: current (%.4f E, %.4f N) m/s, sigma %.4f m/s, %d observable "
                    "direction(s), %d crossovers, rms %.3f m",
                    !d.locked && d.observable_directions > 0 ? "lock lost, correction held"
                    : !d.locked                              ? "lock lost, correction dropped"
                    : d.switches != drift_last_.switches     ? "moved to a better minimum"
                    : !drift_last_.locked                    ? "locked"
                                                             : "observability changed",
                    d.current_mps.x(), d.current_mps.y(), d.sigmaMax_mps(), d.observable_directions,
                    d.crossovers, d.rms_residual_m);
      addEvent({t_s, "drift", detail, truth_xy, believed_xy});
    }
    drift_seen_ = true;
    drift_last_ = d;
    map_rebuilds_ = tick.map_rebuilds;
  }
  for (const std::string& transition : tick.transitions) {
    addEvent({t_s, "state", transition, truth_xy, est_xy});
  }
  if (tick.zone_exhausted && !zone_exhausted_) {
    zone_exhausted_ = true;
    result_.zone_exhausted_s = t_s;
    const bool ends = config_.behavior.safety.on_zone_exhausted == core::ZoneExhaustedAction::kEnd;
    addEvent({t_s, "exhausted",
              ends ? "every unmapped region searched: the mission ends"
                   : "every unmapped region searched: the behavior holds at the zone "
                     "centre",
              truth_xy, est_xy});
  }
  if (tick.winner != last_winner_) {
    if (tick.winner != tick.adaptive && !tick.winner.empty()) {
      addEvent({t_s, "safety", tick.winner + " took control", truth_xy, est_xy});
    } else if (!last_winner_.empty() && last_winner_ != tick.adaptive) {
      addEvent({t_s, "safety", last_winner_ + " released", truth_xy, est_xy});
    }
    last_winner_ = tick.winner;
  }

  const bool grounded = step.grounded;
  if (t_s + 1e-9 >= next_record_s_ || grounded || last_step) {
    TrackSample s;
    s.t_s = t_s;
    s.truth = step.truth.pose;
    s.estimate = step.nav.pose;
    s.speed_mps = step.truth.speed_mps;
    s.true_altitude_m = step.true_altitude_m;
    s.measured_altitude_m = last_altitude_;
    s.measured_depth_m = tick.filter_ready ? tick.bottom_depth_m : kNaN;
    s.state = tick.state;
    s.has_waypoint = tick.has_waypoint;
    s.waypoint_m = tick.waypoint_m;
    s.winner = tick.winner;
    s.corrected_m = believed_xy;
    addTrack(std::move(s));
    next_record_s_ += config_.output.record_interval_s;
  }
  while (next_coverage_ < config_.output.coverage_times_h.size() &&
         t_s + 1e-9 >= config_.output.coverage_times_h[next_coverage_] * 3600.0) {
    rec.coverage_over_time.push_back(
        {config_.output.coverage_times_h[next_coverage_], metrics_.coverage()});
    result_.zone_coverage_over_time.push_back(
        {config_.output.coverage_times_h[next_coverage_], zone_metrics_.coverage()});
    ++next_coverage_;
  }
  if (grounded) {
    grounded_ = true;
    metrics_.onGrounded();
    addEvent({t_s, "grounded",
              std::isfinite(step.bottom_depth_m) ? "the bottom is above the vehicle"
                                                 : "the vehicle reached land (no data)",
              truth_xy, est_xy});
    return true;
  }
  if (tick.mission_complete) {
    timer_expired_ = true;
    addEvent({t_s, "end",
              zone_exhausted_ && t_s + 1e-9 < config_.duration_s
                  ? "mission ended: zone exhausted (safety.on_zone_exhausted: end)"
                  : "mission timer expired",
              truth_xy, est_xy});
    return true;
  }
  return last_step;
}

void MissionRecorder::markInterrupted(const PlantStep& step) {
  if (grounded_ || timer_expired_) return;  // the mission had ended by itself at that step
  result_.interrupted = true;
  char detail[96];
  std::snprintf(detail, sizeof detail, "stopped at t = %.1f s of %.1f s (signal)", step.t_s,
                config_.duration_s);
  addEvent({step.t_s, "interrupted", detail, step.truth.pose.position_m, step.nav.pose.position_m});
}

MissionResult MissionRecorder::finish(const core::FeatureMaps& behavior_maps, double wall_s) {
  if (stream_.isOpen()) {
    result_.streamed = true;
    (void)stream_.close(&result_.stream_error);
  }
  if (has_last_point_) result_.record.path.push_back(last_point_);
  has_last_point_ = false;
  MissionResult result = std::move(result_);
  result.metrics = metrics_.finish(behavior_maps.featureCount(), behavior_maps.visitedCount());
  metrics_.judgeBehaviorMap(behavior_maps.featureLayer(), &result.metrics);
  result.metrics.contour_length_m =
      lengthInside(result.target_contour, config_.behavior.mission.zone);
  result.zone_coverage = zone_metrics_.coverage();
  result.zone_contour_length_m = lengthInside(all_lines_, config_.behavior.mission.zone);
  result.metrics.coverage_over_time = result.record.coverage_over_time;
  result.true_feature_cells = metrics_.trueFeatureCells();
  result.true_crossed_cells = metrics_.crossedCells();
  if (drift_seen_) {
    result.metrics.drift_enabled = true;
    result.metrics.drift_current_east_mps = drift_last_.current_mps.x();
    result.metrics.drift_current_north_mps = drift_last_.current_mps.y();
    result.metrics.drift_sigma_mps = drift_last_.sigmaMax_mps();
    result.metrics.drift_observable_directions = drift_last_.observable_directions;
    result.metrics.drift_map_rebuilds = static_cast<int>(map_rebuilds_);
  }
  result.metrics.wall_time_s = wall_s;
  result.metrics.real_time_factor = wall_s > 0.0 ? result.metrics.sim_time_s / wall_s : 0.0;
  result.ok = true;
  return result;
}

}  // namespace trench_finder::mission
