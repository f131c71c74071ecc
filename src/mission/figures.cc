// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/figures.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <exception>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <utility>
#include <vector>

#include "trench_finder/mission/output_writers.h"

namespace trench_finder::mission {
namespace {

// Layout [px].
constexpr int kMarginLeft = 90;
constexpr int kMarginTop = 60;
constexpr int kMarginRight = 260;
constexpr int kMarginBottom = 70;
constexpr int kMinPlotWidth = 200;
constexpr int kMaxPlotWidth = 4000;
constexpr int kMaxPlotHeight = 1200;
constexpr int kMinImageHeight = 560;
constexpr int kColourBarWidth = 24;
constexpr int kColourBarHeight = 240;
constexpr int kSideGap = 30;  // plot edge to colour bar / legend
constexpr int kLegendRowHeight = 24;
constexpr int kLegendSampleWidth = 36;
constexpr int kTickLength = 6;
constexpr int kMaxTicks = 12;
constexpr int kSymbolMinCellPx = 9;
// Margin around a contour figure's content, as a fraction of its larger side.
constexpr double kContourViewMargin = 0.05;  // cells at least this wide get the paper's 'o' / '+'
// [px] Track points closer than this to the last kept point are not drawn (same picture).
constexpr double kDecimatePx = 0.5;
// [px] Dash pattern of the estimated track.
constexpr double kDashOnPx = 12.0;
constexpr double kDashOffPx = 8.0;
// [px] Far-off points are clamped before fixed-point conversion (no int overflow).
constexpr double kClampPx = 1.0e6;
// Fractional bits of OpenCV drawing coordinates (sub-pixel, anti-aliased lines).
constexpr int kShift = 4;
constexpr double kShiftScale = 16.0;

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kTitleScale = 0.8;
constexpr double kLabelScale = 0.45;

// BGR colours. cv::Scalar's and cv::Vec3b's constructors only store their values but are not
// declared noexcept, hence the NOLINT.
// NOLINTBEGIN(cert-err58-cpp)
const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kRed(0, 0, 255);
const cv::Scalar kOrange(0, 140, 255);
const cv::Scalar kMagenta(255, 0, 255);
const cv::Scalar kGreen(0, 190, 0);
const cv::Scalar kBlue(220, 90, 0);
const cv::Scalar kCyan(230, 200, 0);
const cv::Scalar kOverlayGrey(200, 200, 200);
const cv::Scalar kSymbolGrey(90, 90, 90);
const cv::Vec3b kLandGrey(170, 170, 170);
const cv::Vec3b kOffGridWhite(255, 255, 255);
// NOLINTEND(cert-err58-cpp)

void setError(std::string* error, std::string message) {
  if (error != nullptr) *error = std::move(message);
}

bool validBox(const core::Box2& b) {
  return std::isfinite(b.west_m) && std::isfinite(b.south_m) && std::isfinite(b.east_m) &&
         std::isfinite(b.north_m) && b.west_m < b.east_m && b.south_m < b.north_m;
}

bool finitePoint(const core::Point2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

// Grows `box` (invalid = empty) to hold `p`.
void grow(core::Box2* box, bool* empty, const core::Point2& p) {
  if (!finitePoint(p)) return;
  if (*empty) {
    *box = {p.x(), p.y(), p.x(), p.y()};
    *empty = false;
    return;
  }
  box->west_m = std::min(box->west_m, p.x());
  box->south_m = std::min(box->south_m, p.y());
  box->east_m = std::max(box->east_m, p.x());
  box->north_m = std::max(box->north_m, p.y());
}

void growBox(core::Box2* box, bool* empty, const core::Box2& b) {
  grow(box, empty, {b.west_m, b.south_m});
  grow(box, empty, {b.east_m, b.north_m});
}

// A degenerate (zero width or height) box gets a small extent so that a single point or
// a straight east-west line can still be drawn.
core::Box2 padDegenerate(core::Box2 b) {
  constexpr double kMinExtent_m = 10.0;
  if (b.east_m - b.west_m < kMinExtent_m) {
    const double c = 0.5 * (b.west_m + b.east_m);
    b.west_m = c - 0.5 * kMinExtent_m;
    b.east_m = c + 0.5 * kMinExtent_m;
  }
  if (b.north_m - b.south_m < kMinExtent_m) {
    const double c = 0.5 * (b.south_m + b.north_m);
    b.south_m = c - 0.5 * kMinExtent_m;
    b.north_m = c + 0.5 * kMinExtent_m;
  }
  return b;
}

// ---------------------------------------------------------------------------
// Text (Hershey simplex: ASCII only) and image files.
// ---------------------------------------------------------------------------

// "%.*f" / "%g" text without a "-0" after rounding.
std::string dropNegativeZero(std::string s) {
  if (s.size() > 1 && s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) {
    s.erase(0, 1);
  }
  return s;
}

std::string shortText(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return dropNegativeZero(buf);
}

// `v` with printf "%.*f" (`decimals` places), "-0.0" written "0.0".
std::string fixedText(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return dropNegativeZero(buf);
}

// `s` with every byte outside printable ASCII replaced by '?' (putText draws ASCII only).
std::string asciiText(const std::string& s) {
  std::string out = s;
  for (char& c : out) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u > 0x7e) c = '?';
  }
  return out;
}

// Width in pixels of `s` drawn in kFont at `scale` and `thickness`.
int textWidth(const std::string& s, double scale, int thickness) {
  int baseline = 0;
  return cv::getTextSize(asciiText(s), kFont, scale, thickness, &baseline).width;
}

// Encodes `image` by the extension of `path` (".png" when there is none) and writes it.
bool saveImage(const std::string& path, const cv::Mat& image, std::string* error) {
  std::string ext = ".png";
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) {
    ext = path.substr(dot);
    for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  }
  std::vector<uchar> bytes;
  if (!cv::imencode(ext, image, bytes)) {
    if (error != nullptr)
      *error = "cannot write '" + path + "': OpenCV cannot encode '" + ext + "'";
    return false;
  }
  return writeTextFile(path, std::string(bytes.begin(), bytes.end()), error);
}

