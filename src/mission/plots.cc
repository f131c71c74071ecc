// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/plots.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <exception>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "trench_finder/mission/image_text.h"
#include "trench_finder/mission/output_writers.h"

namespace trench_finder::mission {
namespace {

// Layout [px] (as figures.cc).
constexpr int kMarginLeft = 90;
constexpr int kMarginTop = 72;  // title and the y axis name above the plot
constexpr int kMarginRight = 260;
constexpr int kMarginBottom = 70;
constexpr int kMinImageHeight = 360;
constexpr int kSideGap = 30;
constexpr int kLegendRowHeight = 24;
constexpr int kLegendSampleWidth = 36;
constexpr int kTickLength = 6;
constexpr int kMaxTicks = 10;
constexpr double kBandAlpha = 0.22;
constexpr double kClampPx = 1.0e6;
constexpr int kShift = 4;
constexpr double kShiftScale = 16.0;
constexpr double kDashOnPx = 10.0;
constexpr double kDashOffPx = 6.0;

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kTitleScale = 0.8;
constexpr double kLabelScale = 0.45;
constexpr double kAxisNameScale = 0.55;

const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kGridGrey(225, 225, 225);
const cv::Scalar kSymbolGrey(90, 90, 90);

// tab10, RGB.
constexpr std::array<std::array<int, 3>, 10> kPalette = {{{31, 119, 180},
                                                          {214, 39, 40},
                                                          {255, 127, 14},
                                                          {44, 160, 44},
                                                          {148, 103, 189},
                                                          {140, 86, 75},
                                                          {227, 119, 194},
                                                          {127, 127, 127},
                                                          {188, 189, 34},
                                                          {23, 190, 207}}};

void setError(std::string* error, std::string message) {
  if (error != nullptr) *error = std::move(message);
}

cv::Scalar bgr(int index) {
  const std::vector<int> c = paletteRgb(index);
  return cv::Scalar(c[2], c[1], c[0]);
}

void putLabel(cv::Mat& img, const std::string& s, cv::Point org, double scale, int thickness,
              const cv::Scalar& colour = kBlack) {
  cv::putText(img, asciiText(s), org, kFont, scale, colour, thickness, cv::LINE_AA);
}

// A round tick step (1, 2 or 5 x 10^k) giving at most kMaxTicks ticks over `span`.
double tickStep(double span) {
  if (!(span > 0.0) || !std::isfinite(span)) return 1.0;
  const double raw = span / kMaxTicks;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * decade >= raw * (1.0 - 1e-9)) return m * decade;
  }
  return 10.0 * decade;
}

