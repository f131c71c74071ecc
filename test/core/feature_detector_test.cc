// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/feature_detector.h"

#include <gtest/gtest.h>

#include <limits>

namespace trench_finder::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

SensedPoint at(double x_m, double signal, double t_s = 0.0) {
  SensedPoint p;
  p.stamp = Time::fromSeconds(t_s);
  p.position_m = Point2(x_m, 2.0 * x_m);
  p.bottom_depth_m = signal;
  p.signal = signal;
  return p;
}

DetectionConfig contour(double threshold = 7.0, double dead_band = 0.02) {
  DetectionConfig c;
  c.mode = FeatureMode::kContour;
  c.threshold = threshold;
  c.dead_band = dead_band;
  return c;
}

TEST(FeatureDetectorContour, GivenFirstSampleAboveBandWhenUpdatedThenSideSetAndNoDetection) {
  FeatureDetector d(contour());
  Detection out;
  EXPECT_EQ(d.side(), 0);
  EXPECT_FALSE(d.update(at(0.0, 8.0), &out));
  EXPECT_EQ(d.side(), 1);
  EXPECT_FALSE(d.inFeature());
}

TEST(FeatureDetectorContour, GivenFirstSamplesInsideBandWhenBelowThenFirstAssignmentIsNoCrossing) {
  FeatureDetector d(contour());
  Detection out;
  EXPECT_FALSE(d.update(at(0.0, 7.01), &out));
  EXPECT_EQ(d.side(), 0);
  EXPECT_TRUE(d.inFeature());
  EXPECT_FALSE(d.update(at(1.0, 6.0), &out));  // 0 -> -1 is not a crossing
  EXPECT_EQ(d.side(), -1);
  EXPECT_TRUE(d.update(at(2.0, 8.0), &out));  // -1 -> +1 is
  EXPECT_EQ(d.side(), 1);
}

TEST(FeatureDetectorContour, GivenCrossingDownwardWhenUpdatedThenPositionAndStampInterpolated) {
  FeatureDetector d(contour());
  Detection out;
  EXPECT_FALSE(d.update(at(0.0, 7.5, 10.0), &out));
  ASSERT_TRUE(d.update(at(10.0, 6.5, 11.0), &out));
  EXPECT_NEAR(out.position_m.x(), 5.0, 1e-12);
  EXPECT_NEAR(out.position_m.y(), 10.0, 1e-12);
  EXPECT_EQ(out.stamp, Time::fromSeconds(10.5));
  EXPECT_DOUBLE_EQ(out.signal, 6.5);
  EXPECT_EQ(d.side(), -1);
}

TEST(FeatureDetectorContour, GivenCrossingUpwardWhenUpdatedThenInterpolatedAtThreshold) {
  FeatureDetector d(contour());
  Detection out;
  d.update(at(0.0, 6.0), &out);
  ASSERT_TRUE(d.update(at(4.0, 8.0), &out));  // 7.0 is half way
  EXPECT_NEAR(out.position_m.x(), 2.0, 1e-12);
  ASSERT_TRUE(d.update(at(5.0, 6.9), &out));  // past 6.98: flips straight back
  EXPECT_NEAR(out.position_m.x(), 4.0 + 1.0 / 1.1, 1e-12);
}

TEST(FeatureDetectorContour, GivenThresholdPassedInsideBandWhenFlipThenReportedWhereItWasPassed) {
  FeatureDetector d(contour());
  Detection out;
  d.update(at(0.0, 7.5, 0.0), &out);
  EXPECT_FALSE(d.update(at(1.0, 6.99, 1.0), &out));  // below 7 but inside the band: side stays +1
  EXPECT_EQ(d.side(), 1);
  ASSERT_TRUE(d.update(at(2.0, 6.97, 2.0), &out));  // leaves the band here, passed 7 before
  const double x = 0.5 / 0.51;                      // where 7.5 -> 6.99 passes 7.0
  EXPECT_NEAR(out.position_m.x(), x, 1e-12);
  EXPECT_NEAR(out.position_m.y(), 2.0 * x, 1e-12);
  EXPECT_NEAR((out.stamp - Time()).seconds(), x, 1e-9);
  EXPECT_DOUBLE_EQ(out.signal, 6.97);
}

