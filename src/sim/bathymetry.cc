// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/sim/bathymetry.h"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <cpl_string.h>
#include <gdal.h>
#include <ogr_srs_api.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <utility>

#include "trench_finder/config/input_file.h"
#include "trench_finder/config/yaml_schema.h"

namespace trench_finder::sim {
namespace {

constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// [cells] Largest accepted grid side (keeps rows * cols well inside an int).
constexpr std::int64_t kMaxCellsPerSide = 46340;
// [cells] Largest raster loadRaster accepts: 10^8 cells = 400 MB of float32 depths.
constexpr std::int64_t kMaxRasterCells = 100000000;
// Relative tolerance between a raster's cell width and height (square cells).
constexpr double kSquareCellTolerance = 1e-6;
// [m] Tolerance of the sidecar's upper-left vs lower-left origin consistency check.
constexpr double kOriginTolerance_m = 1e-3;
// [m] Largest coordinate of a grid's corner: beyond, a double no longer resolves a cell of
// the grid (1e9 m keeps 1e-7 m steps; UTM and every projected frame stay below 1e8 m).
constexpr double kMaxGridCoordinate_m = 1e9;
// [cells] Most cells loadAsc reserves from the header before reading them.
constexpr std::int64_t kAscReserveCells = std::int64_t{1} << 20;
// The ESRI ASCII grid's no-data value when its header gives none.
constexpr double kAscNoData = -9999.0;
// Default 16-bit PNG no-data value (shared/data/bathymetry/README.md).
constexpr int kPngNoData = 65535;

void setError(std::string* error, std::string message) {
  if (error != nullptr) *error = std::move(message);
}

// Whether something is at `path` (a file, a folder, a FIFO...), without opening it for a read.
bool fileExists(const std::string& path) {
  bool missing = false;
  (void)config::inputFileProblem(path, &missing);
  return !missing;
}

// "" when `path` is a regular file to read; else "<path>: missing file (cannot open<what>)"
// when nothing is there, or the reason (a folder, a FIFO, a device: refused without blocking;
// no permission; a name too long).
std::string inputProblem(const std::string& path, const std::string& what = "") {
  bool missing = false;
  std::string problem = config::inputFileProblem(path, &missing);
  if (problem.empty() || !missing) return problem;
  return path + ": missing file (cannot open" + what + ")";
}

std::string directoryOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return "";
  return path.substr(0, slash + 1);
}

std::string stemOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const auto dot = base.find_last_of('.');
  if (dot != std::string::npos && dot > 0) base.resize(dot);
  return base;
}

