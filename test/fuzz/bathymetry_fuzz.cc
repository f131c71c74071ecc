// Copyright 2026 trench_finder developers. Apache-2.0.
//
// libFuzzer target: the bathymetry loaders (sim/bathymetry.h). The first byte chooses the
// loader and its options, the rest is the file:
//   byte 0 % 2 == 0: a grid sidecar (.yaml; Bathymetry::loadSidecar) in a scratch folder that
//                    also holds a 3 x 4 float32 TIFF `grid.tif` and a 3 x 4 16-bit PNG
//                    `grid.png` (made once, at start), which it may name;
//   byte 0 % 2 == 1: an ESRI ASCII grid (.asc; Bathymetry::loadAsc, and loadRaster through
//                    GDAL's AAIGrid driver when the text starts with an ncols/nrows key).
//   bit 1: origin native (else lower-left); bit 2: elevation values.
// Properties: nothing throws, crashes, hangs or trips a sanitizer; a failed load leaves the
// output grid as it was and says why (naming the file); a loaded grid is consistent (size,
// finite extent, depth() at each cell centre is that cell's value, min <= max).
#include <cpl_conv.h>
#include <gdal.h>

#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz/fuzz_support.h"
#include "trench_finder/sim/bathymetry.h"

namespace tf = trench_finder;

namespace {

// A 3 x 4 image of `type` at `path` through GDAL (`driver` GTiff, or PNG by a MEM copy).
void makeImage(const char* driver, const std::string& path, GDALDataType type) {
  GDALAllRegister();
  GDALDriverH mem = GDALGetDriverByName("MEM");
  GDALDatasetH ds = GDALCreate(mem, "", 4, 3, 1, type, nullptr);
  tf::fuzz::require(ds != nullptr, "cannot make the fixture image");
  std::vector<double> values(12);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = 2.0 + static_cast<double>(i);
  values[5] = type == GDT_Float32 ? std::nan("") : 65535.0;  // one no-data cell
  tf::fuzz::require(GDALRasterIO(GDALGetRasterBand(ds, 1), GF_Write, 0, 0, 4, 3, values.data(), 4,
                                 3, GDT_Float64, 0, 0) == CE_None,
                    "cannot write the fixture image");
  GDALDatasetH out = GDALCreateCopy(GDALGetDriverByName(driver), path.c_str(), ds, FALSE, nullptr,
                                    nullptr, nullptr);
  tf::fuzz::require(out != nullptr, "cannot save the fixture image");
  GDALClose(out);
  GDALClose(ds);
}

bool startsWithAscKey(const std::string& text) {
  std::size_t i = 0;
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i])) != 0) ++i;
  std::string word;
  while (i < text.size() && word.size() < 5) {
    word += static_cast<char>(std::tolower(static_cast<unsigned char>(text[i++])));
  }
  return word == "ncols" || word == "nrows";
}