TEST(FeatureDetectorContour, GivenGentleSlopeWhenCrossedThenNoDeadBandBias) {
  // 0.01 m/m, samples 0.2 m apart: the signal leaves the +-0.02 band 2 m past
  // the 7 m point; the detection is at the 7 m point, both ways.
  FeatureDetector d(contour());
  Detection out;
  int detections = 0;
  for (int i = 0; i <= 200; ++i) {
    const double x = 0.2 * i;  // 0 .. 40 m, 7 m at x = 20
    if (d.update(at(x, 6.8 + 0.01 * x), &out)) {
      ++detections;
      EXPECT_NEAR(out.position_m.x(), 20.0, 1e-9);
    }
  }
  for (int i = 200; i >= 0; --i) {
    const double x = 0.2 * i;
    if (d.update(at(x, 6.8 + 0.01 * x), &out)) {
      ++detections;
      EXPECT_NEAR(out.position_m.x(), 20.0, 1e-9);
    }
  }
  EXPECT_EQ(detections, 2);
}

TEST(FeatureDetectorContour, GivenNoisePassingThresholdSeveralTimesWhenFlipThenMidpointOfPasses) {
  FeatureDetector d(contour());
  Detection out;
  d.update(at(0.0, 7.5), &out);
  EXPECT_FALSE(d.update(at(1.0, 6.99), &out));  // falling pass at x = 0.5 / 0.51
  EXPECT_FALSE(d.update(at(2.0, 7.01), &out));  // rising pass at 1.5: the other direction
  EXPECT_FALSE(d.update(at(3.0, 6.99), &out));  // falling pass at 2.5
  ASSERT_TRUE(d.update(at(4.0, 6.5), &out));
  EXPECT_NEAR(out.position_m.x(), 0.5 * (0.5 / 0.51 + 2.5), 1e-9);
  // After leaving the band the passes are settled: the next crossing stands alone.
  ASSERT_TRUE(d.update(at(5.0, 7.5), &out));
  EXPECT_NEAR(out.position_m.x(), 4.5, 1e-12);
}

TEST(FeatureDetectorContour, GivenResetWhenInsideBandThenEarlierPassesForgotten) {
  FeatureDetector d(contour());
  Detection out;
  d.update(at(0.0, 7.5), &out);
  d.update(at(1.0, 6.99), &out);  // a falling pass at ~0.98
  d.reset();
  EXPECT_FALSE(d.update(at(10.0, 7.5), &out));
  EXPECT_FALSE(d.update(at(11.0, 7.01), &out));
  ASSERT_TRUE(d.update(at(12.0, 6.5), &out));
  EXPECT_NEAR(out.position_m.x(), 11.0 + 0.01 / 0.51, 1e-12);
}

TEST(FeatureDetectorContour, GivenNoiseInsideDeadBandWhenUpdatedThenNoChatterAndInFeature) {
  FeatureDetector d(contour());
  Detection out;
  d.update(at(0.0, 7.5), &out);
  int detections = 0;
  for (int i = 0; i < 100; ++i) {
    const double s = 7.0 + ((i % 2) != 0 ? 0.019 : -0.019);
    detections += d.update(at(1.0 + i, s), &out) ? 1 : 0;
    EXPECT_TRUE(d.inFeature());
  }
  EXPECT_EQ(detections, 0);
  EXPECT_EQ(d.side(), 1);
  EXPECT_TRUE(d.update(at(200.0, 6.979), &out));
}