std::string lowerCase(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Parses a whole token as a double (no trailing characters).
bool parseDouble(const std::string& token, double* out) {
  if (token.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  if (end == token.c_str() || *end != '\0') return false;
  *out = v;
  return true;
}

// ---------------------------------------------------------------------------
// Sidecar (YAML): every key declared once (shared/data/bathymetry/README.md), checked by the
// schema layer (config/yaml_schema.h): unknown and duplicate keys, types, ranges.
// ---------------------------------------------------------------------------
struct Sidecar {
  int rows = 0;
  int cols = 0;
  double cell_size_m = 0.0;
  double x_ll = 0.0;
  double y_ll = 0.0;
  double x_ul = 0.0;
  double y_ul = 0.0;
  std::string name;
  std::string tiff;
  std::string png;
  double png_scale = 0.0;
  double png_offset = 0.0;
  int png_nodata = kPngNoData;
};

config::schema::Key sidecarSchema(Sidecar* s) {
  using config::schema::custom;
  using config::schema::integer;
  using config::schema::Key;
  using config::schema::number;
  using config::schema::section;
  using config::schema::text;
  // Descriptive keys: any value.
  const auto info = [](config::schema::Context&, const YAML::Node&, const std::string&,
                       const YAML::Mark&) { return true; };
  const auto note = [&info](const char* name) { return custom(name, info); };
  return section(
      "",
      {
          text("name", &s->name).doc("the grid's name (default: the file's stem)"),
          section("files",
                  {
                      text("float32_tiff", &s->tiff).doc("depth, float32 GeoTIFF, beside the file"),
                      text("uint16_png", &s->png).doc("depth, 16-bit PNG (png_encoding)"),
                  })
              .required(),
          integer("rows", &s->rows).within(1, static_cast<double>(kMaxCellsPerSide)).required(),
          integer("cols", &s->cols).within(1, static_cast<double>(kMaxCellsPerSide)).required(),
          number("cell_size_m", &s->cell_size_m).finite().unit("m").required(),
          note("row_order"),
          section("origin_upper_left", {number("x", &s->x_ul).finite().unit("m"),
                                        number("y", &s->y_ul).finite().unit("m")})
              .requireAll({"x", "y"}),
          section("origin_lower_left", {number("x", &s->x_ll).finite().unit("m"),
                                        number("y", &s->y_ll).finite().unit("m")})
              .requireAll({"x", "y"})
              .required(),
          section("extent_m", {note("width"), note("height")}),
          note("cell_reference"),
          note("value"),
          section("nodata", {note("float32_tiff"),
                             integer("uint16_png", &s->png_nodata).within(0, kPngNoData)}),
          section("png_encoding", {note("depth_m"), number("scale", &s->png_scale).finite(),
                                   number("offset", &s->png_offset).finite()}),
          note("depth_min_m"),
          note("depth_max_m"),
          note("valid_fraction"),
          note("source"),
          note("what"),
          note("processing"),
          note("crs"),
          note("license"),
      });
}

// ---------------------------------------------------------------------------
// GDAL: every raster is read through it (the sidecar's TIFF / PNG too).
// ---------------------------------------------------------------------------

void registerGdalDrivers() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

// Collects GDAL's error messages instead of printing them, for the current thread
// (GDAL's handler stack is per thread), while it is alive.
class GdalErrors {
 public:
  GdalErrors() { CPLPushErrorHandlerEx(&GdalErrors::handle, this); }
  ~GdalErrors() { CPLPopErrorHandler(); }
  GdalErrors(const GdalErrors&) = delete;
  GdalErrors& operator=(const GdalErrors&) = delete;

  /// " (GDAL: first error)" or "" when GDAL reported none.
  [[nodiscard]] std::string suffix() const {
    return first_.empty() ? std::string() : " (GDAL: " + first_ + ")";
  }

 private:
  static void CPL_STDCALL handle(CPLErr level, CPLErrorNum /*number*/, const char* message) {
    auto* self = static_cast<GdalErrors*>(CPLGetErrorHandlerUserData());
    if (self == nullptr || level < CE_Failure || message == nullptr) return;
    if (self->first_.empty()) self->first_ = message;
  }

  std::string first_;
};

// An open GDAL dataset, closed on destruction.
class GdalDataset {
 public:
  GdalDataset() = default;
  explicit GdalDataset(GDALDatasetH h) : h_(h) {}
  ~GdalDataset() { reset(nullptr); }
  GdalDataset(const GdalDataset&) = delete;
  GdalDataset& operator=(const GdalDataset&) = delete;
  void reset(GDALDatasetH h) {
    if (h_ != nullptr) GDALClose(h_);
    h_ = h;
  }
  [[nodiscard]] GDALDatasetH get() const { return h_; }

 private:
  GDALDatasetH h_ = nullptr;
};

std::string gdalTypeName(GDALDataType type) {
  const char* name = GDALGetDataTypeName(type);
  return name != nullptr ? name : "unknown";
}

// Opens `path` as a raster. False with `*error` = "path: missing file" or
// "path: unreadable ...".
bool openRaster(const std::string& path, const GdalErrors& gdal, GdalDataset* ds,
                std::string* error) {
  // A folder, a FIFO or a device is refused before GDAL opens it (a FIFO would block); a
  // path with nothing there may still be a GDAL connection string (NETCDF:"file":var).
  if (fileExists(path)) {
    const std::string problem = inputProblem(path);
    if (!problem.empty()) {
      setError(error, problem);
      return false;
    }
  }
  registerGdalDrivers();
  ds->reset(GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR,
                       nullptr, nullptr, nullptr));
  if (ds->get() != nullptr) return true;
  // A GDAL connection string (NETCDF:"file":var) names no file of its own.
  if (!fileExists(path) && path.find(':') == std::string::npos) {
    setError(error, path + ": missing file (cannot open)");
  } else {
    setError(error, path + ": unreadable: not a raster format GDAL reads" + gdal.suffix());
  }
  return false;
}

// Reads band `band` row by row as doubles: visit(row, values of that row) for each row. No-data
// cells (the band's no-data value, else `default_nodata` when given; its mask; non-finite
// values) are passed as NaN.
template <typename Visit>
bool readBandRows(const std::string& path, GDALRasterBandH band, int rows, int cols,
                  const double* default_nodata, const GdalErrors& gdal, Visit visit,
                  std::string* error) {
  int has_nodata = 0;
  double nodata = GDALGetRasterNoDataValue(band, &has_nodata);
  if (has_nodata == 0 && default_nodata != nullptr) {
    has_nodata = 1;
    nodata = *default_nodata;
  }
  const int mask_flags = GDALGetMaskFlags(band);
  // A mask of its own (an internal mask, an alpha band); the no-data mask is the value test.
  const bool use_mask = (mask_flags & (GMF_ALL_VALID | GMF_NODATA)) == 0;
  GDALRasterBandH mask = use_mask ? GDALGetMaskBand(band) : nullptr;
  std::vector<double> values(static_cast<std::size_t>(cols));
  std::vector<std::uint8_t> valid(use_mask ? static_cast<std::size_t>(cols) : 0);
  for (int r = 0; r < rows; ++r) {
    if (GDALRasterIO(band, GF_Read, 0, r, cols, 1, values.data(), cols, 1, GDT_Float64, 0, 0) !=
        CE_None) {
      setError(error, path + ": unreadable: cannot read row " + std::to_string(r) + gdal.suffix());
      return false;
    }
    if (mask != nullptr && GDALRasterIO(mask, GF_Read, 0, r, cols, 1, valid.data(), cols, 1,
                                        GDT_Byte, 0, 0) != CE_None) {
      setError(error, path + ": unreadable: cannot read the mask of row " + std::to_string(r) +
                          gdal.suffix());
      return false;
    }
    for (int c = 0; c < cols; ++c) {
      double& v = values[static_cast<std::size_t>(c)];
      const bool masked = mask != nullptr && valid[static_cast<std::size_t>(c)] == 0;
      if (!std::isfinite(v) || masked ||
          (has_nodata != 0 && (v == nodata || (std::isnan(nodata) && std::isnan(v))))) {
        v = kNaN;
      }
    }
    visit(r, values);
  }
  return true;
}

// Reads the sidecar's single-band image of `type` and rows x cols (the sidecar's size) into
// `*out`, value(raw) per valid cell. Only non-finite values are no data here (the sidecar
// names the PNG's no-data value itself).
template <typename Convert>
bool readSidecarImage(const std::string& path, int rows, int cols, GDALDataType type,
                      const char* what, Convert convert, std::vector<float>* out,
                      std::string* error) {
  const GdalErrors gdal;
  GdalDataset ds;
  if (!openRaster(path, gdal, &ds, error)) {
    if (inputProblem(path).empty()) setError(error, path + ": unreadable image" + gdal.suffix());
    return false;
  }
  const int bands = GDALGetRasterCount(ds.get());
  GDALRasterBandH band = bands == 1 ? GDALGetRasterBand(ds.get(), 1) : nullptr;
  if (band == nullptr || GDALGetRasterDataType(band) != type) {
    setError(error, path + ": expected " + what + ", got " +
                        (band == nullptr ? std::string("no single band")
                                         : gdalTypeName(GDALGetRasterDataType(band))) +
                        " with " + std::to_string(bands) + " band(s)");
    return false;
  }
  const int image_rows = GDALGetRasterYSize(ds.get());
  const int image_cols = GDALGetRasterXSize(ds.get());
  if (image_rows != rows || image_cols != cols) {
    setError(error, path + ": wrong size " + std::to_string(image_rows) + " x " +
                        std::to_string(image_cols) + " (rows x cols), the sidecar says " +
                        std::to_string(rows) + " x " + std::to_string(cols));
    return false;
  }
  // The band's own no-data value is not the sidecar's: read the raw values.
  out->assign(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols), kNaNf);
  std::vector<double> values(static_cast<std::size_t>(cols));
  for (int r = 0; r < rows; ++r) {
    if (GDALRasterIO(band, GF_Read, 0, r, cols, 1, values.data(), cols, 1, GDT_Float64, 0, 0) !=
        CE_None) {
      setError(error,
               path + ": unreadable image: cannot read row " + std::to_string(r) + gdal.suffix());
      return false;
    }
    for (int c = 0; c < cols; ++c) {
      (*out)[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
             static_cast<std::size_t>(c)] = convert(values[static_cast<std::size_t>(c)]);
    }
  }
  return true;
}

