// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/sim/procedural_world.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "trench_finder/sim/sim_random.h"

namespace trench_finder::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
// max |P'(u)| of P(u) = (1 - u^2)^2, at u = 1 / sqrt(3).
const double kMaxDP = 8.0 / (3.0 * std::sqrt(3.0));
const double kUAtMaxDP = 1.0 / std::sqrt(3.0);
// Shares of max_slope_m_per_m: across trenches and on banks, and along a trench axis (the
// along-axis term is scaled by up to 1.5 on the inside of a bend: sqrt(0.8^2 + 0.375^2) < 0.9).
constexpr double kRadialShare = 0.8;
constexpr double kAlongShare = 0.25;
constexpr double kAxisStep_m = 10.0;
constexpr double kTrenchGap_m = 100.0;  // between two trenches' level lines
constexpr int kPlacementTries = 200;
constexpr double kIslandEdgeInset_m = 250.0;
constexpr double kIslandWobbleMax = 0.15;
// Coasts: the shore lies 40-80 m (+- 20 m) from each edge; its offset changes by at most
// 2 pi 20 / 400 m per m along the edge, so |grad(edge distance - offset)| <= 1.05.
constexpr double kShoreMax_m = 100.0;
constexpr double kShoreSlopeMax = 1.05;

// One random stream per part of the world.
enum Stream : std::uint64_t {
  kFloorStream = 1,
  kTextureStream = 2,
  kTrenchStream = 3,
  kCoastStream = 4,
  kIslandStream = 5
};

double smoothstep(double t) {
  const double u = std::clamp(t, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}

double profile(double u) {  // P(u)
  if (!(u < 1.0)) return 0.0;
  const double v = 1.0 - u * u;
  return v * v;
}

double maxAbsDP(double u) {  // max |P'| over [0, u]
  if (u >= kUAtMaxDP) return kMaxDP;
  return 4.0 * u * (1.0 - u * u);
}

double levelU(double ratio) {  // P(u) = ratio, ratio in (0, 1]
  return std::sqrt(std::max(0.0, 1.0 - std::sqrt(ratio)));
}

int drawCount(Random* rng, int lo, int hi) {
  if (hi <= lo) return lo;
  const int n = lo + static_cast<int>(rng->uniform() * static_cast<double>(hi - lo + 1));
  return std::min(n, hi);
}

double distanceToSegment(const core::Point2& p, const core::Point2& a, const core::Point2& b,
                         double* t_out) {
  const core::Point2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  *t_out = t;
  return (a + t * ab - p).norm();
}

double distanceToAxis(const core::Point2& p, const std::vector<core::Point2>& axis) {
  double best = kInf;
  double t = 0.0;
  for (std::size_t i = 0; i + 1 < axis.size(); ++i) {
    best = std::min(best, distanceToSegment(p, axis[i], axis[i + 1], &t));
  }
  if (axis.size() == 1) best = (p - axis[0]).norm();
  return best;
}

// The nominal-excess trench with its derived radius R (before placement).
struct TrenchDesign {
  double half_width_m = 0.0;
  double excess_m = 0.0;
  double radius_m = 0.0;
};

// Largest axis excess E for half width h whose radial slope stays within `slope`.
double largestExcess(double gap_m, double half_width_m, double slope) {
  const double target = half_width_m * slope / kMaxDP;  // f(E) = (G + E) u(G / (G + E)) <= target
  const auto f = [gap_m](double e) { return (gap_m + e) * levelU(gap_m / (gap_m + e)); };
  double lo = 0.0;
  double hi = 1.0;
  while (f(hi) < target && hi < 1e6) hi *= 2.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) <= target ? lo : hi) = mid;
  }
  return lo;
}

// E(s) of a trench: E_n with the saddles' dips.
double axisExcess(const ProceduralTrench& t, double s) {
  double e = t.axis_excess_m;
  for (const ProceduralSaddle& sd : t.saddles) {
    const double off = std::abs(s - sd.centre_s_m) - 0.5 * sd.flat_m;
    const double w = off <= 0.0 ? 1.0 : 1.0 - smoothstep(off / sd.ramp_m);
    e += (sd.axis_excess_m - t.axis_excess_m) * w;
  }
  return e;
}

