// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/output_writers.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <exception>
#include <limits>
#include <utility>

namespace trench_finder::mission {
namespace {

// Decimal places of the CSV / GeoJSON outputs.
constexpr int kMetreDecimals = 3;   // [m], [s], [m/s]: millimetre / millisecond resolution
constexpr int kRadianDecimals = 5;  // [rad]: 1e-5 rad = 0.0006 deg
// JSON layouts: the containers less deep than this one member a line.
constexpr int kGeoJsonExpandedDepth = 5;  // down to "coordinates": one polyline a line
constexpr int kMetricsExpandedDepth = 2;  // the object and coverage_over_time: one sample a line

void setError(std::string* error, std::string message) {
  if (error != nullptr) *error = std::move(message);
}

// "-0", "-0.000", "-0e+00": a negative zero after rounding, written without the sign.
std::string dropNegativeZero(std::string s) {
  if (s.size() < 2 || s[0] != '-') return s;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const char c = s[i];
    if (c == 'e' || c == 'E') break;
    if (c != '0' && c != '.') return s;
  }
  return s.substr(1);
}

// A number for header / comment text: up to 10 significant digits (UTM metres survive).
std::string compactNumber(double value) {
  if (!std::isfinite(value)) return "nan";
  return dropNegativeZero(formatString("%.10g", value));
}

std::string metres(double v) { return fixedOrEmpty(v, kMetreDecimals); }
std::string radians(double v) { return fixedOrEmpty(v, kRadianDecimals); }

bool finitePoint(const core::Point2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

// Splits `line` at non-finite points; keeps pieces of two or more points.
void appendFinitePieces(const sim::Polyline& line, std::vector<sim::Polyline>* out) {
  sim::Polyline piece;
  for (const core::Point2& p : line) {
    if (finitePoint(p)) {
      piece.push_back(p);
      continue;
    }
    if (piece.size() >= 2) out->push_back(piece);
    piece.clear();
  }
  if (piece.size() >= 2) out->push_back(std::move(piece));
}

}  // namespace

std::string formatString(const char* fmt, ...) {
  char buf[64];
  std::va_list args;
  va_start(args, fmt);
  std::va_list copy;
  va_copy(copy, args);
  const int n = std::vsnprintf(buf, sizeof(buf), fmt, args);
  va_end(args);
  std::string out;
  if (n >= 0 && static_cast<std::size_t>(n) < sizeof(buf)) {
    out.assign(buf, static_cast<std::size_t>(n));
  } else if (n >= 0) {
    out.assign(static_cast<std::size_t>(n) + 1, '\0');
    std::vsnprintf(out.data(), out.size(), fmt, copy);
    out.resize(static_cast<std::size_t>(n));
  }
  va_end(copy);
  return out;
}

// ---------------------------------------------------------------------------
// Helpers.
// ---------------------------------------------------------------------------

std::string jsonString(const std::string& s) {
  std::string out;
  out.reserve(s.size() + 2);
  out += '"';
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20 || c == 0x7f) {
          out += formatString("\\u%04x", static_cast<unsigned>(c));
        } else {
          out += ch;
        }
    }
  }
  out += '"';
  return out;
}

std::string jsonNumber(double value) {
  if (!std::isfinite(value)) return "null";
  return dropNegativeZero(formatString("%.6g", value));
}

std::string jsonNumberExact(double value) {
  if (!std::isfinite(value)) return "null";
  if (value == 0.0) return "0";
  char buf[32];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof(buf), value);
  return std::string(buf, r.ptr);
}

