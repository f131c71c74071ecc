// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The ROS edge: ROS messages to core structs and back, and every message the
// nodes fill from core types (the nodes only call these). Frames follow
// REP 103 (ENU: x = East, y = North, z = Up; yaw counter-clockwise from East)
// and REP 105 (map -> odom -> base_link), which is also the core's frame, so
// positions pass through unchanged; the only conversions are
//   depth (positive down)  <->  z (positive up):   z = -depth_m
//   heading (ENU yaw)      <->  orientation quaternion (core/frames.h)
//   core::Time (int64 ns)  <->  ros::Time (sec, nsec), exact
// The paper's [North, East] positions and compass headings never reach this
// layer: the config and mission loaders convert them on reading, in the one
// place that does so (core/frames.h: fromNorthEast, yawFromCompass).
// An altimeter return is sensor_msgs/Range: range in metres (float32), +inf
// for "no return" and -inf for "too close" (REP 117), NaN for an erroneous
// reading.
//
// Only the core, the standard library and ROS messages: the behavior node
// links this without the simulator or the mission layer.
#pragma once

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Transform.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>
#include <sensor_msgs/Range.h>
#include <visualization_msgs/MarkerArray.h>

#include <cstdint>
#include <string>
#include <vector>

#include "trench_finder/BehaviorCommand.h"
#include "trench_finder/BehaviorState.h"
#include "trench_finder/GetBehaviorMaps.h"
#include "trench_finder/core/arbiter.h"
#include "trench_finder/core/behavior_stack.h"
#include "trench_finder/core/command.h"
#include "trench_finder/core/config.h"
#include "trench_finder/core/contour_tracker.h"
#include "trench_finder/core/grid_map.h"
#include "trench_finder/core/samples.h"
#include "trench_finder/core/time.h"
#include "trench_finder/core/waypoint_ranker.h"
#include "trench_finder/ros/input_gate.h"

