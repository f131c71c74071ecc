// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/sim/charles_basin.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace trench_finder::sim {
namespace {

// Domain [m]: x = East 0..2200, y = North 0..1800.
constexpr double kWidth_m = 2200.0;
constexpr double kHeight_m = 1800.0;
// [m] Land (no data) where the distance to the domain edge is below this.
constexpr double kLandBand_m = 60.0;
// [m] Width of the banks: depth rises smoothly from 0 at the land edge to the floor.
constexpr double kBankWidth_m = 120.0;

// Main trench: a Gaussian ridge (in depth) around a gently curved axis running WSW -> ENE.
constexpr std::array<std::array<double, 2>, 4> kMainAxis_m = {
    {{{520.0, 690.0}}, {{800.0, 735.0}}, {{1100.0, 855.0}}, {{1380.0, 925.0}}}};
constexpr double kMainAmplitude_m = 6.0;
// [m] Gaussian width: the 7 m contour (floor 4 m) lies w * sqrt(ln 2) ~= 75 m from the axis.
constexpr double kMainWidth_m = 90.0;

// North-east trench: two Gaussian bowls with a saddle between them.
struct Pit {
  double x_m;
  double y_m;
  double amplitude_m;
  double width_m;
};
constexpr std::array<Pit, 2> kPits = {{{1380.0, 1380.0, 5.0, 100.0}, {1570.0, 1295.0, 5.0, 100.0}}};

// Floor texture: a few fixed sines, +-0.15 m at most, faded out near the trenches.
struct Wave {
  double amplitude_m;
  double kx_rad_per_m;
  double ky_rad_per_m;
  double phase_rad;
};
constexpr std::array<Wave, 3> kTexture = {
    {{0.06, 0.0131, 0.0047, 0.3}, {0.05, -0.0061, 0.0173, 1.7}, {0.04, 0.0229, 0.0197, 4.1}}};

double smoothstep(double t) {
  const double u = std::clamp(t, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}

double distanceToSegment(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax;
  const double dy = by - ay;
  const double len2 = dx * dx + dy * dy;
  const double t =
      len2 > 0.0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / len2, 0.0, 1.0) : 0.0;
  const double ex = px - (ax + t * dx);
  const double ey = py - (ay + t * dy);
  return std::sqrt(ex * ex + ey * ey);
}

double distanceToMainAxis(double x, double y) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < kMainAxis_m.size(); ++i) {
    d = std::min(d, distanceToSegment(x, y, kMainAxis_m[i][0], kMainAxis_m[i][1],
                                      kMainAxis_m[i + 1][0], kMainAxis_m[i + 1][1]));
  }
  return d;
}

// Depth [m] at (x, y); NaN on land.
double basinDepth(double x, double y, double floor_m) {
  const double edge = std::min({x, kWidth_m - x, y, kHeight_m - y});
  if (edge < kLandBand_m) return std::numeric_limits<double>::quiet_NaN();
  const double bank = smoothstep((edge - kLandBand_m) / kBankWidth_m);

  const double dm = distanceToMainAxis(x, y) / kMainWidth_m;
  const double main = kMainAmplitude_m * std::exp(-dm * dm);
  double pits = 0.0;
  for (const Pit& pit : kPits) {
    const double ux = (x - pit.x_m) / pit.width_m;
    const double uy = (y - pit.y_m) / pit.width_m;
    pits += pit.amplitude_m * std::exp(-(ux * ux + uy * uy));
  }
  // Texture fades where the trenches are more than ~0.15 m deep, so it does not bend the 7 m line.
  const double trench = main + pits;
  const double fade = std::exp(-(trench / 0.3) * (trench / 0.3));
  double texture = 0.0;
  for (const Wave& w : kTexture) {
    texture += w.amplitude_m * std::sin(w.kx_rad_per_m * x + w.ky_rad_per_m * y + w.phase_rad);
  }
  return bank * (floor_m + texture * fade) + trench;
}

}  // namespace

Bathymetry makeCharlesBasin(const CharlesBasinParams& params) {
  const double cell = params.cell_size_m;
  if (!(cell > 0.0) || !std::isfinite(cell) || !std::isfinite(params.floor_depth_m)) {
    return Bathymetry();
  }
  // Whole cells covering the domain (1e-6 slack so that 1800 / 10 gives exactly 180).
  const int cols = std::max(1, static_cast<int>(std::ceil(kWidth_m / cell - 1e-6)));
  const int rows = std::max(1, static_cast<int>(std::ceil(kHeight_m / cell - 1e-6)));
  std::vector<float> depth(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
  for (int r = 0; r < rows; ++r) {
    const double y = (static_cast<double>(rows - r) - 0.5) * cell;
    for (int c = 0; c < cols; ++c) {
      const double x = (static_cast<double>(c) + 0.5) * cell;
      depth[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
            static_cast<std::size_t>(c)] =
          static_cast<float>(basinDepth(x, y, params.floor_depth_m));
    }
  }
  return Bathymetry(rows, cols, cell, 0.0, 0.0, std::move(depth), "charles_basin_synthetic");
}

}  // namespace trench_finder::sim