// ---------------------------------------------------------------------------
// Drawing primitives. "Plot" images are the plot area's sub-image (clipping for free),
// and take plot-relative fixed-point coordinates.
// ---------------------------------------------------------------------------

struct Canvas {
  cv::Mat image;
  FigureLayout layout;
  cv::Mat plot() {
    return image(cv::Rect(layout.plot_left_px, layout.plot_top_px, layout.plot_width_px,
                          layout.plot_height_px));
  }
  [[nodiscard]] int plotRight() const { return layout.plot_left_px + layout.plot_width_px; }
  [[nodiscard]] int plotBottom() const { return layout.plot_top_px + layout.plot_height_px; }
};

Canvas makeCanvas(const FigureLayout& layout) {
  Canvas c;
  c.layout = layout;
  c.image = cv::Mat(layout.image_height_px, layout.image_width_px, CV_8UC3, kWhite);
  return c;
}

// Plot-relative pixel position (continuous, pixel centres at +0.5) of a world point.
core::Point2 plotPx(const FigureLayout& l, const core::Point2& w) {
  const core::Point2 p = l.toPixel(w);
  return {std::clamp(p.x() - l.plot_left_px, -kClampPx, kClampPx),
          std::clamp(p.y() - l.plot_top_px, -kClampPx, kClampPx)};
}

// OpenCV fixed-point point (integer coordinates are pixel centres in OpenCV).
cv::Point fixedPoint(const core::Point2& plot_px) {
  return {static_cast<int>(std::lround((plot_px.x() - 0.5) * kShiftScale)),
          static_cast<int>(std::lround((plot_px.y() - 0.5) * kShiftScale))};
}

// Continuous plot-pixel runs of `points`, split at non-finite points and decimated.
std::vector<std::vector<core::Point2>> pixelRuns(const FigureLayout& l,
                                                 const std::vector<core::Point2>& points) {
  std::vector<std::vector<core::Point2>> runs;
  std::vector<core::Point2> run;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!finitePoint(points[i])) {
      if (run.size() >= 2) runs.push_back(run);
      run.clear();
      continue;
    }
    const core::Point2 p = plotPx(l, points[i]);
    const bool last = i + 1 == points.size() || !finitePoint(points[i + 1]);
    if (run.empty() || last || (p - run.back()).norm() >= kDecimatePx) run.push_back(p);
  }
  if (run.size() >= 2) runs.push_back(std::move(run));
  return runs;
}

void drawSolid(cv::Mat& plot, const std::vector<std::vector<core::Point2>>& runs,
               const cv::Scalar& colour, int thickness, int line_type = cv::LINE_AA) {
  std::vector<std::vector<cv::Point>> fixed;
  fixed.reserve(runs.size());
  for (const auto& run : runs) {
    std::vector<cv::Point> f;
    f.reserve(run.size());
    for (const auto& p : run) f.push_back(fixedPoint(p));
    fixed.push_back(std::move(f));
  }
  if (!fixed.empty()) cv::polylines(plot, fixed, false, colour, thickness, line_type, kShift);
}

// A dashed line whose pattern continues across the points of a run.
void drawDashed(cv::Mat& plot, const std::vector<std::vector<core::Point2>>& runs,
                const cv::Scalar& colour, int thickness) {
  const double period = kDashOnPx + kDashOffPx;
  for (const auto& run : runs) {
    double phase = 0.0;
    for (std::size_t i = 1; i < run.size(); ++i) {
      const core::Point2& a = run[i - 1];
      const core::Point2 d = run[i] - a;
      const double len = d.norm();
      double t = 0.0;
      while (t < len) {
        const bool on = phase < kDashOnPx;
        const double step = std::min((on ? kDashOnPx : period) - phase, len - t);
        if (on) {
          cv::line(plot, fixedPoint(a + d * (t / len)), fixedPoint(a + d * ((t + step) / len)),
                   colour, thickness, cv::LINE_AA, kShift);
        }
        t += step;
        phase += step;
        if (phase >= period) phase -= period;
      }
    }
  }
}

void drawPolylines(cv::Mat& plot, const FigureLayout& l, const std::vector<sim::Polyline>& lines,
                   const cv::Scalar& colour, int thickness) {
  std::vector<std::vector<core::Point2>> runs;
  for (const auto& line : lines) {
    auto r = pixelRuns(l, line);
    runs.insert(runs.end(), r.begin(), r.end());
  }
  drawSolid(plot, runs, colour, thickness);
}

