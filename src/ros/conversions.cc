// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/ros/conversions.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "trench_finder/core/frames.h"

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

}  // namespace trench_finder::ros1