std::string csvField(const std::string& s) {
  const bool needs_quotes = s.find_first_of(",\"\r\n") != std::string::npos ||
                            (!s.empty() && (s.front() == ' ' || s.back() == ' '));
  if (!needs_quotes) return s;
  std::string out;
  out.reserve(s.size() + 4);
  out += '"';
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

std::string fixedOrEmpty(double value, int decimals) {
  if (!std::isfinite(value)) return {};
  if (decimals < 0) decimals = 0;
  if (decimals > 17) decimals = 17;
  return dropNegativeZero(formatString("%.*f", decimals, value));
}

bool writeTextFile(const std::string& path, const std::string& content, std::string* error) {
  if (path.empty()) {
    setError(error, "cannot write '': empty output path");
    return false;
  }
  errno = 0;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    const int e = errno;
    setError(error, "cannot write '" + path + "': " +
                        (e != 0 ? std::string(std::strerror(e)) : std::string("cannot open")));
    return false;
  }
  const std::size_t written = std::fwrite(content.data(), 1, content.size(), f);
  const int write_errno = errno;
  const bool closed = std::fclose(f) == 0;
  if (written != content.size() || !closed) {
    const int e = write_errno != 0 ? write_errno : errno;
    setError(error, "cannot write '" + path + "': " +
                        (e != 0 ? std::string(std::strerror(e)) : std::string("write failed")));
    return false;
  }
  return true;
}

// ---------------------------------------------------------------------------
// CSV writers.
// ---------------------------------------------------------------------------

const char* const kTrackCsvHeader =
    "t_s,true_x_m,true_y_m,true_heading_rad,est_x_m,est_y_m,est_heading_rad,speed_mps,"
    "true_altitude_m,measured_altitude_m,measured_depth_m,state,waypoint_x_m,waypoint_y_m,"
    "winner,corrected_x_m,corrected_y_m\n";
const char* const kEventsCsvHeader = "t_s,kind,detail,true_x_m,true_y_m,est_x_m,est_y_m\n";

void appendTrackRow(const TrackSample& s, std::string* row) {
  std::string& out = *row;
  out += metres(s.t_s);
  out += ',';
  out += metres(s.truth.position_m.x());
  out += ',';
  out += metres(s.truth.position_m.y());
  out += ',';
  out += radians(s.truth.heading_rad);
  out += ',';
  out += metres(s.estimate.position_m.x());
  out += ',';
  out += metres(s.estimate.position_m.y());
  out += ',';
  out += radians(s.estimate.heading_rad);
  out += ',';
  out += metres(s.speed_mps);
  out += ',';
  out += metres(s.true_altitude_m);
  out += ',';
  out += metres(s.measured_altitude_m);
  out += ',';
  out += metres(s.measured_depth_m);
  out += ',';
  out += csvField(s.state);
  out += ',';
  if (s.has_waypoint) {
    out += metres(s.waypoint_m.x());
    out += ',';
    out += metres(s.waypoint_m.y());
  } else {
    out += ',';
  }
  out += ',';
  out += csvField(s.winner);
  out += ',';
  out += metres(s.corrected_m.x());
  out += ',';
  out += metres(s.corrected_m.y());
  out += '\n';
}

void appendEventRow(const MissionEvent& e, std::string* row) {
  std::string& out = *row;
  out += metres(e.t_s);
  out += ',';
  out += csvField(e.kind);
  out += ',';
  out += csvField(e.detail);
  out += ',';
  out += metres(e.true_position_m.x());
  out += ',';
  out += metres(e.true_position_m.y());
  out += ',';
  out += metres(e.estimated_position_m.x());
  out += ',';
  out += metres(e.estimated_position_m.y());
  out += '\n';
}

bool writeTrackCsv(const std::string& path, const MissionRecord& record, std::string* error) {
  std::string out = kTrackCsvHeader;
  out.reserve(out.size() + record.track.size() * 120);
  for (const TrackSample& s : record.track) appendTrackRow(s, &out);
  return writeTextFile(path, out, error);
}

bool writeEventsCsv(const std::string& path, const MissionRecord& record, std::string* error) {
  std::string out = kEventsCsvHeader;
  for (const MissionEvent& e : record.events) appendEventRow(e, &out);
  return writeTextFile(path, out, error);
}

