// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/sensor_processor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <vector>

namespace trench_finder::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kVehicleDepth = 2.0;

NavigationSample nav(double t_s, double x_m, double y_m = 0.0, double depth_m = kVehicleDepth) {
  NavigationSample n;
  n.stamp = Time::fromSeconds(t_s);
  n.pose.position_m = Point2(x_m, y_m);
  n.pose.heading_rad = 0.0;
  n.vehicle_depth_m = depth_m;
  n.speed_mps = 1.0;
  return n;
}

AltimeterSample alt(double t_s, double altitude_m, bool valid = true) {
  AltimeterSample a;
  a.stamp = Time::fromSeconds(t_s);
  a.altitude_m = altitude_m;
  a.valid = valid;
  return a;
}

bool zeroRejects(const RejectCounters& r) {
  return r.not_finite == 0 && r.out_of_range == 0 && r.dropout == 0 && r.time_backwards == 0 &&
         r.no_navigation == 0 && r.overflow == 0 && r.outlier == 0 && r.nav_jump == 0;
}

// Everything a run produced, gathered from one publish() per tick.
struct RunResult {
  std::vector<SensedPoint> sensed;
  std::vector<Detection> detections;
  Blackboard last;
};

// A vehicle at kVehicleDepth running East along y = 0, `step_m` per 0.1 s
// tick, one navigation and one altimeter sample per tick, over the bottom
// `depth(x)` with Gaussian altimeter noise.
RunResult runLine(SensorProcessor* sp, const std::function<double(double)>& depth, double sigma_m,
                  unsigned seed, int ticks, double step_m = 0.1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_m > 0.0 ? sigma_m : 1.0);
  RunResult r;
  for (int k = 0; k < ticks; ++k) {
    const double t = 0.1 * k;
    const double x = step_m * k;
    EXPECT_TRUE(sp->addNavigation(nav(t, x)));
    const double v = sigma_m > 0.0 ? noise(rng) : 0.0;
    sp->addAltimeter(alt(t, depth(x) - kVehicleDepth + v));
    sp->publish(Time::fromSeconds(t), &r.last);
    for (int i = 0; i < r.last.sensed_count; ++i) r.sensed.push_back(r.last.sensed[i]);
    for (int i = 0; i < r.last.detection_count; ++i) r.detections.push_back(r.last.detections[i]);
  }
  return r;
}

SensorConfig sensorConfig(int window = 5) {
  SensorConfig s;
  s.filter_window_samples = window;
  return s;
}

DetectionConfig contourConfig() { return DetectionConfig{}; }  // scalar CONTOUR at 7 m, +/- 0.02

// ---------------------------------------------------------------- rejection

TEST(SensorProcessor, GivenNoNavigationWhenAltimeterSampleThenRejectedAsNoNavigation) {
  SensorProcessor sp(sensorConfig(1), contourConfig());
  EXPECT_FALSE(sp.addAltimeter(alt(0.0, 5.0)));
  EXPECT_EQ(sp.rejected().no_navigation, 1U);
  Blackboard b;
  sp.publish(Time::fromSeconds(0.0), &b);
  EXPECT_EQ(b.sensed_count, 0);
  EXPECT_EQ(b.accepted_samples, 0U);
  EXPECT_FALSE(b.navigation_valid);
  EXPECT_FALSE(b.altitude_valid);
}

TEST(SensorProcessor, GivenBadAltimeterSamplesWhenAddedThenEachRejectedCountedAndNeverSensed) {
  SensorConfig sc = sensorConfig(1);  // window 1: any accepted sample would be sensed at once
  SensorProcessor sp(sc, contourConfig());
  ASSERT_TRUE(sp.addNavigation(nav(0.0, 0.0)));
  EXPECT_FALSE(sp.addAltimeter(alt(0.1, kNaN)));
  EXPECT_FALSE(sp.addAltimeter(alt(0.2, kInf)));
  EXPECT_FALSE(sp.addAltimeter(alt(0.3, -kInf)));
  EXPECT_FALSE(sp.addAltimeter(alt(0.4, -1.0)));  // negative
  EXPECT_FALSE(sp.addAltimeter(alt(0.5, 0.0)));   // below min 0.1
  EXPECT_FALSE(sp.addAltimeter(alt(0.6, sc.max_valid_altitude_m + 0.01)));
  EXPECT_FALSE(sp.addAltimeter(alt(0.7, 5.0, /*valid=*/false)));   // dropout
  EXPECT_FALSE(sp.addAltimeter(alt(0.8, kNaN, /*valid=*/false)));  // dropout checked first
  const RejectCounters& r = sp.rejected();
  EXPECT_EQ(r.not_finite, 3U);
  EXPECT_EQ(r.out_of_range, 3U);
  EXPECT_EQ(r.dropout, 2U);
  EXPECT_EQ(r.time_backwards, 0U);
  EXPECT_EQ(r.no_navigation, 0U);
  Blackboard b;
  sp.publish(Time::fromSeconds(1.0), &b);
  EXPECT_EQ(b.sensed_count, 0);
  EXPECT_EQ(b.detection_count, 0);
  EXPECT_EQ(b.accepted_samples, 0U);
  EXPECT_FALSE(b.altitude_valid);
  EXPECT_FALSE(b.filter_ready);
}