int decimalsFor(double step) {
  if (step >= 1.0) return 0;
  return std::min(6, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  [[nodiscard]] bool valid() const { return lo <= hi; }
};

// Fills the missing ends of `r` from `given_lo/hi` (NaN: keep) and widens a flat range.
bool finishRange(Range r, double given_lo, double given_hi, double* lo, double* hi) {
  if (std::isfinite(given_lo)) r.lo = given_lo;
  if (std::isfinite(given_hi)) r.hi = given_hi;
  if (!std::isfinite(r.lo) || !std::isfinite(r.hi)) return false;
  if (r.hi < r.lo) std::swap(r.lo, r.hi);
  if (r.hi - r.lo < 1e-12 * std::max(1.0, std::abs(r.lo))) {
    const double pad = std::max(0.5, 0.05 * std::abs(r.lo));
    if (!std::isfinite(given_lo)) r.lo -= pad;
    if (!std::isfinite(given_hi)) r.hi += pad;
    if (r.hi <= r.lo) r.hi = r.lo + pad;
  }
  *lo = r.lo;
  *hi = r.hi;
  return true;
}

struct Mapping {
  LineChartLayout l;
  double x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;
  // Plot-relative pixel coordinates (continuous).
  [[nodiscard]] double px(double x) const {
    return std::clamp((x - x0) / (x1 - x0) * l.plot_width_px, -kClampPx, kClampPx);
  }
  [[nodiscard]] double py(double y) const {
    return std::clamp((y1 - y) / (y1 - y0) * l.plot_height_px, -kClampPx, kClampPx);
  }
  [[nodiscard]] cv::Point fixed(double x, double y) const {
    return {static_cast<int>(std::lround(px(x) * kShiftScale)),
            static_cast<int>(std::lround(py(y) * kShiftScale))};
  }
};

// Index runs [begin, end) where every one of `cols` is finite.
std::vector<std::pair<std::size_t, std::size_t>> finiteRuns(
    std::size_t n, const std::vector<const std::vector<double>*>& cols) {
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  std::size_t start = 0;
  bool in_run = false;
  for (std::size_t i = 0; i <= n; ++i) {
    bool good = i < n;
    for (const auto* c : cols) good = good && std::isfinite((*c)[i]);
    if (good && !in_run) {
      start = i;
      in_run = true;
    } else if (!good && in_run) {
      runs.emplace_back(start, i);
      in_run = false;
    }
  }
  return runs;
}

void drawBand(cv::Mat& plot, const Mapping& m, const PlotSeries& s, const cv::Scalar& colour) {
  if (s.y_low.empty()) return;
  std::vector<std::vector<cv::Point>> polys;
  for (const auto& [b, e] : finiteRuns(s.x.size(), {&s.x, &s.y_low, &s.y_high})) {
    std::vector<cv::Point> poly;
    for (std::size_t i = b; i < e; ++i) poly.push_back(m.fixed(s.x[i], s.y_high[i]));
    for (std::size_t i = e; i-- > b;) poly.push_back(m.fixed(s.x[i], s.y_low[i]));
    if (e - b == 1) {  // a single point: a thin vertical bar
      poly = {m.fixed(s.x[b], s.y_high[b]), m.fixed(s.x[b], s.y_low[b])};
      cv::polylines(plot, std::vector<std::vector<cv::Point>>{poly}, false, colour, 6, cv::LINE_AA,
                    kShift);
      continue;
    }
    polys.push_back(std::move(poly));
  }
  if (polys.empty()) return;
  cv::Mat overlay = plot.clone();
  cv::fillPoly(overlay, polys, colour, cv::LINE_AA, kShift);
  cv::addWeighted(overlay, kBandAlpha, plot, 1.0 - kBandAlpha, 0.0, plot);
}

void drawLine(cv::Mat& plot, const Mapping& m, const PlotSeries& s, const cv::Scalar& colour) {
  for (const auto& [b, e] : finiteRuns(s.x.size(), {&s.x, &s.y})) {
    if (s.markers) {
      for (std::size_t i = b; i < e; ++i) {
        cv::circle(plot, m.fixed(s.x[i], s.y[i]), static_cast<int>(4 * kShiftScale), colour,
                   cv::FILLED, cv::LINE_AA, kShift);
      }
    }
    if (e - b < 2) continue;
    if (!s.dashed) {
      std::vector<cv::Point> pts;
      for (std::size_t i = b; i < e; ++i) pts.push_back(m.fixed(s.x[i], s.y[i]));
      cv::polylines(plot, std::vector<std::vector<cv::Point>>{pts}, false, colour, 2, cv::LINE_AA,
                    kShift);
      continue;
    }
    double phase = 0.0;
    const double period = kDashOnPx + kDashOffPx;
    for (std::size_t i = b + 1; i < e; ++i) {
      const double ax = m.px(s.x[i - 1]), ay = m.py(s.y[i - 1]);
      const double bx = m.px(s.x[i]), by = m.py(s.y[i]);
      const double len = std::hypot(bx - ax, by - ay);
      double t = 0.0;
      while (t < len) {
        const bool on = phase < kDashOnPx;
        const double step = std::min(len - t, on ? kDashOnPx - phase : period - phase);
        if (on) {
          const double f0 = t / len, f1 = (t + step) / len;
          const cv::Point p0(static_cast<int>(std::lround((ax + f0 * (bx - ax)) * kShiftScale)),
                             static_cast<int>(std::lround((ay + f0 * (by - ay)) * kShiftScale)));
          const cv::Point p1(static_cast<int>(std::lround((ax + f1 * (bx - ax)) * kShiftScale)),
                             static_cast<int>(std::lround((ay + f1 * (by - ay)) * kShiftScale)));
          cv::line(plot, p0, p1, colour, 2, cv::LINE_AA, kShift);
        }
        t += step;
        phase += step;
        if (phase >= period - 1e-9) phase = 0.0;
      }
    }
  }
}

bool draw(const std::string& path, const std::vector<PlotSeries>& series, const LineChartOptions& o,
          std::string* error) {
  if (series.empty()) {
    setError(error, "cannot write '" + path + "': no series to draw");
    return false;
  }
  Range xr;
  Range yr;
  for (const PlotSeries& s : series) {
    if (s.y.size() != s.x.size() ||
        (!s.y_low.empty() && (s.y_low.size() != s.x.size() || s.y_high.size() != s.x.size())) ||
        (s.y_low.empty() && !s.y_high.empty())) {
      setError(error, "cannot write '" + path + "': series '" + s.label +
                          "' has x, y and band vectors of different sizes");
      return false;
    }
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i])) continue;
      const bool any =
          std::isfinite(s.y[i]) ||
          (!s.y_low.empty() && (std::isfinite(s.y_low[i]) || std::isfinite(s.y_high[i])));
      if (!any) continue;
      xr.add(s.x[i]);
      yr.add(s.y[i]);
      if (!s.y_low.empty()) {
        yr.add(s.y_low[i]);
        yr.add(s.y_high[i]);
      }
    }
  }
  for (const auto& [v, label] : o.x_ticks) xr.add(v);
  Mapping m;
  m.l = lineChartLayout(o);
  if (!finishRange(xr, o.x_min, o.x_max, &m.x0, &m.x1) ||
      !finishRange(yr, o.y_min, o.y_max, &m.y0, &m.y1)) {
    setError(error, "cannot write '" + path + "': no finite point to draw and no axis range");
    return false;
  }
  const LineChartLayout& l = m.l;
  cv::Mat image(l.image_height_px, l.image_width_px, CV_8UC3, kWhite);
  cv::Mat plot = image(cv::Rect(l.plot_left_px, l.plot_top_px, l.plot_width_px, l.plot_height_px));
  const int bottom = l.plot_top_px + l.plot_height_px;

  // Grid lines and ticks.
  std::vector<std::pair<double, std::string>> xt = o.x_ticks;
  if (xt.empty()) {
    const double step = tickStep(m.x1 - m.x0);
    for (double v = std::ceil(m.x0 / step - 1e-9) * step; v <= m.x1 + 1e-9 * step; v += step) {
      xt.emplace_back(v, fixedText(v, decimalsFor(step)));
    }
  }
  const double ystep = tickStep(m.y1 - m.y0);
  std::vector<std::pair<double, std::string>> yt;
  for (double v = std::ceil(m.y0 / ystep - 1e-9) * ystep; v <= m.y1 + 1e-9 * ystep; v += ystep) {
    yt.emplace_back(v, fixedText(v, decimalsFor(ystep)));
  }
  for (const auto& [v, s] : xt) {
    if (v < m.x0 - 1e-9 || v > m.x1 + 1e-9) continue;
    const int x = static_cast<int>(std::lround(m.px(v)));
    cv::line(plot, {x, 0}, {x, l.plot_height_px - 1}, kGridGrey, 1);
  }
  for (const auto& [v, s] : yt) {
    const int y = static_cast<int>(std::lround(m.py(v)));
    cv::line(plot, {0, y}, {l.plot_width_px - 1, y}, kGridGrey, 1);
  }

  // Bands first (all of them), then the lines over every band.
  for (std::size_t k = 0; k < series.size(); ++k) {
    const int c = series[k].colour_index >= 0 ? series[k].colour_index : static_cast<int>(k);
    drawBand(plot, m, series[k], bgr(c));
  }
  for (std::size_t k = 0; k < series.size(); ++k) {
    const int c = series[k].colour_index >= 0 ? series[k].colour_index : static_cast<int>(k);
    drawLine(plot, m, series[k], bgr(c));
  }

  // Frame, tick marks and labels.
  cv::rectangle(
      image,
      cv::Rect(l.plot_left_px - 1, l.plot_top_px - 1, l.plot_width_px + 2, l.plot_height_px + 2),
      kBlack, 1);
  for (const auto& [v, s] : xt) {
    if (v < m.x0 - 1e-9 || v > m.x1 + 1e-9) continue;
    const int x = l.plot_left_px + static_cast<int>(std::lround(m.px(v)));
    cv::line(image, {x, bottom}, {x, bottom + kTickLength}, kBlack, 1);
    putLabel(image, s, {x - textWidth(s, kLabelScale, 1) / 2, bottom + kTickLength + 16},
             kLabelScale, 1);
  }
  for (const auto& [v, s] : yt) {
    const int y = l.plot_top_px + static_cast<int>(std::lround(m.py(v)));
    cv::line(image, {l.plot_left_px - 1 - kTickLength, y}, {l.plot_left_px - 1, y}, kBlack, 1);
    putLabel(image, s, {l.plot_left_px - kTickLength - 6 - textWidth(s, kLabelScale, 1), y + 5},
             kLabelScale, 1);
  }
  if (!o.x_label.empty()) {
    putLabel(image, o.x_label,
             {l.plot_left_px + l.plot_width_px / 2 - textWidth(o.x_label, kAxisNameScale, 1) / 2,
              bottom + 52},
             kAxisNameScale, 1);
  }
  if (!o.y_label.empty()) putLabel(image, o.y_label, {8, l.plot_top_px - 10}, kAxisNameScale, 1);
  if (!o.title.empty()) {
    // Long titles are set smaller so that they fit the image.
    const int room = l.image_width_px - 8;
    const int full = textWidth(o.title, kTitleScale, 2);
    const double scale = full > room ? kTitleScale * room / full : kTitleScale;
    const int w = textWidth(o.title, scale, 2);
    const int centre = l.plot_left_px + l.plot_width_px / 2;
    const int x = std::max(4, std::min(centre - w / 2, l.image_width_px - w - 4));
    putLabel(image, o.title, {x, 32}, scale, 2);
  }

  // Legend.
  const int x0 = l.plot_left_px + l.plot_width_px + kSideGap;
  int y = l.plot_top_px;
  auto fitted = [&](const std::string& text, int text_x) {
    const int room = l.image_width_px - text_x - 4;
    const int width = textWidth(text, kLabelScale, 1);
    return width > room ? kLabelScale * room / width : kLabelScale;
  };
  for (std::size_t k = 0; k < series.size(); ++k) {
    const PlotSeries& s = series[k];
    const cv::Scalar colour = bgr(s.colour_index >= 0 ? s.colour_index : static_cast<int>(k));
    const int mid = y + kLegendRowHeight / 2;
    if (!s.y_low.empty()) {
      cv::Mat swatch = image(cv::Rect(x0, mid - 8, kLegendSampleWidth, 16));
      cv::Mat fill(swatch.size(), swatch.type(), colour);
      cv::addWeighted(fill, kBandAlpha, swatch, 1.0 - kBandAlpha, 0.0, swatch);
    }
    if (s.dashed) {
      cv::line(image, {x0, mid}, {x0 + 14, mid}, colour, 2, cv::LINE_AA);
      cv::line(image, {x0 + 22, mid}, {x0 + kLegendSampleWidth, mid}, colour, 2, cv::LINE_AA);
    } else {
      cv::line(image, {x0, mid}, {x0 + kLegendSampleWidth, mid}, colour, 2, cv::LINE_AA);
    }
    if (s.markers) cv::circle(image, {x0 + kLegendSampleWidth / 2, mid}, 4, colour, cv::FILLED);
    const int text_x = x0 + kLegendSampleWidth + 10;
    putLabel(image, s.label, {text_x, mid + 5}, fitted(s.label, text_x), 1);
    y += kLegendRowHeight;
  }
  y += 16;
  for (const std::string& note : o.notes) {
    putLabel(image, note, {x0, y}, fitted(note, x0), 1, kSymbolGrey);
    y += 20;
  }
  return saveImage(path, image, error);
}

}  // namespace

