// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/ros/sim_node.h"

#include <geometry_msgs/TransformStamped.h>
#include <ros/callback_queue.h>
#include <rosgraph_msgs/Clock.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "trench_finder/GetBehaviorMaps.h"
#include "trench_finder/SimStatus.h"
#include "trench_finder/config/yaml_schema.h"
#include "trench_finder/core/grid_geometry.h"
#include "trench_finder/core/trench_finder_state.h"
#include "trench_finder/mission/mission_outputs.h"
#include "trench_finder/mission/output_folder.h"
#include "trench_finder/ros/conversions.h"
#include "trench_finder/ros/param_yaml.h"

namespace trench_finder::ros1 {
namespace {

// The node's parameters. A function-local static: its construction may throw, which at
// namespace scope could not be caught.
const std::set<std::string>& simKeys() {
  static const std::set<std::string> keys = {
      "mission_file", "seed",           "overrides",      "output_dir",        "mode",
      "speedup",      "step_timeout_s", "republish_s",    "startup_timeout_s", "map_frame",
      "odom_frame",   "base_frame",     "altimeter_frame"};
  return keys;
}

}  // namespace

struct SimNode::Broadcasters {
  tf2_ros::TransformBroadcaster dynamic;
  tf2_ros::StaticTransformBroadcaster fixed;
};

bool loadSimNodeParams(const ros::NodeHandle& pnh, SimNodeParams* out,
                       std::vector<std::string>* errors) {
  const std::string& ns = pnh.getNamespace();
  const YAML::Node params = parametersUnder(ns);
  const std::size_t before = errors->size();
  for (const auto& kv : params) {
    const std::string key = kv.first.as<std::string>();
    if (simKeys().count(key) == 0) {
      errors->push_back(
          ns + "/" + key + ": " +
          config::schema::unknownMessage(
              "parameter", key, std::vector<std::string>(simKeys().begin(), simKeys().end())));
    }
  }
  std::string mission_file;
  std::string mode = "lockstep";
  std::vector<std::pair<std::string, std::string>> overrides;
  readParam(params, ns, "mission_file", &mission_file, errors);
  readOverrides(params, ns, &overrides, errors);
  readParam(params, ns, "mode", &mode, errors);
  readParam(params, ns, "speedup", &out->speedup, errors);
  readParam(params, ns, "step_timeout_s", &out->step_timeout_s, errors);
  readParam(params, ns, "republish_s", &out->republish_s, errors);
  readParam(params, ns, "startup_timeout_s", &out->startup_timeout_s, errors);
  readParam(params, ns, "output_dir", &out->output_dir, errors);
  readParam(params, ns, "map_frame", &out->map_frame, errors);
  readParam(params, ns, "odom_frame", &out->odom_frame, errors);
  readParam(params, ns, "base_frame", &out->base_frame, errors);
  readParam(params, ns, "altimeter_frame", &out->altimeter_frame, errors);
  if (mode == "lockstep") {
    out->lockstep = true;
  } else if (mode == "free_run") {
    out->lockstep = false;
  } else {
    errors->push_back(ns + "/mode: must be lockstep or free_run (got '" + mode + "')");
  }
  if (!(out->speedup >= 0.0) || !std::isfinite(out->speedup)) {
    errors->push_back(ns + "/speedup: must be a finite number >= 0 (0: as fast as possible)");
  }
  if (!(out->step_timeout_s > 0.0)) errors->push_back(ns + "/step_timeout_s: must be > 0");
  if (!(out->republish_s >= 0.0) || !std::isfinite(out->republish_s)) {
    errors->push_back(ns + "/republish_s: must be a finite number >= 0 (0: never re-send a step)");
  }
  if (!(out->startup_timeout_s > 0.0)) errors->push_back(ns + "/startup_timeout_s: must be > 0");
  if (mission_file.empty()) {
    errors->push_back(ns +
                      "/mission_file: required (a mission file, e.g. config/missions/"
                      "mission1.yaml)");
    return false;
  }
  std::vector<std::pair<std::string, std::string>> ov;
  if (params["seed"]) {
    ov.emplace_back("seed", params["seed"].IsScalar() ? params["seed"].Scalar() : "?");
  }
  ov.insert(ov.end(), overrides.begin(), overrides.end());
  const mission::MissionLoadResult loaded = mission::loadMission(mission_file, ov);
  for (const std::string& e : loaded.errors) errors->push_back(e);
  if (!loaded.ok()) return false;
  out->spec = loaded.config;
  out->spec.behavior.safety.mission_time_limit_s = out->spec.duration_s;
  if (out->output_dir.empty()) out->output_dir = "out/" + out->spec.name + "_ros";
  // The outputs replace the folder as a whole at the end (mission/output_folder.h): refused
  // now, not after the mission, when it holds other files.
  std::string out_error;
  if (!mission::checkReplaceable(out->output_dir, &out_error)) {
    errors->push_back("~output_dir: " + out_error);
  }
  return errors->size() == before;
}

SimNode::SimNode(const ros::NodeHandle& nh, const SimNodeParams& params,
                 const sim::Bathymetry& world)
    : nh_(nh), params_(params), world_(world), plant_(params.spec, world) {
  const core::GridGeometry geometry(params_.spec.behavior.mission.zone,
                                    params_.spec.behavior.mission.cell_size_m);
  recorder_ = std::make_unique<mission::MissionRecorder>(params_.spec, world_, geometry);
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  range_pub_ = nh_.advertise<sensor_msgs::Range>("altimeter", 100);
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 100);
  truth_pub_ = nh_.advertise<nav_msgs::Odometry>("ground_truth", 100);
  status_pub_ = nh_.advertise<trench_finder::SimStatus>("sim_status", 100);
  command_sub_ = nh_.subscribe("command", 100, &SimNode::onCommand, this, hints);
  state_sub_ = nh_.subscribe("behavior_state", 100, &SimNode::onState, this, hints);
  tf_ = std::make_unique<Broadcasters>();
  // The altimeter looks down: its +x axis (the Range axis) along the body's -z.
  tf_->fixed.sendTransform(stampedTransform(altimeterMount(), params_.base_frame,
                                            params_.altimeter_frame, ros::Time(0)));
  command_ = plant_.initialCommand();
}