TEST(SensorProcessor, GivenAltitudeOnValidBoundsWhenAddedThenAccepted) {
  SensorConfig sc = sensorConfig(1);
  SensorProcessor sp(sc, contourConfig());
  ASSERT_TRUE(sp.addNavigation(nav(0.0, 0.0)));
  EXPECT_TRUE(sp.addAltimeter(alt(0.1, sc.min_valid_altitude_m)));
  EXPECT_TRUE(sp.addAltimeter(alt(0.2, sc.max_valid_altitude_m)));
  EXPECT_TRUE(zeroRejects(sp.rejected()));
}

TEST(SensorProcessor, GivenAltimeterStampGoingBackwardsWhenAddedThenRejectedEqualStampAccepted) {
  SensorProcessor sp(sensorConfig(1), contourConfig());
  ASSERT_TRUE(sp.addNavigation(nav(0.0, 0.0)));
  ASSERT_TRUE(sp.addAltimeter(alt(1.0, 5.0)));
  EXPECT_FALSE(sp.addAltimeter(alt(0.9, 5.0)));
  EXPECT_EQ(sp.rejected().time_backwards, 1U);
  EXPECT_TRUE(sp.addAltimeter(alt(1.0, 5.5)));  // equal stamp
  Blackboard b;
  sp.publish(Time::fromSeconds(1.0), &b);
  EXPECT_EQ(b.accepted_samples, 2U);
  ASSERT_EQ(b.sensed_count, 2);
  EXPECT_DOUBLE_EQ(b.sensed[1].bottom_depth_m, 5.5 + kVehicleDepth);
}

TEST(SensorProcessor, GivenBadNavigationWhenAddedThenRejectedAndLatestGoodPoseKept) {
  SensorProcessor sp(sensorConfig(1), contourConfig());
  ASSERT_TRUE(sp.addNavigation(nav(1.0, 10.0, 20.0)));
  EXPECT_FALSE(sp.addNavigation(nav(1.1, kNaN)));
  EXPECT_FALSE(sp.addNavigation(nav(1.2, 0.0, kInf)));
  NavigationSample bad_heading = nav(1.3, 0.0);
  bad_heading.pose.heading_rad = kNaN;
  EXPECT_FALSE(sp.addNavigation(bad_heading));
  EXPECT_FALSE(sp.addNavigation(nav(1.4, 0.0, 0.0, kNaN)));
  NavigationSample bad_speed = nav(1.5, 0.0);
  bad_speed.speed_mps = kNaN;
  EXPECT_FALSE(sp.addNavigation(bad_speed));
  EXPECT_FALSE(sp.addNavigation(nav(0.5, 0.0)));  // older than 1.0
  EXPECT_EQ(sp.rejected().not_finite, 5U);
  EXPECT_EQ(sp.rejected().time_backwards, 1U);
  EXPECT_TRUE(sp.addNavigation(nav(1.0, 11.0, 20.0)));  // equal stamp accepted

  ASSERT_TRUE(sp.addAltimeter(alt(1.0, 4.0)));
  Blackboard b;
  sp.publish(Time::fromSeconds(1.0), &b);
  EXPECT_TRUE(b.navigation_valid);
  EXPECT_DOUBLE_EQ(b.pose.position_m.x(), 11.0);
  EXPECT_DOUBLE_EQ(b.pose.position_m.y(), 20.0);
  ASSERT_EQ(b.sensed_count, 1);
  EXPECT_TRUE(std::isfinite(b.sensed[0].position_m.x()));
  EXPECT_DOUBLE_EQ(b.sensed[0].position_m.x(), 11.0);
}

TEST(SensorProcessor, GivenOnlyNavigationRejectedWhenAltimeterThenNoNavigation) {
  SensorProcessor sp(sensorConfig(1), contourConfig());
  EXPECT_FALSE(sp.addNavigation(nav(0.0, kNaN)));
  EXPECT_FALSE(sp.addAltimeter(alt(0.0, 5.0)));
  EXPECT_EQ(sp.rejected().no_navigation, 1U);
}

// ------------------------------------------------------- filter and settling

TEST(SensorProcessor, GivenFilterNotFullWhenSamplesAcceptedThenNoSensedPointsUntilWindowFull) {
  SensorProcessor sp(sensorConfig(5), contourConfig());
  ASSERT_TRUE(sp.addNavigation(nav(0.0, 3.0, 4.0, 2.5)));
  Blackboard b;
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(sp.addAltimeter(alt(0.1 * i, 1.0 + i)));
    sp.publish(Time::fromSeconds(0.1 * i), &b);
    EXPECT_EQ(b.sensed_count, 0) << i;
    EXPECT_FALSE(b.filter_ready);
    EXPECT_EQ(b.accepted_samples, static_cast<std::uint64_t>(i + 1));
  }
  EXPECT_DOUBLE_EQ(b.filtered_altitude_m, 2.5);  // mean of 1..4: filtered before it settles
  ASSERT_TRUE(sp.addAltimeter(alt(0.4, 5.0)));
  sp.publish(Time::fromSeconds(0.4), &b);
  EXPECT_TRUE(b.filter_ready);
  ASSERT_EQ(b.sensed_count, 1);
  const SensedPoint& p = b.sensed[0];
  EXPECT_DOUBLE_EQ(b.filtered_altitude_m, 3.0);
  EXPECT_DOUBLE_EQ(p.bottom_depth_m, 3.0 + 2.5);  // filtered altitude + vehicle depth
  EXPECT_DOUBLE_EQ(p.signal, p.bottom_depth_m);
  EXPECT_DOUBLE_EQ(b.bottom_depth_m, 5.5);
  EXPECT_EQ(p.stamp, Time::fromSeconds(0.4));
  EXPECT_DOUBLE_EQ(p.position_m.x(), 3.0);
  EXPECT_DOUBLE_EQ(p.position_m.y(), 4.0);
}

