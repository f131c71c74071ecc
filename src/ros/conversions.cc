// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/ros/conversions.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "trench_finder/core/contour_tracker.h"
#include "trench_finder/core/frames.h"
#include "trench_finder/core/trench_finder_state.h"

namespace trench_finder::ros1 {
namespace {

constexpr std::int64_t kNsPerS = 1000000000LL;

nav_msgs::OccupancyGrid emptyGrid(const core::GridGeometry& g, const std::string& frame_id,
                                  ros::Time stamp) {
  nav_msgs::OccupancyGrid grid;
  grid.header.frame_id = frame_id;
  grid.header.stamp = stamp;
  grid.info.map_load_time = stamp;
  grid.info.resolution = static_cast<float>(g.cellSize_m());
  grid.info.width = static_cast<std::uint32_t>(g.cols());
  grid.info.height = static_cast<std::uint32_t>(g.rows());
  grid.info.origin.position.x = g.zone().west_m;
  grid.info.origin.position.y = g.zone().south_m;
  grid.info.origin.orientation.w = 1.0;
  grid.data.assign(static_cast<std::size_t>(g.cellCount()), -1);
  return grid;
}

}  // namespace

core::Time toCoreTime(const ros::Time& t) {
  return core::Time::fromNanoseconds(static_cast<std::int64_t>(t.sec) * kNsPerS +
                                     static_cast<std::int64_t>(t.nsec));
}

ros::Time toRosTime(core::Time t) {
  const std::int64_t ns = std::max<std::int64_t>(0, t.nanoseconds());
  ros::Time out;
  out.sec = static_cast<std::uint32_t>(ns / kNsPerS);
  out.nsec = static_cast<std::uint32_t>(ns % kNsPerS);
  return out;
}

bool navigationFromOdometry(const nav_msgs::Odometry& msg, core::NavigationSample* out) {
  const auto& p = msg.pose.pose.position;
  const auto& q = msg.pose.pose.orientation;
  const double speed = msg.twist.twist.linear.x;
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(q.x) ||
      !std::isfinite(q.y) || !std::isfinite(q.z) || !std::isfinite(q.w) || !std::isfinite(speed)) {
    return false;
  }
  out->stamp = toCoreTime(msg.header.stamp);
  out->pose.position_m = core::Point2(p.x, p.y);
  out->pose.heading_rad = core::yawFromQuaternion(q.x, q.y, q.z, q.w);
  out->vehicle_depth_m = -p.z;
  out->speed_mps = speed;
  return true;
}

nav_msgs::Odometry odometryFromNavigation(const core::NavigationSample& nav,
                                          const std::string& frame_id,
                                          const std::string& child_frame_id) {
  nav_msgs::Odometry msg;
  msg.header.stamp = toRosTime(nav.stamp);
  msg.header.frame_id = frame_id;
  msg.child_frame_id = child_frame_id;
  msg.pose.pose.position.x = nav.pose.position_m.x();
  msg.pose.pose.position.y = nav.pose.position_m.y();
  msg.pose.pose.position.z = -nav.vehicle_depth_m;
  const core::YawQuaternion q = core::quaternionFromYaw(nav.pose.heading_rad);
  msg.pose.pose.orientation.w = q.w;
  msg.pose.pose.orientation.z = q.z;
  msg.twist.twist.linear.x = nav.speed_mps;
  return msg;
}

bool altimeterFromRange(const sensor_msgs::Range& msg, core::AltimeterSample* out) {
  const double r = static_cast<double>(msg.range);
  if (std::isnan(r)) return false;
  out->stamp = toCoreTime(msg.header.stamp);
  if (std::isinf(r)) {
    out->valid = false;
    out->altitude_m = std::numeric_limits<double>::quiet_NaN();
  } else {
    out->valid = true;
    out->altitude_m = r;
  }
  return true;
}

sensor_msgs::Range rangeFromAltimeter(const core::AltimeterSample& sample,
                                      const RangeDescription& d) {
  sensor_msgs::Range msg;
  msg.header.stamp = toRosTime(sample.stamp);
  msg.header.frame_id = d.frame_id;
  msg.radiation_type = sensor_msgs::Range::ULTRASOUND;
  msg.field_of_view = static_cast<float>(d.field_of_view_rad);
  msg.min_range = static_cast<float>(d.min_range_m);
  msg.max_range = static_cast<float>(d.max_range_m);
  msg.range = sample.valid && std::isfinite(sample.altitude_m)
                  ? static_cast<float>(sample.altitude_m)
                  : std::numeric_limits<float>::infinity();
  return msg;
}

