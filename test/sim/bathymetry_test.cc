// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/sim/bathymetry.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace trench_finder::sim {
namespace {

#ifndef TRENCH_FINDER_SOURCE_DIR
#define TRENCH_FINDER_SOURCE_DIR "."
#endif

constexpr const char* kMerimbula = "merimbula_anuga_10m_crop2000x1600";
constexpr const char* kMunkholmen = "munkholmen_uuvsim_10m";
constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();

std::string dataDir() { return std::string(TRENCH_FINDER_SOURCE_DIR) + "/data/bathymetry/"; }

// The shipped file NAME/NAME<suffix>.
std::string shipped(const std::string& name, const std::string& suffix) {
  return dataDir() + name + "/" + name + suffix;
}

std::string sidecarPath(const std::string& name) { return shipped(name, ".yaml"); }

// A fresh scratch folder per test (under gtest's temp dir).
std::string scratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string dir =
      ::testing::TempDir() + "tf_bathy_" + info->test_suite_name() + "_" + info->name() + "/";
  const std::string cmd = "mkdir -p '" + dir + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  return dir;
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

void copyFile(const std::string& from, const std::string& to) {
  std::ifstream in(from, std::ios::binary);
  ASSERT_TRUE(in.good()) << from;
  std::ofstream out(to, std::ios::binary);
  out << in.rdbuf();
  ASSERT_TRUE(out.good()) << to;
}

// A minimal valid sidecar body naming `tiff` / `png` (either may be empty = key absent).
std::string sidecarText(int rows, int cols, const std::string& tiff, const std::string& png) {
  std::string text = "name: test_grid\nfiles:\n";
  if (!tiff.empty()) text += "  float32_tiff: " + tiff + "\n";
  if (!png.empty()) text += "  uint16_png: " + png + "\n";
  text += "rows: " + std::to_string(rows) + "\ncols: " + std::to_string(cols) +
          "\ncell_size_m: 10.0\norigin_lower_left:\n  x: 1000.0\n  y: 2000.0\n"
          "nodata:\n  float32_tiff: NaN\n  uint16_png: 65535\n"
          "png_encoding:\n  scale: 0.01\n  offset: -10.0\n";
  return text;
}

Bathymetry loadOrFail(const std::string& yaml, BathymetryLoadOptions options = {}) {
  Bathymetry grid;
  std::string error;
  EXPECT_TRUE(Bathymetry::loadSidecar(yaml, options, &grid, &error)) << error;
  return grid;
}

// ---------------------------------------------------------------------------
// Shipped grids
// ---------------------------------------------------------------------------

TEST(Bathymetry, GivenMerimbulaSidecarWhenLoadedThenSizeRangeAndLowerLeftOrigin) {
  const Bathymetry grid = loadOrFail(sidecarPath(kMerimbula));
  EXPECT_EQ(grid.rows(), 160);
  EXPECT_EQ(grid.cols(), 200);
  EXPECT_DOUBLE_EQ(grid.cellSize_m(), 10.0);
  EXPECT_EQ(grid.name(), kMerimbula);
  EXPECT_NEAR(grid.minDepth_m(), -0.26, 0.01);
  EXPECT_NEAR(grid.maxDepth_m(), 8.41, 0.01);
  const core::Box2 e = grid.extent();
  EXPECT_DOUBLE_EQ(e.west_m, 0.0);
  EXPECT_DOUBLE_EQ(e.south_m, 0.0);
  EXPECT_DOUBLE_EQ(e.east_m, 2000.0);
  EXPECT_DOUBLE_EQ(e.north_m, 1600.0);
  EXPECT_DOUBLE_EQ(grid.nativeOffset_m().x(), -756200.0);
  EXPECT_DOUBLE_EQ(grid.nativeOffset_m().y(), -5911800.0);
  // The sidecar's valid fraction: 0.7849375 of 32000 cells = 25118 valid cells.
  int valid = 0;
  for (float v : grid.data()) valid += std::isnan(v) ? 0 : 1;
  EXPECT_EQ(valid, 25118);
}

TEST(Bathymetry, GivenNativeOriginWhenLoadedThenUtmCoordinatesMatchShiftedGrid) {
  BathymetryLoadOptions native;
  native.origin = BathymetryLoadOptions::Origin::kNative;
  const Bathymetry utm = loadOrFail(sidecarPath(kMerimbula), native);
  const Bathymetry local = loadOrFail(sidecarPath(kMerimbula));
  EXPECT_DOUBLE_EQ(utm.extent().west_m, 756200.0);
  EXPECT_DOUBLE_EQ(utm.extent().north_m, 5913400.0);
  EXPECT_DOUBLE_EQ(utm.nativeOffset_m().norm(), 0.0);
  // native + offset = local, for a point in the middle of the basin.
  const core::Point2 p_native(756200.0 + 1000.0, 5911800.0 + 800.0);
  const core::Point2 p_local = p_native + local.nativeOffset_m();
  const double d = utm.depth(p_native);
  ASSERT_FALSE(std::isnan(d));
  EXPECT_NEAR(local.depth(p_local), d, 1e-9);
  EXPECT_EQ(utm.cellCentre(0, 0).x(), 756205.0);
  EXPECT_EQ(utm.cellCentre(0, 0).y(), 5913395.0);
}

class ShippedGrid : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedGrid, GivenTiffAndPngWhenBothLoadedThenAgreeWithin5mmAndShareNoData) {
  const std::string name = GetParam();
  const Bathymetry from_tiff = loadOrFail(sidecarPath(name));
  // A PNG-only copy: a sidecar that names only the PNG (copied next to it).
  const std::string dir = scratchDir();
  copyFile(shipped(name, "_depth_u16.png"), dir + "grid_u16.png");
  writeFile(dir + "grid.yaml", sidecarText(from_tiff.rows(), from_tiff.cols(), "", "grid_u16.png"));
  const Bathymetry from_png = loadOrFail(dir + "grid.yaml");
  ASSERT_EQ(from_png.rows(), from_tiff.rows());
  ASSERT_EQ(from_png.cols(), from_tiff.cols());
  int valid = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < from_tiff.data().size(); ++i) {
    const float a = from_tiff.data()[i];
    const float b = from_png.data()[i];
    ASSERT_EQ(std::isnan(a), std::isnan(b)) << "cell " << i;
    if (std::isnan(a)) continue;
    ++valid;
    worst = std::max(worst, std::fabs(static_cast<double>(a) - static_cast<double>(b)));
  }
  EXPECT_GT(valid, 1000);
  // Half the 0.01 m quantisation step, plus float rounding at up to 64 m depth (ulp 7.6e-6).
  EXPECT_LE(worst, 0.005 + 2e-5);
}