core::Point2 axisPointAt(const std::vector<core::Point2>& axis, double s) {
  double acc = 0.0;
  for (std::size_t i = 0; i + 1 < axis.size(); ++i) {
    const double len = (axis[i + 1] - axis[i]).norm();
    if (s <= acc + len || i + 2 == axis.size()) {
      const double f = len > 0.0 ? std::clamp((s - acc) / len, 0.0, 1.0) : 0.0;
      return axis[i] + f * (axis[i + 1] - axis[i]);
    }
    acc += len;
  }
  return axis.front();
}

// A trench axis of `length_m` from the origin, heading `heading_rad`, curvature
// k(s) = k_max (a1 sin(2 pi s / l1 + p1) + a2 sin(2 pi s / l2 + p2)), a1 + a2 = 1.
std::vector<core::Point2> axisShape(Random* rng, double length_m, double max_curvature_per_m) {
  const double heading0 = rng->uniform(0.0, 2.0 * kPi);
  const double a1 = rng->uniform(0.3, 0.7);
  const double l1 = rng->uniform(400.0, 1200.0);
  const double l2 = rng->uniform(250.0, 700.0);
  const double p1 = rng->uniform(0.0, 2.0 * kPi);
  const double p2 = rng->uniform(0.0, 2.0 * kPi);
  std::vector<core::Point2> axis{core::Point2(0.0, 0.0)};
  double heading = heading0;
  double s = 0.0;
  while (s < length_m - 1e-9) {
    const double ds = std::min(kAxisStep_m, length_m - s);
    const double mid = s + 0.5 * ds;
    const double k = max_curvature_per_m * (a1 * std::sin(2.0 * kPi * mid / l1 + p1) +
                                            (1.0 - a1) * std::sin(2.0 * kPi * mid / l2 + p2));
    heading += 0.5 * k * ds;
    axis.push_back(axis.back() + ds * core::Point2(std::cos(heading), std::sin(heading)));
    heading += 0.5 * k * ds;
    s += ds;
  }
  return axis;
}

double axesGap(const ProceduralTrench& a, const ProceduralTrench& b) {
  double best = kInf;
  for (const core::Point2& p : a.axis_m) best = std::min(best, distanceToAxis(p, b.axis_m));
  return best;
}

// Saddles and pits along a placed trench.
void addSaddlesAndPits(Random* rng, const ProceduralWorldParams& prm, double gap_m,
                       double radial_slope, double along_slope, ProceduralTrench* t) {
  const double h = 0.5 * t->width_m;
  // Saddles: disjoint supports inside [h + 20, length - h - 20].
  const int saddles = drawCount(rng, prm.saddle_count_min, prm.saddle_count_max);
  for (int k = 0; k < saddles; ++k) {
    double magnitude = rng->uniform(0.1, 0.4);
    const bool below = rng->bernoulli(0.5);
    double excess = below ? magnitude : -magnitude;
    if (excess > t->axis_excess_m - 0.05) excess = -magnitude;  // a waist needs room below E_n
    const double flat = rng->uniform(0.0, 100.0);
    const double ramp = std::max(1.5 * (t->axis_excess_m - excess) / along_slope, h);
    const double half_support = 0.5 * flat + ramp;
    const double lo = h + 20.0 + half_support;
    const double hi = t->length_m - h - 20.0 - half_support;
    for (int tries = 0; tries < 50 && lo < hi; ++tries) {
      const double c = rng->uniform(lo, hi);
      bool clear = true;
      for (const ProceduralSaddle& o : t->saddles) {
        clear = clear && std::abs(c - o.centre_s_m) > half_support + 0.5 * o.flat_m + o.ramp_m;
      }
      if (clear) {
        t->saddles.push_back({c, flat, ramp, excess});
        break;
      }
    }
  }
  // Pits: bowls of radius rho = 0.7 h on the regular stretches.
  const double rho = 0.7 * h;
  const double trench_slope =
      (gap_m + t->axis_excess_m) * maxAbsDP(rho / t->radius_m) / t->radius_m;
  const double e_max = rho * (radial_slope - trench_slope) / kMaxDP;
  const int pits = drawCount(rng, prm.pit_count_min, prm.pit_count_max);
  for (int k = 0; k < pits && e_max > 0.05; ++k) {
    const double e = rng->uniform(0.5, 1.0) * e_max;
    for (int tries = 0; tries < 50; ++tries) {
      const double s = rng->uniform(0.0, t->length_m);
      bool clear = true;
      for (const ProceduralSaddle& o : t->saddles) {
        clear = clear && std::abs(s - o.centre_s_m) > rho + 20.0 + 0.5 * o.flat_m + o.ramp_m;
      }
      for (const ProceduralPit& o : t->pits) {
        clear = clear && std::abs(s - o.centre_s_m) > rho + o.radius_m;
      }
      if (clear) {
        t->pits.push_back({axisPointAt(t->axis_m, s), s, rho, e});
        break;
      }
    }
  }
}

