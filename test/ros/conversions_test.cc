// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/ros/conversions.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "trench_finder/core/frames.h"
#include "trench_finder/mission/mission_config.h"
#include "trench_finder/mission/mission_outputs.h"
#include "trench_finder/mission/mission_runner.h"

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

// --- Frames (REP 103 / REP 105) ---------------------------------------------------------------

Eigen::Isometry3d toEigen(const geometry_msgs::Transform& t) {
  const Eigen::Quaterniond q(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z);
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = q.normalized().toRotationMatrix();
  out.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  return out;
}

TEST(FrameConversion, GivenAHeadingNorthWhenConvertedThenTheBodyXAxisPointsAlongPlusY) {
  // REP 103: ENU, yaw counter-clockwise from East. Heading North (pi/2) is +y; East (0) +x.
  core::Pose2 pose;
  pose.position_m = core::fromNorthEast(30.0, 10.0);  // the paper's [N, E]: x = E, y = N
  pose.heading_rad = core::yawFromCompass(0.0);       // compass North
  const Eigen::Isometry3d t = toEigen(poseTransform(pose, 4.0));
  EXPECT_NEAR(t.translation().x(), 10.0, 1e-12);
  EXPECT_NEAR(t.translation().y(), 30.0, 1e-12);
  EXPECT_NEAR(t.translation().z(), -4.0, 1e-12);  // 4 m deep is z = -4
  const Eigen::Vector3d forward = t.linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(forward.x(), 0.0, 1e-12);
  EXPECT_NEAR(forward.y(), 1.0, 1e-12);
  EXPECT_NEAR(forward.z(), 0.0, 1e-12);
  // Compass East (90 degrees clockwise from North) is ENU yaw 0: body x along +x.
  pose.heading_rad = core::yawFromCompass(core::kPi / 2.0);
  const Eigen::Vector3d east =
      toEigen(poseTransform(pose, 0.0)).linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(east.x(), 1.0, 1e-12);
  EXPECT_NEAR(east.y(), 0.0, 1e-12);
}

TEST(FrameConversion, GivenTruthAndEstimateWhenMapToOdomComposedWithTheEstimateThenTheTruth) {
  // REP 105: map -> odom -> base_link is the true pose; odom -> base_link the estimate.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-2000.0, 2000.0);
  std::uniform_real_distribution<double> yaw(-core::kPi, core::kPi);
  std::uniform_real_distribution<double> depth(0.0, 20.0);
  for (int i = 0; i < 200; ++i) {
    core::Pose2 truth;
    truth.position_m = core::Point2(pos(rng), pos(rng));
    truth.heading_rad = yaw(rng);
    core::Pose2 estimate;
    estimate.position_m = core::Point2(pos(rng), pos(rng));
    estimate.heading_rad = yaw(rng);
    const double truth_depth = depth(rng);
    const double estimate_depth = depth(rng);
    const Eigen::Isometry3d map_odom =
        toEigen(mapToOdom(truth, truth_depth, estimate, estimate_depth));
    const Eigen::Isometry3d odom_base = toEigen(poseTransform(estimate, estimate_depth));
    const Eigen::Isometry3d map_base = toEigen(poseTransform(truth, truth_depth));
    const Eigen::Isometry3d composed = map_odom * odom_base;
    EXPECT_LT((composed.translation() - map_base.translation()).norm(), 1e-9) << i;
    EXPECT_LT((composed.linear() - map_base.linear()).norm(), 1e-12) << i;
  }
}

TEST(FrameConversion, GivenPerfectNavigationWhenMapToOdomThenIdentity) {
  core::Pose2 p;
  p.position_m = core::Point2(712.5, -40.25);
  p.heading_rad = 2.5;
  const geometry_msgs::Transform t = mapToOdom(p, 3.0, p, 3.0);
  EXPECT_NEAR(t.translation.x, 0.0, 1e-9);
  EXPECT_NEAR(t.translation.y, 0.0, 1e-9);
  EXPECT_EQ(t.translation.z, 0.0);
  EXPECT_EQ(t.rotation.w, 1.0);
  EXPECT_EQ(t.rotation.z, 0.0);
}