nav_msgs::OccupancyGrid featureGrid(const core::FeatureMaps& maps, const std::string& frame_id,
                                    ros::Time stamp) {
  nav_msgs::OccupancyGrid grid = emptyGrid(maps.geometry(), frame_id, stamp);
  const auto& visits = maps.visitLayer();
  const auto& features = maps.featureLayer();
  for (std::size_t i = 0; i < grid.data.size() && i < visits.size(); ++i) {
    if (features[i] != 0) {
      grid.data[i] = 100;
    } else if (visits[i] != 0) {
      grid.data[i] = 0;
    }
  }
  return grid;
}

nav_msgs::OccupancyGrid visitedGrid(const core::FeatureMaps& maps, const std::string& frame_id,
                                    ros::Time stamp) {
  nav_msgs::OccupancyGrid grid = emptyGrid(maps.geometry(), frame_id, stamp);
  const auto& visits = maps.visitLayer();
  for (std::size_t i = 0; i < grid.data.size() && i < visits.size(); ++i) {
    const int c = std::min<int>(visits[i], 20);
    grid.data[i] = static_cast<std::int8_t>(c == 0 ? 0 : 1 + (99 * c) / 20);
  }
  return grid;
}

std::vector<std::uint16_t> visitCounts(const core::FeatureMaps& maps) { return maps.visitLayer(); }

bool mapsFromMessages(const nav_msgs::OccupancyGrid& feature_grid,
                      const std::vector<std::uint16_t>& visit_counts,
                      const core::GridGeometry& geometry, core::FeatureMaps* out,
                      std::string* error) {
  const auto n = static_cast<std::size_t>(geometry.cellCount());
  if (feature_grid.info.width != static_cast<std::uint32_t>(geometry.cols()) ||
      feature_grid.info.height != static_cast<std::uint32_t>(geometry.rows()) ||
      feature_grid.data.size() != n || visit_counts.size() != n) {
    *error = "the behavior's maps are " + std::to_string(feature_grid.info.width) + " x " +
             std::to_string(feature_grid.info.height) + " cells (" +
             std::to_string(visit_counts.size()) + " visit counts), the mission's grid " +
             std::to_string(geometry.cols()) + " x " + std::to_string(geometry.rows());
    return false;
  }
  if (std::fabs(static_cast<double>(feature_grid.info.resolution) - geometry.cellSize_m()) > 1e-3 ||
      std::fabs(feature_grid.info.origin.position.x - geometry.zone().west_m) > 1e-6 ||
      std::fabs(feature_grid.info.origin.position.y - geometry.zone().south_m) > 1e-6) {
    *error = "the behavior's map placement (cell size, origin) differs from the mission's grid";
    return false;
  }
  out->init(geometry);
  for (std::size_t i = 0; i < n; ++i) {
    const core::Cell c = geometry.cellOf(static_cast<int>(i));
    for (std::uint16_t k = 0; k < visit_counts[i]; ++k) (void)out->markVisited(c);
    if (feature_grid.data[i] == 100) (void)out->markFeature(c);
  }
  return true;
}

visualization_msgs::MarkerArray candidateMarkers(const core::RankedCandidate* ranked, int count,
                                                 double cell_size_m, const std::string& frame_id,
                                                 ros::Time stamp) {
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker clear;
  clear.header.frame_id = frame_id;
  clear.header.stamp = stamp;
  clear.ns = "candidates";
  clear.action = visualization_msgs::Marker::DELETEALL;
  array.markers.push_back(clear);
  for (int i = 0; i < count; ++i) {
    visualization_msgs::Marker m;
    m.header = clear.header;
    m.ns = "candidates";
    m.id = i;
    m.type = visualization_msgs::Marker::SPHERE;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.position.x = ranked[i].centre_m.x();
    m.pose.position.y = ranked[i].centre_m.y();
    m.pose.orientation.w = 1.0;
    const double s = (i == 0 ? 0.9 : 0.5) * cell_size_m;
    m.scale.x = m.scale.y = m.scale.z = s;
    const float f = count > 1 ? static_cast<float>(i) / static_cast<float>(count - 1) : 0.0F;
    m.color.r = f;
    m.color.g = 1.0F - f;
    m.color.b = 0.0F;
    m.color.a = 0.9F;
    array.markers.push_back(m);
  }
  return array;
}

