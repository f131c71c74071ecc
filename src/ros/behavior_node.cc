// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/ros/behavior_node.h"

#include <geometry_msgs/PointStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <visualization_msgs/MarkerArray.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <set>

#include "trench_finder/BehaviorCommand.h"
#include "trench_finder/config/config_yaml.h"
#include "trench_finder/ros/behavior_files.h"
#include "trench_finder/ros/conversions.h"
#include "trench_finder/ros/param_yaml.h"

namespace trench_finder::ros1 {
namespace {

// The node's own parameters (the rest are behavior-config keys). A function-local static: its
// construction may throw, which at namespace scope could not be caught.
const std::set<std::string>& nodeKeys() {
  static const std::set<std::string> keys = {
      "config_file",      "mission_file",         "overrides",
      "lockstep",         "odom_frame",           "altimeter_frame",
      "max_sample_age_s", "map_publish_period_s", "track_publish_period_s",
      "track_spacing_s",  "candidate_markers",    "output_dir",
      "checkpoint_path",  "checkpoint_interval_s"};
  return keys;
}

std::string defaultOutputDir() {
  const char* home = std::getenv("ROS_HOME");
  if (home != nullptr && *home != '\0') return std::string(home) + "/trench_finder";
  const char* user = std::getenv("HOME");
  return std::string(user != nullptr ? user : ".") + "/.ros/trench_finder";
}

void checkPositive(double v, const std::string& name, std::vector<std::string>* errors) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    errors->push_back(name + ": must be a finite number > 0 (got " + std::to_string(v) + ")");
  }
}

}  // namespace

bool loadBehaviorNodeParams(const ros::NodeHandle& pnh, BehaviorNodeParams* out,
                            std::vector<std::string>* errors) {
  const std::string& ns = pnh.getNamespace();
  const YAML::Node params = parametersUnder(ns);
  const std::size_t before = errors->size();
  std::string config_file;
  std::string mission_file;
  std::vector<std::pair<std::string, std::string>> overrides;
  readParam(params, ns, "config_file", &config_file, errors);
  readParam(params, ns, "mission_file", &mission_file, errors);
  readOverrides(params, ns, &overrides, errors);
  readParam(params, ns, "lockstep", &out->lockstep, errors);
  readParam(params, ns, "odom_frame", &out->odom_frame, errors);
  readParam(params, ns, "altimeter_frame", &out->altimeter_frame, errors);
  readParam(params, ns, "max_sample_age_s", &out->max_sample_age_s, errors);
  readParam(params, ns, "map_publish_period_s", &out->map_publish_period_s, errors);
  readParam(params, ns, "track_publish_period_s", &out->track_publish_period_s, errors);
  readParam(params, ns, "track_spacing_s", &out->track_spacing_s, errors);
  readParam(params, ns, "candidate_markers", &out->candidate_markers, errors);
  readParam(params, ns, "output_dir", &out->output_dir, errors);
  readParam(params, ns, "checkpoint_path", &out->checkpoint_path, errors);
  readParam(params, ns, "checkpoint_interval_s", &out->checkpoint_interval_s, errors);
  if (out->output_dir.empty()) out->output_dir = defaultOutputDir();
  if (!(out->max_sample_age_s >= 0.0) || !std::isfinite(out->max_sample_age_s)) {
    errors->push_back(ns + "/max_sample_age_s: must be a finite number >= 0 (0: no check)");
  }
  checkPositive(out->map_publish_period_s, ns + "/map_publish_period_s", errors);
  checkPositive(out->track_publish_period_s, ns + "/track_publish_period_s", errors);
  checkPositive(out->track_spacing_s, ns + "/track_spacing_s", errors);
  checkPositive(out->checkpoint_interval_s, ns + "/checkpoint_interval_s", errors);
  if (!out->checkpoint_path.empty() && out->checkpoint_path.back() == '/') {
    errors->push_back(ns + "/checkpoint_path: must name a file, not a folder (got '" +
                      out->checkpoint_path + "')");
  }
  if (out->candidate_markers < 0 || out->candidate_markers > 100000) {
    errors->push_back(ns + "/candidate_markers: must be in [0, 100000]");
  }
  if (out->odom_frame.empty()) errors->push_back(ns + "/odom_frame: must not be empty");
  if (out->altimeter_frame.empty()) errors->push_back(ns + "/altimeter_frame: must not be empty");
  if (!config_file.empty() && !mission_file.empty()) {
    errors->push_back(ns + "/config_file and " + ns + "/mission_file: set one, not both");
    return false;
  }
  if (!overrides.empty() && mission_file.empty()) {
    errors->push_back(ns +
                      "/overrides: only with ~mission_file (set configuration keys as "
                      "private parameters instead)");
  }
  const YAML::Node config_keys = withoutKeys(params, nodeKeys());

  if (!mission_file.empty()) {
    // The behavior section of a mission file, exactly as the headless runner reads it.
    std::vector<std::pair<std::string, std::string>> ov = overrides;
    for (auto& kv : flattenYaml(config_keys, "behavior.overrides")) ov.push_back(kv);
    // (loadMissionBehavior sets the mission timer to duration_s, as the headless runner.)
    MissionBehavior loaded;
    if (loadMissionBehavior(mission_file, ov, &loaded, errors)) {
      out->config = loaded.config;
      out->config_source = "mission file " + mission_file;
    }
    return errors->size() == before;
  }

  YAML::Node tree(YAML::NodeType::Map);
  std::string source = "ROS parameters " + ns;
  if (!config_file.empty()) {
    try {
      tree = YAML::LoadFile(config_file);
      if (tree.IsNull()) tree = YAML::Node(YAML::NodeType::Map);
    } catch (const YAML::Exception& e) {
      errors->push_back(ns + "/config_file: cannot read '" + config_file + "': " + e.what());
      return false;
    }
    source = config_file + " + ROS parameters " + ns;
  }
  mergeYaml(tree, config_keys);
  const config::LoadResult r = config::loadConfigNode(tree, source);
  for (const std::string& e : r.errors) errors->push_back(e);
  if (r.ok()) {
    out->config = r.config;
    out->config_source = source;
  }
  return errors->size() == before;
}