// Reads the float32 TIFF: one Float32 band of rows x cols; non-finite = no data.
bool readTiff(const std::string& path, int rows, int cols, std::vector<float>* out,
              std::string* error) {
  return readSidecarImage(
      path, rows, cols, GDT_Float32, "a single-band float32 image",
      [](double v) { return std::isfinite(v) ? static_cast<float>(v) : kNaNf; }, out, error);
}

// Reads the 16-bit PNG: one UInt16 band of rows x cols, depth = value * scale + offset.
bool readPng(const std::string& path, int rows, int cols, double scale, double offset, int nodata,
             std::vector<float>* out, std::string* error) {
  return readSidecarImage(
      path, rows, cols, GDT_UInt16, "a single-band 16-bit image",
      [&](double v) {
        return static_cast<int>(v) == nodata ? kNaNf : static_cast<float>(v * scale + offset);
      },
      out, error);
}

// Vertical unit of a band -> metres per unit; 0 for a unit this loader does not know.
double verticalUnit_m(const std::string& unit) {
  const std::string u = lowerCase(unit);
  if (u.empty() || u == "m" || u == "metre" || u == "metres" || u == "meter" || u == "meters") {
    return 1.0;
  }
  if (u == "ft" || u == "foot" || u == "feet" || u == "international foot") return 0.3048;
  if (u == "us-ft" || u == "us survey foot" || u == "ftus") return 1200.0 / 3937.0;
  return 0.0;
}

// Picks the subdataset named `name` (the part after the last ':' of its GDAL name, or the whole
// name) of a container file (netCDF, HDF5); lists them when `name` is empty or not found.
bool openSubdataset(const std::string& path, const std::string& name, const GdalErrors& gdal,
                    GdalDataset* ds, std::string* error) {
  char** md = GDALGetMetadata(ds->get(), "SUBDATASETS");
  std::vector<std::string> names;
  for (int i = 1;; ++i) {
    const char* n = CSLFetchNameValue(md, ("SUBDATASET_" + std::to_string(i) + "_NAME").c_str());
    if (n == nullptr) break;
    names.emplace_back(n);
  }
  const auto shortName = [](const std::string& full) {
    const auto colon = full.find_last_of(':');
    return colon == std::string::npos ? full : full.substr(colon + 1);
  };
  for (const std::string& full : names) {
    if (name.empty() || !(full == name || shortName(full) == name)) continue;
    const std::string chosen = full;
    ds->reset(nullptr);
    return openRaster(chosen, gdal, ds, error);
  }
  std::string list;
  for (std::size_t i = 0; i < names.size() && i < 8; ++i) {
    list += (i == 0 ? "" : ", ") + shortName(names[i]);
  }
  if (names.size() > 8) list += ", ...";
  if (names.empty()) {
    setError(error, path + ": no raster band" +
                        (name.empty() ? std::string() : " and no subdataset '" + name + "'") +
                        gdal.suffix());
  } else if (name.empty()) {
    setError(error, path + ": holds " + std::to_string(names.size()) +
                        " rasters (subdatasets: " + list + "); name one (world.variable)");
  } else {
    setError(error, path + ": no subdataset '" + name + "' (it holds: " + list + ")");
  }
  return false;
}