TEST(SensorProcessor, GivenVehicleDepthChangesWhenSampleThenLatestDepthUsed) {
  SensorProcessor sp(sensorConfig(1), contourConfig());
  ASSERT_TRUE(sp.addNavigation(nav(0.0, 0.0, 0.0, 2.0)));
  ASSERT_TRUE(sp.addNavigation(nav(0.1, 0.0, 0.0, 3.25)));
  ASSERT_TRUE(sp.addAltimeter(alt(0.1, 4.0)));
  Blackboard b;
  sp.publish(Time::fromSeconds(0.1), &b);
  ASSERT_EQ(b.sensed_count, 1);
  EXPECT_DOUBLE_EQ(b.sensed[0].bottom_depth_m, 7.25);
}

TEST(SensorProcessor, GivenGapLongerThanMaxWhenNextSampleThenFilterRestartsAndResettles) {
  SensorConfig sc = sensorConfig(3);
  sc.max_sample_gap_s = 5.0;
  SensorProcessor sp(sc, contourConfig());
  ASSERT_TRUE(sp.addNavigation(nav(0.0, 0.0)));
  Blackboard b;
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(sp.addAltimeter(alt(0.1 * i, 10.0)));
  sp.publish(Time::fromSeconds(0.2), &b);
  EXPECT_EQ(b.sensed_count, 1);
  // Dropouts for 6 s (rejected: they do not bridge the gap), then a new depth.
  for (int i = 1; i <= 6; ++i) EXPECT_FALSE(sp.addAltimeter(alt(0.2 + i, 5.0, false)));
  ASSERT_TRUE(sp.addAltimeter(alt(6.3, 4.0)));
  sp.publish(Time::fromSeconds(6.3), &b);
  EXPECT_EQ(b.sensed_count, 0);
  EXPECT_FALSE(b.filter_ready);
  EXPECT_DOUBLE_EQ(b.filtered_altitude_m, 4.0);  // old 10 m samples forgotten
  ASSERT_TRUE(sp.addAltimeter(alt(6.4, 4.0)));
  ASSERT_TRUE(sp.addAltimeter(alt(6.5, 4.0)));
  sp.publish(Time::fromSeconds(6.5), &b);
  ASSERT_EQ(b.sensed_count, 1);
  EXPECT_DOUBLE_EQ(b.sensed[0].bottom_depth_m, 4.0 + kVehicleDepth);
  EXPECT_EQ(b.rejected.dropout, 6U);
  EXPECT_EQ(b.accepted_samples, 6U);
}

TEST(SensorProcessor, GivenGapExactlyMaxWhenNextSampleThenNoRestart) {
  SensorConfig sc = sensorConfig(3);
  sc.max_sample_gap_s = 5.0;
  SensorProcessor sp(sc, contourConfig());
  ASSERT_TRUE(sp.addNavigation(nav(0.0, 0.0)));
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(sp.addAltimeter(alt(0.1 * i, 10.0)));
  ASSERT_TRUE(sp.addAltimeter(alt(5.2, 4.0)));
  Blackboard b;
  sp.publish(Time::fromSeconds(5.2), &b);
  EXPECT_TRUE(b.filter_ready);
  EXPECT_EQ(b.sensed_count, 2);
  EXPECT_DOUBLE_EQ(b.filtered_altitude_m, 8.0);  // (10 + 10 + 4) / 3
}

TEST(SensorProcessor, GivenGapWhileOnOneSideWhenRestartedThenDetectorForgetsSide) {
  SensorConfig sc = sensorConfig(1);
  SensorProcessor sp(sc, contourConfig());
  ASSERT_TRUE(sp.addNavigation(nav(0.0, 0.0)));
  ASSERT_TRUE(sp.addAltimeter(alt(0.0, 3.0)));  // bottom 5 m: side -1
  Blackboard b;
  sp.publish(Time::fromSeconds(0.0), &b);
  EXPECT_EQ(b.side, -1);
  ASSERT_TRUE(sp.addAltimeter(alt(10.0, 7.0)));  // bottom 9 m after a gap: not a crossing
  sp.publish(Time::fromSeconds(10.0), &b);
  EXPECT_EQ(b.detection_count, 0);
  EXPECT_EQ(b.side, 1);
  ASSERT_TRUE(sp.addAltimeter(alt(10.1, 3.0)));  // no gap: a crossing
  sp.publish(Time::fromSeconds(10.1), &b);
  EXPECT_EQ(b.detection_count, 1);
}

// ------------------------------------------------------- publish and the board

TEST(SensorProcessor, GivenPublishWhenCalledTwiceThenEventsClearedAndCountersCumulative) {
  SensorProcessor sp(sensorConfig(1), contourConfig());
  ASSERT_TRUE(sp.addNavigation(nav(0.0, 0.0)));
  ASSERT_TRUE(sp.addAltimeter(alt(0.0, 3.0)));
  ASSERT_TRUE(sp.addAltimeter(alt(0.05, 7.0)));  // 5 m -> 9 m: one crossing
  EXPECT_FALSE(sp.addAltimeter(alt(0.06, kNaN)));
  Blackboard b;
  sp.publish(Time::fromSeconds(0.1), &b);
  EXPECT_EQ(b.now, Time::fromSeconds(0.1));
  EXPECT_EQ(b.sensed_count, 2);
  EXPECT_EQ(b.detection_count, 1);
  EXPECT_EQ(b.rejected.not_finite, 1U);
  EXPECT_EQ(b.side, 1);
  EXPECT_FALSE(b.in_feature);
  sp.publish(Time::fromSeconds(0.2), &b);
  EXPECT_EQ(b.now, Time::fromSeconds(0.2));
  EXPECT_EQ(b.sensed_count, 0);
  EXPECT_EQ(b.detection_count, 0);
  EXPECT_EQ(b.rejected.not_finite, 1U);
  EXPECT_EQ(b.accepted_samples, 2U);
  EXPECT_DOUBLE_EQ(b.bottom_depth_m, 9.0);      // standing values stay
  sp.publish(Time::fromSeconds(0.3), nullptr);  // harmless
}