void drawBox(cv::Mat& plot, const FigureLayout& l, const core::Box2& b, const cv::Scalar& colour,
             int thickness) {
  if (!validBox(b)) return;
  const std::vector<core::Point2> ring = {{b.west_m, b.south_m},
                                          {b.east_m, b.south_m},
                                          {b.east_m, b.north_m},
                                          {b.west_m, b.north_m},
                                          {b.west_m, b.south_m}};
  std::vector<cv::Point> f;
  f.reserve(ring.size());
  for (const auto& w : ring) f.push_back(fixedPoint(plotPx(l, w)));
  cv::polylines(plot, std::vector<std::vector<cv::Point>>{f}, true, colour, thickness, cv::LINE_AA,
                kShift);
}

void putLabel(cv::Mat& img, const std::string& s, cv::Point org, double scale, int thickness,
              const cv::Scalar& colour = kBlack) {
  cv::putText(img, asciiText(s), org, kFont, scale, colour, thickness, cv::LINE_AA);
}

// A round tick step (1, 2 or 5 x 10^k m) giving at most kMaxTicks ticks over `span_m`.
double tickStep(double span_m) {
  for (double decade = 1e-3; decade < 1e12; decade *= 10.0) {
    for (const double m : {1.0, 2.0, 5.0}) {
      if (span_m / (m * decade) <= kMaxTicks) return m * decade;
    }
  }
  return span_m;
}

void drawTitle(Canvas& c, const std::string& title) {
  if (title.empty()) return;
  const int w = textWidth(title, kTitleScale, 2);
  const int centre = c.layout.plot_left_px + c.layout.plot_width_px / 2;
  const int x = std::max(4, std::min(centre - w / 2, c.layout.image_width_px - w - 4));
  putLabel(c.image, title, {x, 34}, kTitleScale, 2);
}

// Frame, ticks every tickStep() metres and axis names.
void drawAxes(Canvas& c) {
  const FigureLayout& l = c.layout;
  cv::rectangle(
      c.image,
      cv::Rect(l.plot_left_px - 1, l.plot_top_px - 1, l.plot_width_px + 2, l.plot_height_px + 2),
      kBlack, 1);
  const double step = tickStep(std::max(l.view.width_m(), l.view.height_m()));
  const int decimals = step >= 1.0 ? 0 : 3;
  const int bottom = c.plotBottom();
  for (double v = std::ceil(l.view.west_m / step - 1e-9) * step; v <= l.view.east_m + 1e-9;
       v += step) {
    const int x = static_cast<int>(std::lround(l.toPixel({v, l.view.south_m}).x() - 0.5));
    cv::line(c.image, {x, bottom}, {x, bottom + kTickLength}, kBlack, 1);
    const std::string s = fixedText(v, decimals);
    putLabel(c.image, s, {x - textWidth(s, kLabelScale, 1) / 2, bottom + kTickLength + 16},
             kLabelScale, 1);
  }
  for (double v = std::ceil(l.view.south_m / step - 1e-9) * step; v <= l.view.north_m + 1e-9;
       v += step) {
    const int y = static_cast<int>(std::lround(l.toPixel({l.view.west_m, v}).y() - 0.5));
    cv::line(c.image, {l.plot_left_px - 1 - kTickLength, y}, {l.plot_left_px - 1, y}, kBlack, 1);
    const std::string s = fixedText(v, decimals);
    putLabel(c.image, s, {l.plot_left_px - kTickLength - 6 - textWidth(s, kLabelScale, 1), y + 5},
             kLabelScale, 1);
  }
  const std::string east = "East [m]";
  putLabel(c.image, east,
           {l.plot_left_px + l.plot_width_px / 2 - textWidth(east, 0.55, 1) / 2, bottom + 52}, 0.55,
           1);
  putLabel(c.image, "North [m]", {8, l.plot_top_px - 10}, 0.55, 1);
}

enum class LegendStyle { kLine, kEdgedLine, kDashed, kFilledBox, kOutlineBox, kDisc, kSquare };

struct LegendEntry {
  std::string label;
  cv::Scalar colour;
  LegendStyle style;
};

// Draws the legend entries from image row `top` in the right margin; returns the row below.
int drawLegend(Canvas& c, int top, const std::vector<LegendEntry>& entries) {
  const int x0 = c.plotRight() + kSideGap;
  int y = top;
  for (const LegendEntry& e : entries) {
    const int mid = y + kLegendRowHeight / 2;
    const cv::Point a(x0, mid);
    const cv::Point b(x0 + kLegendSampleWidth, mid);
    switch (e.style) {
      case LegendStyle::kLine:
        cv::line(c.image, a, b, e.colour, 2, cv::LINE_AA);
        break;
      case LegendStyle::kEdgedLine:
        cv::line(c.image, a, b, kWhite, 4, cv::LINE_AA);
        cv::line(c.image, a, b, e.colour, 2, cv::LINE_AA);
        break;
      case LegendStyle::kDashed:
        cv::line(c.image, a, {x0 + 14, mid}, e.colour, 2, cv::LINE_AA);
        cv::line(c.image, {x0 + 22, mid}, b, e.colour, 2, cv::LINE_AA);
        break;
      case LegendStyle::kFilledBox:
        cv::rectangle(c.image, cv::Rect(x0 + 10, mid - 8, 16, 16), e.colour, cv::FILLED);
        cv::rectangle(c.image, cv::Rect(x0 + 10, mid - 8, 16, 16), kSymbolGrey, 1);
        break;
      case LegendStyle::kOutlineBox:
        cv::rectangle(c.image, cv::Rect(x0 + 6, mid - 8, 24, 16), e.colour, 2);
        break;
      case LegendStyle::kDisc:
        cv::circle(c.image, {x0 + 18, mid}, 7, e.colour, cv::FILLED, cv::LINE_AA);
        cv::circle(c.image, {x0 + 18, mid}, 7, kBlack, 1, cv::LINE_AA);
        break;
      case LegendStyle::kSquare:
        cv::rectangle(c.image, cv::Rect(x0 + 12, mid - 6, 12, 12), e.colour, cv::FILLED);
        cv::rectangle(c.image, cv::Rect(x0 + 12, mid - 6, 12, 12), kBlack, 1);
        break;
    }
    // Long labels are set smaller so that they fit the margin.
    const int text_x = x0 + kLegendSampleWidth + 10;
    const int room = c.layout.image_width_px - text_x - 4;
    const int width = textWidth(e.label, kLabelScale, 1);
    const double scale = width > room ? kLabelScale * room / width : kLabelScale;
    putLabel(c.image, e.label, {text_x, mid + 5}, scale, 1);
    y += kLegendRowHeight;
  }
  return y;
}

