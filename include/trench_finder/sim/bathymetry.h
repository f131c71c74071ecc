// Copyright 2026 trench_finder developers. Apache-2.0.
//
// A bathymetry grid: depth [m, positive down] on square cells, NaN = no data
// (land). Ground truth of the simulator only: no behavior ever sees it.
//
// Frame: the core frame (x = East, y = North, metres; see
// core/geometry.h). A grid loaded from georeferenced files (a sidecar, an
// ESRI ASCII grid, any GDAL raster) can keep its native coordinates (e.g.
// UTM) or be shifted so that its lower-left corner is (0, 0)
// (LoadOptions::origin).
//
// depth() interpolates bilinearly between cell centres; where one of the
// four neighbours is no data it falls back to the value of the cell that
// contains the point (NaN if that is no data). Within half a cell of the
// outer edge the value is held at the edge cells' (no extrapolation); the
// outer edge itself is on the grid. Outside the grid: NaN.
//
// Real-time safe: depth(), isLand() and the accessors are allocation-free
// and noexcept. Construction and the loaders allocate; the loaders never
// throw (errors are returned with a message naming the file). Every file a
// loader reads must be a regular file: a folder, a FIFO or a device is an
// error naming it (config/input_file.h), never a blocked read.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "trench_finder/core/geometry.h"

namespace trench_finder::sim {

struct BathymetryLoadOptions {
  enum class Origin { kNative, kLowerLeft };
  Origin origin = Origin::kLowerLeft;
  /// loadRaster: what band 1 holds. kDepth: depth, positive down (the sidecar's
  /// convention); kElevation: height, negative below the datum (depth = -value).
  enum class Values { kDepth, kElevation };
  Values values = Values::kDepth;
  /// loadRaster: in a file of several rasters (netCDF or HDF5 variables: GDAL
  /// subdatasets), the one to load, by name (e.g. "elevation"); empty: the only one.
  std::string subdataset;
};

class Bathymetry {
 public:
  Bathymetry() = default;
  /// `depth_m` is row-major with row 0 = the NORTH edge, col 0 = the west
  /// edge (the layout of the shared data files); `x0_m, y0_m` is the
  /// lower-left (south-west) outer corner. Non-finite values are stored as
  /// NaN (no data). Invalid arguments (rows or cols < 1 or > 46340, a
  /// non-positive or non-finite cell size, a non-finite corner, or
  /// depth_m.size() != rows * cols) give an empty grid (0 x 0, every query
  /// off the grid).
  Bathymetry(int rows, int cols, double cell_size_m, double x0_m, double y0_m,
             std::vector<float> depth_m, std::string name = "");

  /// Loads NAME.yaml and the float32 TIFF it names (else its 16-bit PNG; both
  /// read through GDAL), in the format of shared/data/bathymetry/README.md. Keys used: rows,
  /// cols, cell_size_m, origin_lower_left.{x,y}, files.{float32_tiff,
  /// uint16_png} (relative to the sidecar's folder), png_encoding.{scale,
  /// offset} and nodata.uint16_png (default 65535) for the PNG, name
  /// (default: the file stem), origin_upper_left (optional; checked against
  /// origin_lower_left + rows * cell). Other keys are descriptive and
  /// ignored. The TIFF is used when its file exists (an unreadable or
  /// mis-sized TIFF is an error, not a reason to fall back); the PNG only
  /// when the TIFF is not named or not present. False with `*error`
  /// naming the file (and key) and the problem; `*out` is then unchanged.
  [[nodiscard]] static bool loadSidecar(const std::string& yaml_path,
                                        const BathymetryLoadOptions& options, Bathymetry* out,
                                        std::string* error);
  /// Loads an ESRI ASCII grid (.asc: ncols, nrows, xllcorner|xllcenter,
  /// yllcorner|yllcenter, cellsize, NODATA_value; keys in any case, NODATA
  /// default -9999; an unknown key is an error). Rows are listed north
  /// first. *llcenter is the centre of the south-west cell (the corner is
  /// half a cell further south-west). Values are taken as depth, positive
  /// down, unless `elevation` is true (then depth = -value). At most 46340
  /// cells a side and 10^8 cells (as loadRaster). False with
  /// `*error` = "FILE:LINE: problem"; `*out` is then unchanged.
  [[nodiscard]] static bool loadAsc(const std::string& path, const BathymetryLoadOptions& options,
                                    bool elevation, Bathymetry* out, std::string* error);

  /// Loads band 1 of any raster GDAL reads (GeoTIFF, ESRI ASCII .asc, netCDF,
  /// BAG, ...; docs/MISSIONS.md "Bathymetry files"). The geotransform gives the
  /// cell size and the lower-left corner: it must be north-up (no rotation,
  /// rows north to south, columns west to east) with square cells (relative
  /// tolerance 1e-6). A projected or local CRS in any linear unit is converted
  /// to metres (x = easting, y = northing); no CRS: the coordinates are taken
  /// as metres; a geographic CRS (degrees) is an error. The band's no-data
  /// value, its mask and non-finite values are no data (NaN); its scale,
  /// offset and unit (metres or feet) apply, then options.values' sign. At
  /// most 46340 cells a side and 10^8 cells. False with `*error` naming the
  /// file and the problem (missing, unreadable, no georeferencing, rotated,
  /// non-square, geographic, too large, no valid cell); `*out` is then
  /// unchanged. Name: the file stem.
  [[nodiscard]] static bool loadRaster(const std::string& path,
                                       const BathymetryLoadOptions& options, Bathymetry* out,
                                       std::string* error);

  [[nodiscard]] double depth(const core::Point2& p) const noexcept;
  /// True where there is no data (land) or the point is off the grid.
  [[nodiscard]] bool isLand(const core::Point2& p) const noexcept;

  [[nodiscard]] int rows() const noexcept { return rows_; }
  [[nodiscard]] int cols() const noexcept { return cols_; }
  [[nodiscard]] double cellSize_m() const noexcept { return cell_size_m_; }
  [[nodiscard]] core::Box2 extent() const noexcept;
  /// Value of cell (row from the north edge, col from the west edge); NaN = no data.
  [[nodiscard]] float at(int row, int col) const noexcept;
  /// Centre of cell (row, col) in the grid's frame.
  [[nodiscard]] core::Point2 cellCentre(int row, int col) const noexcept;
  [[nodiscard]] const std::vector<float>& data() const noexcept { return depth_m_; }
  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  /// Extremes over the valid cells (computed at construction); NaN when there are none.
  [[nodiscard]] double minDepth_m() const noexcept;
  [[nodiscard]] double maxDepth_m() const noexcept;
  /// Metres to add to native coordinates to get this grid's frame (non-zero after kLowerLeft).
  [[nodiscard]] core::Point2 nativeOffset_m() const noexcept { return native_offset_m_; }

 private:
  // Builds the grid from a loaded lower-left corner, applying options.origin.
  void assign(int rows, int cols, double cell_size_m, double x_ll_m, double y_ll_m,
              const BathymetryLoadOptions& options, std::vector<float> depth_m, std::string name);

  int rows_ = 0;
  int cols_ = 0;
  double cell_size_m_ = 1.0;
  double x0_m_ = 0.0;
  double y0_m_ = 0.0;
  std::vector<float> depth_m_;
  std::string name_;
  core::Point2 native_offset_m_{0.0, 0.0};
  double min_depth_m_ = std::numeric_limits<double>::quiet_NaN();
  double max_depth_m_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace trench_finder::sim