TEST(FrameConversion, GivenAPureHeadingErrorWhenMapToOdomThenARotationAboutTheOrigin) {
  // Estimate at (100, 0) facing East, truth at (0, 100) facing North: odom is map turned by
  // +90 degrees about the origin, no translation.
  core::Pose2 estimate;
  estimate.position_m = core::Point2(100.0, 0.0);
  core::Pose2 truth;
  truth.position_m = core::Point2(0.0, 100.0);
  truth.heading_rad = core::kPi / 2.0;
  const geometry_msgs::Transform t = mapToOdom(truth, 0.0, estimate, 0.0);
  EXPECT_NEAR(t.translation.x, 0.0, 1e-9);
  EXPECT_NEAR(t.translation.y, 0.0, 1e-9);
  EXPECT_NEAR(t.rotation.w, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(t.rotation.z, std::sqrt(0.5), 1e-12);
}

TEST(FrameConversion, GivenTheAltimeterMountWhenAppliedThenTheRangeAxisPointsDown) {
  // sensor_msgs/Range measures along the sensor's +x: it must be the body's -z.
  const Eigen::Vector3d axis = toEigen(altimeterMount()).linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(axis.x(), 0.0, 1e-12);
  EXPECT_NEAR(axis.y(), 0.0, 1e-12);
  EXPECT_NEAR(axis.z(), -1.0, 1e-12);
  const geometry_msgs::TransformStamped s =
      stampedTransform(altimeterMount(), "base_link", "altimeter", ros::Time(0));
  EXPECT_EQ(s.header.frame_id, "base_link");
  EXPECT_EQ(s.child_frame_id, "altimeter");
}

// --- The behavior node's messages --------------------------------------------------------------

// A bundled mission (config/missions/NAME.yaml) with `overrides`, run by the headless runner:
// a stack in a real mid-mission state.
struct RanMission {
  mission::MissionSpec config;
  sim::Bathymetry world;
  std::unique_ptr<mission::MissionRunner> runner;
};

std::unique_ptr<RanMission> runMission(const std::string& name,
                                       std::vector<std::pair<std::string, std::string>> ov) {
  auto m = std::make_unique<RanMission>();
  const mission::MissionLoadResult loaded = mission::loadMission(
      std::string(TRENCH_FINDER_SOURCE_DIR) + "/config/missions/" + name + ".yaml", ov);
  EXPECT_TRUE(loaded.ok()) << (loaded.errors.empty() ? "" : loaded.errors.front());
  m->config = loaded.config;
  std::string error;
  EXPECT_TRUE(mission::loadWorld(m->config.world, &m->world, &error)) << error;
  m->runner = std::make_unique<mission::MissionRunner>(m->config, m->world);
  (void)m->runner->run();
  return m;
}

std::unique_ptr<RanMission> runMission1(std::vector<std::pair<std::string, std::string>> ov) {
  return runMission("mission1", std::move(ov));
}

TEST(BehaviorStateConversion,
     GivenThePredictiveTrackerMidMissionWhenFilledThenItsStatusAndCounters) {
  const auto m =
      runMission1({{"duration_s", "3600"}, {"behavior.overrides.planner.tracking", "predictive"}});
  const core::BehaviorStack& stack = m->runner->stack();
  const core::ContourTracker& tracker = stack.trenchFinder().tracker();
  const core::ContourTrackerCounters& k = tracker.counters();
  ASSERT_GT(k.aims, 0U) << "the tracker never aimed in an hour of Mission 1";
  ASSERT_GT(k.lines_started, 0U);

  core::ArbiterResult r;
  r.has_command = true;
  r.winner_name = "trench_finder";
  r.winner_priority = 5;
  InputStatus inputs;
  inputs.gate.accepted = 11;
  inputs.gate.stale = 1;
  inputs.gate.out_of_order = 2;
  inputs.gate.not_finite = 3;
  inputs.gate.wrong_frame = 4;
  inputs.rejected_by_core = 5;
  trench_finder::BehaviorState s;
  fillBehaviorState(stack, r, inputs, "odom", ros::Time(3600, 0), &s);

  EXPECT_TRUE(s.tracker_enabled);
  EXPECT_EQ(s.tracking, stack.trenchFinder().status().tracking);
  EXPECT_EQ(s.tracker_filling_hole, tracker.fillingHole());
  EXPECT_EQ(s.tracker_last_end, core::toString(tracker.lastEnd()));
  EXPECT_EQ(s.tracker_holes, static_cast<std::uint32_t>(tracker.holeCount()));
  // The counters as metrics.json reports them (mission::productsOf -> tracker_*).
  const mission::BehaviorProducts p = mission::productsOf(stack);
  ASSERT_TRUE(p.has_tracker);
  EXPECT_EQ(s.tracker_lines_started, p.tracker.lines_started);
  EXPECT_EQ(s.tracker_aims, p.tracker.aims);
  EXPECT_EQ(s.tracker_tracked_crossings, p.tracker.tracked_crossings);
  EXPECT_EQ(s.tracker_aims_overrun, p.tracker.aims_overrun);
  EXPECT_EQ(s.tracker_repeat_detections, p.tracker.repeat_detections);
  EXPECT_EQ(s.tracker_lost, p.tracker.lost);
  EXPECT_EQ(s.tracker_mapped_ahead, p.tracker.mapped_ahead);
  EXPECT_EQ(s.tracker_zone_edge, p.tracker.zone_edge);
  EXPECT_EQ(s.tracker_jumps, p.tracker.jumps);
  EXPECT_EQ(s.tracker_holes_found, p.tracker.holes_found);
  EXPECT_EQ(s.tracker_holes_dropped, p.tracker.holes_dropped);
  EXPECT_EQ(s.tracker_holes_visited, p.tracker.holes_visited);
  EXPECT_EQ(s.tracker_holes_filled, p.tracker.holes_filled);
  // ... and back, as the simulator node reads them for metrics.json.
  const core::ContourTrackerCounters back = trackerCounters(s);
  EXPECT_EQ(back.lines_started, k.lines_started);
  EXPECT_EQ(back.aims, k.aims);
  EXPECT_EQ(back.tracked_crossings, k.tracked_crossings);
  EXPECT_EQ(back.aims_overrun, k.aims_overrun);
  EXPECT_EQ(back.repeat_detections, k.repeat_detections);
  EXPECT_EQ(back.lost, k.lost);
  EXPECT_EQ(back.mapped_ahead, k.mapped_ahead);
  EXPECT_EQ(back.zone_edge, k.zone_edge);
  EXPECT_EQ(back.jumps, k.jumps);
  EXPECT_EQ(back.holes_found, k.holes_found);
  EXPECT_EQ(back.holes_dropped, k.holes_dropped);
  EXPECT_EQ(back.holes_visited, k.holes_visited);
  EXPECT_EQ(back.holes_filled, k.holes_filled);

  // The fields from before the tracker, unchanged.
  EXPECT_EQ(s.header.frame_id, "odom");
  EXPECT_EQ(s.header.stamp.sec, 3600U);
  EXPECT_EQ(s.state, p.final_state);
  EXPECT_EQ(s.search_mode, "spiral");
  EXPECT_EQ(s.adaptive_behavior, "trench_finder");
  EXPECT_EQ(s.feature_cells, static_cast<std::uint32_t>(p.maps.featureCount()));
  EXPECT_EQ(s.visited_cells, static_cast<std::uint32_t>(p.maps.visitedCount()));
  EXPECT_EQ(s.candidate_count, static_cast<std::uint32_t>(p.candidates.size()));
  EXPECT_EQ(s.abandoned_candidates, static_cast<std::uint64_t>(p.abandoned_candidates));
  EXPECT_EQ(s.winner, "trench_finder");
  EXPECT_EQ(s.winner_priority, 5);
  EXPECT_EQ(s.accepted_samples, 11U);
  EXPECT_EQ(s.rejected_stale, 1U);
  EXPECT_EQ(s.rejected_out_of_order, 2U);
  EXPECT_EQ(s.rejected_not_finite, 3U);
  EXPECT_EQ(s.rejected_wrong_frame, 4U);
  EXPECT_EQ(s.rejected_by_core, 5U);
  EXPECT_EQ(s.mission_complete, stack.missionTimer().expired());
  EXPECT_EQ(s.detections.size(), static_cast<std::size_t>(stack.blackboard().detection_count));
  EXPECT_EQ(s.sensed.size(), static_cast<std::size_t>(stack.blackboard().sensed_count));
}

TEST(BehaviorStateConversion, GivenThePaperPlannerOrABaselineWhenFilledThenNoTrackerStatus) {
  for (const char* kind : {"trench_finder", "lawnmower"}) {
    const auto m = runMission1({{"duration_s", "900"},
                                {"behavior.overrides.planner.tracking", "paper"},
                                {"behavior.overrides.adaptive.kind", kind}});
    trench_finder::BehaviorState s;
    s.tracker_aims = 99;  // reused messages are overwritten
    fillBehaviorState(m->runner->stack(), core::ArbiterResult{}, InputStatus{}, "odom",
                      ros::Time(900, 0), &s);
    EXPECT_FALSE(s.tracker_enabled) << kind;
    EXPECT_FALSE(s.tracking) << kind;
    EXPECT_EQ(s.tracker_last_end, "") << kind;
    EXPECT_EQ(s.tracker_aims, 0U) << kind;
    EXPECT_EQ(s.tracker_lines_started, 0U) << kind;
    EXPECT_EQ(s.adaptive_behavior, std::string(m->runner->stack().adaptive().name())) << kind;
    EXPECT_EQ(s.winner, "");
  }
}

TEST(BehaviorStateConversion, GivenTheShallowLayerAndTheAnticipationWhenFilledThenMetricsCounts) {
  // Two hours of Mission 1 with both on (mission1.yaml turns them off, as the paper's vehicle)
  // and a minimum altitude of 3.2 m, so that the basin's banks (>= 5 m deep where Mission 1
  // goes) turn the vehicle away: measured 8 triggers, all anticipated, 72 cells learned.
  const auto on = runMission1({{"duration_s", "7200"},
                               {"behavior.overrides.safety.learned_shallow", "true"},
                               {"behavior.overrides.safety.shoaling_lookahead_s", "10"},
                               {"behavior.overrides.safety.min_altitude_m", "3.2"},
                               {"behavior.overrides.safety.min_altitude_release_m", "3.7"}});
  trench_finder::BehaviorState s;
  fillBehaviorState(on->runner->stack(), core::ArbiterResult{}, InputStatus{}, "odom",
                    ros::Time(7200, 0), &s);
  const mission::BehaviorProducts p = mission::productsOf(on->runner->stack());
  ASSERT_TRUE(p.has_learned_shallow);
  ASSERT_TRUE(p.has_shoaling_anticipation);
  ASSERT_GT(p.min_altitude_triggers, 0) << "no bank met in two hours of Mission 1";
  ASSERT_GT(p.shallow_cells, 0);
  EXPECT_TRUE(s.learned_shallow);
  EXPECT_EQ(static_cast<std::int64_t>(s.shallow_cells), p.shallow_cells);
  EXPECT_EQ(static_cast<std::int64_t>(s.shallow_skips), p.shallow_skips);
  EXPECT_TRUE(s.shoaling_anticipation);
  EXPECT_EQ(static_cast<std::int64_t>(s.min_altitude_triggers), p.min_altitude_triggers);
  EXPECT_EQ(static_cast<std::int64_t>(s.min_altitude_anticipated), p.min_altitude_anticipated);

  const auto off = runMission1({{"duration_s", "900"}});
  s.shallow_cells = 7;  // reused messages are overwritten
  fillBehaviorState(off->runner->stack(), core::ArbiterResult{}, InputStatus{}, "odom",
                    ros::Time(900, 0), &s);
  EXPECT_FALSE(s.learned_shallow);
  EXPECT_EQ(s.shallow_cells, 0U);
  EXPECT_FALSE(s.shoaling_anticipation);
}

TEST(BehaviorMapsConversion, GivenAStackWhenFilledThenTheHeadlessRunnersProducts) {
  const auto m = runMission1({{"duration_s", "1800"}});
  const core::BehaviorStack& stack = m->runner->stack();
  trench_finder::GetBehaviorMaps::Response res;
  fillBehaviorMaps(stack, "odom", &res);
  const mission::BehaviorProducts p = mission::productsOf(stack);
  ASSERT_GT(p.maps.featureCount(), 0);
  EXPECT_EQ(res.visit_counts, p.maps.visitLayer());
  EXPECT_EQ(std::vector<int>(res.candidates.begin(), res.candidates.end()), p.candidates);
  EXPECT_EQ(res.state, p.final_state);
  EXPECT_EQ(res.adaptive_behavior, p.adaptive_behavior);
  EXPECT_EQ(static_cast<std::int64_t>(res.abandoned_candidates), p.abandoned_candidates);
  EXPECT_EQ(static_cast<std::int64_t>(res.features_lost), p.features_lost);
  EXPECT_EQ(static_cast<std::int64_t>(res.turns), p.turns);
  EXPECT_EQ(static_cast<std::int64_t>(res.state_transitions), p.state_transitions);
  EXPECT_EQ(res.feature_map.header.frame_id, "odom");
  core::FeatureMaps back;
  std::string error;
  ASSERT_TRUE(mapsFromMessages(res.feature_map, res.visit_counts, p.maps.geometry(), &back, &error))
      << error;
  EXPECT_EQ(back.featureLayer(), p.maps.featureLayer());
}

TEST(CommandConversion, GivenATickWithoutACommandWhenFilledThenTheLastCommandAndNoWinner) {
  const core::Command last{1.25, 0.75, 2.5};
  core::ArbiterResult r;
  r.winner_name = "min_altitude";
  r.winner_priority = 9;
  const trench_finder::BehaviorCommand none = commandMessage(last, r, "odom", ros::Time(4, 5));
  EXPECT_EQ(none.heading_rad, 1.25);
  EXPECT_EQ(none.speed_mps, 0.75);
  EXPECT_EQ(none.depth_m, 2.5);
  EXPECT_EQ(none.behavior, "");
  EXPECT_EQ(none.priority, 0);
  EXPECT_EQ(none.header.frame_id, "odom");
  EXPECT_EQ(none.header.stamp.nsec, 5U);
  r.has_command = true;
  const trench_finder::BehaviorCommand some = commandMessage(last, r, "odom", ros::Time(4, 5));
  EXPECT_EQ(some.behavior, "min_altitude");
  EXPECT_EQ(some.priority, 9);
}

TEST(TrackConversion, GivenTheBlackboardWhenATrackPoseIsFilledThenTheEstimateInEnu) {
  core::Blackboard board;
  board.pose.position_m = core::Point2(5.0, -6.0);
  board.pose.heading_rad = -core::kPi / 2.0;  // South
  board.vehicle_depth_m = 2.0;
  const geometry_msgs::PoseStamped p = trackPose(board, "odom", ros::Time(1, 0));
  EXPECT_EQ(p.header.frame_id, "odom");
  EXPECT_EQ(p.pose.position.x, 5.0);
  EXPECT_EQ(p.pose.position.y, -6.0);
  EXPECT_EQ(p.pose.position.z, -2.0);
  EXPECT_NEAR(p.pose.orientation.w, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(p.pose.orientation.z, -std::sqrt(0.5), 1e-12);
}

TEST(SearchModeName, GivenEveryModeWhenNamedThenTheConfigFilesSpelling) {
  EXPECT_STREQ(searchModeName(core::SearchMode::kSpiral), "spiral");
  EXPECT_STREQ(searchModeName(core::SearchMode::kLawnmower), "lawnmower");
  EXPECT_STREQ(searchModeName(core::SearchMode::kBox), "box");
  EXPECT_STREQ(searchModeName(core::SearchMode::kWagonWheel), "wagon_wheel");
  EXPECT_STREQ(searchModeName(core::SearchMode::kReactive), "reactive");
}

TEST(BehaviorStateConversion, GivenDriftEstimationWhenFilledThenTheEstimateAndCorrectionInOdom) {
  // Six hours of Mission 3's weak current and biases (the track drifts at about
  // (0.011 E, 0.004 N) m/s) with the estimator on: the case the headless suite pins
  // (MissionRunner.GivenMission3WeakCurrentWithDriftEstimation...), so it locks and corrects.
  const auto on =
      runMission("mission3_weak_current",
                 {{"duration_s", "21600"}, {"behavior.overrides.drift.enabled", "true"}});
  const core::BehaviorStack& stack = on->runner->stack();
  const core::DriftEstimate& d = stack.drift().estimate();
  ASSERT_GT(d.observable_directions, 0) << "the estimate must correct for this case to mean "
                                           "anything";
  trench_finder::BehaviorState s;
  fillBehaviorState(stack, core::ArbiterResult{}, InputStatus{}, "odom", ros::Time(14400, 0), &s);
  EXPECT_TRUE(s.drift_enabled);
  EXPECT_EQ(s.drift_locked, d.locked);
  EXPECT_EQ(s.drift_observable_directions, d.observable_directions);
  // ENU: the current is mostly east (x), a little north (y).
  EXPECT_EQ(s.drift_current.x, d.current_mps.x());
  EXPECT_EQ(s.drift_current.y, d.current_mps.y());
  EXPECT_GT(s.drift_current.x, 0.005);
  EXPECT_GT(s.drift_current.x, s.drift_current.y);
  EXPECT_EQ(s.drift_current.z, 0.0);
  EXPECT_EQ(s.drift_sigma_mps, d.sigmaMax_mps());
  EXPECT_EQ(s.position_correction.x, stack.positionCorrection_m().x());
  EXPECT_EQ(s.position_correction.y, stack.positionCorrection_m().y());
  EXPECT_GT(s.position_correction.x, 20.0) << "hours of an eastward current, corrected";
  EXPECT_EQ(s.drift_searches, d.searches);
  EXPECT_EQ(s.drift_fits, d.updates);
  EXPECT_EQ(s.drift_map_rebuilds, stack.mapRebuilds());
  EXPECT_GT(s.drift_map_rebuilds, 0U) << "a lock moves the maps";

  const auto off = runMission1({{"duration_s", "900"}});
  s.drift_fits = 7;  // reused messages are overwritten
  s.drift_current.x = 1.0;
  s.drift_map_rebuilds = 3;
  fillBehaviorState(off->runner->stack(), core::ArbiterResult{}, InputStatus{}, "odom",
                    ros::Time(900, 0), &s);
  EXPECT_FALSE(s.drift_enabled);
  EXPECT_FALSE(s.drift_locked);
  EXPECT_EQ(s.drift_fits, 0U);
  EXPECT_EQ(s.drift_map_rebuilds, 0U);
  EXPECT_EQ(s.drift_current.x, 0.0);
  EXPECT_EQ(s.position_correction.x, 0.0);
}

}  // namespace
}  // namespace trench_finder::ros1
