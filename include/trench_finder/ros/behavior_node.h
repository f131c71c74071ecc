// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The behavior node: the core's BehaviorStack behind ROS topics. Thin: it
// converts messages (conversions.h), gates them (input_gate.h), ticks the
// stack at its fixed rate and publishes what the stack decided. It links the
// core and the config layer only (behavior_files.h for its files). Interface
// (parameters, topics, frames): README.md, "ROS nodes".
//
// Time modes:
//   free-running  a ros::Timer at the arbiter's period (ROS time: wall time
//                 on a vehicle, /clock in simulation) ticks the stack with the
//                 sensor messages received so far;
//   lockstep      (~lockstep: true) one tick per sim_status message of the
//                 simulator node, once that step's odometry (and altimeter
//                 message, when the status says one was published) have
//                 arrived, whatever order the topics deliver them in; the
//                 tick time is the step's stamp. This reproduces the headless
//                 runner's closed loop exactly.
//
// Checkpoints (~checkpoint_path; checkpoint_file.h): every ~checkpoint_interval_s
// of tick time the stack is saved into a buffer allocated at start and written
// atomically. In lockstep the checkpoint of a tick is written when the next step
// arrives (the simulator has then received that tick's command, so a restarted
// node never resumes at a step the simulator is still waiting for). A node that
// starts with a checkpoint at the path restores it at its first tick (before
// that tick's samples are fed), when the tick is not earlier than the
// checkpoint; BehaviorState says `resumed`.
#pragma once

#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <sensor_msgs/Range.h>

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "trench_finder/BehaviorState.h"
#include "trench_finder/GetBehaviorMaps.h"
#include "trench_finder/SimStatus.h"
#include "trench_finder/core/behavior_stack.h"
#include "trench_finder/core/command.h"
#include "trench_finder/core/config.h"
#include "trench_finder/core/frames.h"
#include "trench_finder/core/waypoint_ranker.h"
#include "trench_finder/ros/checkpoint_file.h"
#include "trench_finder/ros/input_gate.h"

namespace trench_finder::ros1 {

struct BehaviorNodeParams {
  core::TrenchFinderConfig config;
  std::string config_source;  ///< where the config came from, for the log
  bool lockstep = false;
  std::string odom_frame = "odom";
  std::string altimeter_frame = "altimeter";
  double max_sample_age_s = 1.0;
  double map_publish_period_s = 5.0;
  double track_publish_period_s = 5.0;
  double track_spacing_s = 5.0;
  int candidate_markers = 50;
  std::string output_dir;
  std::string checkpoint_path;  ///< "" = no checkpoints
  double checkpoint_interval_s = 60.0;
};

/// Reads the private parameters of `pnh` (see README). False with one message per
/// problem in `*errors`, each naming the parameter or configuration key.
[[nodiscard]] bool loadBehaviorNodeParams(const ros::NodeHandle& pnh, BehaviorNodeParams* out,
                                          std::vector<std::string>* errors);

class BehaviorNode {
 public:
  BehaviorNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh,
               const BehaviorNodeParams& params);

  /// Writes feature_map.csv and visitation_map.csv into params.output_dir (the node calls
  /// it on shutdown; behavior_files.h). False with `*error` when a file cannot be written.
  bool writeMaps(std::string* error) const;

  [[nodiscard]] const core::BehaviorStack& stack() const { return *stack_; }

 private:
  void onOdometry(const nav_msgs::Odometry::ConstPtr& msg);
  void onRange(const sensor_msgs::Range::ConstPtr& msg);
  void onSimStatus(const trench_finder::SimStatus::ConstPtr& msg);
  void onTimer(const ros::TimerEvent& event);
  bool onGetMaps(trench_finder::GetBehaviorMaps::Request& req,
                 trench_finder::GetBehaviorMaps::Response& res);

  void tryLockstepTick();
  void feedPending(core::Time upto);
  /// Free-running: the samples that arrive before the first tick wait in pending_* while a
  /// checkpoint is to be restored at that tick (the restore would overwrite them).
  [[nodiscard]] bool holdingSamples() const {
    return first_tick_ && checkpoint_ && checkpoint_->hasPending();
  }
  void resumeAtFirstTick(core::Time now);
  void writeCheckpoint();
  void tick(core::Time now);
  void publishTick(const core::ArbiterResult& result, ros::Time stamp);
  void publishMaps(ros::Time stamp);
  void publishTrack(ros::Time stamp);
  void publishCandidates(ros::Time stamp);
  [[nodiscard]] InputCounters counters() const;
  static bool warnNow(ros::WallTime* last);

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  BehaviorNodeParams params_;
  std::unique_ptr<core::BehaviorStack> stack_;
  InputGate odom_gate_;
  InputGate range_gate_;
  std::uint64_t rejected_by_core_ = 0;
  // Checkpoints (null without ~checkpoint_path).
  std::unique_ptr<CheckpointFile> checkpoint_;
  std::uint64_t config_tag_ = 0;
  bool first_tick_ = true;       ///< the next tick is the first: restore a checkpoint then
  bool checkpoint_due_ = false;  ///< lockstep: write at the next step
  bool resumed_ = false;
  core::Time resumed_from_;
  bool logged_checkpoint_cost_ = false;
  ros::WallTime last_checkpoint_error_;

  ros::Subscriber odom_sub_;
  ros::Subscriber range_sub_;
  ros::Subscriber status_sub_;
  ros::Publisher command_pub_;
  ros::Publisher state_pub_;
  ros::Publisher waypoint_pub_;
  ros::Publisher feature_map_pub_;
  ros::Publisher visited_map_pub_;
  ros::Publisher candidates_pub_;
  ros::Publisher track_pub_;
  ros::ServiceServer maps_srv_;
  ros::Timer timer_;

  // Lockstep: accepted samples waiting for their step.
  std::deque<core::NavigationSample> pending_nav_;
  std::deque<core::AltimeterSample> pending_alt_;
  bool has_nav_arrival_ = false;  ///< latest stamp that arrived, accepted or not
  core::Time nav_arrival_;
  bool has_alt_arrival_ = false;
  core::Time alt_arrival_;
  bool has_step_ = false;
  core::Time step_time_;
  bool step_expects_altimeter_ = false;

  core::Command last_command_{};
  bool has_ticked_ = false;
  core::Time last_tick_;
  ros::WallTime last_odom_warning_;
  ros::WallTime last_range_warning_;
  ros::WallTime last_tick_warning_;
  trench_finder::BehaviorState state_msg_;
  nav_msgs::Path track_;
  std::vector<core::RankedCandidate> ranked_;
  bool published_maps_ = false;
  core::Time last_map_publish_;
  core::Time last_track_publish_;
  core::Time last_track_pose_;
  bool has_track_pose_ = false;
};

}  // namespace trench_finder::ros1