TEST(SensorProcessor, GivenAltitudeAgeWhenPublishedThenValidOnlyWithinMaxGap) {
  SensorConfig sc = sensorConfig(1);
  sc.max_sample_gap_s = 5.0;
  SensorProcessor sp(sc, contourConfig());
  ASSERT_TRUE(sp.addNavigation(nav(0.0, 0.0)));
  ASSERT_TRUE(sp.addAltimeter(alt(1.0, 3.0)));
  Blackboard b;
  sp.publish(Time::fromSeconds(1.0), &b);
  EXPECT_TRUE(b.altitude_valid);
  sp.publish(Time::fromSeconds(6.0), &b);
  EXPECT_TRUE(b.altitude_valid);
  sp.publish(Time::fromSeconds(6.01), &b);
  EXPECT_FALSE(b.altitude_valid);
  EXPECT_FALSE(sp.addAltimeter(alt(6.5, 3.0, false)));  // a dropout does not revive it
  sp.publish(Time::fromSeconds(6.5), &b);
  EXPECT_FALSE(b.altitude_valid);
}

TEST(SensorProcessor, GivenResetWhenPublishedThenEverythingCleared) {
  SensorProcessor sp(sensorConfig(1), contourConfig());
  ASSERT_TRUE(sp.addNavigation(nav(5.0, 1.0)));
  ASSERT_TRUE(sp.addAltimeter(alt(5.0, 3.0)));
  EXPECT_FALSE(sp.addAltimeter(alt(5.1, kNaN)));
  sp.reset();
  Blackboard b;
  sp.publish(Time::fromSeconds(5.2), &b);
  EXPECT_FALSE(b.navigation_valid);
  EXPECT_FALSE(b.altitude_valid);
  EXPECT_EQ(b.sensed_count, 0);
  EXPECT_EQ(b.accepted_samples, 0U);
  EXPECT_TRUE(zeroRejects(b.rejected));
  EXPECT_FALSE(sp.addAltimeter(alt(0.0, 3.0)));  // no navigation again; old stamps forgotten
  EXPECT_EQ(sp.rejected().no_navigation, 1U);
  EXPECT_TRUE(sp.addNavigation(nav(0.0, 0.0)));
}

TEST(SensorProcessor, GivenMoreSamplesThanBoardCarriesWhenOneTickThenOverflowCountedInBounds) {
  SensorProcessor sp(sensorConfig(1), contourConfig());
  ASSERT_TRUE(sp.addNavigation(nav(0.0, 0.0)));
  const int n = kMaxSensedPerTick + 10;
  for (int i = 0; i < n; ++i) ASSERT_TRUE(sp.addAltimeter(alt(0.001 * i, 3.0 + 0.01 * i)));
  Blackboard b;
  sp.publish(Time::fromSeconds(0.1), &b);
  EXPECT_EQ(b.sensed_count, kMaxSensedPerTick);
  EXPECT_EQ(b.rejected.overflow, 10U);
  EXPECT_EQ(b.accepted_samples, static_cast<std::uint64_t>(n));
  // The list holds the first kMaxSensedPerTick in order.
  EXPECT_DOUBLE_EQ(b.sensed[kMaxSensedPerTick - 1].bottom_depth_m,
                   3.0 + 0.01 * (kMaxSensedPerTick - 1) + kVehicleDepth);
  // Next tick starts empty, overflow stays counted.
  ASSERT_TRUE(sp.addAltimeter(alt(0.2, 3.0)));
  sp.publish(Time::fromSeconds(0.2), &b);
  EXPECT_EQ(b.sensed_count, 1);
  EXPECT_EQ(b.rejected.overflow, 10U);
}

TEST(SensorProcessor, GivenMoreDetectionsThanBoardCarriesWhenOneTickThenOverflowCounted) {
  DetectionConfig dc;
  dc.mode = FeatureMode::kRegion;  // every sample deeper than 7.02 m is a detection
  SensorProcessor sp(sensorConfig(1), dc);
  ASSERT_TRUE(sp.addNavigation(nav(0.0, 0.0)));
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(sp.addAltimeter(alt(0.001 * i, 8.0)));
  Blackboard b;
  sp.publish(Time::fromSeconds(0.1), &b);
  EXPECT_EQ(b.sensed_count, 20);
  EXPECT_EQ(b.detection_count, kMaxDetectionsPerTick);
  EXPECT_EQ(b.rejected.overflow, static_cast<std::uint64_t>(20 - kMaxDetectionsPerTick));
  EXPECT_TRUE(b.in_feature);
}

// ------------------------------------------- contour detection on noisy data