bool writeMapCsv(const std::string& path, const core::FeatureMaps& maps, MapLayer layer,
                 std::string* error) {
  const core::GridGeometry& g = maps.geometry();
  const int rows = g.rows();
  const int cols = g.cols();
  const std::size_t cells = static_cast<std::size_t>(g.cellCount());
  const bool visits = layer == MapLayer::kVisits;
  if ((visits ? maps.visitLayer().size() : maps.featureLayer().size()) < cells) {
    setError(error, "cannot write '" + path + "': map layer smaller than its geometry (init()?)");
    return false;
  }
  std::string out =
      "# rows=" + std::to_string(rows) + " cols=" + std::to_string(cols) +
      " cell_size_m=" + compactNumber(g.cellSize_m()) +
      " west_m=" + compactNumber(g.zone().west_m) + " south_m=" + compactNumber(g.zone().south_m) +
      " layer=" + (visits ? "visits" : "features") + " order=north_row_first,west_col_first\n";
  out.reserve(out.size() + cells * (visits ? 3 : 2));
  for (int row = rows - 1; row >= 0; --row) {
    for (int col = 0; col < cols; ++col) {
      if (col > 0) out += ',';
      const auto i = static_cast<std::size_t>(g.index(core::Cell{col, row}));
      const unsigned v = visits ? static_cast<unsigned>(maps.visitLayer()[i])
                                : (maps.featureLayer()[i] != 0 ? 1u : 0u);
      out += std::to_string(v);
    }
    out += '\n';
  }
  return writeTextFile(path, out, error);
}

CoverageCell coverageCell(std::size_t i, const std::vector<std::uint8_t>& contour,
                          const std::vector<std::uint8_t>& features,
                          const std::vector<std::uint8_t>& crossed) {
  const bool on = i < contour.size() && contour[i] != 0;
  const bool mapped = i < features.size() && features[i] != 0;
  if (!on) return mapped ? CoverageCell::kOffContour : CoverageCell::kNone;
  if (mapped) return CoverageCell::kMapped;
  return i < crossed.size() && crossed[i] != 0 ? CoverageCell::kMissedCrossed
                                               : CoverageCell::kMissed;
}

bool writeCoverageMapCsv(const std::string& path, const core::GridGeometry& g,
                         const std::vector<std::uint8_t>& contour_cells,
                         const std::vector<std::uint8_t>& true_feature_cells,
                         const std::vector<std::uint8_t>& crossed_cells, std::string* error) {
  const std::size_t cells = static_cast<std::size_t>(g.cellCount());
  if (contour_cells.size() < cells || true_feature_cells.size() < cells ||
      (!crossed_cells.empty() && crossed_cells.size() < cells)) {
    setError(error, "cannot write '" + path + "': coverage layers smaller than the map grid");
    return false;
  }
  std::string out = "# rows=" + std::to_string(g.rows()) + " cols=" + std::to_string(g.cols()) +
                    " cell_size_m=" + compactNumber(g.cellSize_m()) +
                    " west_m=" + compactNumber(g.zone().west_m) +
                    " south_m=" + compactNumber(g.zone().south_m) +
                    " layer=coverage values=0_none,1_missed,2_mapped,3_off_contour,"
                    "4_missed_though_crossed order=north_row_first,west_col_first\n";
  out.reserve(out.size() + cells * 2);
  for (int row = g.rows() - 1; row >= 0; --row) {
    for (int col = 0; col < g.cols(); ++col) {
      if (col > 0) out += ',';
      const auto i = static_cast<std::size_t>(g.index(core::Cell{col, row}));
      out += static_cast<char>('0' + static_cast<int>(coverageCell(
                                         i, contour_cells, true_feature_cells, crossed_cells)));
    }
    out += '\n';
  }
  return writeTextFile(path, out, error);
}

// ---------------------------------------------------------------------------
// JSON writers.
// ---------------------------------------------------------------------------

