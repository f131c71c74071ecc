// Copyright 2026 trench_finder developers. Apache-2.0.
//
// PNG figures of a headless mission, after the paper's Figs. 14-27
// (Bennett & Leonard 2000): the vehicle path over the bathymetry (Figs. 14,
// 15, 19, 20, 25, 26), the feature / visitation / overlay maps (Figs. 16-18,
// 21-23) and the contour estimated from the mission data (Fig. 27).
//
// Every figure is drawn North UP, East RIGHT, at one scale for both axes,
// with a title, axis ticks in metres of the core frame (x = East, y = North),
// a legend and (track figure) a depth colour bar. The plot area is
// `plot_width_px` wide (default 1000 px: images of about 1350 px); see
// figureLayout(). Uses OpenCV core / imgproc / imgcodecs only (no GUI).
//
// Every function returns false with `*error` (when not null) naming the
// path and the problem (a missing folder, an empty view, an OpenCV error);
// none throws (cv::Exception is caught inside). Not real-time code.
//
// The one C++ figure module (one set of margins, dashes and colours): the
// mission report's figures (report.h). The sweeps' figures (docs/results/)
// are drawn by the Python sweep analysis, scripts/results/ (matplotlib).
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "trench_finder/core/geometry.h"
#include "trench_finder/core/grid_map.h"
#include "trench_finder/mission/mission_record.h"
#include "trench_finder/sim/bathymetry.h"
#include "trench_finder/sim/contour.h"

namespace trench_finder::mission {

/// Where a figure's plot sits in the image and how world metres map to pixels.
struct FigureLayout {
  core::Box2 view;        ///< world area shown in the plot [m]
  double px_per_m = 1.0;  ///< same scale on both axes
  int plot_left_px = 0;   ///< image column of the plot's west edge
  int plot_top_px = 0;    ///< image row of the plot's north edge
  int plot_width_px = 0;
  int plot_height_px = 0;
  int image_width_px = 0;
  int image_height_px = 0;