SimNode::~SimNode() = default;

void SimNode::onCommand(const trench_finder::BehaviorCommand::ConstPtr& msg) {
  if (!msg->behavior.empty() && std::isfinite(msg->heading_rad) && std::isfinite(msg->speed_mps) &&
      std::isfinite(msg->depth_m)) {
    command_ = core::Command{msg->heading_rad, msg->speed_mps, msg->depth_m};
  }
  has_command_stamp_ = true;
  command_stamp_ = toCoreTime(msg->header.stamp);
}

void SimNode::onState(const trench_finder::BehaviorState::ConstPtr& msg) {
  last_state_ = *msg;
  ++states_received_;
  for (const auto& d : msg->detections) {
    detections_.push_back(
        core::Detection{toCoreTime(d.stamp), core::Point2(d.position.x, d.position.y), d.signal});
  }
  for (const auto& s : msg->sensed) {
    core::SensedPoint p;
    p.stamp = toCoreTime(s.stamp);
    p.position_m = core::Point2(s.position.x, s.position.y);
    p.bottom_depth_m = s.bottom_depth_m;
    sensed_.push_back(p);
  }
  for (const auto& t : msg->transitions) transitions_.push_back(t);
  has_state_stamp_ = true;
  state_stamp_ = toCoreTime(msg->header.stamp);
}

bool SimNode::waitForBehavior() {
  const ros::WallTime deadline =
      ros::WallTime::now() + ros::WallDuration(params_.startup_timeout_s);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    rosgraph_msgs::Clock c;
    c.clock = ros::Time(0, 1);
    clock_pub_.publish(c);
    const bool connected = command_sub_.getNumPublishers() > 0 &&
                           state_sub_.getNumPublishers() > 0 && odom_pub_.getNumSubscribers() > 0 &&
                           range_pub_.getNumSubscribers() > 0 &&
                           (!params_.lockstep || status_pub_.getNumSubscribers() > 0);
    if (connected) return true;
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.05));
  }
  return false;
}