struct Wave {
  double amplitude_m;
  double kx;
  double ky;
  double phase;
};

struct Shore {  // one coast: shore at c0 + a sin(2 pi t / l + p) from the edge
  double c0_m;
  double a_m;
  double l_m;
  double p;
  double g;  // gradient bound of (edge distance - shore offset)
};

struct IslandShape {
  ProceduralIsland island;
  double wobble;
  double k;
  double phase;
  double g;
};

std::string fieldError(const char* field, const std::string& problem) {
  return std::string(field) + ": " + problem;
}

}  // namespace

std::string checkProceduralWorldParams(const ProceduralWorldParams& p) {
  const auto positive = [](double v, double max) {
    return std::isfinite(v) && v > 0.0 && v <= max;
  };
  if (!positive(p.width_m, 1e6)) return fieldError("width_m", "must be in (0, 1e6]");
  if (!positive(p.height_m, 1e6)) return fieldError("height_m", "must be in (0, 1e6]");
  if (!positive(p.cell_size_m, 1e4)) return fieldError("cell_size_m", "must be in (0, 1e4]");
  if (p.width_m / p.cell_size_m > 46340.0 || p.height_m / p.cell_size_m > 46340.0) {
    return fieldError("cell_size_m", "gives more than 46340 cells along an edge");
  }
  if (!std::isfinite(p.level_m) || p.level_m <= 0.0) {
    return fieldError("level_m", "must be a positive depth");
  }
  if (!std::isfinite(p.roughness_m) || p.roughness_m < 0.0) {
    return fieldError("roughness_m", "must be >= 0");
  }
  if (!std::isfinite(p.floor_clearance_m) || p.floor_clearance_m < 0.0) {
    return fieldError("floor_clearance_m", "must be >= 0");
  }
  if (!std::isfinite(p.floor_depth_min_m) || !std::isfinite(p.floor_depth_max_m) ||
      p.floor_depth_min_m > p.floor_depth_max_m) {
    return fieldError("floor_depth_min_m", "must be <= floor_depth_max_m");
  }
  if (p.floor_depth_min_m <= p.roughness_m) {
    return fieldError("floor_depth_min_m", "must be deeper than roughness_m (the floor is water)");
  }
  const double cap = p.level_m - p.floor_clearance_m - p.roughness_m;
  if (cap <= p.roughness_m + 0.1) {
    std::ostringstream m;
    m << "leaves no floor: the floor must lie between " << p.roughness_m + 0.1
      << " m and level - floor_clearance_m - roughness_m = " << cap << " m";
    return fieldError("level_m", m.str());
  }
  if (!std::isfinite(p.max_slope_m_per_m) || p.max_slope_m_per_m <= 0.0 ||
      p.max_slope_m_per_m > 1.0) {
    return fieldError("max_slope_m_per_m", "must be in (0, 1]");
  }
  if (p.trench_count_min < 1 || p.trench_count_max < p.trench_count_min || p.trench_count_max > 8) {
    return fieldError("trench_count_min", "needs 1 <= trench_count_min <= trench_count_max <= 8");
  }
  if (!positive(p.trench_width_min_m, 1e5) || !positive(p.trench_width_max_m, 1e5) ||
      p.trench_width_min_m > p.trench_width_max_m) {
    return fieldError("trench_width_min_m", "needs 0 < trench_width_min_m <= trench_width_max_m");
  }
  if (!positive(p.trench_length_min_m, 1e6) || !positive(p.trench_length_max_m, 1e6) ||
      p.trench_length_min_m > p.trench_length_max_m) {
    return fieldError("trench_length_min_m",
                      "needs 0 < trench_length_min_m <= trench_length_max_m");
  }
  if (p.saddle_count_min < 0 || p.saddle_count_max < p.saddle_count_min ||
      p.saddle_count_max > 10) {
    return fieldError("saddle_count_min", "needs 0 <= saddle_count_min <= saddle_count_max <= 10");
  }
  if (p.pit_count_min < 0 || p.pit_count_max < p.pit_count_min || p.pit_count_max > 10) {
    return fieldError("pit_count_min", "needs 0 <= pit_count_min <= pit_count_max <= 10");
  }
  if (!std::isfinite(p.feature_margin_m) || p.feature_margin_m < 0.0 ||
      2.0 * p.feature_margin_m >= std::min(p.width_m, p.height_m)) {
    return fieldError("feature_margin_m", "must be >= 0 and leave room inside the domain");
  }
  if (p.island_count_min < 0 || p.island_count_max < p.island_count_min ||
      p.island_count_max > 20) {
    return fieldError("island_count_min", "needs 0 <= island_count_min <= island_count_max <= 20");
  }
  if (!positive(p.island_radius_min_m, 1e5) || !positive(p.island_radius_max_m, 1e5) ||
      p.island_radius_min_m > p.island_radius_max_m) {
    return fieldError("island_radius_min_m",
                      "needs 0 < island_radius_min_m <= island_radius_max_m");
  }
  if (!std::isfinite(p.island_centre_clearance_m) || p.island_centre_clearance_m < 0.0) {
    return fieldError("island_centre_clearance_m", "must be >= 0");
  }
  return "";
}