BehaviorNode::BehaviorNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh,
                           const BehaviorNodeParams& params)
    : nh_(nh),
      pnh_(pnh),
      params_(params),
      stack_(std::make_unique<core::BehaviorStack>(params.config)),
      odom_gate_(params.odom_frame, core::Duration::fromSeconds(params.max_sample_age_s)),
      range_gate_(params.altimeter_frame, core::Duration::fromSeconds(params.max_sample_age_s)) {
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  odom_sub_ = nh_.subscribe("odom", 100, &BehaviorNode::onOdometry, this, hints);
  range_sub_ = nh_.subscribe("altimeter", 100, &BehaviorNode::onRange, this, hints);
  command_pub_ = nh_.advertise<trench_finder::BehaviorCommand>("command", 100);
  state_pub_ = nh_.advertise<trench_finder::BehaviorState>("behavior_state", 100);
  waypoint_pub_ = nh_.advertise<geometry_msgs::PointStamped>("waypoint", 10);
  feature_map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("feature_map", 1, true);
  visited_map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("visited_map", 1, true);
  candidates_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("candidates", 1, true);
  track_pub_ = nh_.advertise<nav_msgs::Path>("track", 1, true);
  maps_srv_ = nh_.advertiseService("get_behavior_maps", &BehaviorNode::onGetMaps, this);
  if (params_.lockstep) {
    status_sub_ = nh_.subscribe("sim_status", 100, &BehaviorNode::onSimStatus, this, hints);
  } else {
    timer_ =
        nh_.createTimer(ros::Duration(stack_->period().seconds()), &BehaviorNode::onTimer, this);
  }
  ranked_.resize(static_cast<std::size_t>(params_.candidate_markers));
  track_.header.frame_id = params_.odom_frame;
  ROS_INFO("trench_finder_behavior: %s mode, %.1f Hz, config from %s, maps to %s",
           params_.lockstep ? "lockstep" : "free-running", 1.0 / stack_->period().seconds(),
           params_.config_source.c_str(), params_.output_dir.c_str());
  if (!params_.checkpoint_path.empty()) {
    config_tag_ = behaviorConfigTag(params_.config);
    checkpoint_ =
        std::make_unique<CheckpointFile>(params_.checkpoint_path, params_.checkpoint_interval_s,
                                         config_tag_, stack_->checkpointBytes());
    ROS_INFO(
        "trench_finder_behavior: checkpoints every %.1f s of tick time to %s (%zu bytes, "
        "config tag %016llx)",
        params_.checkpoint_interval_s, params_.checkpoint_path.c_str(), checkpoint_->capacity(),
        static_cast<unsigned long long>(config_tag_));
    switch (checkpoint_->open()) {
      case CheckpointFile::Found::kNothing:
      case CheckpointFile::Found::kPending:
        ROS_INFO("trench_finder_behavior: %s", checkpoint_->message().c_str());
        break;
      case CheckpointFile::Found::kRejected:
      case CheckpointFile::Found::kFailed:
        ROS_ERROR("trench_finder_behavior: %s", checkpoint_->message().c_str());
        break;
    }
    if (checkpoint_->staleTemporaries() > 0) {
      ROS_INFO(
          "trench_finder_behavior: removed %d temporary checkpoint file(s) of a writer that "
          "died mid-write (%s.tmp-PID)",
          checkpoint_->staleTemporaries(), checkpoint_->path().c_str());
    }
  }
}