// A straight trench wall (0.1 m/m, 5 m -> 13 m over 80 m) crossed once, noise
// sigma 0.05 m, 5-sample filter, paper dead band 0.02 m. Over 20 noise
// realisations every run gives exactly one detection within 3 m of x = 20 m.
// (About 3 in 1000 realisations chatter at this slope: see the next test.)
TEST(SensorProcessor, GivenNoisySlopeCrossingSevenMetresOnceWhenRunThenExactlyOneDetectionNearIt) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    SensorProcessor sp(sensorConfig(5), contourConfig());
    const RunResult r = runLine(
        &sp, [](double x) { return 5.0 + 0.1 * x; }, 0.05, seed, 800);
    ASSERT_EQ(r.detections.size(), 1U) << "seed " << seed;
    EXPECT_NEAR(r.detections[0].position_m.x(), 20.0, 3.0) << "seed " << seed;
    EXPECT_NEAR(r.detections[0].position_m.y(), 0.0, 1e-12);
    EXPECT_EQ(r.last.side, 1);
    EXPECT_EQ(r.sensed.size(), 800U - 4U);  // all but the 4 settling samples
    EXPECT_TRUE(zeroRejects(r.last.rejected));
  }
}

// On a gentler slope (0.05 m/m) the filtered noise (sigma ~0.022 m) exceeds
// the 0.02 m dead band, so a few realisations chatter near the crossing.
// Invariants that must hold anyway: the vehicle starts on the shallow side and
// ends on the deep side, so the count is odd; every detection is near the
// crossing; and chatter stays rare (measured ~4%; bound 15%).
TEST(SensorProcessor, GivenGentleNoisySlopeWhenManyRunsThenOddCountsNearCrossingAndRareChatter) {
  int chattering = 0;
  const int runs = 100;
  for (unsigned seed = 100; seed < 100 + runs; ++seed) {
    SensorProcessor sp(sensorConfig(5), contourConfig());
    const RunResult r = runLine(
        &sp, [](double x) { return 5.0 + 0.05 * x; }, 0.05, seed, 800);
    ASSERT_EQ(r.detections.size() % 2, 1U) << "seed " << seed;
    for (const Detection& d : r.detections) EXPECT_NEAR(d.position_m.x(), 40.0, 3.0);
    if (r.detections.size() > 1) ++chattering;
  }
  EXPECT_LE(chattering, 15);
}

// Flat bottom 0.1 m shallower than the contour: a flip to the deep side needs
// the filtered signal above 7.02 m, a 0.12 m = 5.4 sigma excursion (sigma
// 0.05/sqrt(5)), and a detection needs two flips. Expect none in 10000 samples.
TEST(SensorProcessor, GivenFlatBottomAtSixPointNineWhenNoisyThenNoDetections) {
  for (double sigma : {0.02, 0.05}) {
    SensorProcessor sp(sensorConfig(5), contourConfig());
    const RunResult r = runLine(
        &sp, [](double) { return 6.9; }, sigma, 7U, 10000);
    EXPECT_EQ(r.detections.size(), 0U) << "sigma " << sigma;
    EXPECT_EQ(r.last.side, -1);
    EXPECT_EQ(r.sensed.size(), 10000U - 4U);
  }
}

TEST(SensorProcessor, GivenFlatBottomAtSixPointFiveWhenNoisyThenNoDetections) {
  SensorProcessor sp(sensorConfig(5), contourConfig());
  const RunResult r = runLine(
      &sp, [](double) { return 6.5; }, 0.05, 11U, 10000);
  EXPECT_EQ(r.detections.size(), 0U);
  EXPECT_FALSE(r.last.in_feature);
}

// A flat bottom EXACTLY at 7.0 m IS the contour, so detections there are
// correct, not false alarms: the dead band cannot and must not suppress them,
// because the filtered noise (sigma 0.009 m at sigma 0.02, 0.022 m at 0.05)
// is comparable to the 0.02 m band. What the band must do is cut chatter:
// without it the 5-sample average crosses 7.0 m ~2050 times in 10000 samples.
// Measured with the band over 50 seeds: 60..89 detections at sigma 0.02,
// 612..711 at sigma 0.05. Asserted: the count is positive, inside a window of
// roughly +/-50% around those, and far below the no-band count.
TEST(SensorProcessor, GivenFlatBottomExactlyAtThresholdWhenNoisyThenBoundedChatter) {
  auto count = [](double sigma, double dead_band) {
    DetectionConfig dc = contourConfig();
    dc.dead_band = dead_band;
    SensorProcessor sp(sensorConfig(5), dc);
    return runLine(
               &sp, [](double) { return 7.0; }, sigma, 2024U, 10000)
        .detections.size();
  };
  const std::size_t quiet = count(0.02, 0.02);
  const std::size_t noisy = count(0.05, 0.02);
  const std::size_t no_band = count(0.05, 0.0);
  EXPECT_GE(quiet, 30U);
  EXPECT_LE(quiet, 150U);
  EXPECT_GE(noisy, 350U);
  EXPECT_LE(noisy, 1000U);
  EXPECT_GE(no_band, 1500U);
  EXPECT_LT(2 * noisy, no_band);  // the band at least halves the chatter (measured: a third)
  EXPECT_LT(quiet, noisy);
  // A band of 5 filtered sigmas suppresses it almost entirely.
  EXPECT_EQ(count(0.05, 0.11), 0U);
}

