// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/output_writers.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "support/scratch_dir.h"

namespace trench_finder::mission {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const std::string kScratchRoot = test::scratchRoot("tf_ow_");
[[maybe_unused]] ::testing::Environment* const kScratchCleanup =
    ::testing::AddGlobalTestEnvironment(new test::ScratchCleanup(kScratchRoot));
std::string scratchDir() { return test::scratchDirIn(kScratchRoot); }

using test::readFile;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) out.push_back(line);
  return out;
}

// RFC 4180 parsing of one record (no embedded newlines needed here).
std::vector<std::string> parseCsvLine(const std::string& line) {
  std::vector<std::string> fields;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  fields.push_back(cur);
  return fields;
}

bool validJson(const std::string& s) { return Json::accept(s); }

std::size_t countOf(const std::string& haystack, const std::string& needle) {
  std::size_t n = 0;
  for (auto p = haystack.find(needle); p != std::string::npos; p = haystack.find(needle, p + 1)) {
    ++n;
  }
  return n;
}

TrackSample sampleAt(double t) {
  TrackSample s;
  s.t_s = t;
  s.truth.position_m = {100.12345, -0.0004};
  s.truth.heading_rad = 1.5707963;
  s.estimate.position_m = {101.5, 2.25};
  s.estimate.heading_rad = -3.14159265;
  s.speed_mps = 1.0;
  s.true_altitude_m = 4.56789;
  s.measured_altitude_m = kNaN;
  s.measured_depth_m = 7.0;
  s.state = "follow";
  s.has_waypoint = true;
  s.waypoint_m = {250.0, 300.5};
  s.winner = "trench_finder";
  s.corrected_m = {111.5, -7.75};
  return s;
}

// ---------------------------------------------------------------------------
// Formatting helpers.
// ---------------------------------------------------------------------------

TEST(CsvField, GivenPlainTextWhenQuotedThenUnchanged) {
  EXPECT_EQ(csvField("search"), "search");
  EXPECT_EQ(csvField(""), "");
}

TEST(CsvField, GivenCommaQuoteOrNewlineWhenQuotedThenRfc4180) {
  EXPECT_EQ(csvField("a,b"), "\"a,b\"");
  EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csvField("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csvField(" padded"), "\" padded\"");
}

TEST(FixedOrEmpty, GivenNonFiniteWhenFormattedThenEmptyField) {
  EXPECT_EQ(fixedOrEmpty(kNaN, 3), "");
  EXPECT_EQ(fixedOrEmpty(std::numeric_limits<double>::infinity(), 3), "");
  EXPECT_EQ(fixedOrEmpty(-std::numeric_limits<double>::infinity(), 5), "");
}

TEST(FixedOrEmpty, GivenTinyNegativeWhenRoundedToZeroThenNoMinusSign) {
  EXPECT_EQ(fixedOrEmpty(-0.0004, 3), "0.000");
  EXPECT_EQ(fixedOrEmpty(-0.0, 5), "0.00000");
  EXPECT_EQ(fixedOrEmpty(-0.0006, 3), "-0.001");
  EXPECT_EQ(fixedOrEmpty(1234.56789, 3), "1234.568");
  EXPECT_EQ(fixedOrEmpty(3.14159265, 5), "3.14159");
}