InputCounters BehaviorNode::counters() const {
  InputCounters c = odom_gate_.counters();
  c += range_gate_.counters();
  return c;
}

void BehaviorNode::onOdometry(const nav_msgs::Odometry::ConstPtr& msg) {
  core::NavigationSample nav;
  const bool finite = navigationFromOdometry(*msg, &nav);
  const core::Time stamp = toCoreTime(msg->header.stamp);
  const InputVerdict v =
      odom_gate_.check(msg->header.frame_id, stamp, toCoreTime(ros::Time::now()), finite);
  if (v != InputVerdict::kAccept) {
    if (warnNow(&last_odom_warning_)) {
      ROS_WARN(
          "trench_finder_behavior: odometry rejected (%s; frame '%s', expected '%s'; "
          "counted in behavior_state)",
          toString(v), msg->header.frame_id.c_str(), odom_gate_.expectedFrame().c_str());
    }
  }
  if (params_.lockstep) {
    if (v == InputVerdict::kAccept) pending_nav_.push_back(nav);
    if (!has_nav_arrival_ || stamp > nav_arrival_) {
      has_nav_arrival_ = true;
      nav_arrival_ = stamp;
    }
    tryLockstepTick();
  } else if (v == InputVerdict::kAccept) {
    if (holdingSamples()) {
      pending_nav_.push_back(nav);  // until the checkpoint is restored at the first tick
    } else if (!stack_->addNavigation(nav)) {
      ++rejected_by_core_;
    }
  }
}

void BehaviorNode::onRange(const sensor_msgs::Range::ConstPtr& msg) {
  core::AltimeterSample a;
  const bool finite = altimeterFromRange(*msg, &a);
  const core::Time stamp = toCoreTime(msg->header.stamp);
  const InputVerdict v =
      range_gate_.check(msg->header.frame_id, stamp, toCoreTime(ros::Time::now()), finite);
  if (v != InputVerdict::kAccept) {
    if (warnNow(&last_range_warning_)) {
      ROS_WARN(
          "trench_finder_behavior: altimeter rejected (%s; frame '%s', expected '%s'; "
          "counted in behavior_state)",
          toString(v), msg->header.frame_id.c_str(), range_gate_.expectedFrame().c_str());
    }
  }
  if (params_.lockstep) {
    if (v == InputVerdict::kAccept) pending_alt_.push_back(a);
    if (!has_alt_arrival_ || stamp > alt_arrival_) {
      has_alt_arrival_ = true;
      alt_arrival_ = stamp;
    }
    tryLockstepTick();
  } else if (v == InputVerdict::kAccept) {
    if (holdingSamples()) {
      pending_alt_.push_back(a);
    } else if (!stack_->addAltimeter(a)) {
      ++rejected_by_core_;
    }
  }
}