geometry_msgs::Transform poseTransform(const core::Pose2& pose, double depth_m) {
  geometry_msgs::Transform t;
  t.translation.x = pose.position_m.x();
  t.translation.y = pose.position_m.y();
  t.translation.z = -depth_m;
  const core::YawQuaternion q = core::quaternionFromYaw(pose.heading_rad);
  t.rotation.w = q.w;
  t.rotation.z = q.z;
  return t;
}

geometry_msgs::Transform mapToOdom(const core::Pose2& truth, double truth_depth_m,
                                   const core::Pose2& estimate, double estimate_depth_m) {
  // T_map_odom * T_odom_base = T_map_base, all yaw-only: the rotation is the heading error,
  // the translation what is left of the true position after rotating the estimate.
  const core::Pose2& e = estimate;
  const core::Pose2& t = truth;
  core::Pose2 error;
  error.heading_rad = core::wrapAngle(t.heading_rad - e.heading_rad);
  const double c = std::cos(error.heading_rad);
  const double s = std::sin(error.heading_rad);
  error.position_m = core::Point2(t.position_m.x() - (c * e.position_m.x() - s * e.position_m.y()),
                                  t.position_m.y() - (s * e.position_m.x() + c * e.position_m.y()));
  // z: -truth_depth = z_map_odom + (-estimate_depth).
  return poseTransform(error, truth_depth_m - estimate_depth_m);
}

geometry_msgs::Transform altimeterMount() {
  geometry_msgs::Transform t;
  t.rotation.y = std::sqrt(0.5);
  t.rotation.w = std::sqrt(0.5);
  return t;
}

geometry_msgs::TransformStamped stampedTransform(const geometry_msgs::Transform& transform,
                                                 const std::string& parent,
                                                 const std::string& child, ros::Time stamp) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform = transform;
  return t;
}

const char* searchModeName(core::SearchMode mode) {
  switch (mode) {
    case core::SearchMode::kSpiral:
      return "spiral";
    case core::SearchMode::kLawnmower:
      return "lawnmower";
    case core::SearchMode::kBox:
      return "box";
    case core::SearchMode::kWagonWheel:
      return "wagon_wheel";
    case core::SearchMode::kReactive:
      return "reactive";
  }
  return "?";
}

trench_finder::BehaviorCommand commandMessage(const core::Command& command,
                                              const core::ArbiterResult& result,
                                              const std::string& frame_id, ros::Time stamp) {
  trench_finder::BehaviorCommand cmd;
  cmd.header.stamp = stamp;
  cmd.header.frame_id = frame_id;
  cmd.heading_rad = command.heading_rad;
  cmd.speed_mps = command.speed_mps;
  cmd.depth_m = command.depth_m;
  cmd.behavior = result.has_command ? result.winner_name : "";
  cmd.priority = result.has_command ? result.winner_priority : 0;
  return cmd;
}

geometry_msgs::PoseStamped trackPose(const core::Blackboard& board, const std::string& frame_id,
                                     ros::Time stamp) {
  geometry_msgs::PoseStamped p;
  p.header.stamp = stamp;
  p.header.frame_id = frame_id;
  const geometry_msgs::Transform t = poseTransform(board.pose, board.vehicle_depth_m);
  p.pose.position.x = t.translation.x;
  p.pose.position.y = t.translation.y;
  p.pose.position.z = t.translation.z;
  p.pose.orientation = t.rotation;
  return p;
}

