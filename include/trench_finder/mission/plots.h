// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Line charts (PNG, OpenCV core / imgproc / imgcodecs, no GUI) for the
// results report: several series, each a median line with an optional shaded
// band (the interquartile range), on one pair of axes with ticks, grid lines,
// axis names, a title and a legend in the right margin. Same look as the
// mission figures (figures.h): white background, Hershey simplex text, 90 px
// left / 72 px top / 70 px bottom / 260 px right margins, the y axis name
// above the axis, a title too long for the image set smaller.
//
// Non-finite points split a series' line and band (a gap). Every function
// returns false with `*error` naming the path and the problem; none throws.
// Not real-time code.
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace trench_finder::mission {

struct PlotSeries {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;       ///< the line (e.g. the median)
  std::vector<double> y_low;   ///< band lower edge (e.g. Q1); empty: no band
  std::vector<double> y_high;  ///< band upper edge (e.g. Q3); same size as y_low
  int colour_index = -1;       ///< palette index (stable colours across figures); -1: position
  bool dashed = false;
  bool markers = false;  ///< a dot at every finite point (sparse data)
};

struct LineChartOptions {
  std::string title;
  std::string x_label;
  std::string y_label;
  /// Axis ranges; NaN: the data's range (lines and bands; a flat range is widened).
  double x_min = std::numeric_limits<double>::quiet_NaN();
  double x_max = std::numeric_limits<double>::quiet_NaN();
  double y_min = std::numeric_limits<double>::quiet_NaN();
  double y_max = std::numeric_limits<double>::quiet_NaN();
  int plot_width_px = 900;   ///< clamped to [200, 4000]
  int plot_height_px = 480;  ///< clamped to [150, 3000]
  /// Text lines under the legend (e.g. "band: interquartile range").
  std::vector<std::string> notes;
  /// Custom x ticks (value, label), e.g. categories; empty: round numbers.
  std::vector<std::pair<double, std::string>> x_ticks;
};

/// Where the plot area sits in the image [px] (for tests and callers that annotate).
struct LineChartLayout {
  int plot_left_px = 0;
  int plot_top_px = 0;
  int plot_width_px = 0;
  int plot_height_px = 0;
  int image_width_px = 0;
  int image_height_px = 0;
};
[[nodiscard]] LineChartLayout lineChartLayout(const LineChartOptions& options);

/// The palette colour `index` (wraps around) as {r, g, b}. Colour 0 blue, 1 red, 2 orange,
/// 3 green, 4 purple, 5 brown, 6 pink, 7 grey, 8 olive, 9 cyan (the "tab10" colours).
[[nodiscard]] std::vector<int> paletteRgb(int index);

/// Draws `series` to `path` (PNG by the extension). False when `series` is empty, a
/// series' vectors differ in size, no point is finite (and no axis range is given), or
/// the file cannot be written.
[[nodiscard]] bool drawLineChart(const std::string& path, const std::vector<PlotSeries>& series,
                                 const LineChartOptions& options, std::string* error);

}  // namespace trench_finder::mission