void SimNode::publishSensors(const mission::PlantStep& step) {
  rosgraph_msgs::Clock clock;
  clock.clock = toRosTime(step.now);
  clock_pub_.publish(clock);
  if (step.has_altimeter) {
    RangeDescription d;
    d.frame_id = params_.altimeter_frame;
    d.field_of_view_rad = 2.0 * params_.spec.altimeter.beam_half_angle_rad;
    d.max_range_m = params_.spec.altimeter.max_range_m;
    range_pub_.publish(rangeFromAltimeter(step.altimeter, d));
  }
  odom_pub_.publish(odometryFromNavigation(step.nav, params_.odom_frame, params_.base_frame));
}

void SimNode::publishStep(const mission::PlantStep& step, bool finished) {
  const ros::Time stamp = toRosTime(step.now);
  if (!finished) {
    publishSensors(step);
    core::NavigationSample truth;
    truth.stamp = step.now;
    truth.pose = step.truth.pose;
    truth.vehicle_depth_m = step.truth.depth_m;
    truth.speed_mps = step.truth.speed_mps;
    truth_pub_.publish(odometryFromNavigation(truth, params_.map_frame, params_.base_frame));

    // map -> odom is the navigation error: T_map_odom * T_odom_base = T_map_base.
    std::vector<geometry_msgs::TransformStamped> tfs;
    tfs.push_back(stampedTransform(
        mapToOdom(step.truth.pose, step.truth.depth_m, step.nav.pose, step.nav.vehicle_depth_m),
        params_.map_frame, params_.odom_frame, stamp));
    tfs.push_back(stampedTransform(poseTransform(step.nav.pose, step.nav.vehicle_depth_m),
                                   params_.odom_frame, params_.base_frame, stamp));
    tf_->dynamic.sendTransform(tfs);
  }
  publishStatus(step, finished);
}

void SimNode::publishStatus(const mission::PlantStep& step, bool finished) {
  trench_finder::SimStatus st;
  const ros::Time stamp = toRosTime(step.now);
  st.header.stamp = stamp;
  st.step = static_cast<std::uint64_t>(step.index);
  st.total_steps = static_cast<std::uint64_t>(plant_.tickCount());
  st.lockstep = params_.lockstep;
  st.altimeter_published = step.has_altimeter && !finished;
  st.finished = finished;
  st.grounded = recorder_->grounded();
  st.contour_coverage = recorder_->coverage();
  st.nav_error_m = (step.truth.pose.position_m - step.nav.pose.position_m).norm();
  const double wall_s = (ros::WallTime::now() - wall_start_).toSec();
  st.real_time_factor = wall_s > 0.0 ? step.t_s / wall_s : 0.0;
  status_pub_.publish(st);
}

bool SimNode::waitForTick(const mission::PlantStep& step) {
  const core::Time t = step.now;
  const ros::WallTime start = ros::WallTime::now();
  const ros::WallTime deadline = start + ros::WallDuration(params_.step_timeout_s);
  const bool republish = params_.republish_s > 0.0;
  ros::WallTime next_republish = start + ros::WallDuration(republish ? params_.republish_s : 0.0);
  bool republished = false;
  ros::CallbackQueue* queue = ros::getGlobalCallbackQueue();
  while (ros::ok()) {
    if (has_command_stamp_ && command_stamp_ >= t && has_state_stamp_ && state_stamp_ >= t) {
      return true;
    }
    const ros::WallTime now = ros::WallTime::now();
    if (now > deadline) return false;
    if (republish && now >= next_republish) {
      // The behavior has not answered: it may have died and restarted (respawn), after this
      // step's messages went out. Sent again (no ground truth, no tf: nothing the behavior
      // reads), it rejoins at this step; a behavior that already has them drops the repeats.
      if (!republished) {
        republished = true;
        ++republished_steps_;
        ROS_WARN(
            "trench_finder_sim: no answer from the behavior for step %lld (t = %.3f s) within "
            "%.1f s: sending the step again every %.1f s (a restarted behavior rejoins here; "
            "giving up after %.1f s)",
            static_cast<long long>(step.index), step.t_s, params_.republish_s, params_.republish_s,
            params_.step_timeout_s);
      }
      publishSensors(step);
      publishStatus(step, false);
      next_republish = now + ros::WallDuration(params_.republish_s);
    }
    queue->callAvailable(ros::WallDuration(0.001));
  }
  return false;
}