TEST(SensorProcessor, GivenMovingVehicleWhenFilteredThenPointAtTheWindowMeanPosition) {
  // 0.1 m per sample, 5-sample window: the filtered depth is the depth at the
  // window's mean position, 0.2 m behind the newest sample; placing it at the
  // newest would put every detection 0.2 m (half the window's path) late.
  SensorProcessor sp(sensorConfig(5), contourConfig());
  const RunResult r = runLine(
      &sp, [](double x) { return 6.0 + 0.1 * x; }, 0.0, 1U, 200);  // 7 m at x = 10
  ASSERT_FALSE(r.sensed.empty());
  for (const SensedPoint& p : r.sensed) {
    EXPECT_NEAR(p.bottom_depth_m, 6.0 + 0.1 * p.position_m.x(), 1e-9) << "x " << p.position_m.x();
  }
  ASSERT_EQ(r.detections.size(), 1U);
  EXPECT_NEAR(r.detections[0].position_m.x(), 10.0, 1e-9);
}

// --------------------------------------------------------------- gradient

DetectionConfig gradientConfig(FeatureMode mode, double threshold) {
  DetectionConfig dc;
  dc.type = DetectionType::kGradient;
  dc.mode = mode;
  dc.threshold = threshold;
  dc.dead_band = 0.005;
  dc.gradient_baseline_m = 10.0;
  return dc;
}

// Flat 5 m to x = 100, a 0.1 m/m ramp down to 10 m at x = 150, flat after.
double ramp(double x) {
  if (x < 100.0) return 5.0;
  if (x < 150.0) return 5.0 + 0.1 * (x - 100.0);
  return 10.0;
}

TEST(SensorProcessor, GivenRampWhenGradientSignalThenSlopeAlongPathPositiveWhenDeepening) {
  SensorProcessor sp(sensorConfig(5), gradientConfig(FeatureMode::kContour, 0.05));
  const RunResult r = runLine(&sp, ramp, 0.0, 1U, 2500);  // x = 0 .. 250 m
  ASSERT_FALSE(r.sensed.empty());
  // No signal until 10 m of path lie behind the first settled sample (x = 0.4);
  // the point is placed at its window's mean position, 0.2 m behind the newest.
  EXPECT_GE(r.sensed.front().position_m.x(), 10.2 - 1e-9);
  EXPECT_LE(r.sensed.front().position_m.x(), 10.4);
  for (const SensedPoint& p : r.sensed) {
    const double x = p.position_m.x();
    if (x < 99.0 || (x > 161.0)) {
      EXPECT_NEAR(p.signal, 0.0, 1e-9) << "x " << x;
    } else if (x > 111.0 && x < 149.0) {
      EXPECT_NEAR(p.signal, 0.1, 1e-6) << "x " << x;  // full baseline on the ramp
    }
    EXPECT_GE(p.signal, -1e-9);
    EXPECT_LE(p.signal, 0.1 + 1e-6);
  }
  // CONTOUR at 0.05 m/m: the slope over 10 m reaches 0.05 at x ~ 105 going
  // onto the ramp and falls back through it at x ~ 155 (filter lag ~0.2 m).
  ASSERT_EQ(r.detections.size(), 2U);
  EXPECT_NEAR(r.detections[0].position_m.x(), 105.2, 0.5);
  EXPECT_NEAR(r.detections[1].position_m.x(), 155.2, 0.5);
}

TEST(SensorProcessor, GivenRampClimbedWhenGradientSignalThenSlopeNegative) {
  DetectionConfig dc = gradientConfig(FeatureMode::kRegion, -0.05);
  dc.region_side = RegionSide::kBelow;  // slopes steeper than -0.05 m/m (getting shallower)
  SensorProcessor climbing(sensorConfig(5), dc);
  const RunResult r = runLine(
      &climbing, [](double x) { return ramp(250.0 - x); }, 0.0, 1U, 2500);
  ASSERT_FALSE(r.detections.empty());
  double min_signal = 0.0;
  for (const SensedPoint& p : r.sensed) min_signal = std::min(min_signal, p.signal);
  EXPECT_NEAR(min_signal, -0.1, 1e-6);
  // The ramp is at x in [100, 150] (250 - 150 .. 250 - 100). The 10 m slope
  // passes -0.055 (entering) at x = 105.5 and -0.045 (leaving) at x = 155.5,
  // plus ~0.2 m of filter lag; one detection per 0.1 m sample in between.
  EXPECT_NEAR(r.detections.front().position_m.x(), 105.7, 0.3);
  EXPECT_NEAR(r.detections.back().position_m.x(), 155.6, 0.3);
  EXPECT_NEAR(static_cast<double>(r.detections.size()), 500.0, 5.0);
}

TEST(SensorProcessor, GivenSlowVehicleWhenGradientThenHistoryStillSpansBaseline) {
  // 0.02 m per sample: 10 m of baseline is 500 samples, more than the history
  // holds without decimation.
  SensorProcessor sp(sensorConfig(5), gradientConfig(FeatureMode::kRange, 0.0));
  const RunResult r = runLine(
      &sp, [](double x) { return 4.0 + 0.03 * x; }, 0.0, 1U, 1500, 0.02);  // x to 30 m
  ASSERT_FALSE(r.sensed.empty());
  EXPECT_NEAR(r.sensed.front().position_m.x(), 10.08, 0.05);
  for (const SensedPoint& p : r.sensed) EXPECT_NEAR(p.signal, 0.03, 1e-9);
}

