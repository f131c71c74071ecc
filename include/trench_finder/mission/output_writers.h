// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Text outputs of a headless mission: track.csv, events.csv, map CSVs,
// GeoJSON contours and metrics.json, plus the contour estimated from the
// mission's own depth data (the paper's Fig. 27).
//
// Frame: the core frame (x = East, y = North, metres; core/geometry.h).
// Every writer builds its whole text in memory and writes it in one go; it
// returns false, with `*error` (when not null) naming the path and the
// problem, when the file cannot be written (e.g. a missing folder). No
// writer throws. Formatting is deterministic (fixed printf formats, "C"
// style decimal point, "-0" normalised to "0"), so two runs with the same
// seed give byte-identical files (apart from wall-clock metrics).
// Not real-time code: everything here allocates.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "trench_finder/core/grid_geometry.h"
#include "trench_finder/core/grid_map.h"
#include "trench_finder/mission/json.h"
#include "trench_finder/mission/metrics.h"
#include "trench_finder/mission/mission_record.h"
#include "trench_finder/sim/contour.h"

namespace trench_finder::mission {

// ---------------------------------------------------------------------------
// Small formatting helpers (public so that the other writers and tests share them).
// ---------------------------------------------------------------------------

/// `s` as a JSON string literal, quotes included: escapes `"`, `\`, and control
/// characters (\b \f \n \r \t, others as \u00XX); other bytes (UTF-8) pass through.
[[nodiscard]] std::string jsonString(const std::string& s);
/// A JSON number with printf "%.6g" (NaN / inf: `null`; -0: `0`).
[[nodiscard]] std::string jsonNumber(double value);
/// A JSON number that reads back as the same double: the shortest such decimal
/// (std::to_chars; NaN / inf: `null`; -0: `0`). For values a run is reproduced from
/// (a sweep record's start), where "%.6g" would move the start by up to 0.5 mm.
[[nodiscard]] std::string jsonNumberExact(double value);

/// One CSV field (RFC 4180): quoted, with inner quotes doubled, when it contains
/// a comma, a quote, CR or LF, or starts/ends with a space; otherwise unchanged.
[[nodiscard]] std::string csvField(const std::string& s);
/// printf into a std::string (any length).
[[nodiscard]] __attribute__((format(printf, 1, 2))) std::string formatString(const char* fmt, ...);
/// `value` with printf "%.*f" (`decimals` places); NaN / inf give "" (an empty
/// CSV field); "-0.000" is written "0.000".
[[nodiscard]] std::string fixedOrEmpty(double value, int decimals);

/// Writes `content` to `path` (created or truncated). False with `*error` =
/// "cannot write '<path>': <reason>" when the file cannot be opened or written.
[[nodiscard]] bool writeTextFile(const std::string& path, const std::string& content,
                                 std::string* error);

// ---------------------------------------------------------------------------
// Writers.
// ---------------------------------------------------------------------------

/// The header lines of track.csv and events.csv, and one row of each (appended to `*row`):
/// what writeTrackCsv() / writeEventsCsv() write, and what a RecordStream streams.
extern const char* const kTrackCsvHeader;
extern const char* const kEventsCsvHeader;
void appendTrackRow(const TrackSample& sample, std::string* row);
void appendEventRow(const MissionEvent& event, std::string* row);

/// track.csv: one row per TrackSample, header
///   t_s,true_x_m,true_y_m,true_heading_rad,est_x_m,est_y_m,est_heading_rad,speed_mps,
///   true_altitude_m,measured_altitude_m,measured_depth_m,state,waypoint_x_m,waypoint_y_m,winner
/// Metres, seconds and m/s with 3 decimals, radians with 5; NaN as an empty field;
/// empty waypoint fields when `has_waypoint` is false; state / winner CSV-quoted if needed.
[[nodiscard]] bool writeTrackCsv(const std::string& path, const MissionRecord& record,
                                 std::string* error);

/// events.csv: header `t_s,kind,detail,true_x_m,true_y_m,est_x_m,est_y_m`, one row per
/// MissionEvent, kind and detail CSV-quoted (csvField) when needed, 3 decimals.
[[nodiscard]] bool writeEventsCsv(const std::string& path, const MissionRecord& record,
                                  std::string* error);

enum class MapLayer {
  kVisits,    ///< visit count per cell (0 = never sensed)
  kFeatures,  ///< 1 = feature cell, 0 = not
};

/// A map layer as CSV. First line, a comment stating size, placement and orientation:
///   # rows=R cols=C cell_size_m=S west_m=W south_m=S0 layer=visits|features
///   order=north_row_first,west_col_first
/// (one line), then R lines of C comma-separated integers: the FIRST data line is the
/// NORTH-most map row (FeatureMaps row R-1), the first value of a line the west-most
/// column. I.e. the file reads like a map, north up. An empty map (0 x 0) gives the
/// comment line only.
[[nodiscard]] bool writeMapCsv(const std::string& path, const core::FeatureMaps& maps,
                               MapLayer layer, std::string* error);

/// The value of one cell of the judged map (docs/METRICS.md, coverage_map.csv).
enum class CoverageCell : std::uint8_t {
  kNone = 0,           ///< not a true contour cell, no detection
  kMissed = 1,         ///< true contour cell, not mapped, the true track never crossed it
  kMapped = 2,         ///< true contour cell held by the true-position feature map
  kOffContour = 3,     ///< a true-position detection outside the true contour cells
  kMissedCrossed = 4,  ///< true contour cell, not mapped, although the true track crossed it
};

/// Classifies cell `i` of the three layers (row-major over one geometry; a missing
/// `crossed` entry counts as not crossed).
[[nodiscard]] CoverageCell coverageCell(std::size_t i, const std::vector<std::uint8_t>& contour,
                                        const std::vector<std::uint8_t>& features,
                                        const std::vector<std::uint8_t>& crossed);

/// The map the coverage metrics judge, same layout as writeMapCsv, one CoverageCell value per
/// cell. `contour_cells` and `true_feature_cells` must cover `geometry`; `crossed_cells` may
/// be empty (no cell crossed).
[[nodiscard]] bool writeCoverageMapCsv(const std::string& path, const core::GridGeometry& geometry,
                                       const std::vector<std::uint8_t>& contour_cells,
                                       const std::vector<std::uint8_t>& true_feature_cells,
                                       const std::vector<std::uint8_t>& crossed_cells,
                                       std::string* error);

// clang-tidy 14 reports the implicit special members of any struct holding an nlohmann::json
// (whose own are noexcept) as throwing; none of them throws.
// NOLINTNEXTLINE(bugprone-exception-escape)
struct GeoJsonOptions {
  /// Members written into the feature's properties after the crs note (e.g. name, level_m,
  /// source); an object or null.
  Json properties;
  /// When set: the metres to ADD to a written [x, y] to get the world's native
  /// coordinates (e.g. UTM), i.e. -sim::Bathymetry::nativeOffset_m(). Written as the
  /// properties native_offset_x_m / native_offset_y_m and mentioned in crs_note.
  std::optional<core::Point2> native_offset_m;
};

/// A GeoJSON FeatureCollection with ONE MultiLineString feature holding `lines`
/// (coordinates [x, y] in the mission's local metres, 3 decimals; polylines with fewer
/// than two points are skipped). Properties: "crs_note" (local metres, x = East,
/// y = North, and how to get native coordinates), then the native offset if given,
/// then `options.properties`. Note: RFC 7946 expects WGS84 longitude/latitude; these
/// files are for plotting in local metres (QGIS: load without a CRS or with a local
/// engineering CRS) and say so in crs_note.
[[nodiscard]] bool writeGeoJson(const std::string& path, const std::vector<sim::Polyline>& lines,
                                const GeoJsonOptions& options, std::string* error);

/// One metric: its JSON key and value (a number, integer or boolean) and, for reports, its
/// meaning and unit.
struct MetricEntry {
  std::string key;
  Json value;
  std::string meaning;
  std::string unit;  ///< "" for ratios and counts
};
/// Every Metrics field (not coverage_over_time) in the fixed order of metrics.json:
/// contour_coverage, feature_precision, time_on_target, path_length_m, revisit_ratio,
/// time_to_first_detection_s, nav_error_final_m, nav_error_max_m, grounded, sim_time_s,
/// wall_time_s, real_time_factor, contour_cells, contour_cells_mapped, contour_cells_crossed,
/// contour_crossed, feature_cells, visited_cells, contour_length_m, time_to_90pct_s,
/// tracking_rate_cells_per_h, corrected_nav_error_final_m, corrected_nav_error_max_m,
/// drift_enabled, drift_current_east_mps, drift_current_north_mps, drift_sigma_mps,
/// drift_observable_directions, map_precision, map_contour_coverage, drift_map_rebuilds.
[[nodiscard]] std::vector<MetricEntry> metricEntries(const Metrics& metrics);

/// The metrics as metrics.json has them: metricEntries() in order, then
/// "coverage_over_time": [{"t_h": .., "contour_coverage": ..}, ...].
void to_json(Json& j, const Metrics& metrics);
/// Reads what to_json writes (and metrics.json of older versions): contour_coverage and
/// time_to_first_detection_s are required, the other metrics optional (default values), null
/// numbers read as NaN. Throws JsonRecordError naming the key.
void from_json(const Json& j, Metrics& metrics);
/// The metric keys of `fields` (every metricEntries() key, the rules of from_json) into
/// `*metrics`; coverage_over_time is left alone. Throws JsonRecordError naming the key.
void readMetricScalars(const JsonFields& fields, Metrics* metrics);

/// metrics.json: to_json(metrics), then the members of `extra` (an object or null: e.g.
/// mission name, seed, world). Numbers "%.6g", NaN as null, booleans true/false; two-space
/// indentation, one key per line (the coverage samples one a line), trailing newline.
/// An `extra` key equal to a metric key is an error (nothing is written).
[[nodiscard]] bool writeMetricsJson(const std::string& path, const Metrics& metrics,
                                    const Json& extra, std::string* error);

// ---------------------------------------------------------------------------
// The contour estimated from the mission's data (paper Fig. 27).
// ---------------------------------------------------------------------------

/// Grids `samples` (through a DepthGrid) into the cells of `geometry` by their ESTIMATED position:
/// the mean depth of the samples in each cell, NaN where a cell has none. Samples off the grid or
/// with a non-finite position or depth are ignored. Row-major in GridGeometry::index order (row 0 =
/// SOUTH, as FeatureMaps).
[[nodiscard]] std::vector<float> gridDepthSamples(const std::vector<DepthSample>& samples,
                                                  const core::GridGeometry& geometry);

/// The `level_m` depth contour estimated from the mission data: the record's binned depths
/// (MissionRecord::depths, binned on `geometry`, the behavior's map grid; a different grid
/// gives no contour), then sim::contourLines() on that grid
/// (flipped to its north-first layout, cell centres = GridGeometry::cellCentre).
/// Positions are where the vehicle BELIEVED it was, so with navigation drift the
/// estimated contour is drawn in the vehicle's drifting frame (Figs. 26-27).
/// The contour only exists where the vehicle sampled on both sides of the level in
/// neighbouring cells: marching squares needs valid values at the four cell centres of a
/// square, so unsampled cells (NaN) leave gaps, and a contour the vehicle followed along
/// one side only does not appear. Empty when there are no samples or the grid is empty.
[[nodiscard]] std::vector<sim::Polyline> estimatedContour(const MissionRecord& record,
                                                          const core::GridGeometry& geometry,
                                                          double level_m);

}  // namespace trench_finder::mission