TEST(FeatureDetectorContour, GivenSignalExactlyOnBandEdgeWhenUpdatedThenSideUnchanged) {
  FeatureDetector d(contour(7.0, 0.25));  // exactly representable band edges
  Detection out;
  d.update(at(0.0, 8.0), &out);
  EXPECT_FALSE(d.update(at(1.0, 6.75), &out));  // not strictly below 6.75
  EXPECT_EQ(d.side(), 1);
  EXPECT_TRUE(d.inFeature());  // |6.75 - 7| <= 0.25
  EXPECT_TRUE(d.update(at(2.0, 6.7499), &out));
}

TEST(FeatureDetectorContour, GivenRepeatedCrossingsWhenUpdatedThenOneDetectionEach) {
  FeatureDetector d(contour());
  Detection out;
  int detections = 0;
  const double signals[] = {6.0, 8.0, 8.5, 6.0, 5.0, 7.5, 6.5};
  for (int i = 0; i < 7; ++i) detections += d.update(at(i, signals[i]), &out) ? 1 : 0;
  EXPECT_EQ(detections, 4);
}

TEST(FeatureDetectorContour, GivenNonFiniteSignalWhenUpdatedThenIgnoredAndStateUnchanged) {
  FeatureDetector d(contour());
  Detection out;
  out.signal = -123.0;
  d.update(at(0.0, 7.5), &out);
  EXPECT_FALSE(d.update(at(5.0, kNaN), &out));
  EXPECT_FALSE(d.update(at(6.0, std::numeric_limits<double>::infinity()), &out));
  EXPECT_FALSE(d.update(at(7.0, -std::numeric_limits<double>::infinity()), &out));
  EXPECT_EQ(d.side(), 1);
  EXPECT_EQ(out.signal, -123.0);  // untouched
  // The previous sample is still x = 0: interpolation between 0 and 10.
  ASSERT_TRUE(d.update(at(10.0, 6.5), &out));
  EXPECT_NEAR(out.position_m.x(), 5.0, 1e-12);
}

TEST(FeatureDetectorContour, GivenNonFinitePositionWhenUpdatedThenIgnored) {
  FeatureDetector d(contour());
  Detection out;
  d.update(at(0.0, 7.5), &out);
  SensedPoint bad = at(1.0, 6.0);
  bad.position_m.x() = kNaN;
  EXPECT_FALSE(d.update(bad, &out));
  EXPECT_EQ(d.side(), 1);
}

TEST(FeatureDetectorContour, GivenNullOutputWhenDetectionThenStateUpdatedWithoutCrash) {
  FeatureDetector d(contour());
  d.update(at(0.0, 7.5), nullptr);
  EXPECT_TRUE(d.update(at(1.0, 6.5), nullptr));
  EXPECT_EQ(d.side(), -1);
}

TEST(FeatureDetectorContour, GivenResetWhenUpdatedThenFirstAssignmentAgainNoCrossing) {
  FeatureDetector d(contour());
  Detection out;
  d.update(at(0.0, 7.5), &out);
  d.reset();
  EXPECT_EQ(d.side(), 0);
  EXPECT_FALSE(d.inFeature());
  EXPECT_FALSE(d.update(at(1.0, 6.5), &out));
  EXPECT_EQ(d.side(), -1);
}

DetectionConfig range() {
  DetectionConfig c;
  c.mode = FeatureMode::kRange;
  c.range_min = 6.5;
  c.range_max = 7.5;
  c.dead_band = 0.25;
  return c;
}