void SimNode::takeTick(mission::BehaviorTick* tick) {
  const trench_finder::BehaviorState& s = last_state_;
  tick->state = s.state;
  tick->has_waypoint = s.has_waypoint;
  tick->waypoint_m = core::Point2(s.waypoint.x, s.waypoint.y);
  tick->winner = s.winner;
  tick->adaptive = s.adaptive_behavior;
  tick->transitions.swap(transitions_);
  transitions_.clear();
  tick->filter_ready = s.filter_ready;
  tick->bottom_depth_m = s.bottom_depth_m;
  tick->mission_complete = s.mission_complete;
  tick->zone_exhausted = s.search_phase == core::toString(core::SearchPhase::kExhausted);
  tick->detections = detections_.data();
  tick->detection_count = static_cast<int>(detections_.size());
  tick->sensed = sensed_.data();
  tick->sensed_count = static_cast<int>(sensed_.size());
  // Drift estimation: the correction places detections at the true point (the recorder
  // subtracts the navigation's error from the believed position, nav + correction).
  tick->position_correction_m = core::Point2(s.position_correction.x, s.position_correction.y);
  tick->drift = nullptr;
  if (s.drift_enabled) {
    drift_.current_mps = core::Point2(s.drift_current.x, s.drift_current.y);
    drift_.covariance = Eigen::Matrix2d::Identity() * (s.drift_sigma_mps * s.drift_sigma_mps);
    drift_.locked = s.drift_locked;
    drift_.observable_directions = s.drift_observable_directions;
    drift_.observable = s.drift_observable_directions == 2;
    drift_.searches = s.drift_searches;
    drift_.updates = s.drift_fits;
    tick->drift = &drift_;
    tick->map_rebuilds = s.drift_map_rebuilds;
  }
}

int SimNode::run() {
  wall_start_ = ros::WallTime::now();
  if (!waitForBehavior()) {
    ROS_FATAL(
        "trench_finder_sim: no behavior node connected within %.0f s (it must publish "
        "'command' and 'behavior_state' and subscribe to 'odom', 'altimeter'%s)",
        params_.startup_timeout_s, params_.lockstep ? " and 'sim_status'" : "");
    return 1;
  }
  if (!params_.lockstep && params_.speedup == 0.0) {
    ROS_WARN(
        "trench_finder_sim: free_run with speedup 0 runs as fast as the simulator can, "
        "faster than the behavior can answer: the loop is then nearly open. Use lockstep "
        "for fast, exact runs.");
  }
  ROS_INFO("trench_finder_sim: %s, %s, %lld steps of %.3f s", params_.spec.name.c_str(),
           params_.lockstep ? "lockstep" : "free-running",
           static_cast<long long>(plant_.tickCount()), plant_.period().seconds());
  // The outputs' folder, begun now: track.csv and events.csv stream into its staging folder
  // as the mission runs (memory bounded in the mission's length; mission/output_folder.h).
  if (std::string out_error; !folder_.begin(params_.output_dir, &out_error) ||
                             !recorder_->streamTo(folder_.staging(), &out_error)) {
    ROS_FATAL("trench_finder_sim: ~output_dir: %s", out_error.c_str());
    folder_.discard();
    return 1;
  }
  wall_start_ = ros::WallTime::now();
  const std::int64_t ticks = plant_.tickCount();
  std::string error;
  mission::BehaviorTick tick;
  ros::CallbackQueue* queue = ros::getGlobalCallbackQueue();
  for (std::int64_t k = 1; k <= ticks; ++k) {
    const mission::PlantStep& step = plant_.step(command_);
    publishStep(step, false);
    if (params_.lockstep) {
      if (!waitForTick(step)) {
        if (ros::ok()) {
          char text[200];
          std::snprintf(text, sizeof text,
                        "no command and state from the behavior for step %lld (t = %.3f s) "
                        "within %.1f s",
                        static_cast<long long>(k), step.t_s, params_.step_timeout_s);
          error = text;
        } else {
          error = "interrupted";
          recorder_->markInterrupted(step);
        }
        break;
      }
    } else if (params_.speedup > 0.0) {
      const ros::WallTime target = wall_start_ + ros::WallDuration(step.t_s / params_.speedup);
      do {
        const ros::WallDuration left = target - ros::WallTime::now();
        queue->callAvailable(left > ros::WallDuration(0) ? left : ros::WallDuration(0));
      } while (ros::WallTime::now() < target && ros::ok());
    } else {
      queue->callAvailable(ros::WallDuration(0));
    }
    takeTick(&tick);
    const bool end = recorder_->record(step, tick, k == ticks);
    detections_.clear();
    sensed_.clear();
    if (end) break;
    if (!ros::ok()) {
      error = "interrupted";
      recorder_->markInterrupted(step);
      break;
    }
  }
  return finish(error);
}