void BehaviorNode::onSimStatus(const trench_finder::SimStatus::ConstPtr& msg) {
  if (msg->finished) {
    publishMaps(msg->header.stamp);
    publishTrack(msg->header.stamp);
    return;
  }
  const core::Time stamp = toCoreTime(msg->header.stamp);
  // A step already answered: the simulator sent it again (its ~republish_s) before our
  // answer reached it. Nothing to do; its sensor messages are dropped as repeats.
  if (has_ticked_ && stamp <= last_tick_) return;
  // A new step: the simulator has the answer to the previous one, whose checkpoint is now
  // safe to write (a restarted node resumes at a step after it).
  if (checkpoint_due_) {
    checkpoint_due_ = false;
    writeCheckpoint();
  }
  has_step_ = true;
  step_time_ = stamp;
  step_expects_altimeter_ = msg->altimeter_published;
  tryLockstepTick();
}

void BehaviorNode::tryLockstepTick() {
  if (!has_step_) return;
  if (!has_nav_arrival_ || nav_arrival_ < step_time_) return;
  if (step_expects_altimeter_ && (!has_alt_arrival_ || alt_arrival_ < step_time_)) return;
  if (first_tick_) resumeAtFirstTick(step_time_);
  feedPending(step_time_);
  has_step_ = false;
  tick(step_time_);
}

void BehaviorNode::feedPending(core::Time upto) {
  // Everything up to `upto` in stamp order, navigation first on equal stamps (as the
  // headless runner does within a step).
  while (true) {
    const bool nav_ready = !pending_nav_.empty() && pending_nav_.front().stamp <= upto;
    const bool alt_ready = !pending_alt_.empty() && pending_alt_.front().stamp <= upto;
    if (!nav_ready && !alt_ready) break;
    if (nav_ready && (!alt_ready || pending_nav_.front().stamp <= pending_alt_.front().stamp)) {
      if (!stack_->addNavigation(pending_nav_.front())) ++rejected_by_core_;
      pending_nav_.pop_front();
    } else {
      if (!stack_->addAltimeter(pending_alt_.front())) ++rejected_by_core_;
      pending_alt_.pop_front();
    }
  }
}

void BehaviorNode::onTimer(const ros::TimerEvent& event) {
  // The expected time of this period, not now(): when a timer on sim time catches up after
  // a jump of /clock, its callbacks run back to back, each for its own period.
  const core::Time t = toCoreTime(event.current_expected);
  if (has_ticked_ && t <= last_tick_) return;  // the clock went backwards or stood still
  // A node started into a running clock (a restart): its timer was set up before the first
  // /clock (time 0), so its first event is long overdue. Not a tick: roscpp resets an
  // overdue timer to the present after it, and the first tick (which decides on the
  // checkpoint) is then at the present time.
  if (first_tick_ && toCoreTime(event.current_real) - t > stack_->period()) return;
  if (first_tick_) {
    // The samples held back until now (holdingSamples()) go in after the restore.
    const bool held = holdingSamples();
    resumeAtFirstTick(t);
    if (held) {
      core::Time last = t;
      if (!pending_nav_.empty() && pending_nav_.back().stamp > last) {
        last = pending_nav_.back().stamp;
      }
      if (!pending_alt_.empty() && pending_alt_.back().stamp > last) {
        last = pending_alt_.back().stamp;
      }
      feedPending(last);
    }
  }
  tick(t);
}