bool writeGeoJson(const std::string& path, const std::vector<sim::Polyline>& lines,
                  const GeoJsonOptions& options, std::string* error) {
  try {
    std::vector<sim::Polyline> pieces;
    for (const sim::Polyline& line : lines) appendFinitePieces(line, &pieces);

    std::string note =
        "coordinates are local metres of the mission frame: x = East, y = North (not WGS84)";
    if (options.native_offset_m.has_value()) {
      note +=
          "; add native_offset_x_m / native_offset_y_m to [x, y] for the world's native "
          "coordinates";
    }
    Json properties = Json::object();
    properties["crs_note"] = note;
    if (options.native_offset_m.has_value()) {
      properties["native_offset_x_m"] = options.native_offset_m->x();
      properties["native_offset_y_m"] = options.native_offset_m->y();
    }
    if (options.properties.is_object()) {
      for (auto it = options.properties.begin(); it != options.properties.end(); ++it) {
        properties[it.key()] = it.value();
      }
    }
    Json coordinates = Json::array();
    for (const sim::Polyline& piece : pieces) {
      Json line = Json::array();
      for (const core::Point2& p : piece) line.push_back(Json::array({p.x(), p.y()}));
      coordinates.push_back(std::move(line));
    }
    Json geometry = Json::object();
    geometry["type"] = "MultiLineString";
    geometry["coordinates"] = std::move(coordinates);
    Json feature = Json::object();
    feature["type"] = "Feature";
    feature["properties"] = std::move(properties);
    feature["geometry"] = std::move(geometry);
    Json collection = Json::object();
    collection["type"] = "FeatureCollection";
    collection["features"] = Json::array({std::move(feature)});
    // Coordinates and the native offset in millimetres (%.6g would lose metres of UTM);
    // one polyline a line.
    const JsonLayout layout{kGeoJsonExpandedDepth,
                            JsonNumbers::kSignificant6,
                            {{"coordinates", JsonNumbers::kMillimetres},
                             {"native_offset_x_m", JsonNumbers::kMillimetres},
                             {"native_offset_y_m", JsonNumbers::kMillimetres}}};
    const std::string out = dumpJson(collection, layout) + "\n";
    return writeTextFile(path, out, error);
  } catch (const std::exception& e) {  // nlohmann::json::exception, allocation
    setError(error, "cannot write '" + path + "': " + e.what());
    return false;
  }
}