// The horizontal metres per CRS unit, or 0 with `*error` set: a geographic, geocentric or
// otherwise unusable CRS. No CRS: the coordinates are taken as metres.
double horizontalUnit_m(const std::string& path, GDALDatasetH ds, std::string* error) {
  OGRSpatialReferenceH srs = GDALGetSpatialRef(ds);
  if (srs == nullptr) return 1.0;
  const char* crs_name = OSRGetName(srs);
  const std::string name = crs_name != nullptr ? crs_name : "unnamed";
  if (OSRIsGeographic(srs) != 0) {
    setError(error, path + ": geographic CRS '" + name +
                        "' (degrees): the simulator needs a projected CRS in metres; reproject "
                        "the grid first, e.g. gdalwarp -t_srs EPSG:<UTM zone> in out.tif");
    return 0.0;
  }
  if (OSRIsProjected(srs) == 0 && OSRIsLocal(srs) == 0) {
    setError(error, path + ": CRS '" + name + "' is neither projected nor local (only " +
                        "projected CRSs in linear units are supported)");
    return 0.0;
  }
  if (OSRIsProjected(srs) != 0) {
    // The geotransform's axes (traditional GIS order) must be East and North.
    int count = 0;
    const int* mapping = OSRGetDataAxisToSRSAxisMapping(srs, &count);
    for (int data_axis = 0; data_axis < 2 && mapping != nullptr && count >= 2; ++data_axis) {
      OGRAxisOrientation orientation = OAO_Other;
      if (OSRGetAxis(srs, "PROJCS", std::abs(mapping[data_axis]) - 1, &orientation) == nullptr) {
        continue;
      }
      const OGRAxisOrientation want = data_axis == 0 ? OAO_East : OAO_North;
      const bool flipped = mapping[data_axis] < 0;
      const bool ok = flipped
                          ? (want == OAO_East ? orientation == OAO_West : orientation == OAO_South)
                          : orientation == want;
      if (!ok) {
        setError(error, path + ": CRS '" + name +
                            "': its axes are not easting / northing (e.g. a south-oriented "
                            "CRS); reproject the grid to one that is");
        return 0.0;
      }
    }
  }
  const double unit = OSRGetLinearUnits(srs, nullptr);
  if (!(std::isfinite(unit) && unit > 0.0)) {
    setError(error, path + ": CRS '" + name + "' has no usable linear unit");
    return 0.0;
  }
  return unit;
}

}  // namespace

Bathymetry::Bathymetry(int rows, int cols, double cell_size_m, double x0_m, double y0_m,
                       std::vector<float> depth_m, std::string name)
    : name_(std::move(name)) {
  const bool ok = rows > 0 && cols > 0 && rows <= kMaxCellsPerSide && cols <= kMaxCellsPerSide &&
                  std::isfinite(cell_size_m) && cell_size_m > 0.0 && std::isfinite(x0_m) &&
                  std::isfinite(y0_m) &&
                  depth_m.size() == static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  if (!ok) return;  // an empty grid: every query is off the grid
  rows_ = rows;
  cols_ = cols;
  cell_size_m_ = cell_size_m;
  x0_m_ = x0_m;
  y0_m_ = y0_m;
  depth_m_ = std::move(depth_m);
  for (float& v : depth_m_) {
    if (!std::isfinite(v)) {
      v = kNaNf;  // +-inf are no data too
      continue;
    }
    const double d = static_cast<double>(v);
    if (std::isnan(min_depth_m_) || d < min_depth_m_) min_depth_m_ = d;
    if (std::isnan(max_depth_m_) || d > max_depth_m_) max_depth_m_ = d;
  }
}

namespace {
/// Why a grid's georeferencing cannot be used ("" when it can): its corners must be finite,
/// within kMaxGridCoordinate_m, and distinct (the cell size not lost to rounding).
std::string georeferenceProblem(int rows, int cols, double cell_m, double x_ll_m, double y_ll_m) {
  const double x_ur = x_ll_m + cols * cell_m;
  const double y_ur = y_ll_m + rows * cell_m;
  for (double v : {x_ll_m, y_ll_m, x_ur, y_ur}) {
    if (!std::isfinite(v) || std::fabs(v) > kMaxGridCoordinate_m) {
      std::ostringstream m;
      m << "the grid's corners (" << x_ll_m << ", " << y_ll_m << ") to (" << x_ur << ", " << y_ur
        << ") m lie beyond +/-" << kMaxGridCoordinate_m
        << " m (or are not finite): the cell size is lost to rounding there";
      return m.str();
    }
  }
  if (!(x_ur > x_ll_m && y_ur > y_ll_m))
    return "the grid has no extent (cell size lost to rounding)";
  return "";
}
}  // namespace