void BehaviorNode::resumeAtFirstTick(core::Time now) {
  first_tick_ = false;
  if (!checkpoint_) return;
  const bool had_pending = checkpoint_->hasPending();
  std::size_t size = 0;
  const std::uint8_t* data = checkpoint_->takePending(now, &size);
  if (data != nullptr) {
    core::CheckpointInfo info;
    const core::CheckpointStatus s = stack_->restoreCheckpoint(config_tag_, data, size, &info);
    if (s == core::CheckpointStatus::kOk) {
      resumed_ = true;
      resumed_from_ = info.time;
      const core::FeatureMaps& maps = stack_->adaptive().adaptiveMaps();
      ROS_INFO(
          "trench_finder_behavior: resumed from %s (t = %.3f s, %d visited cells, %d "
          "feature cells; this tick t = %.3f s)",
          checkpoint_->path().c_str(), info.time.seconds(), maps.visitedCount(),
          maps.featureCount(), now.seconds());
    } else {
      checkpoint_->rejectPending(core::toString(s));
      ROS_ERROR("trench_finder_behavior: %s", checkpoint_->message().c_str());
    }
  } else if (had_pending) {
    ROS_WARN("trench_finder_behavior: %s", checkpoint_->message().c_str());
  }
  if (!resumed_) {
    // Again at the first tick, when the node's subscribers (a monitor, a test) are connected.
    ROS_INFO("trench_finder_behavior: first tick at t = %.3f s, a fresh start (%s)", now.seconds(),
             checkpoint_->message().c_str());
  }
  checkpoint_->startInterval(now);
}

void BehaviorNode::writeCheckpoint() {
  const ros::WallTime start = ros::WallTime::now();
  const std::size_t n =
      stack_->saveCheckpoint(config_tag_, checkpoint_->buffer(), checkpoint_->capacity());
  const ros::WallTime saved = ros::WallTime::now();
  std::string error;
  const bool ok = checkpoint_->write(n, last_tick_, &error);
  const ros::WallTime done = ros::WallTime::now();
  const double save_ms = (saved - start).toSec() * 1e3;
  const double write_ms = (done - saved).toSec() * 1e3;
  if (!ok) {
    if (warnNow(&last_checkpoint_error_)) {
      ROS_ERROR(
          "trench_finder_behavior: checkpoint of t = %.3f s not written (%llu failure(s) "
          "so far, %llu written): %s",
          last_tick_.seconds(), static_cast<unsigned long long>(checkpoint_->failures()),
          static_cast<unsigned long long>(checkpoint_->written()), error.c_str());
    }
    return;
  }
  if (!logged_checkpoint_cost_) {
    logged_checkpoint_cost_ = true;
    ROS_INFO(
        "trench_finder_behavior: first checkpoint (t = %.3f s) written to %s: %zu bytes in "
        "%.2f ms (save %.2f ms, write + fsync + rename %.2f ms)",
        last_tick_.seconds(), checkpoint_->path().c_str(), n, save_ms + write_ms, save_ms,
        write_ms);
  } else if (save_ms + write_ms > 250.0 && warnNow(&last_checkpoint_error_)) {
    ROS_WARN("trench_finder_behavior: a checkpoint write took %.0f ms (the control loop waited)",
             save_ms + write_ms);
  }
}

bool BehaviorNode::warnNow(ros::WallTime* last) {
  // Throttled on the wall clock: under /clock a sim-time throttle would fire at the speed-up.
  const ros::WallTime now = ros::WallTime::now();
  if (!last->isZero() && (now - *last).toSec() < 10.0) return false;
  *last = now;
  return true;
}