void fillBehaviorState(const core::BehaviorStack& stack, const core::ArbiterResult& result,
                       const InputStatus& inputs, const std::string& frame_id, ros::Time stamp,
                       trench_finder::BehaviorState* out) {
  const core::AdaptiveBehavior& adaptive = stack.adaptive();
  const core::AdaptiveStatus as = adaptive.adaptiveStatus();
  const bool is_tf = stack.kind() == core::BehaviorKind::kTrenchFinder;
  const core::TrenchFinderBehavior& tf = stack.trenchFinder();
  const core::TrenchFinderStatus& st = tf.status();
  const core::Blackboard& board = stack.blackboard();
  trench_finder::BehaviorState& s = *out;
  s.header.stamp = stamp;
  s.header.frame_id = frame_id;
  s.state = as.state;
  s.search_mode = searchModeName(tf.config().search.mode);
  s.search_phase =
      is_tf && st.state == core::TrenchFinderState::kSearch ? core::toString(st.search_phase) : "";
  s.has_waypoint = as.has_target;
  s.waypoint.x = as.target_m.x();
  s.waypoint.y = as.target_m.y();
  s.waypoint.z = 0.0;
  s.candidate_count = is_tf ? static_cast<std::uint32_t>(st.candidate_count) : 0U;
  s.feature_cells = static_cast<std::uint32_t>(adaptive.adaptiveMaps().featureCount());
  s.visited_cells = static_cast<std::uint32_t>(adaptive.adaptiveMaps().visitedCount());
  s.abandoned_candidates = is_tf ? st.abandoned_candidates : 0U;
  s.adaptive_behavior = adaptive.name();
  s.winner = result.winner_name;
  s.winner_priority = result.winner_priority;
  s.transitions.clear();
  if (adaptive.adaptiveTransitioned()) {
    const core::AdaptiveTransition tr = adaptive.adaptiveTransition();
    s.transitions.push_back(std::string(tr.from) + " -> " + tr.to + ": " + tr.reason);
  }
  s.filter_ready = board.filter_ready;
  s.bottom_depth_m = board.bottom_depth_m;
  s.mission_complete = stack.missionTimer().expired();
  s.detections.resize(static_cast<std::size_t>(board.detection_count));
  for (int i = 0; i < board.detection_count; ++i) {
    const core::Detection& d = board.detections[static_cast<std::size_t>(i)];
    auto& m = s.detections[static_cast<std::size_t>(i)];
    m.stamp = toRosTime(d.stamp);
    m.position.x = d.position_m.x();
    m.position.y = d.position_m.y();
    m.position.z = 0.0;
    m.signal = d.signal;
  }
  s.sensed.resize(static_cast<std::size_t>(board.sensed_count));
  for (int i = 0; i < board.sensed_count; ++i) {
    const core::SensedPoint& p = board.sensed[static_cast<std::size_t>(i)];
    auto& m = s.sensed[static_cast<std::size_t>(i)];
    m.stamp = toRosTime(p.stamp);
    m.position.x = p.position_m.x();
    m.position.y = p.position_m.y();
    m.position.z = 0.0;
    m.bottom_depth_m = p.bottom_depth_m;
  }
  s.rejected_stale = inputs.gate.stale;
  s.rejected_out_of_order = inputs.gate.out_of_order;
  s.rejected_not_finite = inputs.gate.not_finite;
  s.rejected_wrong_frame = inputs.gate.wrong_frame;
  s.rejected_by_core = inputs.rejected_by_core;
  s.accepted_samples = inputs.gate.accepted;

  // The predictive tracker: as metrics.json reports it (mission_outputs.cc, tracker_*).
  const bool predictive = is_tf && tf.config().planner.tracking == core::TrackingMode::kPredictive;
  const core::ContourTracker& tracker = tf.tracker();
  const core::ContourTrackerCounters k =
      predictive ? tracker.counters() : core::ContourTrackerCounters{};
  s.tracker_enabled = predictive;
  s.tracking = predictive && st.tracking;
  s.tracker_filling_hole = predictive && tracker.fillingHole();
  s.tracker_last_end = predictive ? core::toString(tracker.lastEnd()) : "";
  s.tracker_holes = predictive ? static_cast<std::uint32_t>(tracker.holeCount()) : 0U;
  s.tracker_lines_started = k.lines_started;
  s.tracker_aims = k.aims;
  s.tracker_tracked_crossings = k.tracked_crossings;
  s.tracker_aims_overrun = k.aims_overrun;
  s.tracker_repeat_detections = k.repeat_detections;
  s.tracker_lost = k.lost;
  s.tracker_mapped_ahead = k.mapped_ahead;
  s.tracker_zone_edge = k.zone_edge;
  s.tracker_jumps = k.jumps;
  s.tracker_holes_found = k.holes_found;
  s.tracker_holes_dropped = k.holes_dropped;
  s.tracker_holes_visited = k.holes_visited;
  s.tracker_holes_filled = k.holes_filled;

  // The learned shallow layer and the shoaling anticipation (mission_outputs.cc).
  s.learned_shallow = is_tf && tf.config().safety.learned_shallow;
  s.shallow_cells = s.learned_shallow ? static_cast<std::uint32_t>(st.shallow_cells) : 0U;
  s.shallow_skips = s.learned_shallow ? st.shallow_skips : 0U;
  s.shoaling_anticipation = tf.config().safety.shoaling_lookahead_s > 0.0;
  s.min_altitude_triggers = stack.minAltitude().triggerCount();
  s.min_altitude_anticipated = stack.minAltitude().anticipatedCount();

  // Drift estimation (metrics.json drift_*: mission_recorder.cc); the core's frame is odom's (ENU).
  s.drift_enabled = stack.driftEnabled();
  const core::DriftEstimate& d = stack.drift().estimate();
  const bool on = s.drift_enabled;
  s.drift_locked = on && d.locked;
  s.drift_observable_directions = on ? static_cast<std::uint8_t>(d.observable_directions) : 0U;
  s.drift_current.x = on ? d.current_mps.x() : 0.0;
  s.drift_current.y = on ? d.current_mps.y() : 0.0;
  s.drift_current.z = 0.0;
  s.drift_sigma_mps = on ? d.sigmaMax_mps() : 0.0;
  const core::Point2& correction = stack.positionCorrection_m();
  s.position_correction.x = on ? correction.x() : 0.0;
  s.position_correction.y = on ? correction.y() : 0.0;
  s.position_correction.z = 0.0;
  s.drift_searches = on ? d.searches : 0U;
  s.drift_fits = on ? d.updates : 0U;
  s.drift_map_rebuilds = on ? stack.mapRebuilds() : 0U;
}