std::vector<MetricEntry> metricEntries(const Metrics& m) {
  return {
      {"contour_coverage", m.contour_coverage,
       "fraction of the true contour cells in the zone held by the true-position feature map", ""},
      {"feature_precision", m.feature_precision,
       "fraction of the true-position feature cells within one cell of a true contour cell", ""},
      {"time_on_target", m.time_on_target,
       "fraction of mission time truly within one cell of the contour", ""},
      {"path_length_m", m.path_length_m, "true path length over ground", "m"},
      {"revisit_ratio", m.revisit_ratio, "cell entries / distinct cells entered (1 = no revisits)",
       ""},
      {"time_to_first_detection_s", m.time_to_first_detection_s,
       "sim time of the first detection of the target (-1 = never)", "s"},
      {"nav_error_final_m", m.nav_error_final_m, "navigation error |estimate - truth| at the end",
       "m"},
      {"nav_error_max_m", m.nav_error_max_m, "largest navigation error |estimate - truth|", "m"},
      {"grounded", m.grounded,
       "the vehicle reached land or the bottom came above it (the mission ended there)", ""},
      {"sim_time_s", m.sim_time_s, "simulated mission time", "s"},
      {"wall_time_s", m.wall_time_s, "wall-clock time of the simulation loop (outputs excluded)",
       "s"},
      {"real_time_factor", m.real_time_factor, "sim time / wall time", ""},
      {"contour_cells", m.contour_cells,
       "true contour cells inside the zone (denominator of contour_coverage)", ""},
      {"contour_cells_mapped", m.contour_cells_mapped,
       "true contour cells held by the true-position feature map (numerator)", ""},
      {"contour_cells_crossed", m.contour_cells_crossed,
       "true contour cells in which the true track crossed the level (a perfect detector's most)",
       ""},
      {"contour_crossed", m.contour_crossed,
       "contour_cells_crossed / contour_cells: the path's limit for contour_coverage", ""},
      {"feature_cells", m.feature_cells, "cells in the behavior's own feature map (its frame)", ""},
      {"visited_cells", m.visited_cells, "cells in the behavior's own visitation map (its frame)",
       ""},
      {"contour_length_m", m.contour_length_m, "length of the true target contour inside the zone",
       "m"},
      {"time_to_90pct_s", m.time_to_90pct_s,
       "sim time at which contour_coverage first reached 0.9 (-1 = never)", "s"},
      {"tracking_rate_cells_per_h", m.tracking_rate_cells_per_h,
       "true contour cells mapped per hour from the first detection to 0.9 coverage (or the "
       "end; -1 = never detected)",
       "cells/h"},
      {"corrected_nav_error_final_m", m.corrected_nav_error_final_m,
       "error of the position the behavior used (the estimate corrected for the estimated "
       "drift, drift.enabled) at the end",
       "m"},
      {"corrected_nav_error_max_m", m.corrected_nav_error_max_m,
       "largest error of the position the behavior used", "m"},
      {"drift_enabled", m.drift_enabled, "the drift estimator ran (drift.enabled)", ""},
      {"drift_current_east_mps", m.drift_current_east_mps,
       "estimated current, East, in the navigation's frame (0 without drift estimation)", "m/s"},
      {"drift_current_north_mps", m.drift_current_north_mps, "estimated current, North", "m/s"},
      {"drift_sigma_mps", m.drift_sigma_mps,
       "the estimate's standard deviation along its weakest direction", "m/s"},
      {"drift_observable_directions", m.drift_observable_directions,
       "directions of the estimate that were corrected (0: none, 2: both)", ""},
      {"map_precision", m.map_precision,
       "the behavior's own feature cells (its navigation frame) within one cell of a true "
       "contour cell, over its feature cells",
       ""},
      {"map_contour_coverage", m.map_contour_coverage,
       "true contour cells the behavior's own feature map holds, over all true contour cells", ""},
      {"drift_map_rebuilds", m.drift_map_rebuilds,
       "times the behavior's maps were rebuilt under a new estimate", ""},
  };
}

void to_json(Json& j, const Metrics& metrics) {
  j = Json::object();
  for (MetricEntry& e : metricEntries(metrics)) j[e.key] = std::move(e.value);
  Json coverage = Json::array();
  for (const CoverageAt& c : metrics.coverage_over_time) {
    Json sample = Json::object();
    sample["t_h"] = c.t_h;
    sample["contour_coverage"] = c.contour_coverage;
    coverage.push_back(std::move(sample));
  }
  j["coverage_over_time"] = std::move(coverage);
}

void readMetricScalars(const JsonFields& f, Metrics* m) {
  f.number("contour_coverage", true, &m->contour_coverage);
  f.number("feature_precision", false, &m->feature_precision);
  f.number("time_on_target", false, &m->time_on_target);
  f.number("path_length_m", false, &m->path_length_m);
  f.number("revisit_ratio", false, &m->revisit_ratio);
  f.number("time_to_first_detection_s", true, &m->time_to_first_detection_s);
  f.number("nav_error_final_m", false, &m->nav_error_final_m);
  f.number("nav_error_max_m", false, &m->nav_error_max_m);
  f.number("corrected_nav_error_final_m", false, &m->corrected_nav_error_final_m);
  f.number("corrected_nav_error_max_m", false, &m->corrected_nav_error_max_m);
  f.boolean("drift_enabled", false, &m->drift_enabled);
  f.number("drift_current_east_mps", false, &m->drift_current_east_mps);
  f.number("drift_current_north_mps", false, &m->drift_current_north_mps);
  f.number("drift_sigma_mps", false, &m->drift_sigma_mps);
  f.count("drift_observable_directions", false, &m->drift_observable_directions);
  f.number("map_precision", false, &m->map_precision);
  f.number("map_contour_coverage", false, &m->map_contour_coverage);
  f.count("drift_map_rebuilds", false, &m->drift_map_rebuilds);
  f.boolean("grounded", false, &m->grounded);
  f.number("sim_time_s", false, &m->sim_time_s);
  f.number("wall_time_s", false, &m->wall_time_s);
  f.number("real_time_factor", false, &m->real_time_factor);
  f.count("contour_cells", false, &m->contour_cells);
  f.count("contour_cells_mapped", false, &m->contour_cells_mapped);
  f.count("contour_cells_crossed", false, &m->contour_cells_crossed);
  f.number("contour_crossed", false, &m->contour_crossed);
  f.count("feature_cells", false, &m->feature_cells);
  f.count("visited_cells", false, &m->visited_cells);
  f.number("contour_length_m", false, &m->contour_length_m);
  f.number("time_to_90pct_s", false, &m->time_to_90pct_s);
  f.number("tracking_rate_cells_per_h", false, &m->tracking_rate_cells_per_h);
}

