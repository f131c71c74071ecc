// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The ROS edge: ROS messages to core structs and back. Frames follow REP 103
// (ENU: x = East, y = North, z = Up; yaw counter-clockwise from East) and
// REP 105 (map -> odom -> base_link), which is also the core's frame, so
// positions pass through unchanged; the only conversions are
//   depth (positive down)  <->  z (positive up):   z = -depth_m
//   heading (ENU yaw)      <->  orientation quaternion (core/frames.h)
//   core::Time (int64 ns)  <->  ros::Time (sec, nsec), exact
// An altimeter return is sensor_msgs/Range: range in metres (float32), +inf
// for "no return" and -inf for "too close" (REP 117), NaN for an erroneous
// reading.
#pragma once

#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>
#include <sensor_msgs/Range.h>
#include <visualization_msgs/MarkerArray.h>

#include <cstdint>
#include <string>
#include <vector>

#include "trench_finder/core/grid_map.h"
#include "trench_finder/core/samples.h"
#include "trench_finder/core/time.h"
#include "trench_finder/core/waypoint_ranker.h"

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

}  // namespace trench_finder::ros1