TEST_P(ShippedGrid, GivenTiffMissingWhenLoadedThenFallsBackToPng) {
  const std::string name = GetParam();
  const Bathymetry from_tiff = loadOrFail(sidecarPath(name));
  const std::string dir = scratchDir();
  copyFile(shipped(name, "_depth_u16.png"), dir + "grid_u16.png");
  // The sidecar names a TIFF that is not there: the PNG is used.
  writeFile(dir + "grid.yaml",
            sidecarText(from_tiff.rows(), from_tiff.cols(), "absent_f32.tif", "grid_u16.png"));
  const Bathymetry from_png = loadOrFail(dir + "grid.yaml");
  ASSERT_EQ(from_png.data().size(), from_tiff.data().size());
  EXPECT_NEAR(from_png.maxDepth_m(), from_tiff.maxDepth_m(), 0.005 + 2e-5);
}

INSTANTIATE_TEST_SUITE_P(Bathymetry, ShippedGrid, ::testing::Values(kMerimbula, kMunkholmen));

TEST(Bathymetry, GivenMunkholmenSidecarWhenLoadedThenSizeAndRange) {
  const Bathymetry grid = loadOrFail(sidecarPath(kMunkholmen));
  EXPECT_EQ(grid.rows(), 147);
  EXPECT_EQ(grid.cols(), 238);
  EXPECT_NEAR(grid.minDepth_m(), -1.0, 0.01);
  EXPECT_NEAR(grid.maxDepth_m(), 64.2, 0.01);
  for (float v : grid.data()) ASSERT_FALSE(std::isnan(v));  // valid_fraction 1.0
  EXPECT_NEAR(grid.nativeOffset_m().x(), 983.1325227960001, 1e-9);
  EXPECT_NEAR(grid.nativeOffset_m().y(), 743.5804785529999, 1e-9);
}