// Writes `image` to `path`, encoded by the path's extension (PNG when it has none).
// Runs `draw` with OpenCV / allocation errors turned into `*error`.
template <typename Draw>
bool guarded(const std::string& path, std::string* error, Draw draw) {
  try {
    return draw();
  } catch (const cv::Exception& e) {
    setError(error, "cannot write '" + path + "': OpenCV error: " + e.what());
  } catch (const std::exception& e) {
    setError(error, "cannot write '" + path + "': " + e.what());
  }
  return false;
}

// ---------------------------------------------------------------------------
// Track figure parts.
// ---------------------------------------------------------------------------

struct DepthRange {
  bool valid = false;
  double min_m = 0.0;
  double max_m = 1.0;
};

DepthRange depthRange(const sim::Bathymetry& b) {
  DepthRange r;
  for (const float v : b.data()) {
    if (!std::isfinite(v)) continue;
    const auto d = static_cast<double>(v);
    if (!r.valid) {
      r.min_m = r.max_m = d;
      r.valid = true;
    }
    r.min_m = std::min(r.min_m, d);
    r.max_m = std::max(r.max_m, d);
  }
  return r;
}

// 0..255, 255 = shallowest: viridis then shows shallow light (yellow), deep dark (purple).
unsigned char depthLevel(double d, const DepthRange& r) {
  const double span = r.max_m - r.min_m;
  const double t = span > 0.0 ? std::clamp((d - r.min_m) / span, 0.0, 1.0) : 0.5;
  return static_cast<unsigned char>(std::lround(255.0 * (1.0 - t)));
}

// The bathymetry by nearest cell (crisp, no smoothing of the ground truth).
void drawBathymetry(cv::Mat& plot, const FigureLayout& l, const sim::Bathymetry& b,
                    const DepthRange& range) {
  if (b.rows() <= 0 || b.cols() <= 0) return;
  const double cell = b.cellSize_m();
  const core::Point2 nw_centre = b.cellCentre(0, 0);
  const double west = nw_centre.x() - 0.5 * cell;
  const double north = nw_centre.y() + 0.5 * cell;
  cv::Mat levels(plot.rows, plot.cols, CV_8UC1, cv::Scalar(0));
  cv::Mat kind(plot.rows, plot.cols, CV_8UC1, cv::Scalar(0));  // 0 water, 1 land, 2 off grid
  for (int py = 0; py < plot.rows; ++py) {
    const double y = l.view.north_m - (py + 0.5) / l.px_per_m;
    const double fr = std::floor((north - y) / cell);
    auto* lv = levels.ptr<unsigned char>(py);
    auto* kd = kind.ptr<unsigned char>(py);
    for (int px = 0; px < plot.cols; ++px) {
      const double x = l.view.west_m + (px + 0.5) / l.px_per_m;
      const double fc = std::floor((x - west) / cell);
      if (!(fr >= 0.0 && fc >= 0.0 && fr < b.rows() && fc < b.cols())) {
        kd[px] = 2;
        continue;
      }
      const float d = b.at(static_cast<int>(fr), static_cast<int>(fc));
      if (!std::isfinite(d)) {
        kd[px] = 1;
        continue;
      }
      lv[px] = depthLevel(static_cast<double>(d), range);
    }
  }
  cv::Mat colour;
  cv::applyColorMap(levels, colour, cv::COLORMAP_VIRIDIS);
  for (int py = 0; py < plot.rows; ++py) {
    const auto* kd = kind.ptr<unsigned char>(py);
    auto* out = colour.ptr<cv::Vec3b>(py);
    for (int px = 0; px < plot.cols; ++px) {
      if (kd[px] == 1) out[px] = kLandGrey;
      if (kd[px] == 2) out[px] = kOffGridWhite;
    }
  }
  colour.copyTo(plot);
}