TEST(SensorProcessor, GivenStationaryVehicleWhenGradientThenNoSignal) {
  SensorProcessor sp(sensorConfig(1), gradientConfig(FeatureMode::kContour, 0.05));
  Blackboard b;
  for (int k = 0; k < 1000; ++k) {
    ASSERT_TRUE(sp.addNavigation(nav(0.1 * k, 50.0, 50.0)));
    ASSERT_TRUE(sp.addAltimeter(alt(0.1 * k, 3.0 + 0.001 * k)));  // tide, not a slope
    sp.publish(Time::fromSeconds(0.1 * k), &b);
    ASSERT_EQ(b.sensed_count, 0);
  }
  EXPECT_TRUE(b.filter_ready);
  EXPECT_EQ(b.accepted_samples, 1000U);
}

TEST(SensorProcessor, GivenGapWhenGradientThenHistoryRestartsAndBaselineRebuilt) {
  SensorConfig sc = sensorConfig(1);
  sc.max_sample_gap_s = 1.0;
  SensorProcessor sp(sc, gradientConfig(FeatureMode::kContour, 0.05));
  Blackboard b;
  for (int k = 0; k <= 200; ++k) {  // x 0 .. 20 m on a flat 5 m bottom
    ASSERT_TRUE(sp.addNavigation(nav(0.1 * k, 0.1 * k)));
    ASSERT_TRUE(sp.addAltimeter(alt(0.1 * k, 3.0)));
  }
  sp.publish(Time::fromSeconds(20.0), &b);
  EXPECT_EQ(b.sensed_count, kMaxSensedPerTick);
  // 5 s of silence while the vehicle moves 5 m onto an 8 m bottom.
  ASSERT_TRUE(sp.addNavigation(nav(25.0, 25.0)));
  for (int k = 0; k < 99; ++k) {  // 9.8 m more: not yet a baseline since the restart
    ASSERT_TRUE(sp.addNavigation(nav(25.0 + 0.1 * k, 25.0 + 0.1 * k)));
    ASSERT_TRUE(sp.addAltimeter(alt(25.0 + 0.1 * k, 6.0)));
    sp.publish(Time::fromSeconds(25.0 + 0.1 * k), &b);
    ASSERT_EQ(b.sensed_count, 0) << k;  // no slope across the gap (it would be 0.3 m/m)
  }
  ASSERT_TRUE(sp.addNavigation(nav(35.0, 35.0)));
  ASSERT_TRUE(sp.addAltimeter(alt(35.0, 6.0)));
  sp.publish(Time::fromSeconds(35.0), &b);
  ASSERT_EQ(b.sensed_count, 1);
  EXPECT_NEAR(b.sensed[0].signal, 0.0, 1e-12);
  EXPECT_EQ(b.detection_count, 0);
}

TEST(SensorProcessor, GivenZigzagPathWhenGradientThenPathDistanceNotDisplacementUsed) {
  // Out 6 m along x, back 6 m: 12 m of path, 0 m displacement. Bottom depth
  // depends on time only through path: 0.1 m per metre of path.
  SensorProcessor sp(sensorConfig(1), gradientConfig(FeatureMode::kRange, 0.0));
  Blackboard b;
  double path = 0.0;
  double x = 0.0;
  for (int k = 0; k <= 120; ++k) {
    if (k > 0) {
      x += k <= 60 ? 0.1 : -0.1;
      path += 0.1;
    }
    ASSERT_TRUE(sp.addNavigation(nav(0.1 * k, x)));
    ASSERT_TRUE(sp.addAltimeter(alt(0.1 * k, 3.0 + 0.1 * path)));
  }
  sp.publish(Time::fromSeconds(12.0), &b);
  ASSERT_GT(b.sensed_count, 0);
  EXPECT_NEAR(b.sensed[b.sensed_count - 1].signal, 0.1, 1e-9);
  EXPECT_NEAR(b.sensed[b.sensed_count - 1].position_m.x(), 0.0, 1e-9);
}

SensorConfig gatedConfig() {
  SensorConfig c = sensorConfig();
  c.outlier_gate_m = 1.0;
  c.outlier_window_samples = 5;
  return c;
}

// The outlier gate (sensor.outlier_gate_m): isolated false returns never reach the filter.
TEST(SensorProcessor, GivenIsolatedSpikesWhenGatedThenRejectedAsOutliersAndTheFilterUntouched) {
  SensorProcessor sp(gatedConfig(), contourConfig());
  ASSERT_TRUE(sp.addNavigation(nav(0.0, 0.0)));
  int accepted = 0;
  for (int k = 0; k < 50; ++k) {
    // 5 m of altitude, a spike to 0.5 m or 40 m at every 7th sample.
    const double a = k % 7 == 3 ? (k % 2 == 0 ? 0.5 : 40.0) : 5.0 + 0.01 * (k % 3);
    accepted += sp.addAltimeter(alt(0.2 * k, a)) ? 1 : 0;
  }
  EXPECT_EQ(sp.rejected().outlier, 7U);
  EXPECT_EQ(accepted, 43);
  Blackboard b;
  sp.publish(Time::fromSeconds(10.0), &b);
  EXPECT_NEAR(b.filtered_altitude_m, 5.01, 0.02) << "no spike in the moving average";
}

// A true step of the bottom (a cliff) is accepted once it is the window's majority: the gate
// delays a new depth by (window - 1) / 2 samples, never locks it out.
TEST(SensorProcessor, GivenAStepOfTheBottomWhenGatedThenAcceptedAfterHalfTheWindow) {
  SensorProcessor sp(gatedConfig(), contourConfig());
  ASSERT_TRUE(sp.addNavigation(nav(0.0, 0.0)));
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(sp.addAltimeter(alt(0.2 * k, 5.0)));
  std::vector<bool> accepted;
  for (int k = 10; k < 20; ++k) accepted.push_back(sp.addAltimeter(alt(0.2 * k, 9.0)));
  EXPECT_EQ(accepted,
            (std::vector<bool>{false, false, true, true, true, true, true, true, true, true}));
  EXPECT_EQ(sp.rejected().outlier, 2U);
}