TEST(JsonString, GivenSpecialCharactersWhenEscapedThenValidJsonString) {
  EXPECT_EQ(jsonString("plain"), "\"plain\"");
  EXPECT_EQ(jsonString("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(jsonString("l1\nl2\tx\r"), "\"l1\\nl2\\tx\\r\"");
  EXPECT_EQ(jsonString(std::string("\x01", 1)), "\"\\u0001\"");
  EXPECT_EQ(jsonString("caf\xc3\xa9"), "\"caf\xc3\xa9\"") << "UTF-8 passes through";
  EXPECT_TRUE(validJson(jsonString(std::string("all\x02\x1f\"\\\b\f", 10))));
}

TEST(JsonNumber, GivenValuesWhenFormattedThenSixSignificantDigitsAndNullForNaN) {
  EXPECT_EQ(jsonNumber(0.5), "0.5");
  EXPECT_EQ(jsonNumber(24512.345), "24512.3");
  EXPECT_EQ(jsonNumber(-1.0), "-1");
  EXPECT_EQ(jsonNumber(1e-7), "1e-07");
  EXPECT_EQ(jsonNumber(-0.0), "0");
  EXPECT_EQ(jsonNumber(kNaN), "null");
  EXPECT_EQ(jsonNumber(std::numeric_limits<double>::infinity()), "null");
  EXPECT_TRUE(validJson(jsonNumber(1e-7)));
}

TEST(JsonNumberExact, GivenValuesWhenFormattedThenTheShortestTextThatReadsBackTheSameDouble) {
  EXPECT_EQ(jsonNumberExact(800.0), "800");
  EXPECT_EQ(jsonNumberExact(0.1), "0.1");
  EXPECT_EQ(jsonNumberExact(-0.0), "0");
  EXPECT_EQ(jsonNumberExact(kNaN), "null");
  for (const double v : {1088.3312345678901, 940.28612345, -113.385000001, 1e-300, 6.02e23}) {
    EXPECT_EQ(std::strtod(jsonNumberExact(v).c_str(), nullptr), v) << jsonNumberExact(v);
    EXPECT_TRUE(validJson(jsonNumberExact(v)));
  }
}

TEST(WriteTextFile, GivenMissingFolderWhenWritingThenFalseWithPathInError) {
  const std::string path = scratchDir() + "/no_such_folder/out.txt";
  std::string error;
  EXPECT_FALSE(writeTextFile(path, "x", &error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_FALSE(writeTextFile(path, "x", nullptr)) << "a null error pointer is allowed";
  EXPECT_FALSE(writeTextFile("", "x", &error));
}

// ---------------------------------------------------------------------------
// track.csv / events.csv.
// ---------------------------------------------------------------------------

TEST(WriteTrackCsv, GivenOneSampleWhenWrittenThenHeaderAndFixedPrecisionRow) {
  const std::string path = scratchDir() + "/track.csv";
  MissionRecord record;
  record.track.push_back(sampleAt(12.5));
  std::string error;
  ASSERT_TRUE(writeTrackCsv(path, record, &error)) << error;
  const auto rows = lines(readFile(path));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0],
            "t_s,true_x_m,true_y_m,true_heading_rad,est_x_m,est_y_m,est_heading_rad,speed_mps,"
            "true_altitude_m,measured_altitude_m,measured_depth_m,state,waypoint_x_m,"
            "waypoint_y_m,winner,corrected_x_m,corrected_y_m");
  EXPECT_EQ(rows[1],
            "12.500,100.123,0.000,1.57080,101.500,2.250,-3.14159,1.000,4.568,,7.000,follow,"
            "250.000,300.500,trench_finder,111.500,-7.750");
  EXPECT_EQ(parseCsvLine(rows[0]).size(), 17u);
  EXPECT_EQ(parseCsvLine(rows[1]).size(), 17u);
}

TEST(WriteTrackCsv, GivenNoWaypointAndNoWinnerWhenWrittenThenEmptyFields) {
  const std::string path = scratchDir() + "/track.csv";
  MissionRecord record;
  TrackSample s = sampleAt(0.0);
  s.has_waypoint = false;
  s.waypoint_m = {999.0, 999.0};  // must not be written
  s.winner = "";
  s.state = "a,b";  // a state with a comma must stay one field
  s.measured_depth_m = kNaN;
  record.track.push_back(s);
  std::string error;
  ASSERT_TRUE(writeTrackCsv(path, record, &error)) << error;
  const auto rows = lines(readFile(path));
  ASSERT_EQ(rows.size(), 2u);
  const auto f = parseCsvLine(rows[1]);
  ASSERT_EQ(f.size(), 17u);
  EXPECT_EQ(f[10], "") << "NaN measured depth";
  EXPECT_EQ(f[11], "a,b");
  EXPECT_EQ(f[12], "");
  EXPECT_EQ(f[13], "");
  EXPECT_EQ(f[14], "");
  EXPECT_EQ(rows[1].find("999"), std::string::npos);
}

TEST(WriteTrackCsv, GivenEmptyRecordWhenWrittenThenHeaderOnly) {
  const std::string path = scratchDir() + "/track.csv";
  std::string error;
  ASSERT_TRUE(writeTrackCsv(path, MissionRecord{}, &error)) << error;
  EXPECT_EQ(lines(readFile(path)).size(), 1u);
}

TEST(WriteTrackCsv, GivenMissingFolderWhenWrittenThenErrorNamesPath) {
  const std::string path = scratchDir() + "/missing/track.csv";
  MissionRecord record;
  record.track.push_back(sampleAt(1.0));
  std::string error;
  EXPECT_FALSE(writeTrackCsv(path, record, &error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
}

TEST(WriteEventsCsv, GivenDetailWithCommaAndQuotesWhenWrittenThenQuotedAndParsesBack) {
  const std::string path = scratchDir() + "/events.csv";
  MissionRecord record;
  MissionEvent e;
  e.t_s = 3600.25;
  e.kind = "state";
  e.detail = "search -> follow: new feature element detected, \"cell (3, 4)\"";
  e.true_position_m = {10.0, 20.0};
  e.estimated_position_m = {11.5, -0.25};
  record.events.push_back(e);
  MissionEvent end;
  end.t_s = 18000.0;
  end.kind = "end";
  end.detail = "timeout";
  record.events.push_back(end);
  std::string error;
  ASSERT_TRUE(writeEventsCsv(path, record, &error)) << error;
  const auto rows = lines(readFile(path));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], "t_s,kind,detail,true_x_m,true_y_m,est_x_m,est_y_m");
  const auto f = parseCsvLine(rows[1]);
  ASSERT_EQ(f.size(), 7u);
  EXPECT_EQ(f[0], "3600.250");
  EXPECT_EQ(f[1], "state");
  EXPECT_EQ(f[2], e.detail);
  EXPECT_EQ(f[5], "11.500");
  EXPECT_EQ(f[6], "-0.250");
  EXPECT_EQ(rows[2], "18000.000,end,timeout,0.000,0.000,0.000,0.000");
}

TEST(WriteEventsCsv, GivenMissingFolderWhenWrittenThenErrorNamesPath) {
  const std::string path = scratchDir() + "/missing/events.csv";
  std::string error;
  EXPECT_FALSE(writeEventsCsv(path, MissionRecord{}, &error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
}

// ---------------------------------------------------------------------------
// Map CSV.
// ---------------------------------------------------------------------------

core::FeatureMaps smallMaps() {
  core::FeatureMaps maps;
  // 3 columns x 2 rows of 10 m over [100, 130] x [200, 220].
  maps.init(core::GridGeometry(core::Box2{100.0, 200.0, 130.0, 220.0}, 10.0));
  maps.markVisited(core::Cell{0, 0});  // south-west
  maps.markVisited(core::Cell{0, 0});
  maps.markVisited(core::Cell{0, 0});
  maps.markVisited(core::Cell{2, 1});  // north-east
  maps.markFeature(core::Cell{2, 1});
  maps.markFeature(core::Cell{1, 1});  // north-middle, feature => visited once
  return maps;
}

TEST(WriteMapCsv, GivenVisitsWhenWrittenThenNorthRowFirstWithOrientationComment) {
  const std::string path = scratchDir() + "/visits.csv";
  std::string error;
  ASSERT_TRUE(writeMapCsv(path, smallMaps(), MapLayer::kVisits, &error)) << error;
  const auto rows = lines(readFile(path));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0],
            "# rows=2 cols=3 cell_size_m=10 west_m=100 south_m=200 layer=visits "
            "order=north_row_first,west_col_first");
  EXPECT_EQ(rows[1], "0,1,1") << "first data line = north row";
  EXPECT_EQ(rows[2], "3,0,0") << "last data line = south row, west column first";
}

TEST(WriteMapCsv, GivenFeaturesWhenWrittenThenZeroOne) {
  const std::string path = scratchDir() + "/features.csv";
  std::string error;
  ASSERT_TRUE(writeMapCsv(path, smallMaps(), MapLayer::kFeatures, &error)) << error;
  const auto rows = lines(readFile(path));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_NE(rows[0].find("layer=features"), std::string::npos);
  EXPECT_EQ(rows[1], "0,1,1");
  EXPECT_EQ(rows[2], "0,0,0");
}

TEST(WriteMapCsv, GivenUninitialisedMapsWhenWrittenThenCommentOnly) {
  const std::string path = scratchDir() + "/empty.csv";
  std::string error;
  ASSERT_TRUE(writeMapCsv(path, core::FeatureMaps{}, MapLayer::kVisits, &error)) << error;
  const auto rows = lines(readFile(path));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].rfind("# rows=0 cols=0", 0), 0u);
}

