// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The simulator node: the headless runner's plant and recorder
// (mission/mission_plant.h, mission/mission_recorder.h) behind ROS topics,
// with the behavior node in the loop. It is the clock: it publishes /clock
// and stamps every message with sim time. Interface: README.md, "ROS nodes".
//
// Each step k (sim time t_k = k * period):
//   truth <- propagate with the behavior's latest command
//   publish /clock = t_k, the altimeter (when due), the navigation estimate
//   (odom), ground truth (map), tf map -> odom and odom -> base_link, and a
//   SimStatus for the step
//   lockstep:   wait for the BehaviorCommand and BehaviorState stamped t_k
//               (the behavior's tick for this step), then record the step;
//               when no answer came for ~republish_s (wall), publish the step's
//               /clock, altimeter, odom and SimStatus again, so that a behavior
//               node that died and restarted (respawn) rejoins the loop at this
//               step (messages it already had are duplicates it ignores);
//   free_run:   record with the latest BehaviorState received, and pace the
//               loop at ~speedup sim seconds per wall second (0: no pacing).
// At the end (duration, mission timer, grounding): ask the behavior for its
// maps (get_behavior_maps), write the headless runner's outputs, publish a
// final SimStatus with finished = true, exit (0, 3 when grounded, 1 error).
#pragma once

#include <ros/ros.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "trench_finder/BehaviorCommand.h"
#include "trench_finder/BehaviorState.h"
#include "trench_finder/core/drift_estimator.h"
#include "trench_finder/mission/mission_config.h"
#include "trench_finder/mission/mission_plant.h"
#include "trench_finder/mission/mission_recorder.h"
#include "trench_finder/mission/output_folder.h"
#include "trench_finder/sim/bathymetry.h"

namespace trench_finder::ros1 {

struct SimNodeParams {
  mission::MissionSpec spec;  ///< the mission file
  bool lockstep = true;
  double speedup = 10.0;  ///< free_run: sim s per wall s; 0 = as fast as possible
  double step_timeout_s = 10.0;
  double republish_s = 1.0;  ///< lockstep: wall s without an answer until a step is re-sent
  double startup_timeout_s = 30.0;
  std::string output_dir;
  std::string map_frame = "map";
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  std::string altimeter_frame = "altimeter";
};

/// Reads the private parameters and the mission file. False with one message per
/// problem in `*errors`, naming the parameter or the file, line and key.
[[nodiscard]] bool loadSimNodeParams(const ros::NodeHandle& pnh, SimNodeParams* out,
                                     std::vector<std::string>* errors);

class SimNode {
 public:
  /// `world`: loaded with mission::loadWorld(); must outlive the node.
  SimNode(const ros::NodeHandle& nh, const SimNodeParams& params, const sim::Bathymetry& world);
  ~SimNode();
  SimNode(const SimNode&) = delete;
  SimNode& operator=(const SimNode&) = delete;
  /// Runs the mission; returns the process exit code.
  int run();

 private:
  void onCommand(const trench_finder::BehaviorCommand::ConstPtr& msg);
  void onState(const trench_finder::BehaviorState::ConstPtr& msg);
  bool waitForBehavior();
  void publishStep(const mission::PlantStep& step, bool finished);
  void publishSensors(const mission::PlantStep& step);
  void publishStatus(const mission::PlantStep& step, bool finished);
  bool waitForTick(const mission::PlantStep& step);
  void takeTick(mission::BehaviorTick* tick);
  int finish(const std::string& error);

  ros::NodeHandle nh_;
  SimNodeParams params_;
  const sim::Bathymetry& world_;
  mission::MissionPlant plant_;
  std::unique_ptr<mission::MissionRecorder> recorder_;
  mission::OutputFolder folder_;
  ros::Publisher clock_pub_;
  ros::Publisher range_pub_;
  ros::Publisher odom_pub_;
  ros::Publisher truth_pub_;
  ros::Publisher status_pub_;
  ros::Subscriber command_sub_;
  ros::Subscriber state_sub_;
  struct Broadcasters;
  std::unique_ptr<Broadcasters> tf_;

  core::Command command_{};
  bool has_command_stamp_ = false;
  core::Time command_stamp_;
  bool has_state_stamp_ = false;
  core::Time state_stamp_;
  trench_finder::BehaviorState last_state_;
  /// The drift estimate as the last BehaviorState told it (drift.enabled), for the recorder's
  /// events and metrics (crossovers and rms are not on the wire: 0).
  core::DriftEstimate drift_;
  // Everything the behavior reported since the previous recorded step.
  std::vector<core::Detection> detections_;
  std::vector<core::SensedPoint> sensed_;
  std::vector<std::string> transitions_;
  ros::WallTime wall_start_;
  std::uint64_t states_received_ = 0;
  std::int64_t republished_steps_ = 0;  ///< lockstep steps sent again (waitForTick)
};

}  // namespace trench_finder::ros1
