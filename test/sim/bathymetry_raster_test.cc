// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Bathymetry::loadRaster (GDAL): rasters written with GDAL by the tests themselves
// (GeoTIFF, ESRI ASCII, netCDF, BAG when the driver is there), and the bundled grid
// loaded through GDAL against its sidecar load.
#include <cpl_conv.h>
#include <cpl_string.h>
#include <gdal.h>
#include <gtest/gtest.h>
#include <ogr_srs_api.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "support/scratch_dir.h"
#include "trench_finder/sim/bathymetry.h"

namespace trench_finder::sim {
namespace {

#ifndef TRENCH_FINDER_SOURCE_DIR
#define TRENCH_FINDER_SOURCE_DIR "."
#endif

constexpr double kNoData = -9999.0;

const std::string kScratchRoot = test::scratchRoot("tf_raster_");
[[maybe_unused]] ::testing::Environment* const kScratchCleanup =
    ::testing::AddGlobalTestEnvironment(new test::ScratchCleanup(kScratchRoot));
std::string scratchDir() { return test::scratchDirIn(kScratchRoot) + "/"; }

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

// Spec{}'s values as heights (negated; no data kept).
std::vector<double> negated(std::vector<double> values, double nodata_out = kNoData) {
  for (double& v : values) v = v == kNoData ? nodata_out : -v;
  return values;
}

// A raster to write: rows x cols, row 0 north, `values` row-major.
struct Spec {
  int rows = 3;
  int cols = 4;
  double gt[6] = {100.0, 10.0, 0.0, 230.0, 0.0, -10.0};  // 10 m cells, NW corner (100, 230)
  std::vector<double> values = {1, 2, 3, 4, 5, 6, kNoData, 8, 9, 10, 11, 12};
  bool has_nodata = true;
  double nodata = kNoData;
  int epsg = 32755;  // UTM 55S; 0: no CRS
  bool georeferenced = true;
  GDALDataType type = GDT_Float32;
  double scale = 1.0;
  double offset = 0.0;
  std::string unit;
  std::string variable;  // netCDF variable name
};

// Builds the raster in memory, then copies it with `driver` to `path`. False when the
// driver is absent or the copy fails.
bool writeRaster(const std::string& driver, const std::string& path, const Spec& spec,
                 const std::vector<std::string>& creation_options = {}) {
  GDALAllRegister();
  GDALDriverH out_driver = GDALGetDriverByName(driver.c_str());
  if (out_driver == nullptr) return false;
  GDALDatasetH mem =
      GDALCreate(GDALGetDriverByName("MEM"), "", spec.cols, spec.rows, 1, spec.type, nullptr);
  if (mem == nullptr) return false;
  if (spec.georeferenced) {
    double gt[6];
    std::memcpy(gt, spec.gt, sizeof(gt));
    GDALSetGeoTransform(mem, gt);
  }
  if (spec.epsg != 0) {
    OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
    OSRImportFromEPSG(srs, spec.epsg);
    GDALSetSpatialRef(mem, srs);
    OSRDestroySpatialReference(srs);
  }
  GDALRasterBandH band = GDALGetRasterBand(mem, 1);
  std::vector<double> values = spec.values;
  values.resize(static_cast<std::size_t>(spec.rows) * static_cast<std::size_t>(spec.cols), 0.0);
  if (GDALRasterIO(band, GF_Write, 0, 0, spec.cols, spec.rows, values.data(), spec.cols, spec.rows,
                   GDT_Float64, 0, 0) != CE_None) {
    GDALClose(mem);
    return false;
  }
  if (spec.has_nodata) GDALSetRasterNoDataValue(band, spec.nodata);
  if (spec.scale != 1.0) GDALSetRasterScale(band, spec.scale);
  if (spec.offset != 0.0) GDALSetRasterOffset(band, spec.offset);
  if (!spec.unit.empty()) GDALSetRasterUnitType(band, spec.unit.c_str());
  if (!spec.variable.empty())
    GDALSetMetadataItem(band, "NETCDF_VARNAME", spec.variable.c_str(), "");
  char** options = nullptr;
  for (const std::string& o : creation_options) options = CSLAddString(options, o.c_str());
  CPLPushErrorHandler(CPLQuietErrorHandler);
  GDALDatasetH copy =
      GDALCreateCopy(out_driver, path.c_str(), mem, FALSE, options, nullptr, nullptr);
  CPLPopErrorHandler();
  CSLDestroy(options);
  GDALClose(mem);
  if (copy == nullptr) return false;
  GDALClose(copy);
  return true;
}

// A netCDF file of two variables on one grid (GDAL's multidimensional API): `depth` = Spec{}'s
// values and `elevation` = their negatives, on projected x / y coordinates in metres.
bool writeTwoVariableNetcdf(const std::string& path) {
  GDALAllRegister();
  GDALDriverH driver = GDALGetDriverByName("netCDF");
  if (driver == nullptr) return false;
  GDALDatasetH ds = GDALCreateMultiDimensional(driver, path.c_str(), nullptr, nullptr);
  if (ds == nullptr) return false;
  GDALGroupH root = GDALDatasetGetRootGroup(ds);
  GDALDimensionH dy = GDALGroupCreateDimension(root, "y", "HORIZONTAL_Y", nullptr, 3, nullptr);
  GDALDimensionH dx = GDALGroupCreateDimension(root, "x", "HORIZONTAL_X", nullptr, 4, nullptr);
  GDALExtendedDataTypeH f64 = GDALExtendedDataTypeCreate(GDT_Float64);
  GDALExtendedDataTypeH text = GDALExtendedDataTypeCreateString(0);
  bool ok = true;
  const auto write = [&](GDALMDArrayH a, const std::vector<double>& v, const size_t* count) {
    const GUInt64 start[2] = {0, 0};
    ok = ok && GDALMDArrayWrite(a, start, count, nullptr, nullptr, f64, v.data(), v.data(),
                                v.size() * sizeof(double)) != 0;
  };
  const auto attribute = [&](GDALMDArrayH a, const char* key, const char* value) {
    GDALAttributeH h = GDALMDArrayCreateAttribute(a, key, 0, nullptr, text, nullptr);
    ok = ok && h != nullptr && GDALAttributeWriteString(h, value) != 0;
    if (h != nullptr) GDALAttributeRelease(h);
  };
  const size_t cols = 4;
  const size_t rows = 3;
  GDALMDArrayH x = GDALGroupCreateMDArray(root, "x", 1, &dx, f64, nullptr);
  write(x, {105.0, 115.0, 125.0, 135.0}, &cols);  // cell centres
  attribute(x, "standard_name", "projection_x_coordinate");
  attribute(x, "units", "m");
  GDALMDArrayH y = GDALGroupCreateMDArray(root, "y", 1, &dy, f64, nullptr);
  write(y, {225.0, 215.0, 205.0}, &rows);
  attribute(y, "standard_name", "projection_y_coordinate");
  attribute(y, "units", "m");
  GDALDimensionH dims[2] = {dy, dx};
  const size_t count[2] = {rows, cols};
  for (const double sign : {1.0, -1.0}) {
    GDALMDArrayH a =
        GDALGroupCreateMDArray(root, sign > 0 ? "depth" : "elevation", 2, dims, f64, nullptr);
    ok = ok && GDALMDArraySetNoDataValueAsDouble(a, kNoData) != 0;
    const std::vector<double> v = sign > 0 ? Spec{}.values : negated(Spec{}.values);
    write(a, v, count);
    GDALMDArrayRelease(a);
  }
  GDALMDArrayRelease(x);
  GDALMDArrayRelease(y);
  GDALDimensionRelease(dx);
  GDALDimensionRelease(dy);
  GDALExtendedDataTypeRelease(f64);
  GDALExtendedDataTypeRelease(text);
  GDALGroupRelease(root);
  GDALClose(ds);
  return ok;
}

BathymetryLoadOptions native() {
  BathymetryLoadOptions o;
  o.origin = BathymetryLoadOptions::Origin::kNative;
  return o;
}

// Loads `path`; the error message on failure.
std::string loadError(const std::string& path, const BathymetryLoadOptions& options = {}) {
  Bathymetry grid(1, 1, 1.0, 0.0, 0.0, {3.0F});
  std::string error;
  EXPECT_FALSE(Bathymetry::loadRaster(path, options, &grid, &error)) << path;
  EXPECT_NE(error.find(path), std::string::npos) << error;  // names the file
  EXPECT_EQ(grid.rows(), 1);                                // output untouched
  EXPECT_EQ(grid.at(0, 0), 3.0F);
  return error;
}

// The 3 x 4 grid of Spec{}: rows north first, no data at (1, 2), NW corner (100, 230).
void expectSpecGrid(const Bathymetry& grid, double sign, double tolerance = 0.0) {
  ASSERT_EQ(grid.rows(), 3);
  ASSERT_EQ(grid.cols(), 4);
  EXPECT_NEAR(grid.cellSize_m(), 10.0, 1e-9);
  EXPECT_NEAR(grid.extent().west_m, 100.0, 1e-6);
  EXPECT_NEAR(grid.extent().south_m, 200.0, 1e-6);
  EXPECT_NEAR(grid.extent().east_m, 140.0, 1e-6);
  EXPECT_NEAR(grid.extent().north_m, 230.0, 1e-6);
  EXPECT_NEAR(grid.at(0, 0), sign * 1.0, tolerance);   // north-west
  EXPECT_NEAR(grid.at(0, 3), sign * 4.0, tolerance);   // north-east
  EXPECT_NEAR(grid.at(2, 3), sign * 12.0, tolerance);  // south-east
  EXPECT_TRUE(std::isnan(grid.at(1, 2)));
  EXPECT_NEAR(grid.depth({105.0, 225.0}), sign * 1.0, tolerance);  // NW cell centre
  EXPECT_NEAR(grid.depth({135.0, 205.0}), sign * 12.0, tolerance);
  EXPECT_TRUE(grid.isLand({125.0, 215.0}));
}

// ---------------------------------------------------------------------------
// Formats
// ---------------------------------------------------------------------------

TEST(BathymetryRaster, GivenGeoTiffWhenLoadedThenGeotransformGivesCellsOriginAndNoData) {
  const std::string path = scratchDir() + "survey.tif";
  ASSERT_TRUE(writeRaster("GTiff", path, Spec{}));
  Bathymetry grid;
  std::string error;
  ASSERT_TRUE(Bathymetry::loadRaster(path, native(), &grid, &error)) << error;
  expectSpecGrid(grid, 1.0);
  EXPECT_EQ(grid.name(), "survey");
  EXPECT_DOUBLE_EQ(grid.minDepth_m(), 1.0);
  EXPECT_DOUBLE_EQ(grid.maxDepth_m(), 12.0);
  // Lower-left origin (the default): shifted by the south-west corner.
  Bathymetry local;
  ASSERT_TRUE(Bathymetry::loadRaster(path, {}, &local, &error)) << error;
  EXPECT_DOUBLE_EQ(local.extent().west_m, 0.0);
  EXPECT_DOUBLE_EQ(local.extent().south_m, 0.0);
  EXPECT_DOUBLE_EQ(local.nativeOffset_m().x(), -100.0);
  EXPECT_DOUBLE_EQ(local.nativeOffset_m().y(), -200.0);
  EXPECT_DOUBLE_EQ(local.depth({5.0, 25.0}), 1.0);
}

TEST(BathymetryRaster, GivenElevationValuesWhenLoadedThenDepthIsNegated) {
  const std::string path = scratchDir() + "elevation.tif";
  Spec spec;
  spec.values = negated(spec.values);  // heights: negative below the datum
  ASSERT_TRUE(writeRaster("GTiff", path, spec));
  BathymetryLoadOptions o = native();
  o.values = BathymetryLoadOptions::Values::kElevation;
  Bathymetry grid;
  std::string error;
  ASSERT_TRUE(Bathymetry::loadRaster(path, o, &grid, &error)) << error;
  expectSpecGrid(grid, 1.0);
}

TEST(BathymetryRaster, GivenFeetCrsAndPackedValuesWhenLoadedThenConvertedToMetres) {
  const std::string dir = scratchDir();
  // NAD83 / California zone 5 (ftUS): the geotransform is in US survey feet.
  Spec spec;
  spec.epsg = 2229;
  spec.gt[0] = 1000.0;
  spec.gt[3] = 2000.0;
  spec.type = GDT_Int16;  // packed: value = raw * 0.5 - 1, in feet
  spec.scale = 0.5;
  spec.offset = -1.0;
  spec.unit = "ft";
  ASSERT_TRUE(writeRaster("GTiff", dir + "feet.tif", spec));
  Bathymetry grid;
  std::string error;
  ASSERT_TRUE(Bathymetry::loadRaster(dir + "feet.tif", native(), &grid, &error)) << error;
  const double ftus = 1200.0 / 3937.0;
  EXPECT_NEAR(grid.cellSize_m(), 10.0 * ftus, 1e-9);
  EXPECT_NEAR(grid.extent().west_m, 1000.0 * ftus, 1e-6);
  EXPECT_NEAR(grid.extent().north_m, 2000.0 * ftus, 1e-6);
  EXPECT_NEAR(grid.at(0, 0), (1.0 * 0.5 - 1.0) * 0.3048, 1e-6);
  EXPECT_NEAR(grid.at(2, 3), (12.0 * 0.5 - 1.0) * 0.3048, 1e-6);
  EXPECT_TRUE(std::isnan(grid.at(1, 2)));  // the no-data value is raw, before the scale
}

TEST(BathymetryRaster, GivenNorthingFirstCrsWhenLoadedThenEastingIsXAndSouthOrientedIsRefused) {
  const std::string dir = scratchDir();
  Spec sweref;  // SWEREF99 TM: the EPSG axis order is northing, easting
  sweref.epsg = 3006;
  ASSERT_TRUE(writeRaster("GTiff", dir + "sweref.tif", sweref));
  Bathymetry grid;
  std::string error;
  ASSERT_TRUE(Bathymetry::loadRaster(dir + "sweref.tif", native(), &grid, &error)) << error;
  expectSpecGrid(grid, 1.0);
  Spec lo;  // Hartebeesthoek94 / Lo15: westing, southing
  lo.epsg = 2046;
  ASSERT_TRUE(writeRaster("GTiff", dir + "lo15.tif", lo));
  const std::string e = loadError(dir + "lo15.tif");
  EXPECT_NE(e.find("not easting / northing"), std::string::npos) << e;
}

TEST(BathymetryRaster, GivenEsriAsciiGridWhenLoadedThenSameGridAndDefaultNoData) {
  const std::string dir = scratchDir();
  ASSERT_TRUE(writeRaster("AAIGrid", dir + "survey.asc", Spec{}));
  Bathymetry grid;
  std::string error;
  ASSERT_TRUE(Bathymetry::loadRaster(dir + "survey.asc", native(), &grid, &error)) << error;
  expectSpecGrid(grid, 1.0);
  // No NODATA_value line: the ESRI default -9999 is no data (as loadAsc).
  writeFile(dir + "bare.asc",
            "ncols 2\nnrows 2\nxllcenter 5\nyllcenter 5\ncellsize 10\n-3 -9999\n-4 2.5\n");
  BathymetryLoadOptions elevation = native();
  elevation.values = BathymetryLoadOptions::Values::kElevation;
  ASSERT_TRUE(Bathymetry::loadRaster(dir + "bare.asc", elevation, &grid, &error)) << error;
  EXPECT_DOUBLE_EQ(grid.extent().west_m, 0.0);  // xllcenter: corner half a cell west
  EXPECT_EQ(grid.at(0, 0), 3.0F);
  EXPECT_TRUE(std::isnan(grid.at(0, 1)));
  EXPECT_EQ(grid.at(1, 1), -2.5F);
  // The same file through the strict ESRI reader: the same grid.
  Bathymetry strict;
  ASSERT_TRUE(Bathymetry::loadAsc(dir + "bare.asc", native(), true, &strict, &error)) << error;
  ASSERT_EQ(strict.data().size(), grid.data().size());
  for (std::size_t i = 0; i < grid.data().size(); ++i) {
    EXPECT_TRUE(strict.data()[i] == grid.data()[i] ||
                (std::isnan(strict.data()[i]) && std::isnan(grid.data()[i])));
  }
  EXPECT_EQ(strict.extent().west_m, grid.extent().west_m);
  EXPECT_EQ(strict.extent().south_m, grid.extent().south_m);
}

TEST(BathymetryRaster, GivenNetcdfWhenLoadedThenGeotransformValuesAndVariables) {
  const std::string dir = scratchDir();
  Spec depth;
  depth.variable = "depth";
  if (!writeRaster("netCDF", dir + "survey.nc", depth)) GTEST_SKIP() << "no netCDF driver";
  Bathymetry grid;
  std::string error;
  ASSERT_TRUE(Bathymetry::loadRaster(dir + "survey.nc", native(), &grid, &error)) << error;
  expectSpecGrid(grid, 1.0, 1e-6);
  // The single variable may be named; another name is an error.
  BathymetryLoadOptions named = native();
  named.subdataset = "depth";
  ASSERT_TRUE(Bathymetry::loadRaster(dir + "survey.nc", named, &grid, &error)) << error;
  named.subdataset = "height";
  EXPECT_NE(loadError(dir + "survey.nc", named).find("no subdataset 'height'"), std::string::npos);

  // Two variables: GDAL sees subdatasets; the variable must be named.
  ASSERT_TRUE(writeTwoVariableNetcdf(dir + "two.nc"));
  const std::string listed = loadError(dir + "two.nc");
  EXPECT_NE(listed.find("subdatasets: depth, elevation"), std::string::npos) << listed;
  EXPECT_NE(listed.find("world.variable"), std::string::npos) << listed;
  BathymetryLoadOptions pick = native();
  pick.subdataset = "elevation";
  pick.values = BathymetryLoadOptions::Values::kElevation;
  ASSERT_TRUE(Bathymetry::loadRaster(dir + "two.nc", pick, &grid, &error)) << error;
  expectSpecGrid(grid, 1.0, 1e-6);
  pick.subdataset = "slope";
  const std::string absent = loadError(dir + "two.nc", pick);
  EXPECT_NE(absent.find("no subdataset 'slope' (it holds: depth, elevation)"), std::string::npos)
      << absent;
}

TEST(BathymetryRaster, GivenBagWhenTheDriverCanWriteOneThenElevationLoads) {
  GDALAllRegister();
  GDALDriverH bag = GDALGetDriverByName("BAG");
  if (bag == nullptr) GTEST_SKIP() << "this GDAL has no BAG driver";
  if (GDALGetMetadataItem(bag, GDAL_DCAP_CREATECOPY, nullptr) == nullptr) {
    GTEST_SKIP() << "this GDAL's BAG driver cannot write (reading is what loadRaster needs)";
  }
  const std::string path = scratchDir() + "survey.bag";
  Spec spec;  // BAG: elevation, no data 1e6
  spec.nodata = 1e6;
  spec.values = negated(spec.values, 1e6);
  ASSERT_TRUE(writeRaster("BAG", path, spec));
  BathymetryLoadOptions o = native();
  o.values = BathymetryLoadOptions::Values::kElevation;
  Bathymetry grid;
  std::string error;
  ASSERT_TRUE(Bathymetry::loadRaster(path, o, &grid, &error)) << error;
  expectSpecGrid(grid, 1.0, 1e-4);
}

// The bundled grids' float32 TIFFs are GeoTIFFs (a geotransform, no CRS): loaded directly
// through loadRaster they equal their sidecar's load, cell for cell.
class BundledGrid : public ::testing::TestWithParam<std::string> {};

TEST_P(BundledGrid, GivenSidecarTiffWhenLoadedAsRasterThenEqualsSidecarCellForCell) {
  const std::string name = GetParam();
  const std::string data = std::string(TRENCH_FINDER_SOURCE_DIR) + "/data/bathymetry/" + name + "/";
  for (const auto origin :
       {BathymetryLoadOptions::Origin::kLowerLeft, BathymetryLoadOptions::Origin::kNative}) {
    BathymetryLoadOptions o;
    o.origin = origin;
    Bathymetry sidecar;
    Bathymetry raster;
    std::string error;
    ASSERT_TRUE(Bathymetry::loadSidecar(data + name + ".yaml", o, &sidecar, &error)) << error;
    ASSERT_TRUE(Bathymetry::loadRaster(data + name + "_depth_f32.tif", o, &raster, &error))
        << error;
    ASSERT_EQ(raster.rows(), sidecar.rows());
    ASSERT_EQ(raster.cols(), sidecar.cols());
    EXPECT_EQ(raster.cellSize_m(), sidecar.cellSize_m());
    EXPECT_EQ(raster.extent().west_m, sidecar.extent().west_m);
    EXPECT_EQ(raster.extent().south_m, sidecar.extent().south_m);
    EXPECT_EQ(raster.nativeOffset_m(), sidecar.nativeOffset_m());
    int valid = 0;
    for (std::size_t i = 0; i < sidecar.data().size(); ++i) {
      const float a = sidecar.data()[i];
      const float b = raster.data()[i];
      ASSERT_TRUE(std::memcmp(&a, &b, sizeof(float)) == 0 || (std::isnan(a) && std::isnan(b)))
          << "cell " << i;
      valid += std::isnan(a) ? 0 : 1;
    }
    EXPECT_GT(valid, 20000);
    EXPECT_EQ(raster.minDepth_m(), sidecar.minDepth_m());
    EXPECT_EQ(raster.maxDepth_m(), sidecar.maxDepth_m());
  }
}

INSTANTIATE_TEST_SUITE_P(BathymetryRaster, BundledGrid,
                         ::testing::Values("merimbula_anuga_10m_crop2000x1600",
                                           "munkholmen_uuvsim_10m"));

// ---------------------------------------------------------------------------
// Errors: each names the file and the problem; none crashes.
// ---------------------------------------------------------------------------

TEST(BathymetryRaster, GivenMissingOrUnreadableFileWhenLoadedThenErrorSaysWhich) {
  const std::string dir = scratchDir();
  EXPECT_NE(loadError(dir + "absent.tif").find("missing file"), std::string::npos);
  writeFile(dir + "text.tif", "this is not a raster\n");
  const std::string text = loadError(dir + "text.tif");
  EXPECT_NE(text.find("unreadable"), std::string::npos) << text;
  // A GeoTIFF cut short: its header opens, its data is gone.
  Spec big;
  big.rows = 200;
  big.cols = 200;
  big.values.assign(200 * 200, 5.0);
  for (std::size_t i = 0; i < big.values.size(); ++i) big.values[i] = static_cast<double>(i);
  ASSERT_TRUE(writeRaster("GTiff", dir + "whole.tif", big));
  std::ifstream in(dir + "whole.tif", std::ios::binary | std::ios::ate);
  std::string bytes(static_cast<std::size_t>(in.tellg()), '\0');
  in.seekg(0);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_GT(bytes.size(), 100000u);
  writeFile(dir + "cut.tif", bytes.substr(0, 60000));
  const std::string cut = loadError(dir + "cut.tif");
  EXPECT_NE(cut.find("unreadable"), std::string::npos) << cut;
}

TEST(BathymetryRaster, GivenBadGeoreferencingWhenLoadedThenErrorNamesTheProblem) {
  const std::string dir = scratchDir();
  Spec rotated;
  rotated.gt[2] = 0.5;
  ASSERT_TRUE(writeRaster("GTiff", dir + "rotated.tif", rotated));
  EXPECT_NE(loadError(dir + "rotated.tif").find("rotated or sheared"), std::string::npos);
  Spec oblong;
  oblong.gt[5] = -5.0;
  ASSERT_TRUE(writeRaster("GTiff", dir + "oblong.tif", oblong));
  const std::string o = loadError(dir + "oblong.tif");
  EXPECT_NE(o.find("non-square cells 10 x 5"), std::string::npos) << o;
  Spec south_up;
  south_up.gt[3] = 200.0;
  south_up.gt[5] = 10.0;
  ASSERT_TRUE(writeRaster("GTiff", dir + "south_up.tif", south_up));
  EXPECT_NE(loadError(dir + "south_up.tif").find("not north-up"), std::string::npos);
  Spec degrees;
  degrees.epsg = 4326;
  degrees.gt[0] = 149.9;
  degrees.gt[1] = 0.0001;
  degrees.gt[3] = -36.9;
  degrees.gt[5] = -0.0001;
  ASSERT_TRUE(writeRaster("GTiff", dir + "degrees.tif", degrees));
  const std::string g = loadError(dir + "degrees.tif");
  EXPECT_NE(g.find("geographic CRS"), std::string::npos) << g;
  EXPECT_NE(g.find("gdalwarp"), std::string::npos) << g;
  Spec bare;
  bare.georeferenced = false;
  bare.epsg = 0;
  ASSERT_TRUE(writeRaster("GTiff", dir + "bare.tif", bare));
  EXPECT_NE(loadError(dir + "bare.tif").find("no georeferencing"), std::string::npos);
}

TEST(BathymetryRaster, GivenNoValidCellOrNaNsWhenLoadedThenNaNIsNoDataAndAllNoDataIsAnError) {
  const std::string dir = scratchDir();
  Spec empty;
  empty.values.assign(12, kNoData);
  ASSERT_TRUE(writeRaster("GTiff", dir + "empty.tif", empty));
  EXPECT_NE(loadError(dir + "empty.tif").find("holds no data"), std::string::npos);
  Spec nans;
  nans.has_nodata = false;
  nans.values.assign(12, std::numeric_limits<double>::quiet_NaN());
  ASSERT_TRUE(writeRaster("GTiff", dir + "nans.tif", nans));
  EXPECT_NE(loadError(dir + "nans.tif").find("holds no data"), std::string::npos);
  // NaN and infinity in a grid with data: no data cells.
  Spec some;
  some.has_nodata = false;
  some.values[6] = std::numeric_limits<double>::quiet_NaN();
  some.values[7] = std::numeric_limits<double>::infinity();
  ASSERT_TRUE(writeRaster("GTiff", dir + "some.tif", some));
  Bathymetry grid;
  std::string error;
  ASSERT_TRUE(Bathymetry::loadRaster(dir + "some.tif", native(), &grid, &error)) << error;
  EXPECT_TRUE(std::isnan(grid.at(1, 2)));
  EXPECT_TRUE(std::isnan(grid.at(1, 3)));
  EXPECT_EQ(grid.at(1, 1), 6.0F);
  EXPECT_DOUBLE_EQ(grid.maxDepth_m(), 12.0);
}

TEST(BathymetryRaster, GivenAbsurdSizeWhenLoadedThenErrorBeforeReading) {
  const std::string dir = scratchDir();
  GDALAllRegister();
  // Sparse GeoTIFFs: no block written, so the files are tiny whatever their size.
  const auto sparse = [&](const std::string& path, int cols, int rows) {
    char** options = CSLAddString(nullptr, "SPARSE_OK=TRUE");
    options = CSLAddString(options, "TILED=YES");
    GDALDatasetH ds =
        GDALCreate(GDALGetDriverByName("GTiff"), path.c_str(), cols, rows, 1, GDT_Float32, options);
    CSLDestroy(options);
    ASSERT_NE(ds, nullptr) << path;
    double gt[6] = {0.0, 1.0, 0.0, static_cast<double>(rows), 0.0, -1.0};
    GDALSetGeoTransform(ds, gt);
    GDALClose(ds);
  };
  sparse(dir + "wide.tif", 50000, 2);
  sparse(dir + "huge.tif", 20000, 20000);
  const std::string wide = loadError(dir + "wide.tif");
  EXPECT_NE(wide.find("absurd size 2 x 50000"), std::string::npos) << wide;
  const std::string huge = loadError(dir + "huge.tif");
  EXPECT_NE(huge.find("absurd size 20000 x 20000"), std::string::npos) << huge;
  EXPECT_NE(huge.find("at most 100000000 cells"), std::string::npos) << huge;
}

TEST(BathymetryRaster, GivenNullOutputWhenLoadedThenFalse) {
  std::string error;
  EXPECT_FALSE(Bathymetry::loadRaster("x.tif", {}, nullptr, &error));
  EXPECT_FALSE(Bathymetry::loadRaster("x.tif", {}, nullptr, nullptr));
  Bathymetry grid;
  EXPECT_FALSE(Bathymetry::loadRaster(scratchDir() + "absent.tif", {}, &grid, nullptr));
}

}  // namespace
}  // namespace trench_finder::sim