// Vertical depth colour bar in the right margin (top = shallowest); returns the row below.
int drawColourBar(Canvas& c, const DepthRange& range) {
  const int x0 = c.plotRight() + kSideGap;
  const int y0 = c.layout.plot_top_px + 8;
  cv::Mat gradient(kColourBarHeight, 1, CV_8UC1);
  for (int r = 0; r < kColourBarHeight; ++r) {
    gradient.at<unsigned char>(r, 0) =
        static_cast<unsigned char>(std::lround(255.0 * (1.0 - r / (kColourBarHeight - 1.0))));
  }
  cv::Mat bar;
  cv::applyColorMap(gradient, bar, cv::COLORMAP_VIRIDIS);
  cv::Mat wide;
  cv::repeat(bar, 1, kColourBarWidth, wide);
  wide.copyTo(c.image(cv::Rect(x0, y0, kColourBarWidth, kColourBarHeight)));
  cv::rectangle(c.image, cv::Rect(x0 - 1, y0 - 1, kColourBarWidth + 2, kColourBarHeight + 2),
                kBlack, 1);
  putLabel(c.image, "depth [m]", {x0, y0 - 12}, kLabelScale, 1);
  constexpr int kBarTicks = 5;
  for (int k = 0; k < kBarTicks; ++k) {
    const double f = k / (kBarTicks - 1.0);
    const int y = y0 + static_cast<int>(std::lround(f * (kColourBarHeight - 1)));
    const double depth = range.min_m + f * (range.max_m - range.min_m);
    cv::line(c.image, {x0 + kColourBarWidth, y}, {x0 + kColourBarWidth + 5, y}, kBlack, 1);
    putLabel(c.image, fixedText(depth, 1), {x0 + kColourBarWidth + 9, y + 5}, kLabelScale, 1);
  }
  return y0 + kColourBarHeight + 30;
}

void drawMarker(cv::Mat& plot, const FigureLayout& l, const core::Point2& w, LegendStyle style,
                const cv::Scalar& colour) {
  if (!finitePoint(w)) return;
  const core::Point2 p = plotPx(l, w);
  const cv::Point centre = fixedPoint(p);
  if (style == LegendStyle::kDisc) {
    cv::circle(plot, centre, static_cast<int>(7 * kShiftScale), colour, cv::FILLED, cv::LINE_AA,
               kShift);
    cv::circle(plot, centre, static_cast<int>(7 * kShiftScale), kBlack, 1, cv::LINE_AA, kShift);
    return;
  }
  const int h = static_cast<int>(6 * kShiftScale);
  const cv::Point a(centre.x - h, centre.y - h);
  const cv::Point b(centre.x + h, centre.y + h);
  cv::rectangle(plot, a, b, colour, cv::FILLED, cv::LINE_8, kShift);
  cv::rectangle(plot, a, b, kBlack, 1, cv::LINE_8, kShift);
}

core::Box2 defaultTrackView(const sim::Bathymetry& b, const core::Box2& zone,
                            const MissionRecord& record) {
  if (b.rows() > 0 && b.cols() > 0) {
    const double cell = b.cellSize_m();
    const core::Point2 nw = b.cellCentre(0, 0);
    const double west = nw.x() - 0.5 * cell;
    const double north = nw.y() + 0.5 * cell;
    return {west, north - b.rows() * cell, west + b.cols() * cell, north};
  }
  core::Box2 box;
  bool empty = true;
  if (validBox(zone)) growBox(&box, &empty, zone);
  for (const TrackPoint& s : record.path) {
    grow(&box, &empty, s.truth_m);
    grow(&box, &empty, s.estimate_m);
    grow(&box, &empty, s.corrected_m);
  }
  return empty ? core::Box2{} : padDegenerate(box);
}

std::string levelLabel(double level_m, const char* what) {
  if (!std::isfinite(level_m)) return std::string("target ") + what;
  return shortText(level_m) + " m " + what;
}

}  // namespace

// ---------------------------------------------------------------------------
// Public.
// ---------------------------------------------------------------------------

bool figureLayout(const core::Box2& view, int plot_width_px, FigureLayout* out) {
  if (out == nullptr || !validBox(view)) return false;
  int width = std::clamp(plot_width_px, kMinPlotWidth, kMaxPlotWidth);
  double scale = width / view.width_m();
  double height = view.height_m() * scale;
  if (height > kMaxPlotHeight) {
    scale = kMaxPlotHeight / view.height_m();
    width = std::max(1, static_cast<int>(std::lround(view.width_m() * scale)));
    height = kMaxPlotHeight;
  }
  FigureLayout l;
  l.view = view;
  l.px_per_m = scale;
  l.plot_left_px = kMarginLeft;
  l.plot_top_px = kMarginTop;
  l.plot_width_px = width;
  l.plot_height_px = std::max(1, static_cast<int>(std::lround(height)));
  l.image_width_px = kMarginLeft + l.plot_width_px + kMarginRight;
  l.image_height_px = std::max(kMinImageHeight, kMarginTop + l.plot_height_px + kMarginBottom);
  *out = l;
  return true;
}