int SimNode::finish(const std::string& run_error) {
  const double wall_s = (ros::WallTime::now() - wall_start_).toSec();
  const core::GridGeometry geometry(params_.spec.behavior.mission.zone,
                                    params_.spec.behavior.mission.cell_size_m);
  mission::BehaviorProducts products;
  products.maps.init(geometry);
  products.final_state = last_state_.state;
  // The predictive tracker's counters, as the headless runner's metrics.json has them: from
  // the behavior's last state (in lockstep the state of the final step).
  products.has_tracker = last_state_.tracker_enabled;
  products.tracker = trackerCounters(last_state_);
  products.has_learned_shallow = last_state_.learned_shallow;
  products.shallow_cells = static_cast<std::int64_t>(last_state_.shallow_cells);
  products.shallow_skips = static_cast<std::int64_t>(last_state_.shallow_skips);
  products.has_shoaling_anticipation = last_state_.shoaling_anticipation;
  products.min_altitude_triggers = static_cast<std::int64_t>(last_state_.min_altitude_triggers);
  products.min_altitude_anticipated =
      static_cast<std::int64_t>(last_state_.min_altitude_anticipated);
  std::string maps_error;
  trench_finder::GetBehaviorMaps srv;
  if (ros::service::waitForService("get_behavior_maps", ros::Duration(5.0)) &&
      ros::service::call("get_behavior_maps", srv)) {
    if (mapsFromMessages(srv.response.feature_map, srv.response.visit_counts, geometry,
                         &products.maps, &maps_error)) {
      products.candidates.assign(srv.response.candidates.begin(), srv.response.candidates.end());
      products.final_state = srv.response.state;
      products.adaptive_behavior = srv.response.adaptive_behavior;
      products.abandoned_candidates = static_cast<std::int64_t>(srv.response.abandoned_candidates);
      products.features_lost = static_cast<std::int64_t>(srv.response.features_lost);
      products.turns = static_cast<std::int64_t>(srv.response.turns);
      products.state_transitions = static_cast<std::int64_t>(srv.response.state_transitions);
    } else {
      products.maps.init(geometry);
    }
  } else {
    maps_error = "the behavior's maps could not be read (service get_behavior_maps)";
  }
  if (!maps_error.empty()) ROS_ERROR("trench_finder_sim: %s", maps_error.c_str());

  const mission::MissionResult result = recorder_->finish(products.maps, wall_s);
  std::vector<std::string> errors;
  const int failures =
      mission::writeMissionOutputs(&folder_, params_.spec, world_, result, products, &errors);
  for (const std::string& e : errors) ROS_ERROR("trench_finder_sim: %s", e.c_str());
  // The final status, for monitors and for the behavior node (it publishes its maps).
  for (int i = 0; i < 3; ++i) {
    publishStep(plant_.last(), true);
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.05));
  }
  if (republished_steps_ > 0) {
    ROS_INFO("trench_finder_sim: %lld step(s) sent again while waiting for the behavior",
             static_cast<long long>(republished_steps_));
  }
  std::printf("%s\n", mission::summaryLine(params_.spec, result.metrics, failures > 0).c_str());
  std::printf("trench_finder_sim: outputs in %s (report.md)\n", params_.output_dir.c_str());
  std::fflush(stdout);
  if (!run_error.empty()) {
    ROS_ERROR("trench_finder_sim: %s; the mission so far is written to %s", run_error.c_str(),
              params_.output_dir.c_str());
    return 1;
  }
  if (!maps_error.empty() || failures > 0) return 2;
  return result.metrics.grounded ? 3 : 0;
}

}  // namespace trench_finder::ros1