namespace trench_finder::ros1 {

[[nodiscard]] core::Time toCoreTime(const ros::Time& t);
[[nodiscard]] ros::Time toRosTime(core::Time t);

/// The navigation estimate carried by an Odometry message (pose in its header frame).
/// Returns false when a used field is not finite (then `*out` is unchanged).
[[nodiscard]] bool navigationFromOdometry(const nav_msgs::Odometry& msg,
                                          core::NavigationSample* out);
/// An Odometry message: pose in `frame_id`, twist (speed along x) in `child_frame_id`.
[[nodiscard]] nav_msgs::Odometry odometryFromNavigation(const core::NavigationSample& nav,
                                                        const std::string& frame_id,
                                                        const std::string& child_frame_id);

/// The altimeter sample of a Range message: +inf or -inf (no return / too close) give
/// valid = false. Returns false for NaN (an erroneous reading; `*out` unchanged).
[[nodiscard]] bool altimeterFromRange(const sensor_msgs::Range& msg, core::AltimeterSample* out);

struct RangeDescription {
  std::string frame_id = "altimeter";
  double field_of_view_rad = 0.1;
  double min_range_m = 0.0;
  double max_range_m = 50.0;
};
/// A Range message for a sample: range = altitude (float32), +inf when not valid.
[[nodiscard]] sensor_msgs::Range rangeFromAltimeter(const core::AltimeterSample& sample,
                                                    const RangeDescription& description);

/// The feature map as an OccupancyGrid: 100 = feature cell, 0 = visited, -1 = never sensed.
/// Cell (col, row) is data[row * width + col], row 0 at the south edge, origin at the
/// zone's south-west corner: the core's GridGeometry index order, unchanged.
[[nodiscard]] nav_msgs::OccupancyGrid featureGrid(const core::FeatureMaps& maps,
                                                  const std::string& frame_id, ros::Time stamp);
/// The visitation map for viewing: 0 never sensed, else 1 + 99 * min(count, 20) / 20
/// (saturates at 20 samples); the exact counts: visitCounts().
[[nodiscard]] nav_msgs::OccupancyGrid visitedGrid(const core::FeatureMaps& maps,
                                                  const std::string& frame_id, ros::Time stamp);
[[nodiscard]] std::vector<std::uint16_t> visitCounts(const core::FeatureMaps& maps);

/// Rebuilds maps on `geometry` from a featureGrid() and visitCounts(): false with
/// `*error` when the sizes or the placement do not match the geometry.
[[nodiscard]] bool mapsFromMessages(const nav_msgs::OccupancyGrid& feature_grid,
                                    const std::vector<std::uint16_t>& visit_counts,
                                    const core::GridGeometry& geometry, core::FeatureMaps* out,
                                    std::string* error);

/// Ranked candidates as markers: one sphere per candidate (id = rank, best first, green
/// to red by rank) and a DELETEALL first so that stale markers disappear.
[[nodiscard]] visualization_msgs::MarkerArray candidateMarkers(const core::RankedCandidate* ranked,
                                                               int count, double cell_size_m,
                                                               const std::string& frame_id,
                                                               ros::Time stamp);

// ---------------------------------------------------------------------------
// Frames (REP 105): the transforms of the tf tree.
// ---------------------------------------------------------------------------

/// The pose of a frame at `pose` (x, y in the parent frame, ENU yaw) and `depth_m` below the
/// surface (z = -depth_m): odom -> base_link from the navigation estimate, or map -> base_link
/// from the truth.
[[nodiscard]] geometry_msgs::Transform poseTransform(const core::Pose2& pose, double depth_m);

/// map -> odom: the navigation error, the transform T with T * (odom -> base_link) =
/// (map -> base_link), from the true pose and the estimate (both in the core's ENU frame,
/// depths positive down). Identity when the estimate is the truth.
[[nodiscard]] geometry_msgs::Transform mapToOdom(const core::Pose2& truth, double truth_depth_m,
                                                 const core::Pose2& estimate,
                                                 double estimate_depth_m);

/// base_link -> altimeter (static): the altimeter looks down, its +x axis (the
/// sensor_msgs/Range axis) along the body's -z (a +90 degree pitch about y).
[[nodiscard]] geometry_msgs::Transform altimeterMount();

[[nodiscard]] geometry_msgs::TransformStamped stampedTransform(
    const geometry_msgs::Transform& transform, const std::string& parent, const std::string& child,
    ros::Time stamp);

// ---------------------------------------------------------------------------
// The behavior node's messages, filled from core types.
// ---------------------------------------------------------------------------

/// The configured search pattern's name (BehaviorState.search_mode).
[[nodiscard]] const char* searchModeName(core::SearchMode mode);

/// The command of a tick: `command` (the last one when the tick had none: `result.has_command`
/// false leaves behavior "" and priority 0).
[[nodiscard]] trench_finder::BehaviorCommand commandMessage(const core::Command& command,
                                                            const core::ArbiterResult& result,
                                                            const std::string& frame_id,
                                                            ros::Time stamp);

/// A track pose (nav_msgs/Path entry) at the blackboard's navigation estimate.
[[nodiscard]] geometry_msgs::PoseStamped trackPose(const core::Blackboard& board,
                                                   const std::string& frame_id, ros::Time stamp);

/// Everything the node counts about its inputs, for BehaviorState.
struct InputStatus {
  InputCounters gate;                  ///< the input gates (both topics)
  std::uint64_t rejected_by_core = 0;  ///< refused by the stack's sensor processing
};

/// BehaviorState after a tick of `stack` that gave `result`. Fills every field, the
/// predictive tracker's too (core/contour_tracker.h; zeros unless trench_finder runs with
/// planner.tracking predictive). `*out` is reused from tick to tick (its vectors keep their
/// capacity).
void fillBehaviorState(const core::BehaviorStack& stack, const core::ArbiterResult& result,
                       const InputStatus& inputs, const std::string& frame_id, ros::Time stamp,
                       trench_finder::BehaviorState* out);

/// The predictive tracker's counters a BehaviorState carries (fillBehaviorState), for the
/// simulator's metrics.json (tracker_*, when `state.tracker_enabled`).
[[nodiscard]] core::ContourTrackerCounters trackerCounters(
    const trench_finder::BehaviorState& state);

/// The get_behavior_maps answer: the maps, the candidates left (GridGeometry::index, list
/// order; trench_finder only) and the adaptive behavior's end-of-mission summary.
void fillBehaviorMaps(const core::BehaviorStack& stack, const std::string& frame_id,
                      trench_finder::GetBehaviorMaps::Response* out);

}  // namespace trench_finder::ros1