bool drawTrackFigure(const std::string& path, const sim::Bathymetry& bathymetry,
                     const core::Box2& zone, const std::vector<sim::Polyline>& target_contour,
                     const MissionRecord& record, const TrackFigureOptions& options,
                     std::string* error) {
  return guarded(path, error, [&]() {
    const core::Box2 view = options.view.value_or(defaultTrackView(bathymetry, zone, record));
    FigureLayout layout;
    if (!figureLayout(view, options.plot_width_px, &layout)) {
      setError(error, "cannot write '" + path +
                          "': no valid area to draw (empty bathymetry, "
                          "zone and track, or an invalid view)");
      return false;
    }
    Canvas c = makeCanvas(layout);
    cv::Mat plot = c.plot();
    const DepthRange range = depthRange(bathymetry);
    drawBathymetry(plot, layout, bathymetry, range);
    drawBox(plot, layout, zone, kOrange, 2);

    std::vector<core::Point2> truth;
    std::vector<core::Point2> estimate;
    std::vector<core::Point2> corrected;
    truth.reserve(record.path.size());
    estimate.reserve(record.path.size());
    corrected.reserve(record.path.size());
    bool any_correction = false;
    for (const TrackPoint& s : record.path) {
      truth.push_back(s.truth_m);
      estimate.push_back(s.estimate_m);
      corrected.push_back(s.corrected_m);
      any_correction = any_correction || s.corrected_m != s.estimate_m;
    }
    // Drift estimation: the position the behavior used, where it differs from the estimate.
    const bool show_corrected = options.show_corrected_track && any_correction;
    if (options.show_estimated_track) drawDashed(plot, pixelRuns(layout, estimate), kMagenta, 2);
    if (show_corrected) drawDashed(plot, pixelRuns(layout, corrected), kCyan, 2);
    if (options.show_true_track) {
      // Thin, so that hours of zig-zag along the contour stay readable: a crisp 1 px black
      // line on a 3 px white edge (visible on dark and light depths alike).
      const auto runs = pixelRuns(layout, truth);
      drawSolid(plot, runs, kWhite, 3);
      drawSolid(plot, runs, kBlack, 1, cv::LINE_8);
    }
    // The true contour over the tracks: it is the reference the tracks are judged against.
    drawPolylines(plot, layout, target_contour, kRed, 2);
    if (!record.path.empty()) {
      const bool use_truth = options.show_true_track || !options.show_estimated_track;
      const TrackPoint& first = record.path.front();
      const TrackPoint& last = record.path.back();
      drawMarker(plot, layout, use_truth ? last.truth_m : last.estimate_m, LegendStyle::kSquare,
                 kWhite);
      drawMarker(plot, layout, use_truth ? first.truth_m : first.estimate_m, LegendStyle::kDisc,
                 kGreen);
    }

    drawAxes(c);
    drawTitle(c, options.title);
    int y = c.layout.plot_top_px;
    if (range.valid) y = drawColourBar(c, range);
    std::vector<LegendEntry> legend;
    if (options.show_true_track) legend.push_back({"true track", kBlack, LegendStyle::kEdgedLine});
    if (options.show_estimated_track) {
      legend.push_back({"estimated track", kMagenta, LegendStyle::kDashed});
    }
    if (show_corrected) {
      legend.push_back({"corrected track", kCyan, LegendStyle::kDashed});
    }
    legend.push_back(
        {levelLabel(options.target_level_m, "contour (true)"), kRed, LegendStyle::kLine});
    if (validBox(zone)) legend.push_back({"search zone", kOrange, LegendStyle::kOutlineBox});
    legend.push_back({"start", kGreen, LegendStyle::kDisc});
    legend.push_back({"end", kWhite, LegendStyle::kSquare});
    legend.push_back({"land / no data", cv::Scalar(kLandGrey[0], kLandGrey[1], kLandGrey[2]),
                      LegendStyle::kFilledBox});
    drawLegend(c, y, legend);
    return saveImage(path, c.image, error);
  });
}

namespace {

// The area of a map-grid figure: the grid's cells (which may extend past the zone's east /
// north edge) and the zone.
core::Box2 gridFigureView(const core::GridGeometry& g, const core::Box2& zone) {
  core::Box2 box;
  bool empty = true;
  if (g.cols() > 0 && g.rows() > 0) {
    const core::Box2& z = g.zone();
    growBox(&box, &empty,
            {z.west_m, z.south_m, z.west_m + g.cols() * g.cellSize_m(),
             z.south_m + g.rows() * g.cellSize_m()});
  }
  if (validBox(zone)) growBox(&box, &empty, zone);
  return empty ? core::Box2{} : box;
}

// The pixels of one grid cell: integer edges shared by neighbours, no gaps, no overlaps.
cv::Rect cellRectPx(const FigureLayout& layout, const core::GridGeometry& g, const core::Cell& k) {
  const core::Box2& gz = g.zone();
  const double cell = g.cellSize_m();
  auto edgeX = [&](int col) {
    return static_cast<int>(std::lround(plotPx(layout, {gz.west_m + col * cell, 0.0}).x()));
  };
  auto edgeY = [&](int row) {
    return static_cast<int>(std::lround(plotPx(layout, {0.0, gz.south_m + row * cell}).y()));
  };
  const int x0 = edgeX(k.col);
  const int y0 = edgeY(k.row + 1);
  return cv::Rect(x0, y0, std::max(1, edgeX(k.col + 1) - x0), std::max(1, edgeY(k.row) - y0));
}

}  // namespace

core::Box2 mapFigureView(const core::FeatureMaps& maps, const core::Box2& zone) {
  return gridFigureView(maps.geometry(), zone);
}