void from_json(const Json& j, Metrics& metrics) {
  const JsonFields f(j, "metrics must be a JSON object");
  Metrics m;
  readMetricScalars(f, &m);
  if (const Json* c = f.get("coverage_over_time", false); c != nullptr) {
    if (!c->is_array()) JsonFields::fail("coverage_over_time", "expected an array");
    for (std::size_t i = 0; i < c->size(); ++i) {
      const JsonFields sample(
          (*c)[i], "key 'coverage_over_time': element " + std::to_string(i) + " is not an object");
      CoverageAt s;
      sample.number("t_h", true, &s.t_h);
      sample.number("contour_coverage", true, &s.contour_coverage);
      m.coverage_over_time.push_back(s);
    }
  }
  metrics = std::move(m);
}

bool writeMetricsJson(const std::string& path, const Metrics& metrics, const Json& extra,
                      std::string* error) {
  try {
    Json j = metrics;
    if (extra.is_object()) {
      for (auto it = extra.begin(); it != extra.end(); ++it) {
        if (j.contains(it.key())) {
          setError(error, "cannot write '" + path + "': duplicate key '" + it.key() + "'");
          return false;
        }
        j[it.key()] = it.value();
      }
    }
    return writeTextFile(
        path, dumpJson(j, JsonLayout{kMetricsExpandedDepth, JsonNumbers::kSignificant6, {}}) + "\n",
        error);
  } catch (const std::exception& e) {  // nlohmann::json::exception, allocation
    setError(error, "cannot write '" + path + "': " + e.what());
    return false;
  }
}

// ---------------------------------------------------------------------------
// Estimated contour.
// ---------------------------------------------------------------------------

std::vector<float> gridDepthSamples(const std::vector<DepthSample>& samples,
                                    const core::GridGeometry& geometry) {
  DepthGrid grid(geometry);
  for (const DepthSample& s : samples) grid.add(s.estimated_m, s.depth_m);
  return grid.means();
}

std::vector<sim::Polyline> estimatedContour(const MissionRecord& record,
                                            const core::GridGeometry& geometry, double level_m) {
  const int rows = geometry.rows();
  const int cols = geometry.cols();
  const DepthGrid& depths = record.depths;
  if (rows <= 0 || cols <= 0 || depths.samples() == 0 || !std::isfinite(level_m) ||
      depths.geometry().cellCount() != geometry.cellCount()) {
    return {};
  }
  const std::vector<float> south_first = depths.means();
  // sim::contourLines takes the Bathymetry layout: row 0 = north.
  std::vector<float> north_first(south_first.size());
  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < cols; ++col) {
      const auto c = static_cast<std::size_t>(col);
      const auto n = static_cast<std::size_t>(cols);
      north_first[static_cast<std::size_t>(rows - 1 - row) * n + c] =
          south_first[static_cast<std::size_t>(row) * n + c];
    }
  }
  return sim::contourLines(north_first, rows, cols, geometry.cellSize_m(), geometry.zone().west_m,
                           geometry.zone().south_m, level_m);
}

}  // namespace trench_finder::mission