ProceduralWorld makeProceduralWorld(const ProceduralWorldParams& prm, std::uint64_t seed) {
  ProceduralWorld out;
  if (!checkProceduralWorldParams(prm).empty()) return out;
  const double level = prm.level_m;
  const double radial_slope = kRadialShare * prm.max_slope_m_per_m;
  const double along_slope = kAlongShare * prm.max_slope_m_per_m;
  const double bank_slope = kRadialShare * prm.max_slope_m_per_m;

  // Floor and texture.
  Random floor_rng(seed, kFloorStream);
  const double cap = level - prm.floor_clearance_m - prm.roughness_m;
  const double fmax = std::min(prm.floor_depth_max_m, cap);
  const double fmin = std::min(prm.floor_depth_min_m, fmax);
  const double floor_m = fmin + floor_rng.uniform() * (fmax - fmin);
  const double gap_m = level - floor_m;
  out.layout.floor_depth_m = floor_m;
  Random texture_rng(seed, kTextureStream);
  std::array<Wave, 4> waves{};
  double weight_sum = 0.0;
  for (Wave& w : waves) {
    const double dir = texture_rng.uniform(0.0, 2.0 * kPi);
    const double k = 2.0 * kPi / texture_rng.uniform(150.0, 600.0);
    w = {texture_rng.uniform(0.5, 1.0), k * std::cos(dir), k * std::sin(dir),
         texture_rng.uniform(0.0, 2.0 * kPi)};
    weight_sum += w.amplitude_m;
  }
  for (Wave& w : waves) w.amplitude_m *= prm.roughness_m / weight_sum;

  // Trenches.
  Random trench_rng(seed, kTrenchStream);
  const int trench_count = drawCount(&trench_rng, prm.trench_count_min, prm.trench_count_max);
  for (int n = 0; n < trench_count; ++n) {
    TrenchDesign d;
    d.half_width_m = 0.5 * trench_rng.uniform(prm.trench_width_min_m, prm.trench_width_max_m);
    d.excess_m = trench_rng.uniform(0.4, 0.8) * largestExcess(gap_m, d.half_width_m, radial_slope);
    d.radius_m = d.half_width_m / levelU(gap_m / (gap_m + d.excess_m));
    // The axis keeps feature_margin_m inside the domain, and with coasts far enough that the
    // bank is deeper than the level where the level line passes (no bank cuts the trench).
    const double inset = std::max(
        prm.feature_margin_m,
        prm.coasts ? kShoreMax_m + kShoreSlopeMax * prm.level_m / bank_slope + d.half_width_m + 10.0
                   : 0.0);
    const core::Box2 box{inset, inset, prm.width_m - inset, prm.height_m - inset};
    double length = trench_rng.uniform(prm.trench_length_min_m, prm.trench_length_max_m);
    bool placed = false;
    for (int round = 0; round < 20 && !placed; ++round) {
      for (int tries = 0; tries < kPlacementTries && !placed; ++tries) {
        std::vector<core::Point2> axis = axisShape(&trench_rng, length, 1.0 / (1.5 * d.radius_m));
        double minx = kInf, maxx = -kInf, miny = kInf, maxy = -kInf;
        for (const core::Point2& p : axis) {
          minx = std::min(minx, p.x());
          maxx = std::max(maxx, p.x());
          miny = std::min(miny, p.y());
          maxy = std::max(maxy, p.y());
        }
        const double ox0 = box.west_m - minx;
        const double ox1 = box.east_m - maxx;
        const double oy0 = box.south_m - miny;
        const double oy1 = box.north_m - maxy;
        const double ux = trench_rng.uniform();
        const double uy = trench_rng.uniform();
        if (ox0 > ox1 || oy0 > oy1) continue;
        const core::Point2 offset(ox0 + ux * (ox1 - ox0), oy0 + uy * (oy1 - oy0));
        ProceduralTrench t;
        for (core::Point2& p : axis) p += offset;
        t.axis_m = std::move(axis);
        t.length_m = length;
        t.width_m = 2.0 * d.half_width_m;
        t.axis_excess_m = d.excess_m;
        t.radius_m = d.radius_m;
        bool clear = true;
        for (const ProceduralTrench& o : out.layout.trenches) {
          clear = clear && axesGap(t, o) >= d.half_width_m + 0.5 * o.width_m + kTrenchGap_m;
        }
        if (!clear) continue;
        addSaddlesAndPits(&trench_rng, prm, gap_m, radial_slope, along_slope, &t);
        out.layout.trenches.push_back(std::move(t));
        placed = true;
      }
      // Only the first trench must exist: it is shortened until it fits the box.
      if (!placed && n > 0) break;
      length *= 0.85;
    }
  }

  // Coasts.
  out.layout.coasts = prm.coasts;
  std::array<Shore, 4> shores{};  // west, east, south, north
  if (prm.coasts) {
    Random coast_rng(seed, kCoastStream);
    for (Shore& s : shores) {
      s.c0_m = coast_rng.uniform(40.0, 80.0);
      s.a_m = coast_rng.uniform(0.0, 20.0);
      s.l_m = coast_rng.uniform(400.0, 900.0);
      s.p = coast_rng.uniform(0.0, 2.0 * kPi);
      const double slope = 2.0 * kPi * s.a_m / s.l_m;
      s.g = std::sqrt(1.0 + slope * slope);
    }
  }

  // Islands.
  const double bank_reach_m = (floor_m + prm.roughness_m) / bank_slope;
  std::vector<IslandShape> islands;
  if (prm.islands) {
    Random island_rng(seed, kIslandStream);
    const int count = drawCount(&island_rng, prm.island_count_min, prm.island_count_max);
    const core::Point2 centre(0.5 * prm.width_m, 0.5 * prm.height_m);
    for (int n = 0; n < count; ++n) {
      IslandShape is;
      is.island.radius_m = island_rng.uniform(prm.island_radius_min_m, prm.island_radius_max_m);
      is.wobble = island_rng.uniform(0.0, kIslandWobbleMax);
      is.k = island_rng.bernoulli(0.5) ? 2.0 : 3.0;
      is.phase = island_rng.uniform(0.0, 2.0 * kPi);
      const double tangential = is.wobble * is.k / (1.0 - is.wobble);
      is.g = std::sqrt(1.0 + tangential * tangential);
      const double extent = is.island.radius_m * (1.0 + is.wobble);
      const double x0 = kIslandEdgeInset_m;
      const double x1 = prm.width_m - kIslandEdgeInset_m;
      const double y0 = kIslandEdgeInset_m;
      const double y1 = prm.height_m - kIslandEdgeInset_m;
      for (int tries = 0; tries < 500 && x0 < x1 && y0 < y1; ++tries) {
        const core::Point2 c(island_rng.uniform(x0, x1), island_rng.uniform(y0, y1));
        bool clear = (c - centre).norm() >= prm.island_centre_clearance_m + extent;
        for (const ProceduralTrench& t : out.layout.trenches) {
          clear = clear &&
                  distanceToAxis(c, t.axis_m) >= t.radius_m + extent * is.g + bank_reach_m + 10.0;
        }
        for (const IslandShape& o : islands) {
          clear = clear && (c - o.island.centre_m).norm() >=
                               extent + o.island.radius_m * (1.0 + o.wobble) + 50.0;
        }
        if (clear) {
          is.island.centre_m = c;
          islands.push_back(is);
          out.layout.islands.push_back(is.island);
          break;
        }
      }
    }
  }

  // The grid.
  const int cols = std::max(1, static_cast<int>(std::ceil(prm.width_m / prm.cell_size_m - 1e-6)));
  const int rows = std::max(1, static_cast<int>(std::ceil(prm.height_m / prm.cell_size_m - 1e-6)));
  const auto centreOf = [&](int r, int c) {
    return core::Point2((static_cast<double>(c) + 0.5) * prm.cell_size_m,
                        (static_cast<double>(rows - r) - 0.5) * prm.cell_size_m);
  };
  std::vector<double> water(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const core::Point2 p = centreOf(r, c);
      double texture = 0.0;
      for (const Wave& w : waves) {
        texture += w.amplitude_m * std::sin(w.kx * p.x() + w.ky * p.y() + w.phase);
      }
      water[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
            static_cast<std::size_t>(c)] = floor_m + texture;
    }
  }
  for (const ProceduralTrench& t : out.layout.trenches) {
    double minx = kInf, maxx = -kInf, miny = kInf, maxy = -kInf;
    for (const core::Point2& p : t.axis_m) {
      minx = std::min(minx, p.x());
      maxx = std::max(maxx, p.x());
      miny = std::min(miny, p.y());
      maxy = std::max(maxy, p.y());
    }
    const int c0 = std::max(0, static_cast<int>(std::floor((minx - t.radius_m) / prm.cell_size_m)));
    const int c1 =
        std::min(cols - 1, static_cast<int>(std::ceil((maxx + t.radius_m) / prm.cell_size_m)));
    const int r0 =
        std::max(0, static_cast<int>(std::floor(rows - (maxy + t.radius_m) / prm.cell_size_m)) - 1);
    const int r1 = std::min(
        rows - 1, static_cast<int>(std::ceil(rows - (miny - t.radius_m) / prm.cell_size_m)) + 1);
    std::vector<double> seg_s(t.axis_m.size(), 0.0);
    for (std::size_t i = 1; i < t.axis_m.size(); ++i) {
      seg_s[i] = seg_s[i - 1] + (t.axis_m[i] - t.axis_m[i - 1]).norm();
    }
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const core::Point2 p = centreOf(r, c);
        double best = kInf;
        double s = 0.0;
        for (std::size_t i = 0; i + 1 < t.axis_m.size(); ++i) {
          double f = 0.0;
          const double dist = distanceToSegment(p, t.axis_m[i], t.axis_m[i + 1], &f);
          if (dist < best) {
            best = dist;
            s = seg_s[i] + f * (seg_s[i + 1] - seg_s[i]);
          }
        }
        if (!(best < t.radius_m)) continue;
        double depth = floor_m + (gap_m + axisExcess(t, s)) * profile(best / t.radius_m);
        for (const ProceduralPit& pit : t.pits) {
          depth += pit.extra_depth_m * profile((p - pit.centre_m).norm() / pit.radius_m);
        }
        double& w = water[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
                          static_cast<std::size_t>(c)];
        w = std::max(w, depth);
      }
    }
  }

  std::vector<float> depth(water.size());
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const core::Point2 p = centreOf(r, c);
      double shore_m = kInf;  // distance to the nearest shore (bank metres), <= 0 on land
      if (prm.coasts) {
        const std::array<std::pair<double, double>, 4> edge = {{{p.x(), p.y()},
                                                                {prm.width_m - p.x(), p.y()},
                                                                {p.y(), p.x()},
                                                                {prm.height_m - p.y(), p.x()}}};
        for (std::size_t j = 0; j < 4; ++j) {
          const Shore& s = shores[j];
          const double offset = s.c0_m + s.a_m * std::sin(2.0 * kPi * edge[j].second / s.l_m + s.p);
          shore_m = std::min(shore_m, (edge[j].first - offset) / s.g);
        }
      }
      for (const IslandShape& is : islands) {
        const core::Point2 v = p - is.island.centre_m;
        const double theta = std::atan2(v.y(), v.x());
        const double radius =
            is.island.radius_m * (1.0 + is.wobble * std::sin(is.k * theta + is.phase));
        shore_m = std::min(shore_m, (v.norm() - radius) / is.g);
      }
      const std::size_t i = static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
                            static_cast<std::size_t>(c);
      depth[i] = shore_m <= 0.0 ? static_cast<float>(kNaN)
                                : static_cast<float>(std::min(water[i], bank_slope * shore_m));
    }
  }
  out.bathymetry = Bathymetry(rows, cols, prm.cell_size_m, 0.0, 0.0, std::move(depth),
                              "procedural_" + std::to_string(seed));
  return out;
}

}  // namespace trench_finder::sim