bool drawMapFigure(const std::string& path, const core::FeatureMaps& maps, MapFigureKind kind,
                   const core::Box2& zone, const std::string& title,
                   const std::vector<int>& candidate_cells, std::string* error) {
  return guarded(path, error, [&]() {
    const core::GridGeometry& g = maps.geometry();
    const auto cells = static_cast<std::size_t>(g.cellCount());
    if (cells == 0 || maps.visitLayer().size() < cells || maps.featureLayer().size() < cells) {
      setError(error, "cannot write '" + path + "': the maps have no cells (not init()ed)");
      return false;
    }
    FigureLayout layout;
    if (!figureLayout(mapFigureView(maps, zone), 1000, &layout)) {
      setError(error, "cannot write '" + path + "': no valid area to draw");
      return false;
    }
    Canvas c = makeCanvas(layout);
    cv::Mat plot = c.plot();
    const double cell = g.cellSize_m();
    auto cellRect = [&](const core::Cell& k) { return cellRectPx(layout, g, k); };
    const double cell_px = cell * layout.px_per_m;
    const bool symbols = cell_px >= kSymbolMinCellPx;

    unsigned max_visits = 0;
    for (std::size_t i = 0; i < cells; ++i) {
      max_visits = std::max(max_visits, static_cast<unsigned>(maps.visitLayer()[i]));
    }
    const bool show_visits = kind != MapFigureKind::kFeature;
    const bool show_features = kind != MapFigureKind::kVisitation;
    constexpr double kLightest = 215.0;
    constexpr double kDarkest = 60.0;
    auto visitShade = [&](unsigned n) {
      if (kind == MapFigureKind::kOverlay) return kOverlayGrey;
      const double f = max_visits > 1 ? std::log1p(static_cast<double>(n - 1)) /
                                            std::log1p(static_cast<double>(max_visits - 1))
                                      : 0.0;
      const double v = kLightest - f * (kLightest - kDarkest);
      return cv::Scalar(v, v, v);
    };

    if (show_visits) {
      for (std::size_t i = 0; i < cells; ++i) {
        const unsigned n = maps.visitLayer()[i];
        if (n == 0) continue;
        const core::Cell k = g.cellOf(static_cast<int>(i));
        cv::rectangle(plot, cellRect(k), visitShade(n), cv::FILLED);
      }
    }
    int candidates_drawn = 0;
    if (kind == MapFigureKind::kOverlay) {
      for (const int i : candidate_cells) {
        if (i < 0 || static_cast<std::size_t>(i) >= cells) continue;
        cv::rectangle(plot, cellRect(g.cellOf(i)), kBlue, cv::FILLED);
        ++candidates_drawn;
      }
    }
    if (show_features) {
      for (std::size_t i = 0; i < cells; ++i) {
        if (maps.featureLayer()[i] == 0) continue;
        cv::rectangle(plot, cellRect(g.cellOf(static_cast<int>(i))), kRed, cv::FILLED);
      }
    }
    if (symbols) {
      for (std::size_t i = 0; i < cells; ++i) {
        const core::Cell k = g.cellOf(static_cast<int>(i));
        const cv::Rect r = cellRect(k);
        const cv::Point centre(r.x + r.width / 2, r.y + r.height / 2);
        const int arm = std::max(2, static_cast<int>(0.35 * cell_px));
        if (show_visits && maps.visitLayer()[i] > 0) {
          cv::circle(plot, centre, arm, kSymbolGrey, 1, cv::LINE_AA);
        }
        if (show_features && maps.featureLayer()[i] != 0) {
          cv::line(plot, {centre.x - arm, centre.y}, {centre.x + arm, centre.y}, kBlack, 1);
          cv::line(plot, {centre.x, centre.y - arm}, {centre.x, centre.y + arm}, kBlack, 1);
        }
      }
    }
    drawBox(plot, layout, zone, kBlack, 2);

    drawAxes(c);
    drawTitle(c, title);
    std::vector<LegendEntry> legend;
    if (kind == MapFigureKind::kVisitation) {
      legend.push_back({"visited: 1 sample", visitShade(1), LegendStyle::kFilledBox});
      if (max_visits > 1) {
        legend.push_back({"visited: " + std::to_string(max_visits) + " samples",
                          visitShade(max_visits), LegendStyle::kFilledBox});
      }
    }
    if (kind == MapFigureKind::kOverlay) {
      legend.push_back(
          {symbols ? "visited cell (o)" : "visited cell", kOverlayGrey, LegendStyle::kFilledBox});
    }
    if (show_features) {
      legend.push_back(
          {symbols ? "feature cell (+)" : "feature cell", kRed, LegendStyle::kFilledBox});
    }
    if (kind == MapFigureKind::kOverlay) {
      legend.push_back({"candidate cell", kBlue, LegendStyle::kFilledBox});
    }
    if (validBox(zone)) legend.push_back({"search zone", kBlack, LegendStyle::kOutlineBox});
    int y = drawLegend(c, c.layout.plot_top_px, legend) + 24;
    const int x0 = c.plotRight() + kSideGap;
    std::vector<std::string> notes = {"visited cells: " + std::to_string(maps.visitedCount()),
                                      "feature cells: " + std::to_string(maps.featureCount())};
    if (kind == MapFigureKind::kOverlay) {
      notes.push_back("candidate cells: " + std::to_string(candidates_drawn));
    }
    notes.push_back("cell: " + shortText(cell) + " m");
    for (const std::string& note : notes) {
      putLabel(c.image, note, {x0, y}, kLabelScale, 1);
      y += 22;
    }
    return saveImage(path, c.image, error);
  });
}