TEST(WriteMapCsv, GivenMissingFolderWhenWrittenThenErrorNamesPath) {
  const std::string path = scratchDir() + "/missing/visits.csv";
  std::string error;
  EXPECT_FALSE(writeMapCsv(path, smallMaps(), MapLayer::kVisits, &error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
}

TEST(WriteCoverageMapCsv, GivenContourAndTrueFeaturesWhenWrittenThenMissedMappedAndOffContour) {
  const std::string path = scratchDir() + "/coverage.csv";
  const core::GridGeometry g(core::Box2{100.0, 200.0, 130.0, 220.0}, 10.0);  // 3 x 2
  std::vector<std::uint8_t> contour(6, 0);
  std::vector<std::uint8_t> features(6, 0);
  contour[static_cast<std::size_t>(g.index({1, 0}))] = 1;  // mapped
  features[static_cast<std::size_t>(g.index({1, 0}))] = 1;
  contour[static_cast<std::size_t>(g.index({1, 1}))] = 1;   // missed, never crossed
  features[static_cast<std::size_t>(g.index({2, 1}))] = 1;  // off the contour
  contour[static_cast<std::size_t>(g.index({0, 0}))] = 1;   // missed although crossed
  std::vector<std::uint8_t> crossed(6, 0);
  crossed[static_cast<std::size_t>(g.index({0, 0}))] = 1;
  crossed[static_cast<std::size_t>(g.index({1, 0}))] = 1;  // crossed and mapped: mapped
  std::string error;
  ASSERT_TRUE(writeCoverageMapCsv(path, g, contour, features, crossed, &error)) << error;
  const auto rows = lines(readFile(path));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_NE(rows[0].find("layer=coverage"), std::string::npos);
  EXPECT_NE(rows[0].find("order=north_row_first,west_col_first"), std::string::npos);
  EXPECT_EQ(rows[1], "0,1,3") << "north row: missed contour cell, then a detection off it";
  EXPECT_EQ(rows[2], "4,2,0") << "south row: missed though crossed, then mapped";
  // Without the crossed layer every unmapped contour cell is plainly missed.
  ASSERT_TRUE(writeCoverageMapCsv(path, g, contour, features, {}, &error)) << error;
  EXPECT_EQ(lines(readFile(path))[2], "1,2,0");
}

TEST(WriteCoverageMapCsv, GivenLayersSmallerThanTheGridWhenWrittenThenErrorNamesPath) {
  const std::string path = scratchDir() + "/coverage_short.csv";
  const core::GridGeometry g(core::Box2{100.0, 200.0, 130.0, 220.0}, 10.0);
  std::string error;
  EXPECT_FALSE(writeCoverageMapCsv(path, g, std::vector<std::uint8_t>(5, 0),
                                   std::vector<std::uint8_t>(6, 0), {}, &error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_FALSE(writeCoverageMapCsv(path, g, std::vector<std::uint8_t>(6, 0),
                                   std::vector<std::uint8_t>(6, 0), std::vector<std::uint8_t>(2, 1),
                                   &error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
}

// ---------------------------------------------------------------------------
// GeoJSON.
// ---------------------------------------------------------------------------

TEST(WriteGeoJson, GivenTwoLinesWhenWrittenThenOneMultiLineStringFeatureInLocalMetres) {
  const std::string path = scratchDir() + "/contour.geojson";
  std::vector<sim::Polyline> lines_m = {{{0.0, 0.0}, {10.5, 20.25}, {30.0, 40.0}},
                                        {{100.0, 200.0}, {110.0, 210.0}}};
  GeoJsonOptions options;
  options.properties["name"] = "true 7 m contour";
  options.properties["level_m"] = 7.0;
  std::string error;
  ASSERT_TRUE(writeGeoJson(path, lines_m, options, &error)) << error;
  const std::string text = readFile(path);
  EXPECT_TRUE(validJson(text)) << text;
  EXPECT_NE(text.find("\"type\": \"FeatureCollection\""), std::string::npos);
  EXPECT_EQ(countOf(text, "\"type\": \"Feature\""), 1u);
  EXPECT_NE(text.find("\"type\": \"MultiLineString\""), std::string::npos);
  EXPECT_NE(text.find("[[0.000, 0.000], [10.500, 20.250], [30.000, 40.000]]"), std::string::npos)
      << text;
  EXPECT_NE(text.find("[[100.000, 200.000], [110.000, 210.000]]"), std::string::npos);
  EXPECT_NE(text.find("\"crs_note\""), std::string::npos);
  EXPECT_NE(text.find("x = East, y = North"), std::string::npos);
  EXPECT_NE(text.find("\"name\": \"true 7 m contour\""), std::string::npos);
  EXPECT_NE(text.find("\"level_m\": 7"), std::string::npos);
  EXPECT_EQ(text.find("native_offset"), std::string::npos) << "no offset given";
}

TEST(WriteGeoJson, GivenNativeOffsetWhenWrittenThenOffsetPropertiesKeepMetres) {
  const std::string path = scratchDir() + "/contour.geojson";
  GeoJsonOptions options;
  options.native_offset_m = core::Point2{330123.5, 5012345.25};
  std::string error;
  ASSERT_TRUE(writeGeoJson(path, {{{0.0, 0.0}, {1.0, 1.0}}}, options, &error)) << error;
  const std::string text = readFile(path);
  EXPECT_TRUE(validJson(text)) << text;
  EXPECT_NE(text.find("\"native_offset_x_m\": 330123.500"), std::string::npos) << text;
  EXPECT_NE(text.find("\"native_offset_y_m\": 5012345.250"), std::string::npos) << text;
}

TEST(WriteGeoJson, GivenNaNPointsAndShortLinesWhenWrittenThenSplitAndSkipped) {
  const std::string path = scratchDir() + "/contour.geojson";
  std::vector<sim::Polyline> lines_m = {
      {{0.0, 0.0}, {1.0, 0.0}, {kNaN, 0.0}, {5.0, 5.0}, {6.0, 6.0}},  // splits in two
      {{9.0, 9.0}},                                                   // too short: skipped
  };
  std::string error;
  ASSERT_TRUE(writeGeoJson(path, lines_m, GeoJsonOptions{}, &error)) << error;
  const std::string text = readFile(path);
  EXPECT_TRUE(validJson(text)) << text;
  EXPECT_NE(text.find("[[0.000, 0.000], [1.000, 0.000]]"), std::string::npos) << text;
  EXPECT_NE(text.find("[[5.000, 5.000], [6.000, 6.000]]"), std::string::npos) << text;
  EXPECT_EQ(text.find("9.000"), std::string::npos);
  EXPECT_EQ(text.find("nan"), std::string::npos);
}

TEST(WriteGeoJson, GivenNoLinesWhenWrittenThenValidEmptyMultiLineString) {
  const std::string path = scratchDir() + "/empty.geojson";
  std::string error;
  ASSERT_TRUE(writeGeoJson(path, {}, GeoJsonOptions{}, &error)) << error;
  const std::string text = readFile(path);
  EXPECT_TRUE(validJson(text)) << text;
  EXPECT_NE(text.find("\"coordinates\": []"), std::string::npos) << text;
}

TEST(WriteGeoJson, GivenMissingFolderWhenWrittenThenErrorNamesPath) {
  const std::string path = scratchDir() + "/missing/c.geojson";
  std::string error;
  EXPECT_FALSE(writeGeoJson(path, {}, GeoJsonOptions{}, &error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
}

// ---------------------------------------------------------------------------
// metrics.json.
// ---------------------------------------------------------------------------

Metrics sampleMetrics() {
  Metrics m;
  m.contour_coverage = 0.8125;
  m.feature_precision = 0.97;
  m.time_on_target = 0.41;
  m.path_length_m = 24512.345;
  m.revisit_ratio = 1.75;
  m.time_to_first_detection_s = -1.0;
  m.nav_error_final_m = 351.25;
  m.nav_error_max_m = 362.5;
  m.grounded = true;
  m.sim_time_s = 30000.0;
  m.wall_time_s = kNaN;
  m.real_time_factor = 1234.5;
  m.contour_cells = 160;
  m.contour_cells_mapped = 130;
  m.feature_cells = 141;
  m.visited_cells = 2088;
  m.contour_length_m = 1687.5;
  m.coverage_over_time = {{0.5, 0.1}, {1.0, 0.25}};
  return m;
}

TEST(WriteMetricsJson, GivenMetricsWhenWrittenThenEveryKeyOnceWithDeterministicValues) {
  const std::string path = scratchDir() + "/metrics.json";
  std::string error;
  ASSERT_TRUE(
      writeMetricsJson(path, sampleMetrics(), Json{{"mission", "mission_1"}, {"seed", 42}}, &error))
      << error;
  const std::string text = readFile(path);
  EXPECT_TRUE(validJson(text)) << text;
  const char* keys[] = {"contour_coverage",
                        "feature_precision",
                        "time_on_target",
                        "path_length_m",
                        "revisit_ratio",
                        "time_to_first_detection_s",
                        "nav_error_final_m",
                        "nav_error_max_m",
                        "grounded",
                        "sim_time_s",
                        "wall_time_s",
                        "real_time_factor",
                        "contour_cells",
                        "contour_cells_mapped",
                        "feature_cells",
                        "visited_cells",
                        "contour_length_m",
                        "time_to_90pct_s",
                        "tracking_rate_cells_per_h",
                        "coverage_over_time"};
  std::size_t last = 0;
  for (const char* k : keys) {
    const std::string quoted = std::string("\"") + k + "\": ";
    const auto pos = text.find("\n  " + quoted);
    ASSERT_NE(pos, std::string::npos) << k;
    EXPECT_GT(pos, last) << k << " out of order";
    last = pos;
    EXPECT_EQ(countOf(text, "\n  " + quoted), 1u) << k;
  }
  EXPECT_NE(text.find("\"contour_coverage\": 0.8125,"), std::string::npos);
  EXPECT_NE(text.find("\"path_length_m\": 24512.3,"), std::string::npos);
  EXPECT_NE(text.find("\"time_to_first_detection_s\": -1,"), std::string::npos);
  EXPECT_NE(text.find("\"grounded\": true,"), std::string::npos);
  EXPECT_NE(text.find("\"wall_time_s\": null,"), std::string::npos) << "NaN is not JSON";
  EXPECT_NE(text.find("\"contour_cells\": 160,"), std::string::npos);
  EXPECT_NE(text.find("{\"t_h\": 0.5, \"contour_coverage\": 0.1}"), std::string::npos) << text;
  EXPECT_NE(text.find("{\"t_h\": 1, \"contour_coverage\": 0.25}"), std::string::npos);
  EXPECT_NE(text.find("\"mission\": \"mission_1\""), std::string::npos);
  EXPECT_NE(text.find("\"seed\": 42\n}"), std::string::npos);

  // Same input, same bytes.
  const std::string path2 = scratchDir() + "/metrics2.json";
  ASSERT_TRUE(writeMetricsJson(path2, sampleMetrics(), Json{{"mission", "mission_1"}, {"seed", 42}},
                               &error));
  EXPECT_EQ(readFile(path2), text);
}

TEST(WriteMetricsJson, GivenDefaultMetricsWhenWrittenThenFalseGroundedAndEmptyCoverage) {
  const std::string path = scratchDir() + "/metrics.json";
  std::string error;
  ASSERT_TRUE(writeMetricsJson(path, Metrics{}, {}, &error)) << error;
  const std::string text = readFile(path);
  EXPECT_TRUE(validJson(text)) << text;
  EXPECT_NE(text.find("\"grounded\": false,"), std::string::npos);
  EXPECT_NE(text.find("\"coverage_over_time\": []\n}"), std::string::npos) << text;
}

TEST(WriteMetricsJson, GivenExtraKeyEqualToMetricKeyWhenWrittenThenErrorAndNoFile) {
  const std::string path = scratchDir() + "/metrics.json";
  std::string error;
  EXPECT_FALSE(writeMetricsJson(path, Metrics{}, Json{{"path_length_m", 1.0}}, &error));
  EXPECT_NE(error.find("path_length_m"), std::string::npos) << error;
  EXPECT_TRUE(readFile(path).empty());
}

TEST(WriteMetricsJson, GivenStringExtraWithQuotesWhenWrittenThenEscaped) {
  const std::string path = scratchDir() + "/metrics.json";
  std::string error;
  ASSERT_TRUE(
      writeMetricsJson(path, Metrics{}, Json{{"description", "a \"quoted\"\nline\\"}}, &error));
  const std::string text = readFile(path);
  EXPECT_TRUE(validJson(text)) << text;
  EXPECT_NE(text.find("\"description\": \"a \\\"quoted\\\"\\nline\\\\\""), std::string::npos)
      << text;
}

TEST(WriteMetricsJson, GivenMissingFolderWhenWrittenThenErrorNamesPath) {
  const std::string path = scratchDir() + "/missing/metrics.json";
  std::string error;
  EXPECT_FALSE(writeMetricsJson(path, Metrics{}, {}, &error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
}

TEST(MetricsJson, GivenMetricsWhenConvertedAndReadBackThenTheSameValues) {
  Metrics m = sampleMetrics();
  m.contour_cells_crossed = 150;
  m.contour_crossed = 0.9375;
  m.time_to_90pct_s = 7200.0;
  m.coverage_over_time.push_back({2.0, kNaN});
  const Json j = m;
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j.begin().key(), "contour_coverage");
  EXPECT_EQ((--j.end()).key(), "coverage_over_time");
  const Metrics back = j.get<Metrics>();
  EXPECT_EQ(back.contour_coverage, m.contour_coverage);
  EXPECT_EQ(back.path_length_m, m.path_length_m);
  EXPECT_TRUE(back.grounded);
  EXPECT_TRUE(std::isnan(back.wall_time_s));
  EXPECT_EQ(back.contour_cells, 160);
  EXPECT_EQ(back.contour_cells_crossed, 150);
  EXPECT_EQ(back.contour_crossed, 0.9375);
  EXPECT_EQ(back.time_to_90pct_s, 7200.0);
  ASSERT_EQ(back.coverage_over_time.size(), 3u);
  EXPECT_EQ(back.coverage_over_time[1].t_h, 1.0);
  EXPECT_TRUE(std::isnan(back.coverage_over_time[2].contour_coverage));
  EXPECT_EQ(Json(back).dump(), j.dump()) << "to_json(from_json(j)) == j (NaN as null)";

  // What metrics.json holds reads back too ("%.6g" numbers, NaN written as null).
  const std::string path = scratchDir() + "/metrics.json";
  std::string error;
  ASSERT_TRUE(writeMetricsJson(path, m, Json{{"mission", "m"}}, &error)) << error;
  const Metrics from_file = Json::parse(readFile(path)).get<Metrics>();
  EXPECT_DOUBLE_EQ(from_file.path_length_m, 24512.3);
  EXPECT_EQ(from_file.coverage_over_time.size(), 3u);
}

TEST(MetricsJson, GivenAWrongTypeOrAMissingKeyWhenReadThenTheErrorNamesTheKey) {
  Json j = Metrics{};
  j["grounded"] = "yes";
  EXPECT_THROW((void)j.get<Metrics>(), JsonRecordError);
  try {
    (void)j.get<Metrics>();
  } catch (const JsonRecordError& e) {
    EXPECT_STREQ(e.what(), "key 'grounded': expected true or false");
  }
  Json k = Metrics{};
  k.erase("contour_coverage");
  try {
    (void)k.get<Metrics>();
    ADD_FAILURE() << "no exception";
  } catch (const JsonRecordError& e) {
    EXPECT_STREQ(e.what(), "key 'contour_coverage': missing");
  }
}

TEST(DumpJson, GivenLayoutsWhenDumpedThenSeparatorsDepthAndNumberStyles) {
  const Json j = Json::parse(
      R"({"a": 1, "b": [0.1234567, -0.0, 1e-07, 3600.0], "c": {"x": [1.5, 2.25]}, "d": {},)"
      R"( "e": [], "s": "q\"", "t": true, "n": null, "u": 18446744073709551615})");
  EXPECT_EQ(dumpJson(j, JsonLayout{}),
            R"({"a": 1, "b": [0.123457, 0, 1e-07, 3600], "c": {"x": [1.5, 2.25]}, "d": {}, )"
            R"("e": [], "s": "q\"", "t": true, "n": null, "u": 18446744073709551615})");
  EXPECT_EQ(dumpJson(j["c"], JsonLayout{2, JsonNumbers::kMillimetres, {}}),
            "{\n  \"x\": [\n    1.500,\n    2.250\n  ]\n}");
  const JsonLayout by_key{1, JsonNumbers::kSignificant6, {{"x", JsonNumbers::kExact}}};
  Json k = Json::object();
  k["x"] = Json::array({0.1234567, std::nan("")});
  k["y"] = 0.1234567;
  EXPECT_EQ(dumpJson(k, by_key), "{\n  \"x\": [0.1234567, null],\n  \"y\": 0.123457\n}");
}

TEST(MetricEntries, GivenMetricsWhenListedThenThirtyOneKeysWithMeanings) {
  const auto entries = metricEntries(sampleMetrics());
  ASSERT_EQ(entries.size(), 31u);
  for (const auto& e : entries) {
    EXPECT_FALSE(e.meaning.empty()) << e.key;
  }
  EXPECT_EQ(entries[8].key, "grounded");
  EXPECT_TRUE(entries[8].value.is_boolean());
  EXPECT_TRUE(entries[12].value.is_number_integer());
  EXPECT_EQ(entries[3].unit, "m");
  EXPECT_EQ(entries[14].key, "contour_cells_crossed");
  EXPECT_EQ(entries[15].key, "contour_crossed");
  EXPECT_EQ(entries[19].key, "time_to_90pct_s");
  EXPECT_EQ(entries[19].unit, "s");
  EXPECT_EQ(entries[20].key, "tracking_rate_cells_per_h");
  EXPECT_EQ(entries[20].unit, "cells/h");
  EXPECT_EQ(entries[21].key, "corrected_nav_error_final_m");
  EXPECT_EQ(entries[23].key, "drift_enabled");
  EXPECT_TRUE(entries[23].value.is_boolean());
  EXPECT_EQ(entries[24].unit, "m/s");
  EXPECT_EQ(entries[27].key, "drift_observable_directions");
  EXPECT_TRUE(entries[27].value.is_number_integer());
  EXPECT_EQ(entries[28].key, "map_precision");
  EXPECT_EQ(entries[29].key, "map_contour_coverage");
  EXPECT_EQ(entries[30].key, "drift_map_rebuilds");
  EXPECT_TRUE(entries[30].value.is_number_integer());
}

// ---------------------------------------------------------------------------
// Estimated contour.
// ---------------------------------------------------------------------------

// 10 x 10 cells of 10 m over [0, 100]^2.
core::GridGeometry contourGrid() {
  return core::GridGeometry(core::Box2{0.0, 0.0, 100.0, 100.0}, 10.0);
}

TEST(GridDepthSamples, GivenSamplesWhenGriddedThenMeanPerCellNaNElsewhere) {
  const core::GridGeometry g = contourGrid();
  std::vector<DepthSample> samples = {
      {{5.0, 5.0}, 2.0},    {{6.0, 4.0}, 4.0},  // cell (0, 0): mean 3
      {{95.0, 95.0}, 9.0},                      // cell (9, 9)
      {{-5.0, 5.0}, 100.0},                     // off grid: ignored
      {{15.0, 5.0}, kNaN},                      // NaN depth: ignored
      {{kNaN, 5.0}, 100.0},                     // NaN position: ignored
  };
  const auto grid = gridDepthSamples(samples, g);
  ASSERT_EQ(grid.size(), 100u);
  EXPECT_FLOAT_EQ(grid[static_cast<std::size_t>(g.index({0, 0}))], 3.0f);
  EXPECT_FLOAT_EQ(grid[static_cast<std::size_t>(g.index({9, 9}))], 9.0f);
  EXPECT_TRUE(std::isnan(grid[static_cast<std::size_t>(g.index({1, 0}))]));
  int finite = 0;
  for (const float v : grid) finite += std::isfinite(v) ? 1 : 0;
  EXPECT_EQ(finite, 2);
}

// Samples of depth = x / 10 (east is deeper) at every cell centre whose column passes `keep`.
template <typename Keep>
MissionRecord slopeRecord(const core::Point2& drift_m, Keep keep) {
  MissionRecord r;
  const core::GridGeometry g = contourGrid();
  r.depths = DepthGrid(g);
  for (int row = 0; row < g.rows(); ++row) {
    for (int col = 0; col < g.cols(); ++col) {
      if (!keep(col)) continue;
      const core::Point2 p = g.cellCentre({col, row});
      r.depths.add(p + drift_m, p.x() / 10.0);
    }
  }
  return r;
}

TEST(EstimatedContour, GivenSlopeSampledEverywhereWhenContouredThenLineAtLevel) {
  const MissionRecord r = slopeRecord({0.0, 0.0}, [](int) { return true; });
  const auto lines_m = estimatedContour(r, contourGrid(), 5.0);
  ASSERT_FALSE(lines_m.empty());
  double y_min = 1e9;
  double y_max = -1e9;
  for (const auto& line : lines_m) {
    for (const auto& p : line) {
      EXPECT_NEAR(p.x(), 50.0, 1e-6) << "depth 5 m is at x = 50 m";
      y_min = std::min(y_min, p.y());
      y_max = std::max(y_max, p.y());
    }
  }
  // Cell centres run from y = 5 to 95: the contour spans them.
  EXPECT_NEAR(y_min, 5.0, 1e-6);
  EXPECT_NEAR(y_max, 95.0, 1e-6);
  EXPECT_NEAR(sim::totalLength_m(lines_m), 90.0, 1e-6);
}

TEST(EstimatedContour, GivenSamplesWithNorthwardDriftWhenContouredThenDrawnInEstimatedFrame) {
  // The vehicle believed it was 20 m north of the truth: the contour moves with the belief.
  const MissionRecord r = slopeRecord({0.0, 20.0}, [](int) { return true; });
  const auto lines_m = estimatedContour(r, contourGrid(), 5.0);
  ASSERT_FALSE(lines_m.empty());
  double y_min = 1e9;
  for (const auto& line : lines_m) {
    for (const auto& p : line) y_min = std::min(y_min, p.y());
  }
  EXPECT_NEAR(y_min, 25.0, 1e-6) << "rows below the believed track are unsampled";
}

TEST(EstimatedContour, GivenSamplesOnOneSideOnlyWhenContouredThenEmpty) {
  // Only the shallow side (x < 50, depth < 5) was sampled: no crossing of the 5 m level.
  const MissionRecord r = slopeRecord({0.0, 0.0}, [](int col) { return col < 5; });
  EXPECT_TRUE(estimatedContour(r, contourGrid(), 5.0).empty());
  // Both sides sampled but with an unsampled gap column between: no square has four values.
  const MissionRecord gap = slopeRecord({0.0, 0.0}, [](int col) { return col != 4 && col != 5; });
  EXPECT_TRUE(estimatedContour(gap, contourGrid(), 5.0).empty());
}

TEST(EstimatedContour, GivenNoSamplesOrEmptyGridWhenContouredThenEmpty) {
  EXPECT_TRUE(estimatedContour(MissionRecord{}, contourGrid(), 5.0).empty());
  const MissionRecord r = slopeRecord({0.0, 0.0}, [](int) { return true; });
  EXPECT_TRUE(estimatedContour(r, core::GridGeometry{}, 5.0).empty());
  EXPECT_TRUE(estimatedContour(r, contourGrid(), kNaN).empty());
}

}  // namespace
}  // namespace trench_finder::mission