void Bathymetry::assign(int rows, int cols, double cell_size_m, double x_ll_m, double y_ll_m,
                        const BathymetryLoadOptions& options, std::vector<float> depth_m,
                        std::string name) {
  if (options.origin == BathymetryLoadOptions::Origin::kLowerLeft) {
    *this = Bathymetry(rows, cols, cell_size_m, 0.0, 0.0, std::move(depth_m), std::move(name));
    native_offset_m_ = core::Point2(-x_ll_m, -y_ll_m);
  } else {
    *this =
        Bathymetry(rows, cols, cell_size_m, x_ll_m, y_ll_m, std::move(depth_m), std::move(name));
  }
}

bool Bathymetry::loadSidecar(const std::string& yaml_path, const BathymetryLoadOptions& options,
                             Bathymetry* out, std::string* error) {
  if (out == nullptr) {
    setError(error, yaml_path + ": no output grid given");
    return false;
  }
  const std::string problem = inputProblem(yaml_path, " the sidecar");
  if (!problem.empty()) {
    setError(error, problem);
    return false;
  }
  YAML::Node loaded;
  try {
    std::string text;
    std::string read_error;
    if (!config::readInputFile(yaml_path, &text, &read_error)) {
      setError(error, read_error);
      return false;
    }
    loaded = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    setError(error, yaml_path + ": invalid YAML: " + e.what());
    return false;
  } catch (const std::exception& e) {  // std::bad_alloc
    setError(error, yaml_path + ": cannot read the sidecar: " + e.what());
    return false;
  }
  const YAML::Node root(loaded);
  if (!root.IsMap()) {
    setError(error, yaml_path + ": invalid sidecar: the top level must be a map");
    return false;
  }
  try {
    Sidecar sc;
    sc.name = stemOf(yaml_path);
    config::schema::Context ctx(yaml_path);
    (void)config::schema::check(sidecarSchema(&sc), root, "", &ctx);
    const auto fail = [&ctx](const std::string& key, const std::string& message) {
      ctx.error(ctx.markFor(key), key, message);
    };
    const auto joined = [&ctx]() {
      std::string all;
      for (const std::string& e : ctx.errors()) all += (all.empty() ? "" : "; ") + e;
      return all;
    };
    if (ctx.has("cell_size_m") && !ctx.failed("cell_size_m") && !(sc.cell_size_m > 0.0)) {
      fail("cell_size_m", "must be > 0");
    }
    if (!ctx.errors().empty()) {
      setError(error, joined());
      return false;
    }
    const int rows = sc.rows;
    const int cols = sc.cols;
    const double cell = sc.cell_size_m;
    const double x_ll = sc.x_ll;
    const double y_ll = sc.y_ll;
    std::string name = sc.name;
    // Optional consistency check: the upper-left origin, when given, must agree.
    if (ctx.has("origin_upper_left")) {
      const double height = static_cast<double>(rows) * cell;
      if (std::fabs(sc.x_ul - x_ll) > kOriginTolerance_m ||
          std::fabs(sc.y_ul - y_ll - height) > kOriginTolerance_m) {
        fail("origin_upper_left", "inconsistent with origin_lower_left + rows * cell_size_m");
        setError(error, joined());
        return false;
      }
    }
    const std::string dir = directoryOf(yaml_path);
    const std::string tiff_path = sc.tiff.empty() ? "" : dir + sc.tiff;
    const std::string png_path = sc.png.empty() ? "" : dir + sc.png;
    if (tiff_path.empty() && png_path.empty()) {
      fail("files", "names neither float32_tiff nor uint16_png");
      setError(error, joined());
      return false;
    }

    for (const std::string& image : {tiff_path, png_path}) {
      const std::string image_problem = image.empty() ? "" : inputProblem(image);
      if (!image_problem.empty() && fileExists(image)) {
        setError(error, image_problem + " (named in 'files' of " + yaml_path + ")");
        return false;
      }
    }
    std::vector<float> data;
    if (!tiff_path.empty() && fileExists(tiff_path)) {
      if (!readTiff(tiff_path, rows, cols, &data, error)) return false;
    } else if (!png_path.empty() && fileExists(png_path)) {
      for (const char* key : {"png_encoding.scale", "png_encoding.offset"}) {
        if (!ctx.has(key)) fail(key, "is required with a uint16_png");
      }
      if (ctx.has("png_encoding.scale") && !(sc.png_scale > 0.0)) {
        fail("png_encoding.scale", "must be > 0");
      }
      if (!ctx.errors().empty()) {
        setError(error, joined());
        return false;
      }
      if (!readPng(png_path, rows, cols, sc.png_scale, sc.png_offset, sc.png_nodata, &data,
                   error)) {
        return false;
      }
    } else {
      std::string missing;
      if (!tiff_path.empty()) missing = tiff_path;
      if (!png_path.empty()) missing += (missing.empty() ? "" : " and ") + png_path;
      setError(error, yaml_path + ": missing file: " + missing + " (named in 'files')");
      return false;
    }
    if (const std::string bad = georeferenceProblem(rows, cols, cell, x_ll, y_ll); !bad.empty()) {
      setError(error, yaml_path + ": " + bad);
      return false;
    }
    out->assign(rows, cols, cell, x_ll, y_ll, options, std::move(data), std::move(name));
    return true;
  } catch (const std::exception& e) {
    setError(error, yaml_path + ": invalid sidecar: " + e.what());
    return false;
  }
}