void BehaviorNode::tick(core::Time now) {
  has_ticked_ = true;
  last_tick_ = now;
  const core::ArbiterResult r = stack_->tick(now);
  if (r.rejected) {
    if (warnNow(&last_tick_warning_)) {
      ROS_WARN("trench_finder_behavior: tick at %.3f s rejected (time did not advance)",
               now.seconds());
    }
    return;
  }
  const ros::Time stamp = toRosTime(now);
  publishTick(r, stamp);
  if (!published_maps_ || (now - last_map_publish_).seconds() >= params_.map_publish_period_s) {
    publishMaps(stamp);
    publishCandidates(stamp);
  }
  const core::Blackboard& board = stack_->blackboard();
  if (board.navigation_valid &&
      (!has_track_pose_ || (now - last_track_pose_).seconds() >= params_.track_spacing_s)) {
    track_.poses.push_back(trackPose(board, params_.odom_frame, stamp));
    has_track_pose_ = true;
    last_track_pose_ = now;
  }
  if ((now - last_track_publish_).seconds() >= params_.track_publish_period_s) {
    publishTrack(stamp);
    last_track_publish_ = now;
  }
  if (checkpoint_ && checkpoint_->due(now)) {
    if (params_.lockstep) {
      checkpoint_due_ = true;  // written when the next step arrives (onSimStatus)
    } else {
      writeCheckpoint();
    }
  }
}

void BehaviorNode::publishTick(const core::ArbiterResult& r, ros::Time stamp) {
  if (r.has_command) last_command_ = r.command;
  command_pub_.publish(commandMessage(last_command_, r, params_.odom_frame, stamp));
  trench_finder::BehaviorState& s = state_msg_;
  fillBehaviorState(*stack_, r, InputStatus{counters(), rejected_by_core_}, params_.odom_frame,
                    stamp, &s);
  s.resumed = resumed_;
  s.resumed_from_s = resumed_ ? resumed_from_.seconds() : 0.0;
  s.checkpoints_written = checkpoint_ ? checkpoint_->written() : 0U;
  s.checkpoint_failures = checkpoint_ ? checkpoint_->failures() : 0U;
  state_pub_.publish(s);

  if (s.has_waypoint && waypoint_pub_.getNumSubscribers() > 0) {
    geometry_msgs::PointStamped w;
    w.header = s.header;
    w.point = s.waypoint;
    waypoint_pub_.publish(w);
  }
}

void BehaviorNode::publishMaps(ros::Time stamp) {
  const core::FeatureMaps& maps = stack_->adaptive().adaptiveMaps();
  feature_map_pub_.publish(featureGrid(maps, params_.odom_frame, stamp));
  visited_map_pub_.publish(visitedGrid(maps, params_.odom_frame, stamp));
  published_maps_ = true;
  last_map_publish_ = toCoreTime(stamp);
}

void BehaviorNode::publishTrack(ros::Time stamp) {
  if (track_pub_.getNumSubscribers() == 0 && !track_.poses.empty()) return;
  track_.header.stamp = stamp;
  track_pub_.publish(track_);
}

void BehaviorNode::publishCandidates(ros::Time stamp) {
  if (candidates_pub_.getNumSubscribers() == 0 || ranked_.empty() ||
      stack_->kind() != core::BehaviorKind::kTrenchFinder) {
    return;
  }
  const core::Blackboard& board = stack_->blackboard();
  const int n =
      stack_->trenchFinder().rank(board.pose, ranked_.data(), static_cast<int>(ranked_.size()));
  candidates_pub_.publish(candidateMarkers(ranked_.data(), n, params_.config.mission.cell_size_m,
                                           params_.odom_frame, stamp));
}

bool BehaviorNode::onGetMaps(trench_finder::GetBehaviorMaps::Request& /*req*/,
                             trench_finder::GetBehaviorMaps::Response& res) {
  fillBehaviorMaps(*stack_, params_.odom_frame, &res);
  return true;
}

bool BehaviorNode::writeMaps(std::string* error) const {
  return writeBehaviorMaps(params_.output_dir, stack_->adaptive().adaptiveMaps(), error);
}

}  // namespace trench_finder::ros1