core::ContourTrackerCounters trackerCounters(const trench_finder::BehaviorState& s) {
  core::ContourTrackerCounters k;
  k.lines_started = s.tracker_lines_started;
  k.aims = s.tracker_aims;
  k.tracked_crossings = s.tracker_tracked_crossings;
  k.aims_overrun = s.tracker_aims_overrun;
  k.repeat_detections = s.tracker_repeat_detections;
  k.lost = s.tracker_lost;
  k.mapped_ahead = s.tracker_mapped_ahead;
  k.zone_edge = s.tracker_zone_edge;
  k.jumps = s.tracker_jumps;
  k.holes_found = s.tracker_holes_found;
  k.holes_dropped = s.tracker_holes_dropped;
  k.holes_visited = s.tracker_holes_visited;
  k.holes_filled = s.tracker_holes_filled;
  return k;
}

void fillBehaviorMaps(const core::BehaviorStack& stack, const std::string& frame_id,
                      trench_finder::GetBehaviorMaps::Response* out) {
  const core::AdaptiveBehavior& adaptive = stack.adaptive();
  const core::AdaptiveStatus status = adaptive.adaptiveStatus();
  const core::FeatureMaps& maps = adaptive.adaptiveMaps();
  out->feature_map = featureGrid(maps, frame_id, toRosTime(stack.blackboard().now));
  out->visit_counts = visitCounts(maps);
  out->candidates.clear();
  out->abandoned_candidates = 0;
  if (stack.kind() == core::BehaviorKind::kTrenchFinder) {
    // The candidate list exists only for trench_finder.
    const core::TrenchFinderBehavior& tf = stack.trenchFinder();
    out->candidates.reserve(static_cast<std::size_t>(tf.candidates().size()));
    for (int i = 0; i < tf.candidates().size(); ++i) {
      out->candidates.push_back(tf.candidates().indexAt(i));
    }
    out->abandoned_candidates = tf.status().abandoned_candidates;
  }
  out->state = status.state;
  out->adaptive_behavior = adaptive.name();
  out->features_lost = status.features_lost;
  out->turns = status.turns;
  out->state_transitions = status.transitions;
}

}  // namespace trench_finder::ros1