  /// Image position (x = column, y = row, continuous: pixel (c, r) covers [c, c+1) x
  /// [r, r+1)) of a world point. North up: a larger world y gives a SMALLER row.
  [[nodiscard]] core::Point2 toPixel(const core::Point2& world_m) const noexcept {
    return {static_cast<double>(plot_left_px) + (world_m.x() - view.west_m) * px_per_m,
            static_cast<double>(plot_top_px) + (view.north_m - world_m.y()) * px_per_m};
  }
};

/// The layout of every figure: a plot `plot_width_px` wide (clamped to [200, 4000]) and as
/// tall as the view's aspect ratio gives; a plot that would be taller than 1200 px is
/// narrowed to 1200 px of height instead (tall views). Margins: 90 px left (tick labels), 60 px top
/// (title), 70 px bottom (tick labels, axis name), 260 px right (colour bar, legend); the
/// image is at least 560 px tall so that the legend fits. False when `view` is not a
/// finite box with positive width and height.
[[nodiscard]] bool figureLayout(const core::Box2& view, int plot_width_px, FigureLayout* out);

// ---------------------------------------------------------------------------
// Track figure (Figs. 14, 15, 19, 20, 25, 26).
// ---------------------------------------------------------------------------

struct TrackFigureOptions {
  std::string title;
  /// World area shown (close-ups: Figs. 15, 20). Default: the bathymetry's extent (or, with
  /// an empty bathymetry, the zone and the track).
  std::optional<core::Box2> view;
  int plot_width_px = 1000;
  /// Depth of the target contour, for the legend ("7 m contour"); NaN: "target contour".
  double target_level_m = std::numeric_limits<double>::quiet_NaN();
  bool show_true_track = true;       ///< Fig. 25: the actual path
  bool show_estimated_track = true;  ///< Fig. 26: the dead-reckoned path
  /// The position the behavior used (TrackPoint::corrected_m), drawn only where drift
  /// estimation moved it from the estimate.
  bool show_corrected_track = true;
};

/// The vehicle path over the bathymetry. Depth as a colour map (viridis, shallow = light
/// yellow, deep = dark purple, scaled to the grid's depth range), land (no data) grey,
/// outside the grid white; the search `zone` as an orange rectangle (skipped when not a
/// valid box); the true track as a thin black line with a white edge; the estimated track
/// as a dashed magenta line; the corrected track (drift estimation: the position the behavior
/// used), where it differs from the estimate, as a dashed cyan line; `target_contour` (true
/// contour polylines) in red over the
/// tracks; the start (first
/// track sample) as a green disc and the end as a white square, both at the TRUE position
/// (at the estimated one when only the estimated track is shown); axis ticks every 200 or
/// 500 m (a round step giving at most 12 ticks), a legend and a depth colour bar.
[[nodiscard]] bool drawTrackFigure(const std::string& path, const sim::Bathymetry& bathymetry,
                                   const core::Box2& zone,
                                   const std::vector<sim::Polyline>& target_contour,
                                   const MissionRecord& record, const TrackFigureOptions& options,
                                   std::string* error);

// ---------------------------------------------------------------------------
// Map figures (Figs. 16-18, 21-23).
// ---------------------------------------------------------------------------

enum class MapFigureKind {
  kVisitation,  ///< Fig. 17: visited cells grey, darker for more samples (log scale)
  kFeature,     ///< Fig. 16: feature cells red
  kOverlay,     ///< Fig. 18: visited grey + feature red + candidate cells blue
};

/// The area a map figure shows: the grid's cells (which may extend past the zone's east /
/// north edge) and the zone.
[[nodiscard]] core::Box2 mapFigureView(const core::FeatureMaps& maps, const core::Box2& zone);

/// One layer of the behavior's maps on a white background, one filled square per cell, the
/// `zone` as a black rectangle. `candidate_cells` (GridGeometry::index values, e.g. the
/// candidate set's unvisited cells) are drawn blue in kOverlay (ignored otherwise;
/// out-of-range indices are skipped). When cells are at least 9 px wide the paper's
/// symbols are added: 'o' on visited cells and '+' on feature cells. False for maps without
/// cells (not init()ed).
[[nodiscard]] bool drawMapFigure(const std::string& path, const core::FeatureMaps& maps,
                                 MapFigureKind kind, const core::Box2& zone,
                                 const std::string& title, const std::vector<int>& candidate_cells,
                                 std::string* error);

/// The judged map (docs/METRICS.md, coverage_map.csv): each true contour cell coloured by
/// coverageCell() (mapped green, missed though crossed orange, never crossed purple), the
/// true-position detections off the contour red, the true `contour` line in black, the `zone`
/// as a black rectangle; counts in the side panel. The layers are row-major over `geometry`
/// (`crossed` may be empty). False when the grid has no cells or the layers are short.
[[nodiscard]] bool drawCoverageFigure(const std::string& path, const core::GridGeometry& geometry,
                                      const std::vector<std::uint8_t>& contour_cells,
                                      const std::vector<std::uint8_t>& true_feature_cells,
                                      const std::vector<std::uint8_t>& crossed_cells,
                                      const std::vector<sim::Polyline>& contour,
                                      const core::Box2& zone, const std::string& title,
                                      std::string* error);

// ---------------------------------------------------------------------------
// Estimated contour figure (Fig. 27).
// ---------------------------------------------------------------------------

/// The area a contour figure shows: the zone (when valid) and every finite point of both
/// sets of polylines, with a margin of 5% of the larger side (so the zone shows).
[[nodiscard]] core::Box2 contourFigureView(const std::vector<sim::Polyline>& estimated,
                                           const std::vector<sim::Polyline>& truth,
                                           const core::Box2& zone);

/// The contour estimated from the mission data (estimatedContour(), in the vehicle's
/// believed frame) in blue over the true contour in red, the zone as a black rectangle,
/// on white. False when there is nothing to show (no valid zone and no points).
[[nodiscard]] bool drawContourFigure(const std::string& path,
                                     const std::vector<sim::Polyline>& estimated,
                                     const std::vector<sim::Polyline>& truth,
                                     const core::Box2& zone, const std::string& title,
                                     std::string* error);

}  // namespace trench_finder::mission