void checkGrid(const tf::sim::Bathymetry& g) {
  tf::fuzz::require(g.rows() >= 1 && g.cols() >= 1, "a loaded grid without cells");
  tf::fuzz::require(
      g.data().size() == static_cast<std::size_t>(g.rows()) * static_cast<std::size_t>(g.cols()),
      "a loaded grid's data is not rows x cols");
  const tf::core::Box2 e = g.extent();
  tf::fuzz::require(std::isfinite(e.west_m) && std::isfinite(e.south_m) &&
                        std::isfinite(e.east_m) && std::isfinite(e.north_m) &&
                        e.east_m > e.west_m && e.north_m > e.south_m,
                    "a loaded grid's extent is not finite and positive");
  tf::fuzz::require(!(g.minDepth_m() > g.maxDepth_m()), "min depth above max depth");
  // A few cells (all of a small grid): depth() at the centre is the cell's value.
  const int step_r = std::max(1, g.rows() / 8);
  const int step_c = std::max(1, g.cols() / 8);
  for (int r = 0; r < g.rows(); r += step_r) {
    for (int c = 0; c < g.cols(); c += step_c) {
      const double at = static_cast<double>(g.at(r, c));
      const double d = g.depth(g.cellCentre(r, c));
      // The centre is rounded to the coordinates' precision (at 6e6 m, 1e-9 m), so the
      // neighbours weigh in by about 1e-10: a tolerance scaled by the largest value around
      // the cell still catches a centre that lands in the wrong cell (an error of order 1).
      double scale = 1.0;
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          const int rr = r + dr;
          const int cc = c + dc;
          if (rr < 0 || cc < 0 || rr >= g.rows() || cc >= g.cols()) continue;
          const double v = std::fabs(static_cast<double>(g.at(rr, cc)));
          if (std::isfinite(v)) scale = std::max(scale, v);
        }
      }
      const bool same = (std::isnan(at) && std::isnan(d)) || std::fabs(at - d) <= 1e-6 * scale;
      // An inner cell's centre interpolates exactly at its own value; with a huge grid origin
      // (1e15 m) the centre may round into the neighbour: only check when representable.
      if (std::fabs(e.west_m) < 1e9 && std::fabs(e.south_m) < 1e9 && g.cellSize_m() > 1e-3) {
        tf::fuzz::require(same, "depth() at a cell centre is not the cell's value");
      }
    }
  }
}

tf::sim::Bathymetry sentinel() {
  return tf::sim::Bathymetry(1, 1, 1.0, 0.0, 0.0, {3.0f}, "sentinel");
}

void checkResult(bool ok, const tf::sim::Bathymetry& g, const std::string& error,
                 const std::string& path) {
  if (ok) {
    checkGrid(g);
    return;
  }
  tf::fuzz::require(g.name() == "sentinel" && g.rows() == 1 && g.cols() == 1,
                    "a failed load changed the output grid");
  tf::fuzz::require(!error.empty(), "a failed load without a message");
  // The sidecar, or the image in its folder it names.
  tf::fuzz::require(error.find(path) != std::string::npos ||
                        error.find(tf::fuzz::scratchDir()) != std::string::npos,
                    "an error that does not name the file");
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  CPLSetConfigOption("CPL_LOG", "/dev/null");  // GDAL's own messages are collected, not printed
  makeImage("GTiff", tf::fuzz::scratchDir() + "/grid.tif", GDT_Float32);
  makeImage("PNG", tf::fuzz::scratchDir() + "/grid.png", GDT_UInt16);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t mode = data[0];
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  tf::sim::BathymetryLoadOptions options;
  options.origin = (mode & 2U) != 0 ? tf::sim::BathymetryLoadOptions::Origin::kNative
                                    : tf::sim::BathymetryLoadOptions::Origin::kLowerLeft;
  const bool elevation = (mode & 4U) != 0;
  options.values = elevation ? tf::sim::BathymetryLoadOptions::Values::kElevation
                             : tf::sim::BathymetryLoadOptions::Values::kDepth;
  if ((mode & 1U) == 0) {
    const std::string path = tf::fuzz::writeScratch("sidecar.yaml", text);
    tf::sim::Bathymetry g = sentinel();
    std::string error;
    const bool ok = tf::sim::Bathymetry::loadSidecar(path, options, &g, &error);
    checkResult(ok, g, error, path);
    return 0;
  }
  const std::string path = tf::fuzz::writeScratch("grid.asc", text);
  {
    tf::sim::Bathymetry g = sentinel();
    std::string error;
    const bool ok = tf::sim::Bathymetry::loadAsc(path, options, elevation, &g, &error);
    checkResult(ok, g, error, path);
  }
  if (startsWithAscKey(text)) {
    tf::sim::Bathymetry g = sentinel();
    std::string error;
    const bool ok = tf::sim::Bathymetry::loadRaster(path, options, &g, &error);
    checkResult(ok, g, error, path);
  }
  return 0;
}