LineChartLayout lineChartLayout(const LineChartOptions& options) {
  LineChartLayout l;
  l.plot_left_px = kMarginLeft;
  l.plot_top_px = kMarginTop;
  l.plot_width_px = std::clamp(options.plot_width_px, 200, 4000);
  l.plot_height_px = std::clamp(options.plot_height_px, 150, 3000);
  l.image_width_px = kMarginLeft + l.plot_width_px + kMarginRight;
  l.image_height_px = std::max(kMinImageHeight, kMarginTop + l.plot_height_px + kMarginBottom);
  return l;
}

std::vector<int> paletteRgb(int index) {
  const auto n = static_cast<int>(kPalette.size());
  const auto& c = kPalette[static_cast<std::size_t>(((index % n) + n) % n)];
  return {c[0], c[1], c[2]};
}

bool drawLineChart(const std::string& path, const std::vector<PlotSeries>& series,
                   const LineChartOptions& options, std::string* error) {
  try {
    return draw(path, series, options, error);
  } catch (const cv::Exception& e) {
    setError(error, "cannot write '" + path + "': OpenCV error: " + e.what());
  } catch (const std::exception& e) {
    setError(error, "cannot write '" + path + "': " + e.what());
  }
  return false;
}

}  // namespace trench_finder::mission
