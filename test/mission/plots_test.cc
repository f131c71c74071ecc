// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/plots.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "support/scratch_dir.h"

namespace trench_finder::mission {
namespace {

const std::string kScratchRoot = test::scratchRoot("tf_plots_");
[[maybe_unused]] ::testing::Environment* const kScratchCleanup =
    ::testing::AddGlobalTestEnvironment(new test::ScratchCleanup(kScratchRoot));
std::string scratchDir() { return test::scratchDirIn(kScratchRoot); }

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

PlotSeries rising(const std::string& label, double scale) {
  PlotSeries s;
  s.label = label;
  for (int i = 0; i <= 20; ++i) {
    const double x = 0.5 * i;
    const double y = scale * (1.0 - std::exp(-0.3 * x));
    s.x.push_back(x);
    s.y.push_back(y);
    s.y_low.push_back(std::max(0.0, y - 0.05));
    s.y_high.push_back(std::min(1.0, y + 0.05));
  }
  return s;
}

LineChartOptions coverageOptions() {
  LineChartOptions o;
  o.title = "Coverage vs time";
  o.x_label = "mission time [h]";
  o.y_label = "contour coverage";
  o.y_min = 0.0;
  o.y_max = 1.0;
  o.notes = {"band: interquartile range"};
  return o;
}

bool isWhite(const cv::Vec3b& p) { return p[0] == 255 && p[1] == 255 && p[2] == 255; }
bool isGrey(const cv::Vec3b& p) { return p[0] == p[1] && p[1] == p[2]; }

// Pixels inside the plot area whose colour is neither white nor a grey (grid lines).
int colouredPixelsInPlot(const cv::Mat& img, const LineChartLayout& l) {
  int n = 0;
  for (int r = l.plot_top_px; r < l.plot_top_px + l.plot_height_px; ++r) {
    for (int c = l.plot_left_px; c < l.plot_left_px + l.plot_width_px; ++c) {
      const cv::Vec3b p = img.at<cv::Vec3b>(r, c);
      if (!isWhite(p) && !isGrey(p)) ++n;
    }
  }
  return n;
}

TEST(DrawLineChart, GivenTwoSeriesWithBandsWhenDrawnThenPngHasColouredPixelsInsideTheAxes) {
  const std::string path = scratchDir() + "/chart.png";
  std::string error;
  ASSERT_TRUE(drawLineChart(path, {rising("a", 0.9), rising("b", 0.5)}, coverageOptions(), &error))
      << error;
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  const LineChartLayout l = lineChartLayout(coverageOptions());
  EXPECT_EQ(img.cols, l.image_width_px);
  EXPECT_EQ(img.rows, l.image_height_px);
  // Two 2 px lines across 900 px plus their bands: far more than a few stray pixels.
  EXPECT_GT(colouredPixelsInPlot(img, l), 5000);
  // The first series' colour (palette 0, blue) appears on its line: a pixel close to it.
  const std::vector<int> blue = paletteRgb(0);
  bool found = false;
  for (int r = l.plot_top_px; r < l.plot_top_px + l.plot_height_px && !found; ++r) {
    for (int c = l.plot_left_px; c < l.plot_left_px + l.plot_width_px && !found; ++c) {
      const cv::Vec3b p = img.at<cv::Vec3b>(r, c);
      found = std::abs(p[2] - blue[0]) < 8 && std::abs(p[1] - blue[1]) < 8 &&
              std::abs(p[0] - blue[2]) < 8;
    }
  }
  EXPECT_TRUE(found);
  // The frame: a black column just left of the plot.
  const cv::Vec3b frame = img.at<cv::Vec3b>(l.plot_top_px + 10, l.plot_left_px - 1);
  EXPECT_EQ(frame, cv::Vec3b(0, 0, 0));
  // Something (legend text and swatches) in the right margin.
  int margin_ink = 0;
  for (int r = l.plot_top_px; r < l.plot_top_px + 60; ++r) {
    for (int c = l.plot_left_px + l.plot_width_px + 5; c < l.image_width_px; ++c) {
      margin_ink += isWhite(img.at<cv::Vec3b>(r, c)) ? 0 : 1;
    }
  }
  EXPECT_GT(margin_ink, 100);
}

TEST(DrawLineChart, GivenDataAboveTheYRangeWhenDrawnThenClippedToThePlot) {
  const std::string path = scratchDir() + "/clipped.png";
  PlotSeries s = rising("high", 3.0);  // mostly above y_max = 1
  std::string error;
  ASSERT_TRUE(drawLineChart(path, {s}, coverageOptions(), &error)) << error;
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  const LineChartLayout l = lineChartLayout(coverageOptions());
  // Above the plot (between the title and the frame) no series colour leaks out.
  const std::vector<int> blue = paletteRgb(0);
  int leaked = 0;
  for (int r = l.plot_top_px - 8; r < l.plot_top_px - 1; ++r) {
    for (int c = l.plot_left_px + 300; c < l.plot_left_px + l.plot_width_px; ++c) {
      const cv::Vec3b p = img.at<cv::Vec3b>(r, c);
      leaked += (std::abs(p[2] - blue[0]) < 30 && std::abs(p[0] - blue[2]) < 30) ? 1 : 0;
    }
  }
  EXPECT_EQ(leaked, 0);
  EXPECT_GT(colouredPixelsInPlot(img, l), 500);
}

TEST(DrawLineChart, GivenGapsAndAutoRangeWhenDrawnThenWritten) {
  PlotSeries s;
  s.label = "gappy";
  s.x = {0.0, 1.0, 2.0, 3.0, 4.0};
  s.y = {1.0, 2.0, kNaN, 4.0, 5.0};
  s.markers = true;
  s.dashed = true;
  LineChartOptions o;
  o.x_ticks = {{0.0, "perfect"}, {4.0, "mission3"}};
  std::string error;
  const std::string path = scratchDir() + "/gaps.png";
  ASSERT_TRUE(drawLineChart(path, {s}, o, &error)) << error;
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_GT(colouredPixelsInPlot(img, lineChartLayout(o)), 100);
}

TEST(DrawLineChart, GivenBadInputWhenDrawnThenFalseWithAReason) {
  std::string error;
  const std::string dir = scratchDir();
  EXPECT_FALSE(drawLineChart(dir + "/none.png", {}, LineChartOptions{}, &error));
  EXPECT_NE(error.find("no series"), std::string::npos) << error;

  PlotSeries mismatched;
  mismatched.label = "m";
  mismatched.x = {0.0, 1.0};
  mismatched.y = {0.0};
  EXPECT_FALSE(drawLineChart(dir + "/m.png", {mismatched}, LineChartOptions{}, &error));
  EXPECT_NE(error.find("different sizes"), std::string::npos) << error;

  PlotSeries all_nan;
  all_nan.label = "nan";
  all_nan.x = {0.0, 1.0};
  all_nan.y = {kNaN, kNaN};
  EXPECT_FALSE(drawLineChart(dir + "/nan.png", {all_nan}, LineChartOptions{}, &error));
  EXPECT_NE(error.find("no finite point"), std::string::npos) << error;

  EXPECT_FALSE(
      drawLineChart("/nonexistent_dir/x.png", {rising("a", 0.5)}, coverageOptions(), &error));
  EXPECT_NE(error.find("/nonexistent_dir/x.png"), std::string::npos) << error;
}

TEST(Palette, GivenIndicesWhenPaletteThenTab10AndWrapsAround) {
  EXPECT_EQ(paletteRgb(0), (std::vector<int>{31, 119, 180}));
  EXPECT_EQ(paletteRgb(1), (std::vector<int>{214, 39, 40}));
  EXPECT_EQ(paletteRgb(10), paletteRgb(0));
  EXPECT_EQ(paletteRgb(-1), paletteRgb(9));
}

TEST(LineChartLayout, GivenExtremeSizesWhenLayoutThenClamped) {
  LineChartOptions o;
  o.plot_width_px = 10;
  o.plot_height_px = 100000;
  const LineChartLayout l = lineChartLayout(o);
  EXPECT_EQ(l.plot_width_px, 200);
  EXPECT_EQ(l.plot_height_px, 3000);
  EXPECT_EQ(l.image_width_px, l.plot_left_px + 200 + 260);
}

}  // namespace
}  // namespace trench_finder::mission