bool Bathymetry::loadAsc(const std::string& path, const BathymetryLoadOptions& options,
                         bool elevation, Bathymetry* out, std::string* error) {
  if (out == nullptr) {
    setError(error, path + ": no output grid given");
    return false;
  }
  const std::string problem = inputProblem(path);
  if (!problem.empty()) {
    setError(error, problem);
    return false;
  }
  std::ifstream in(path);
  if (!in) {
    setError(error, path + ": missing file (cannot open)");
    return false;
  }
  try {
    auto fail = [&](int line, const std::string& what) {
      setError(error, path + ":" + std::to_string(line) + ": " + what);
      return false;
    };
    double ncols = kNaN;
    double nrows = kNaN;
    double xll = kNaN;
    double yll = kNaN;
    bool x_centre = false;
    bool y_centre = false;
    double cell = kNaN;
    double nodata = kAscNoData;

    std::string line;
    int line_no = 0;
    std::vector<float> data;
    std::int64_t expected = -1;
    int data_start_line = 0;
    bool in_header = true;
    while (std::getline(in, line)) {
      ++line_no;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      std::istringstream tokens(line);
      std::string first;
      if (!(tokens >> first)) continue;  // blank line
      double probe = 0.0;
      if (in_header && !parseDouble(first, &probe)) {
        const std::string key = lowerCase(first);
        std::string value_token;
        double value = 0.0;
        if (!(tokens >> value_token) || !parseDouble(value_token, &value) ||
            !std::isfinite(value)) {
          return fail(line_no, "header key '" + first + "' needs a finite number");
        }
        std::string extra;
        if (tokens >> extra)
          return fail(line_no, "unexpected text after header key '" + first + "'");
        if (key == "ncols") {
          ncols = value;
        } else if (key == "nrows") {
          nrows = value;
        } else if (key == "xllcorner" || key == "xllcenter") {
          xll = value;
          x_centre = key == "xllcenter";
        } else if (key == "yllcorner" || key == "yllcenter") {
          yll = value;
          y_centre = key == "yllcenter";
        } else if (key == "cellsize") {
          cell = value;
        } else if (key == "nodata_value") {
          nodata = value;
        } else if (key == "dx" || key == "dy") {
          return fail(line_no, "'" + first + "': only square cells (cellsize) are supported");
        } else {
          return fail(line_no, "unknown header key '" + first + "'");
        }
        continue;
      }
      if (in_header) {
        in_header = false;
        data_start_line = line_no;
        const auto need = [&](double v, const char* key) {
          return std::isnan(v) ? fail(line_no, std::string("header lacks '") + key + "'") : true;
        };
        if (!need(ncols, "ncols") || !need(nrows, "nrows") || !need(xll, "xllcorner|xllcenter") ||
            !need(yll, "yllcorner|yllcenter") || !need(cell, "cellsize")) {
          return false;
        }
        if (ncols != std::floor(ncols) || nrows != std::floor(nrows) || ncols < 1 || nrows < 1 ||
            ncols > static_cast<double>(kMaxCellsPerSide) ||
            nrows > static_cast<double>(kMaxCellsPerSide)) {
          return fail(line_no, "ncols and nrows must be integers in [1, " +
                                   std::to_string(kMaxCellsPerSide) + "]");
        }
        if (!(cell > 0.0)) return fail(line_no, "cellsize must be > 0");
        expected = static_cast<std::int64_t>(ncols) * static_cast<std::int64_t>(nrows);
        if (expected > kMaxRasterCells) {
          return fail(line_no, "ncols x nrows = " + std::to_string(expected) + " cells, at most " +
                                   std::to_string(kMaxRasterCells));
        }
        // Grown as the values come: the header alone does not reserve 400 MB.
        data.reserve(static_cast<std::size_t>(std::min<std::int64_t>(expected, kAscReserveCells)));
      }
      // Data: re-read the whole line.
      std::istringstream values(line);
      std::string token;
      while (values >> token) {
        double v = 0.0;
        if (!parseDouble(token, &v)) return fail(line_no, "not a number: '" + token + "'");
        if (static_cast<std::int64_t>(data.size()) >= expected) {
          return fail(line_no, "more values than nrows x ncols = " + std::to_string(expected));
        }
        const bool no_data = !std::isfinite(v) || v == nodata;
        data.push_back(no_data ? kNaNf : static_cast<float>(elevation ? -v : v));
      }
    }
    if (in_header) return fail(line_no, "no data values after the header");
    if (static_cast<std::int64_t>(data.size()) != expected) {
      return fail(line_no, "only " + std::to_string(data.size()) + " values (data from line " +
                               std::to_string(data_start_line) +
                               "), expected nrows x ncols = " + std::to_string(expected));
    }
    const double x_ll = x_centre ? xll - 0.5 * cell : xll;
    const double y_ll = y_centre ? yll - 0.5 * cell : yll;
    if (const std::string bad =
            georeferenceProblem(static_cast<int>(nrows), static_cast<int>(ncols), cell, x_ll, y_ll);
        !bad.empty()) {
      return fail(data_start_line, bad);
    }
    out->assign(static_cast<int>(nrows), static_cast<int>(ncols), cell, x_ll, y_ll, options,
                std::move(data), stemOf(path));
    return true;
  } catch (const std::exception& e) {
    setError(error, path + ": cannot read: " + e.what());
    return false;
  }
}