TEST(FeatureDetectorRange, GivenSamplesWhenInsideRangeThenDetectionAtEachSamplePosition) {
  FeatureDetector d(range());
  Detection out;
  EXPECT_FALSE(d.update(at(0.0, 6.4), &out));
  EXPECT_FALSE(d.inFeature());
  ASSERT_TRUE(d.update(at(1.0, 6.5), &out));  // bound inclusive
  EXPECT_NEAR(out.position_m.x(), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(out.signal, 6.5);
  ASSERT_TRUE(d.update(at(2.0, 7.0), &out));
  EXPECT_NEAR(out.position_m.x(), 2.0, 1e-12);
  EXPECT_TRUE(d.update(at(3.0, 7.5), &out));
  EXPECT_TRUE(d.inFeature());
}

TEST(FeatureDetectorRange, GivenInsideWhenSignalWithinDeadBandOutsideThenStillInside) {
  FeatureDetector d(range());
  Detection out;
  d.update(at(0.0, 7.0), &out);
  EXPECT_TRUE(d.update(at(1.0, 7.7), &out));   // <= 7.5 + 0.25
  EXPECT_TRUE(d.update(at(2.0, 6.3), &out));   // >= 6.5 - 0.25
  EXPECT_TRUE(d.update(at(3.0, 7.75), &out));  // exactly on the widened bound
  EXPECT_FALSE(d.update(at(4.0, 7.76), &out));
  EXPECT_FALSE(d.inFeature());
  // Outside again: the widened bound no longer applies, re-entry needs the true range.
  EXPECT_FALSE(d.update(at(5.0, 7.6), &out));
  EXPECT_TRUE(d.update(at(6.0, 7.4), &out));
  EXPECT_FALSE(d.update(at(7.0, 6.2), &out));  // below 6.5 - 0.25
}

TEST(FeatureDetectorRange, GivenNeverInsideWhenUpdatedThenNoDetection) {
  FeatureDetector d(range());
  Detection out;
  int detections = 0;
  for (int i = 0; i < 50; ++i) detections += d.update(at(i, 5.0 + 0.02 * i), &out) ? 1 : 0;
  EXPECT_EQ(detections, 0);
  EXPECT_FALSE(d.update(at(60.0, kNaN), &out));
}

DetectionConfig region(RegionSide side) {
  DetectionConfig c;
  c.mode = FeatureMode::kRegion;
  c.threshold = 7.0;
  c.dead_band = 0.25;
  c.region_side = side;
  return c;
}

TEST(FeatureDetectorRegion, GivenAboveWhenSignalCrossesThenHysteresisOnBothEdges) {
  FeatureDetector d(region(RegionSide::kAbove));
  Detection out;
  EXPECT_FALSE(d.update(at(0.0, 7.2), &out));  // above 7 but not past the band
  EXPECT_FALSE(d.inFeature());
  ASSERT_TRUE(d.update(at(1.0, 7.3), &out));
  EXPECT_NEAR(out.position_m.x(), 1.0, 1e-12);
  EXPECT_TRUE(d.update(at(2.0, 6.8), &out));  // below 7 but not past the band: still inside
  EXPECT_TRUE(d.update(at(3.0, 6.75), &out));
  EXPECT_FALSE(d.update(at(4.0, 6.7), &out));
  EXPECT_FALSE(d.inFeature());
  EXPECT_FALSE(d.update(at(5.0, 7.1), &out));
}

TEST(FeatureDetectorRegion, GivenBelowWhenSignalCrossesThenMirroredHysteresis) {
  FeatureDetector d(region(RegionSide::kBelow));
  Detection out;
  EXPECT_FALSE(d.update(at(0.0, 6.8), &out));
  ASSERT_TRUE(d.update(at(1.0, 6.7), &out));
  EXPECT_TRUE(d.update(at(2.0, 7.2), &out));
  EXPECT_FALSE(d.update(at(3.0, 7.3), &out));
  EXPECT_FALSE(d.inFeature());
  EXPECT_FALSE(d.update(at(4.0, 6.9), &out));
  EXPECT_TRUE(d.update(at(5.0, 1.0), &out));
}

TEST(FeatureDetectorRegion, GivenInsideWhenNonFiniteThenIgnoredAndStillInside) {
  FeatureDetector d(region(RegionSide::kAbove));
  Detection out;
  d.update(at(0.0, 9.0), &out);
  EXPECT_FALSE(d.update(at(1.0, kNaN), &out));
  EXPECT_TRUE(d.inFeature());
  EXPECT_TRUE(d.update(at(2.0, 9.0), &out));
}

}  // namespace
}  // namespace trench_finder::core