// ---------------------------------------------------------------------------
// Sidecar errors
// ---------------------------------------------------------------------------

TEST(Bathymetry, GivenMissingSidecarWhenLoadedThenErrorNamesFileAndOutputUntouched) {
  Bathymetry grid(1, 1, 1.0, 0.0, 0.0, {3.0F});
  std::string error;
  const std::string path = scratchDir() + "nope.yaml";
  EXPECT_FALSE(Bathymetry::loadSidecar(path, {}, &grid, &error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("missing"), std::string::npos) << error;
  EXPECT_EQ(grid.rows(), 1);
  EXPECT_EQ(grid.at(0, 0), 3.0F);
}

TEST(Bathymetry, GivenSidecarNamingAbsentImagesWhenLoadedThenErrorNamesBothFiles) {
  const std::string dir = scratchDir();
  writeFile(dir + "grid.yaml", sidecarText(4, 5, "a_f32.tif", "a_u16.png"));
  Bathymetry grid;
  std::string error;
  EXPECT_FALSE(Bathymetry::loadSidecar(dir + "grid.yaml", {}, &grid, &error));
  EXPECT_NE(error.find(dir + "a_f32.tif"), std::string::npos) << error;
  EXPECT_NE(error.find(dir + "a_u16.png"), std::string::npos) << error;
  EXPECT_NE(error.find("missing"), std::string::npos) << error;
  EXPECT_EQ(grid.rows(), 0);
}

TEST(Bathymetry, GivenImageOfWrongSizeWhenLoadedThenErrorNamesImageAndSizes) {
  const std::string dir = scratchDir();
  copyFile(shipped(kMerimbula, "_depth_f32.tif"), dir + "g_f32.tif");
  copyFile(shipped(kMerimbula, "_depth_u16.png"), dir + "g_u16.png");
  writeFile(dir + "tiff.yaml", sidecarText(161, 200, "g_f32.tif", ""));
  writeFile(dir + "png.yaml", sidecarText(160, 199, "", "g_u16.png"));
  Bathymetry grid;
  std::string error;
  EXPECT_FALSE(Bathymetry::loadSidecar(dir + "tiff.yaml", {}, &grid, &error));
  EXPECT_NE(error.find(dir + "g_f32.tif"), std::string::npos) << error;
  EXPECT_NE(error.find("wrong size 160 x 200"), std::string::npos) << error;
  EXPECT_NE(error.find("161 x 200"), std::string::npos) << error;
  EXPECT_FALSE(Bathymetry::loadSidecar(dir + "png.yaml", {}, &grid, &error));
  EXPECT_NE(error.find(dir + "g_u16.png"), std::string::npos) << error;
  EXPECT_NE(error.find("wrong size"), std::string::npos) << error;
}

TEST(Bathymetry, GivenImageOfWrongTypeOrGarbageWhenLoadedThenErrorNamesImage) {
  const std::string dir = scratchDir();
  // The 16-bit PNG named as the float32 TIFF: wrong type.
  copyFile(shipped(kMerimbula, "_depth_u16.png"), dir + "g_u16.png");
  writeFile(dir + "type.yaml", sidecarText(160, 200, "g_u16.png", ""));
  writeFile(dir + "garbage.tif", "this is not a TIFF");
  writeFile(dir + "garbage.yaml", sidecarText(160, 200, "garbage.tif", ""));
  Bathymetry grid;
  std::string error;
  EXPECT_FALSE(Bathymetry::loadSidecar(dir + "type.yaml", {}, &grid, &error));
  EXPECT_NE(error.find(dir + "g_u16.png"), std::string::npos) << error;
  EXPECT_NE(error.find("float32"), std::string::npos) << error;
  EXPECT_FALSE(Bathymetry::loadSidecar(dir + "garbage.yaml", {}, &grid, &error));
  EXPECT_NE(error.find(dir + "garbage.tif"), std::string::npos) << error;
  EXPECT_NE(error.find("unreadable"), std::string::npos) << error;
}

TEST(Bathymetry, GivenBadYamlKeysWhenLoadedThenErrorNamesFileAndKey) {
  const std::string dir = scratchDir();
  struct Case {
    std::string body;
    std::string key;
  };
  std::string no_cell = sidecarText(4, 5, "x.tif", "");
  no_cell.replace(no_cell.find("cell_size_m: 10.0\n"), 18, "");
  std::string text_rows = sidecarText(4, 5, "x.tif", "");
  text_rows.replace(text_rows.find("rows: 4"), 7, "rows: four");
  std::string frac_cols = sidecarText(4, 5, "x.tif", "");
  frac_cols.replace(frac_cols.find("cols: 5"), 7, "cols: 5.5");
  std::string neg_cell = sidecarText(4, 5, "x.tif", "");
  neg_cell.replace(neg_cell.find("cell_size_m: 10.0"), 17, "cell_size_m: -1");
  std::string no_origin_y = sidecarText(4, 5, "x.tif", "");
  no_origin_y.replace(no_origin_y.find("  y: 2000.0\n"), 12, "");
  const std::vector<Case> cases = {
      {no_cell, "cell_size_m"},
      {text_rows, "rows"},
      {frac_cols, "cols"},
      {neg_cell, "cell_size_m"},
      {no_origin_y, "origin_lower_left"},
      {"rows: 4\ncols: 5\ncell_size_m: 10\norigin_lower_left: {x: 0, y: 0}\n", "files"},
      {sidecarText(4, 5, "x.tif", "") + "origin_upper_left: {x: 1000.0, y: 2000.0}\n",
       "origin_upper_left"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string path = dir + "case" + std::to_string(i) + ".yaml";
    writeFile(path, cases[i].body);
    Bathymetry grid;
    std::string error;
    EXPECT_FALSE(Bathymetry::loadSidecar(path, {}, &grid, &error)) << cases[i].body;
    EXPECT_NE(error.find(path), std::string::npos) << error;
    EXPECT_NE(error.find(": " + cases[i].key + ": "), std::string::npos) << error;
  }
}

// The sidecar's keys go through the schema layer: a duplicate or unknown key is an error at
// its line and column (yaml-cpp alone keeps one of two duplicates silently).
TEST(Bathymetry, GivenADuplicateOrUnknownSidecarKeyWhenLoadedThenErrorAtItsLine) {
  const std::string dir = scratchDir();
  const std::string path = dir + "dup.yaml";
  writeFile(path, "rows: 4\nrows: 5\n" + sidecarText(4, 5, "x.tif", "").substr(0) + "colz: 3\n");
  Bathymetry grid;
  std::string error;
  EXPECT_FALSE(Bathymetry::loadSidecar(path, {}, &grid, &error));
  EXPECT_NE(error.find(path + ":2:1: rows: duplicate key (first at line 1)"), std::string::npos)
      << error;
  EXPECT_NE(error.find(": colz: unknown key 'colz'; did you mean 'cols'?"), std::string::npos)
      << error;
}

TEST(Bathymetry, GivenMalformedYamlWhenLoadedThenErrorNamesFile) {
  const std::string dir = scratchDir();
  writeFile(dir + "bad.yaml", "rows: [4\ncols: 5\n");
  writeFile(dir + "list.yaml", "- 1\n- 2\n");
  for (const std::string& path : {dir + "bad.yaml", dir + "list.yaml"}) {
    Bathymetry grid;
    std::string error;
    EXPECT_FALSE(Bathymetry::loadSidecar(path, {}, &grid, &error));
    EXPECT_NE(error.find(path), std::string::npos) << error;
  }
  Bathymetry grid;
  EXPECT_FALSE(Bathymetry::loadSidecar(dir + "bad.yaml", {}, nullptr, nullptr));
  EXPECT_FALSE(Bathymetry::loadSidecar(dir + "bad.yaml", {}, &grid, nullptr));
}

// ---------------------------------------------------------------------------
// ESRI ASCII grids
// ---------------------------------------------------------------------------

// 3 rows x 4 cols, north row first; one no-data cell at (1, 2).
const char* const kAscData =
    "1 2 3 4\n"
    "5 6 -9999 8\n"
    "9 10 11 12\n";

TEST(Bathymetry, GivenAscWithCornerHeaderWhenLoadedThenRowsNorthFirstAndNoDataIsNaN) {
  const std::string path = scratchDir() + "corner.asc";
  writeFile(path, std::string("ncols 4\nNROWS 3\nXllCorner 100\nyllcorner 200\ncellsize 10\n"
                              "NODATA_value -9999\n") +
                      kAscData);
  BathymetryLoadOptions native;
  native.origin = BathymetryLoadOptions::Origin::kNative;
  Bathymetry grid;
  std::string error;
  ASSERT_TRUE(Bathymetry::loadAsc(path, native, false, &grid, &error)) << error;
  EXPECT_EQ(grid.rows(), 3);
  EXPECT_EQ(grid.cols(), 4);
  EXPECT_EQ(grid.name(), "corner");
  EXPECT_DOUBLE_EQ(grid.extent().west_m, 100.0);
  EXPECT_DOUBLE_EQ(grid.extent().south_m, 200.0);
  EXPECT_DOUBLE_EQ(grid.extent().east_m, 140.0);
  EXPECT_DOUBLE_EQ(grid.extent().north_m, 230.0);
  EXPECT_EQ(grid.at(0, 0), 1.0F);   // north-west
  EXPECT_EQ(grid.at(2, 3), 12.0F);  // south-east
  EXPECT_TRUE(std::isnan(grid.at(1, 2)));
  // The north-west cell's centre is at (105, 225) and holds 1.
  EXPECT_DOUBLE_EQ(grid.depth({105.0, 225.0}), 1.0);
  EXPECT_DOUBLE_EQ(grid.depth({135.0, 205.0}), 12.0);
  EXPECT_TRUE(grid.isLand({125.0, 215.0}));
  EXPECT_DOUBLE_EQ(grid.minDepth_m(), 1.0);
  EXPECT_DOUBLE_EQ(grid.maxDepth_m(), 12.0);
}

TEST(Bathymetry, GivenAscWithCentreHeaderWhenLoadedThenCornerIsHalfACellSouthWest) {
  const std::string path = scratchDir() + "centre.asc";
  // The same grid as the corner test: the south-west cell centre is (105, 205).
  writeFile(path, std::string("NCOLS 4\nNROWS 3\nXLLCENTER 105\nYLLCENTER 205\nCELLSIZE 10\n"
                              "NODATA_VALUE -9999\n") +
                      kAscData);
  Bathymetry grid;
  std::string error;
  ASSERT_TRUE(Bathymetry::loadAsc(path, {}, false, &grid, &error)) << error;
  // Lower-left origin: shifted by the corner (100, 200).
  EXPECT_DOUBLE_EQ(grid.extent().west_m, 0.0);
  EXPECT_DOUBLE_EQ(grid.extent().east_m, 40.0);
  EXPECT_DOUBLE_EQ(grid.nativeOffset_m().x(), -100.0);
  EXPECT_DOUBLE_EQ(grid.nativeOffset_m().y(), -200.0);
  EXPECT_DOUBLE_EQ(grid.depth({5.0, 25.0}), 1.0);
  EXPECT_DOUBLE_EQ(grid.depth(core::Point2(135.0, 205.0) + grid.nativeOffset_m()), 12.0);
}

TEST(Bathymetry, GivenAscElevationWhenLoadedThenDepthIsNegatedAndDefaultNoDataApplies) {
  const std::string path = scratchDir() + "elev.asc";
  // No NODATA_value line: the ESRI default -9999 applies. CRLF line ends, values across lines.
  writeFile(path,
            "ncols 2\r\nnrows 2\r\nxllcorner 0\r\nyllcorner 0\r\ncellsize 5\r\n-3 -9999\r\n"
            "-4\r\n2.5\r\n");
  Bathymetry grid;
  std::string error;
  ASSERT_TRUE(Bathymetry::loadAsc(path, {}, true, &grid, &error)) << error;
  EXPECT_EQ(grid.at(0, 0), 3.0F);
  EXPECT_TRUE(std::isnan(grid.at(0, 1)));
  EXPECT_EQ(grid.at(1, 0), 4.0F);
  EXPECT_EQ(grid.at(1, 1), -2.5F);
}

TEST(Bathymetry, GivenBadAscWhenLoadedThenErrorNamesFileAndLine) {
  const std::string dir = scratchDir();
  const std::string header = "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 5\n";
  struct Case {
    std::string body;
    std::string where;  // "FILE:LINE:"
    std::string what;
  };
  const std::vector<Case> cases = {
      {header + "1 2\n3 x\n", ":7:", "not a number"},
      {header + "1 2\n3\n", ":7:", "only 3 values"},
      {header + "1 2\n3 4 5\n", ":7:", "more values"},
      {"ncols 2\nnrows 2\nxllcorner 0\ncellsize 5\n1 2\n3 4\n", ":5:", "yllcorner"},
      {"ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 5\nfoo 3\n1 2\n3 4\n",
       ":6:", "unknown header key"},
      {"ncols 2.5\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 5\n1 2\n3 4\n", ":6:", "integers"},
      {"ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize -5\n1 2\n3 4\n", ":6:", "cellsize"},
      {"ncols 2\nnrows abc\n", ":2:", "nrows"},
      {header, ":5:", "no data values"},
      // Found by the bathymetry fuzzer: an origin so far out that the cell size is lost to
      // rounding (the grid had no extent); the corner of the data's first line is named.
      {"ncols 3\nnrows 2\nxllcenter 5e152\nyllcenter 5\ncellsize 10\n-1 -2 -3\n-4 -5 6\n",
       ":6:", "lie beyond"},
      {"ncols 3\nnrows 2\nxllcorner 2e9\nyllcorner 5\ncellsize 10\n-1 -2 -3\n-4 -5 6\n",
       ":6:", "lie beyond"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string path = dir + "case" + std::to_string(i) + ".asc";
    writeFile(path, cases[i].body);
    Bathymetry grid;
    std::string error;
    EXPECT_FALSE(Bathymetry::loadAsc(path, {}, false, &grid, &error)) << cases[i].body;
    EXPECT_NE(error.find(path + cases[i].where), std::string::npos) << error;
    EXPECT_NE(error.find(cases[i].what), std::string::npos) << error;
    EXPECT_EQ(grid.rows(), 0);
  }
  Bathymetry grid;
  std::string error;
  EXPECT_FALSE(Bathymetry::loadAsc(dir + "absent.asc", {}, false, &grid, &error));
  EXPECT_NE(error.find(dir + "absent.asc"), std::string::npos) << error;
}

// ---------------------------------------------------------------------------
// Interpolation
// ---------------------------------------------------------------------------

// depth = a x + b y + c sampled at the cell centres (exactly representable values).
Bathymetry planeGrid(int rows, int cols, double cell, double x0, double y0, double a, double b,
                     double c) {
  std::vector<float> v(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
  for (int r = 0; r < rows; ++r) {
    for (int col = 0; col < cols; ++col) {
      const double x = x0 + (col + 0.5) * cell;
      const double y = y0 + (rows - r - 0.5) * cell;
      v[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
        static_cast<std::size_t>(col)] = static_cast<float>(a * x + b * y + c);
    }
  }
  return Bathymetry(rows, cols, cell, x0, y0, std::move(v), "plane");
}

TEST(Bathymetry, GivenPlaneWhenSampledBetweenCentresThenReproducedExactly) {
  const double a = 0.125;
  const double b = -0.0625;
  const double c = 20.0;
  const Bathymetry grid = planeGrid(20, 30, 10.0, -100.0, 50.0, a, b, c);
  std::mt19937 rng(12345);
  // Interior: between the first and the last cell centres.
  std::uniform_real_distribution<double> ux(-95.0, 195.0);
  std::uniform_real_distribution<double> uy(55.0, 245.0);
  double worst = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const core::Point2 p(ux(rng), uy(rng));
    worst = std::max(worst, std::fabs(grid.depth(p) - (a * p.x() + b * p.y() + c)));
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(Bathymetry, GivenPointNearOuterEdgeWhenSampledThenHeldAtEdgeCellsAndNaNOutside) {
  const Bathymetry grid = planeGrid(4, 5, 10.0, 0.0, 0.0, 1.0, 0.0, 0.0);  // depth = x
  // Within half a cell of the west edge: the west column's value (x = 5).
  EXPECT_DOUBLE_EQ(grid.depth({0.0, 20.0}), 5.0);
  EXPECT_DOUBLE_EQ(grid.depth({2.5, 0.0}), 5.0);
  EXPECT_DOUBLE_EQ(grid.depth({50.0, 40.0}), 45.0);  // north-east outer corner is on the grid
  EXPECT_DOUBLE_EQ(grid.depth({47.0, 1.0}), 45.0);
  EXPECT_DOUBLE_EQ(grid.depth({12.5, 20.0}), 12.5);
  EXPECT_TRUE(std::isnan(grid.depth({-0.001, 20.0})));
  EXPECT_TRUE(std::isnan(grid.depth({50.001, 20.0})));
  EXPECT_TRUE(std::isnan(grid.depth({25.0, 40.001})));
  EXPECT_TRUE(std::isnan(grid.depth({25.0, -1.0})));
  EXPECT_TRUE(grid.isLand({-1.0, 20.0}));
  EXPECT_FALSE(grid.isLand({25.0, 20.0}));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(grid.depth({nan, 20.0})));
  EXPECT_TRUE(std::isnan(grid.depth({25.0, std::numeric_limits<double>::infinity()})));
}

TEST(Bathymetry, GivenNoDataNeighbourWhenSampledThenContainingCellValueIsUsed) {
  // 3 x 3, row 0 north; the north-east cell is no data.
  const Bathymetry grid(3, 3, 10.0, 0.0, 0.0,
                        {1.0F, 2.0F, kNaNf, 4.0F, 5.0F, 6.0F, 7.0F, 8.0F, 9.0F});
  // Between centres of (0,1), (0,2), (1,1), (1,2): one is NaN -> containing cell.
  EXPECT_DOUBLE_EQ(grid.depth({18.0, 18.0}), 5.0);    // in cell (1, 1)
  EXPECT_DOUBLE_EQ(grid.depth({18.0, 22.0}), 2.0);    // in cell (0, 1)
  EXPECT_DOUBLE_EQ(grid.depth({22.0, 18.0}), 6.0);    // in cell (1, 2)
  EXPECT_TRUE(std::isnan(grid.depth({22.0, 22.0})));  // in the NaN cell
  EXPECT_TRUE(grid.isLand({25.0, 25.0}));
  // Away from the NaN: still bilinear (centre of the south-west square).
  EXPECT_DOUBLE_EQ(grid.depth({10.0, 10.0}), (4.0 + 5.0 + 7.0 + 8.0) / 4.0);
  EXPECT_DOUBLE_EQ(grid.minDepth_m(), 1.0);
  EXPECT_DOUBLE_EQ(grid.maxDepth_m(), 9.0);
}

TEST(Bathymetry, GivenInvalidConstructorArgumentsThenEmptyGridOffEverywhere) {
  const Bathymetry wrong_size(2, 2, 10.0, 0.0, 0.0, {1.0F, 2.0F, 3.0F});
  EXPECT_EQ(wrong_size.rows(), 0);
  EXPECT_TRUE(std::isnan(wrong_size.depth({5.0, 5.0})));
  EXPECT_TRUE(wrong_size.isLand({5.0, 5.0}));
  EXPECT_TRUE(std::isnan(wrong_size.minDepth_m()));
  const Bathymetry bad_cell(1, 1, 0.0, 0.0, 0.0, {1.0F});
  EXPECT_EQ(bad_cell.cols(), 0);
  const Bathymetry empty;
  EXPECT_TRUE(std::isnan(empty.depth({0.0, 0.0})));
  EXPECT_TRUE(std::isnan(empty.at(0, 0)));
  // Infinite values are no data.
  const Bathymetry inf(1, 2, 1.0, 0.0, 0.0, {std::numeric_limits<float>::infinity(), 2.0F});
  EXPECT_TRUE(std::isnan(inf.at(0, 0)));
  EXPECT_DOUBLE_EQ(inf.maxDepth_m(), 2.0);
  EXPECT_TRUE(std::isnan(inf.at(1, 0)));
  EXPECT_TRUE(std::isnan(inf.at(0, -1)));
  EXPECT_TRUE(std::isnan(inf.at(0, 2)));
}

// Issue 13, "Crashes": a folder given as the world grid aborted the mission runner
// (std::ios_failure out of YAML::LoadFile); a FIFO blocked the read forever.
TEST(Bathymetry, GivenAFolderOrAFifoAsTheSidecarOrTheAscWhenLoadedThenAnErrorNamingIt) {
  const std::string dir = scratchDir();
  const std::string fifo = dir + "grid.fifo";
  std::remove(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string long_path = dir + std::string(300, 'g') + "/grid.yaml";
  for (const std::string& path : {std::string("/tmp"), fifo, long_path}) {
    Bathymetry grid(1, 1, 1.0, 0.0, 0.0, {3.0F});
    std::string error;
    EXPECT_FALSE(Bathymetry::loadSidecar(path, {}, &grid, &error));
    EXPECT_EQ(error.rfind(path + ": cannot open file", 0), 0U) << error;
    EXPECT_FALSE(Bathymetry::loadAsc(path, {}, false, &grid, &error));
    EXPECT_EQ(error.rfind(path + ": cannot open file", 0), 0U) << error;
    EXPECT_FALSE(Bathymetry::loadRaster(path, {}, &grid, &error));
    EXPECT_EQ(error.rfind(path + ": cannot open file", 0), 0U) << error;
    EXPECT_EQ(grid.rows(), 1);
    EXPECT_EQ(grid.at(0, 0), 3.0F);
  }
  std::string error;
  Bathymetry grid;
  EXPECT_FALSE(Bathymetry::loadSidecar("/tmp", {}, &grid, &error));
  EXPECT_NE(error.find("a folder, not a regular file"), std::string::npos) << error;
  EXPECT_FALSE(Bathymetry::loadAsc(fifo, {}, false, &grid, &error));
  EXPECT_NE(error.find("a FIFO (named pipe), not a regular file"), std::string::npos) << error;
  std::remove(fifo.c_str());
}

TEST(Bathymetry, GivenASidecarNamingAFolderAsItsImageWhenLoadedThenAnErrorNamingTheImage) {
  const std::string dir = scratchDir();
  const std::string cmd = "mkdir -p '" + dir + "image.tif'";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  writeFile(dir + "grid.yaml", sidecarText(4, 5, "image.tif", ""));
  Bathymetry grid;
  std::string error;
  EXPECT_FALSE(Bathymetry::loadSidecar(dir + "grid.yaml", {}, &grid, &error));
  EXPECT_EQ(error.rfind(dir + "image.tif: cannot open file: a folder", 0), 0U) << error;
  EXPECT_NE(error.find(dir + "grid.yaml"), std::string::npos) << error;
}

// Found by fuzzing (test/fuzz/bathymetry_fuzz.cc): a header claiming 46340 x 46340 cells
// reserved 8.6 GB before reading a value.
TEST(Bathymetry, GivenAnAscHeaderClaimingTooManyCellsWhenLoadedThenAnErrorWithoutReserving) {
  const std::string dir = scratchDir();
  writeFile(dir + "huge.asc",
            "ncols 46340\nnrows 46340\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2 3\n");
  writeFile(dir + "big.asc",
            "ncols 10000\nnrows 10000\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2 3\n");
  Bathymetry grid;
  std::string error;
  EXPECT_FALSE(Bathymetry::loadAsc(dir + "huge.asc", {}, false, &grid, &error));
  EXPECT_NE(error.find(dir + "huge.asc:6: ncols x nrows = 2147395600 cells, at most 100000000"),
            std::string::npos)
      << error;
  EXPECT_FALSE(Bathymetry::loadAsc(dir + "big.asc", {}, false, &grid, &error));
  EXPECT_NE(error.find("only 3 values"), std::string::npos) << error;
}

}  // namespace
}  // namespace trench_finder::sim