bool Bathymetry::loadRaster(const std::string& path, const BathymetryLoadOptions& options,
                            Bathymetry* out, std::string* error) {
  if (out == nullptr) {
    setError(error, path + ": no output grid given");
    return false;
  }
  try {
    const GdalErrors gdal;
    GdalDataset ds;
    if (!openRaster(path, gdal, &ds, error)) return false;
    const bool container = GDALGetRasterCount(ds.get()) == 0;
    if (container || !options.subdataset.empty()) {
      if (!container) {
        // A single-variable file: the name must be that variable's.
        const char* var = GDALGetMetadataItem(GDALGetRasterBand(ds.get(), 1), "NETCDF_VARNAME", "");
        if (var == nullptr || options.subdataset != var) {
          setError(error, path + ": no subdataset '" + options.subdataset + "' (the file holds " +
                              "one raster" +
                              (var != nullptr ? std::string(", '") + var + "'" : "") +
                              "; leave world.variable out)");
          return false;
        }
      } else if (!openSubdataset(path, options.subdataset, gdal, &ds, error)) {
        return false;
      }
    }
    if (GDALGetRasterCount(ds.get()) < 1) {
      setError(error, path + ": no raster band");
      return false;
    }
    const std::int64_t cols = GDALGetRasterXSize(ds.get());
    const std::int64_t rows = GDALGetRasterYSize(ds.get());
    if (rows < 1 || cols < 1 || rows > kMaxCellsPerSide || cols > kMaxCellsPerSide ||
        rows * cols > kMaxRasterCells) {
      setError(error, path + ": absurd size " + std::to_string(rows) + " x " +
                          std::to_string(cols) + " (rows x cols): each side must be in [1, " +
                          std::to_string(kMaxCellsPerSide) + "] and rows x cols at most " +
                          std::to_string(kMaxRasterCells) + " cells");
      return false;
    }
    // Georeferencing: north-up, square cells.
    double gt[6] = {0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
    if (GDALGetGeoTransform(ds.get(), gt) != CE_None) {
      setError(error, path +
                          ": no georeferencing (geotransform): give a GeoTIFF, a world file "
                          "beside the image, or a sidecar .yaml (world.type: grid)");
      return false;
    }
    for (double g : gt) {
      if (!std::isfinite(g)) {
        setError(error, path + ": non-finite geotransform");
        return false;
      }
    }
    if (gt[2] != 0.0 || gt[4] != 0.0) {
      setError(error, path + ": rotated or sheared grid (geotransform terms " +
                          formatNumber(gt[2]) + ", " + formatNumber(gt[4]) +
                          "): only north-up grids are supported; warp it north-up first "
                          "(gdalwarp)");
      return false;
    }
    if (!(gt[1] > 0.0) || !(gt[5] < 0.0)) {
      setError(error, path + ": not north-up (pixel size " + formatNumber(gt[1]) + ", " +
                          formatNumber(gt[5]) +
                          "): columns must run west to east and rows north to south");
      return false;
    }
    if (std::fabs(gt[1] + gt[5]) > kSquareCellTolerance * gt[1]) {
      setError(error, path + ": non-square cells " + formatNumber(gt[1]) + " x " +
                          formatNumber(-gt[5]) +
                          " (width x height): resample to square cells first (gdalwarp -tr)");
      return false;
    }
    const double unit = horizontalUnit_m(path, ds.get(), error);
    if (!(unit > 0.0)) return false;

    GDALRasterBandH band = GDALGetRasterBand(ds.get(), 1);
    const char* unit_type = GDALGetRasterUnitType(band);
    const double vertical = verticalUnit_m(unit_type != nullptr ? unit_type : "");
    if (!(vertical > 0.0)) {
      setError(error, path + ": band 1 has the unknown unit '" + std::string(unit_type) +
                          "' (metres or feet expected)");
      return false;
    }
    int has_scale = 0;
    int has_offset = 0;
    const double scale = GDALGetRasterScale(band, &has_scale);
    const double offset = GDALGetRasterOffset(band, &has_offset);
    const double sign = options.values == BathymetryLoadOptions::Values::kElevation ? -1.0 : 1.0;
    const double factor = sign * vertical * (has_scale != 0 ? scale : 1.0);
    const double shift = sign * vertical * (has_offset != 0 ? offset : 0.0);

    std::vector<float> data(static_cast<std::size_t>(rows * cols), kNaNf);
    std::int64_t valid = 0;
    const auto store = [&](int r, const std::vector<double>& values) {
      for (std::int64_t c = 0; c < cols; ++c) {
        const double v = values[static_cast<std::size_t>(c)];
        if (std::isnan(v)) continue;
        const float d = static_cast<float>(v * factor + shift);
        if (!std::isfinite(d)) continue;
        data[static_cast<std::size_t>(r * cols + c)] = d;
        ++valid;
      }
    };
    // An ESRI ASCII grid without NODATA_value: the format's default, as loadAsc.
    const char* driver = GDALGetDriverShortName(GDALGetDatasetDriver(ds.get()));
    const double esri_nodata = kAscNoData;
    const bool asc = driver != nullptr && std::string(driver) == "AAIGrid";
    if (!readBandRows(path, band, static_cast<int>(rows), static_cast<int>(cols),
                      asc ? &esri_nodata : nullptr, gdal, store, error)) {
      return false;
    }
    if (valid == 0) {
      setError(error, path + ": band 1 holds no data (every cell is no data or not finite)");
      return false;
    }
    const double cell = gt[1] * unit;
    const double x_ll = gt[0] * unit;
    const double y_ll = (gt[3] + static_cast<double>(rows) * gt[5]) * unit;
    if (const std::string bad =
            georeferenceProblem(static_cast<int>(rows), static_cast<int>(cols), cell, x_ll, y_ll);
        !bad.empty()) {
      setError(error, path + ": " + bad);
      return false;
    }
    out->assign(static_cast<int>(rows), static_cast<int>(cols), cell, x_ll, y_ll, options,
                std::move(data), stemOf(path));
    return true;
  } catch (const std::exception& e) {  // std::bad_alloc
    setError(error, path + ": cannot load: " + e.what());
    return false;
  }
}

double Bathymetry::depth(const core::Point2& p) const noexcept {
  if (rows_ <= 0) return kNaN;
  // Continuous cell coordinates from the south-west corner [cells].
  const double u = (p.x() - x0_m_) / cell_size_m_;
  const double v = (p.y() - y0_m_) / cell_size_m_;
  const double cols = static_cast<double>(cols_);
  const double rows = static_cast<double>(rows_);
  if (!(u >= 0.0 && u <= cols && v >= 0.0 && v <= rows)) return kNaN;  // also NaN input
  // The containing cell (points on the east/north edge belong to the last cell).
  const int cc = std::min(static_cast<int>(u), cols_ - 1);
  const int cs = std::min(static_cast<int>(v), rows_ - 1);  // from the south
  // Between cell centres; within half a cell of the outer edge the clamp holds the edge value.
  const double fu = std::clamp(u - 0.5, 0.0, cols - 1.0);
  const double fv = std::clamp(v - 0.5, 0.0, rows - 1.0);
  const int c0 = std::min(static_cast<int>(fu), cols_ - 1);
  const int s0 = std::min(static_cast<int>(fv), rows_ - 1);
  const int c1 = std::min(c0 + 1, cols_ - 1);
  const int s1 = std::min(s0 + 1, rows_ - 1);
  const double tu = fu - static_cast<double>(c0);
  const double tv = fv - static_cast<double>(s0);
  const std::size_t stride = static_cast<std::size_t>(cols_);
  const auto value = [&](int col, int south_row) {
    return static_cast<double>(depth_m_[static_cast<std::size_t>(rows_ - 1 - south_row) * stride +
                                        static_cast<std::size_t>(col)]);
  };
  const double z00 = value(c0, s0);
  const double z10 = value(c1, s0);
  const double z01 = value(c0, s1);
  const double z11 = value(c1, s1);
  if (std::isnan(z00) || std::isnan(z10) || std::isnan(z01) || std::isnan(z11)) {
    return value(cc, cs);
  }
  const double south = z00 + (z10 - z00) * tu;
  const double north = z01 + (z11 - z01) * tu;
  return south + (north - south) * tv;
}

bool Bathymetry::isLand(const core::Point2& p) const noexcept { return std::isnan(depth(p)); }

core::Box2 Bathymetry::extent() const noexcept {
  return {x0_m_, y0_m_, x0_m_ + static_cast<double>(cols_) * cell_size_m_,
          y0_m_ + static_cast<double>(rows_) * cell_size_m_};
}

float Bathymetry::at(int row, int col) const noexcept {
  if (row < 0 || col < 0 || row >= rows_ || col >= cols_) return kNaNf;
  return depth_m_[static_cast<std::size_t>(row) * static_cast<std::size_t>(cols_) +
                  static_cast<std::size_t>(col)];
}

core::Point2 Bathymetry::cellCentre(int row, int col) const noexcept {
  return {x0_m_ + (static_cast<double>(col) + 0.5) * cell_size_m_,
          y0_m_ + (static_cast<double>(rows_ - row) - 0.5) * cell_size_m_};
}

double Bathymetry::minDepth_m() const noexcept { return min_depth_m_; }

double Bathymetry::maxDepth_m() const noexcept { return max_depth_m_; }

}  // namespace trench_finder::sim