TEST(SensorProcessor, GivenTheGateOffWhenSpikesThenEverySampleAcceptedAsThePaperFilters) {
  SensorProcessor sp(sensorConfig(), contourConfig());
  ASSERT_TRUE(sp.addNavigation(nav(0.0, 0.0)));
  for (int k = 0; k < 20; ++k) EXPECT_TRUE(sp.addAltimeter(alt(0.2 * k, k == 10 ? 40.0 : 5.0)));
  EXPECT_EQ(sp.rejected().outlier, 0U);
}

// A restart (a gap longer than max_sample_gap_s) empties the gate's window too: the bottom
// met after a long dropout is not judged against the depth before it.
TEST(SensorProcessor, GivenAGapWhenGatedThenTheNewDepthIsAcceptedAtOnce) {
  SensorProcessor sp(gatedConfig(), contourConfig());
  ASSERT_TRUE(sp.addNavigation(nav(0.0, 0.0)));
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(sp.addAltimeter(alt(0.2 * k, 5.0)));
  for (int k = 0; k < 5; ++k) EXPECT_TRUE(sp.addAltimeter(alt(20.0 + 0.2 * k, 12.0))) << k;
  EXPECT_EQ(sp.rejected().outlier, 0U);
}

// Finite but absurd navigation (a fuzzed 1e300 m position) is rejected as out of range, the
// last good pose kept: no plan is ever made from it.
TEST(SensorProcessor, GivenAbsurdNavigationWhenAddedThenRejectedOutOfRangeAndTheGoodPoseKept) {
  SensorProcessor sp(sensorConfig(), contourConfig());
  ASSERT_TRUE(sp.addNavigation(nav(0.0, 10.0)));
  EXPECT_FALSE(sp.addNavigation(nav(0.1, 1e300)));
  EXPECT_FALSE(sp.addNavigation(nav(0.2, 0.0, -2e7)));
  EXPECT_FALSE(sp.addNavigation(nav(0.3, 0.0, 0.0, 1e9)));
  NavigationSample fast = nav(0.4, 0.0);
  fast.speed_mps = 1e6;
  EXPECT_FALSE(sp.addNavigation(fast));
  EXPECT_EQ(sp.rejected().out_of_range, 4U);
  EXPECT_TRUE(sp.addNavigation(nav(0.5, 9.9e6)));  // 9 900 km: far, not absurd
  Blackboard b;
  sp.publish(Time::fromSeconds(0.5), &b);
  EXPECT_EQ(b.pose.position_m.x(), 9.9e6);
}

SensorConfig jumpGatedConfig() {
  SensorConfig c = sensorConfig();
  c.nav_jump_gate_m = 10.0;
  c.nav_jump_confirm_samples = 3;
  return c;
}

// The navigation jump gate (sensor.nav_jump_gate_m): a glitch of one sample is rejected, the
// pose held; a move the speed allows is not a jump.
TEST(SensorProcessor, GivenAOneSampleNavigationJumpWhenGatedThenRejectedAndThePoseHeld) {
  SensorProcessor sp(jumpGatedConfig(), contourConfig());
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(sp.addNavigation(nav(0.1 * k, 0.1 * k)));
  EXPECT_FALSE(sp.addNavigation(nav(1.0, 50.0)));  // 49 m off at 1 m/s: a glitch
  EXPECT_TRUE(sp.addNavigation(nav(1.1, 1.1)));
  EXPECT_EQ(sp.rejected().nav_jump, 1U);
  Blackboard b;
  sp.publish(Time::fromSeconds(1.1), &b);
  EXPECT_DOUBLE_EQ(b.pose.position_m.x(), 1.1);
}

// A jump that persists (a position fix) is accepted at the third agreeing sample, and the
// filter restarts: depths sensed in the old frame are not averaged with the new.
TEST(SensorProcessor, GivenAPersistentJumpWhenGatedThenAcceptedAsAFixAndTheFilterRestarted) {
  SensorProcessor sp(jumpGatedConfig(), contourConfig());
  for (int k = 0; k < 10; ++k) {
    ASSERT_TRUE(sp.addNavigation(nav(0.1 * k, 0.1 * k)));
    ASSERT_TRUE(sp.addAltimeter(alt(0.1 * k, 5.0)));
  }
  Blackboard b;
  sp.publish(Time::fromSeconds(0.9), &b);
  ASSERT_TRUE(b.filter_ready);
  EXPECT_FALSE(sp.addNavigation(nav(1.0, 40.0)));
  EXPECT_FALSE(sp.addNavigation(nav(1.1, 40.1)));
  EXPECT_TRUE(sp.addNavigation(nav(1.2, 40.2)));  // the third in a row: a fix
  EXPECT_TRUE(sp.addNavigation(nav(1.3, 40.3)));
  EXPECT_EQ(sp.rejected().nav_jump, 2U);
  sp.publish(Time::fromSeconds(1.3), &b);
  EXPECT_DOUBLE_EQ(b.pose.position_m.x(), 40.3);
  EXPECT_FALSE(b.filter_ready) << "restarted at the fix";
}

}  // namespace
}  // namespace trench_finder::core
