// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/ros/conversions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "trench_finder/core/frames.h"

namespace trench_finder::ros1 {
namespace {

TEST(TimeConversion, GivenNanosecondTimesWhenRoundTrippedThenExact) {
  for (const std::int64_t ns : {0LL, 1LL, 999999999LL, 1000000000LL, 18000000000000LL + 7}) {
    EXPECT_EQ(toCoreTime(toRosTime(core::Time::fromNanoseconds(ns))).nanoseconds(), ns);
  }
}

TEST(OdometryConversion, GivenANavigationSampleWhenRoundTrippedThenPositionDepthSpeedExact) {
  core::NavigationSample nav;
  nav.stamp = core::Time::fromNanoseconds(1234567890123LL);
  nav.pose.position_m = core::Point2(712.345678901, -3.25);
  nav.pose.heading_rad = 2.9;
  nav.vehicle_depth_m = 1.75;
  nav.speed_mps = 0.987654321;
  const nav_msgs::Odometry msg = odometryFromNavigation(nav, "odom", "base_link");
  EXPECT_EQ(msg.header.frame_id, "odom");
  EXPECT_EQ(msg.child_frame_id, "base_link");
  EXPECT_DOUBLE_EQ(msg.pose.pose.position.z, -1.75);  // REP 103: z up
  core::NavigationSample back;
  ASSERT_TRUE(navigationFromOdometry(msg, &back));
  EXPECT_EQ(back.stamp.nanoseconds(), nav.stamp.nanoseconds());
  EXPECT_EQ(back.pose.position_m.x(), nav.pose.position_m.x());
  EXPECT_EQ(back.pose.position_m.y(), nav.pose.position_m.y());
  EXPECT_EQ(back.vehicle_depth_m, nav.vehicle_depth_m);
  EXPECT_EQ(back.speed_mps, nav.speed_mps);
}

TEST(OdometryConversion, GivenAnyHeadingWhenRoundTrippedThenEqualsTheHeadlessWireHeading) {
  // The headless runner feeds the behavior yawThroughQuaternion(heading); the ROS path must
  // give the very same double, or a lockstep run would drift from the headless one.
  for (double yaw = -3.14159; yaw < 3.1416; yaw += 0.0123) {
    core::NavigationSample nav;
    nav.pose.heading_rad = yaw;
    core::NavigationSample back;
    ASSERT_TRUE(navigationFromOdometry(odometryFromNavigation(nav, "odom", "base_link"), &back));
    EXPECT_EQ(back.pose.heading_rad, core::yawThroughQuaternion(yaw)) << yaw;
    EXPECT_NEAR(back.pose.heading_rad, yaw, 1e-12);
  }
}

TEST(OdometryConversion, GivenANaNFieldWhenConvertedThenRejected) {
  core::NavigationSample nav;
  nav_msgs::Odometry msg = odometryFromNavigation(nav, "odom", "base_link");
  msg.pose.pose.position.x = std::numeric_limits<double>::quiet_NaN();
  core::NavigationSample out;
  out.speed_mps = 42.0;
  EXPECT_FALSE(navigationFromOdometry(msg, &out));
  EXPECT_EQ(out.speed_mps, 42.0);  // untouched
  msg = odometryFromNavigation(nav, "odom", "base_link");
  msg.twist.twist.linear.x = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(navigationFromOdometry(msg, &out));
}

TEST(RangeConversion, GivenAValidSampleWhenRoundTrippedThenSinglePrecisionValue) {
  core::AltimeterSample a{core::Time::fromSeconds(3.2), 6.123456789, true};
  RangeDescription d;
  d.frame_id = "altimeter";
  d.max_range_m = 50.0;
  const sensor_msgs::Range msg = rangeFromAltimeter(a, d);
  EXPECT_EQ(msg.header.frame_id, "altimeter");
  EXPECT_EQ(msg.radiation_type, sensor_msgs::Range::ULTRASOUND);
  EXPECT_FLOAT_EQ(msg.max_range, 50.0F);
  core::AltimeterSample back;
  ASSERT_TRUE(altimeterFromRange(msg, &back));
  EXPECT_TRUE(back.valid);
  EXPECT_EQ(back.altitude_m, static_cast<double>(static_cast<float>(6.123456789)));
}

TEST(RangeConversion, GivenNoReturnWhenConvertedThenPlusInfinityAndBackInvalid) {
  core::AltimeterSample a{core::Time::fromSeconds(1.0), 0.0, false};
  const sensor_msgs::Range msg = rangeFromAltimeter(a, RangeDescription{});
  EXPECT_TRUE(std::isinf(msg.range) && msg.range > 0.0F);
  core::AltimeterSample back;
  ASSERT_TRUE(altimeterFromRange(msg, &back));
  EXPECT_FALSE(back.valid);
  sensor_msgs::Range close = msg;
  close.range = -std::numeric_limits<float>::infinity();  // REP 117: too close
  ASSERT_TRUE(altimeterFromRange(close, &back));
  EXPECT_FALSE(back.valid);
}

TEST(RangeConversion, GivenNaNRangeWhenConvertedThenRejected) {
  sensor_msgs::Range msg;
  msg.range = std::numeric_limits<float>::quiet_NaN();
  core::AltimeterSample out;
  EXPECT_FALSE(altimeterFromRange(msg, &out));
}

core::FeatureMaps sampleMaps(const core::GridGeometry& g) {
  core::FeatureMaps maps;
  maps.init(g);
  for (int k = 0; k < 300; ++k) (void)maps.markVisited(core::Cell{3, 2});
  (void)maps.markVisited(core::Cell{0, 0});
  (void)maps.markFeature(core::Cell{3, 2});
  (void)maps.markFeature(core::Cell{7, 4});  // unvisited: becomes visited once
  return maps;
}

TEST(GridConversion, GivenMapsWhenPublishedThenGridLayoutMatchesTheCoreIndexOrder) {
  const core::GridGeometry g(core::Box2{200.0, 200.0, 300.0, 260.0}, 10.0);
  const core::FeatureMaps maps = sampleMaps(g);
  const nav_msgs::OccupancyGrid grid = featureGrid(maps, "odom", ros::Time(5, 0));
  EXPECT_EQ(grid.info.width, 10u);
  EXPECT_EQ(grid.info.height, 6u);
  EXPECT_FLOAT_EQ(grid.info.resolution, 10.0F);
  EXPECT_DOUBLE_EQ(grid.info.origin.position.x, 200.0);
  EXPECT_DOUBLE_EQ(grid.info.origin.position.y, 200.0);
  EXPECT_EQ(grid.data[static_cast<std::size_t>(g.index({3, 2}))], 100);
  EXPECT_EQ(grid.data[static_cast<std::size_t>(g.index({7, 4}))], 100);
  EXPECT_EQ(grid.data[0], 0);   // visited, no feature
  EXPECT_EQ(grid.data[1], -1);  // never sensed
  const nav_msgs::OccupancyGrid visited = visitedGrid(maps, "odom", ros::Time(5, 0));
  EXPECT_EQ(visited.data[static_cast<std::size_t>(g.index({3, 2}))], 100);  // saturated
  EXPECT_EQ(visited.data[1], 0);
  EXPECT_GT(visited.data[0], 0);
}

TEST(GridConversion, GivenPublishedMapsWhenRebuiltThenCountsAndFeaturesEqual) {
  const core::GridGeometry g(core::Box2{200.0, 200.0, 300.0, 260.0}, 10.0);
  const core::FeatureMaps maps = sampleMaps(g);
  core::FeatureMaps back;
  std::string error;
  ASSERT_TRUE(mapsFromMessages(featureGrid(maps, "odom", ros::Time(1, 0)), visitCounts(maps), g,
                               &back, &error))
      << error;
  EXPECT_EQ(back.visitLayer(), maps.visitLayer());
  EXPECT_EQ(back.featureLayer(), maps.featureLayer());
  EXPECT_EQ(back.featureCount(), 2);
  EXPECT_EQ(back.visitedCount(), maps.visitedCount());
}

TEST(GridConversion, GivenMapsOfAnotherGridWhenRebuiltThenAnErrorNamesBothSizes) {
  const core::GridGeometry g(core::Box2{200.0, 200.0, 300.0, 260.0}, 10.0);
  const core::GridGeometry other(core::Box2{0.0, 0.0, 50.0, 50.0}, 10.0);
  const core::FeatureMaps maps = sampleMaps(g);
  core::FeatureMaps back;
  std::string error;
  EXPECT_FALSE(mapsFromMessages(featureGrid(maps, "odom", ros::Time(1, 0)), visitCounts(maps),
                                other, &back, &error));
  EXPECT_NE(error.find("10 x 6"), std::string::npos) << error;
  EXPECT_NE(error.find("5 x 5"), std::string::npos) << error;
}

TEST(CandidateMarkers, GivenRankedCandidatesWhenConvertedThenDeleteAllThenOneSphereEachInRank) {
  core::RankedCandidate ranked[3];
  for (int i = 0; i < 3; ++i) ranked[i].centre_m = core::Point2(10.0 * i, 5.0);
  const auto array = candidateMarkers(ranked, 3, 10.0, "odom", ros::Time(2, 0));
  ASSERT_EQ(array.markers.size(), 4u);
  EXPECT_EQ(array.markers[0].action, visualization_msgs::Marker::DELETEALL);
  for (int i = 0; i < 3; ++i) {
    const auto& m = array.markers[static_cast<std::size_t>(i + 1)];
    EXPECT_EQ(m.id, i);
    EXPECT_EQ(m.header.frame_id, "odom");
    EXPECT_DOUBLE_EQ(m.pose.position.x, 10.0 * i);
  }
  EXPECT_GT(array.markers[1].color.g, array.markers[3].color.g);  // best is greenest
}

}  // namespace
}  // namespace trench_finder::ros1