bool drawCoverageFigure(const std::string& path, const core::GridGeometry& g,
                        const std::vector<std::uint8_t>& contour_cells,
                        const std::vector<std::uint8_t>& true_feature_cells,
                        const std::vector<std::uint8_t>& crossed_cells,
                        const std::vector<sim::Polyline>& contour, const core::Box2& zone,
                        const std::string& title, std::string* error) {
  return guarded(path, error, [&]() {
    const auto cells = static_cast<std::size_t>(g.cellCount());
    if (cells == 0 || contour_cells.size() < cells || true_feature_cells.size() < cells ||
        (!crossed_cells.empty() && crossed_cells.size() < cells)) {
      setError(error,
               "cannot write '" + path + "': no cells, or coverage layers smaller than the grid");
      return false;
    }
    FigureLayout layout;
    if (!figureLayout(gridFigureView(g, zone), 1000, &layout)) {
      setError(error, "cannot write '" + path + "': no valid area to draw");
      return false;
    }
    Canvas c = makeCanvas(layout);
    cv::Mat plot = c.plot();
    const double cell = g.cellSize_m();
    const cv::Scalar kMapped = kGreen;
    const cv::Scalar kMissedCrossed = kOrange;
    const cv::Scalar kMissed(200, 60, 150);  // purple (BGR)
    int counts[5] = {0, 0, 0, 0, 0};
    for (std::size_t i = 0; i < cells; ++i) {
      const CoverageCell v = coverageCell(i, contour_cells, true_feature_cells, crossed_cells);
      ++counts[static_cast<int>(v)];
      if (v == CoverageCell::kNone) continue;
      const cv::Scalar& colour = v == CoverageCell::kMapped          ? kMapped
                                 : v == CoverageCell::kMissedCrossed ? kMissedCrossed
                                 : v == CoverageCell::kMissed        ? kMissed
                                                                     : kRed;
      cv::rectangle(plot, cellRectPx(layout, g, g.cellOf(static_cast<int>(i))), colour, cv::FILLED);
    }
    drawPolylines(plot, layout, contour, kBlack, 1);
    drawBox(plot, layout, zone, kBlack, 2);
    drawAxes(c);
    drawTitle(c, title);
    const int contour_total = counts[1] + counts[2] + counts[4];
    std::vector<LegendEntry> legend = {
        {"contour cell mapped", kMapped, LegendStyle::kFilledBox},
        {"missed, track crossed it", kMissedCrossed, LegendStyle::kFilledBox},
        {"missed, never crossed", kMissed, LegendStyle::kFilledBox},
        {"detection off the contour", kRed, LegendStyle::kFilledBox},
        {"true contour", kBlack, LegendStyle::kLine}};
    if (validBox(zone)) legend.push_back({"search zone", kBlack, LegendStyle::kOutlineBox});
    int y = drawLegend(c, c.layout.plot_top_px, legend) + 24;
    const int x0 = c.plotRight() + kSideGap;
    const std::vector<std::string> notes = {"contour cells: " + std::to_string(contour_total),
                                            "mapped: " + std::to_string(counts[2]),
                                            "crossed, missed: " + std::to_string(counts[4]),
                                            "never crossed: " + std::to_string(counts[1]),
                                            "off the contour: " + std::to_string(counts[3]),
                                            "cell: " + shortText(cell) + " m"};
    for (const std::string& note : notes) {
      putLabel(c.image, note, {x0, y}, kLabelScale, 1);
      y += 22;
    }
    return saveImage(path, c.image, error);
  });
}

core::Box2 contourFigureView(const std::vector<sim::Polyline>& estimated,
                             const std::vector<sim::Polyline>& truth, const core::Box2& zone) {
  core::Box2 box;
  bool empty = true;
  if (validBox(zone)) growBox(&box, &empty, zone);
  for (const auto* set : {&estimated, &truth}) {
    for (const auto& line : *set) {
      for (const auto& p : line) grow(&box, &empty, p);
    }
  }
  if (empty) return core::Box2{};
  box = padDegenerate(box);
  return box.inflated(kContourViewMargin * std::max(box.width_m(), box.height_m()));
}

bool drawContourFigure(const std::string& path, const std::vector<sim::Polyline>& estimated,
                       const std::vector<sim::Polyline>& truth, const core::Box2& zone,
                       const std::string& title, std::string* error) {
  return guarded(path, error, [&]() {
    FigureLayout layout;
    if (!figureLayout(contourFigureView(estimated, truth, zone), 1000, &layout)) {
      setError(error, "cannot write '" + path + "': nothing to draw (no zone, no contour)");
      return false;
    }
    Canvas c = makeCanvas(layout);
    cv::Mat plot = c.plot();
    drawBox(plot, layout, zone, kBlack, 1);
    drawPolylines(plot, layout, truth, kRed, 2);
    drawPolylines(plot, layout, estimated, kBlue, 2);
    drawAxes(c);
    drawTitle(c, title);
    std::vector<LegendEntry> legend = {
        {"true contour", kRed, LegendStyle::kLine},
        {"estimated (mission data)", kBlue, LegendStyle::kLine},
    };
    if (validBox(zone)) legend.push_back({"search zone", kBlack, LegendStyle::kOutlineBox});
    drawLegend(c, c.layout.plot_top_px, legend);
    return saveImage(path, c.image, error);
  });
}

}  // namespace trench_finder::mission
