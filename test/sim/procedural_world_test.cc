// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/sim/procedural_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "trench_finder/core/grid_geometry.h"
#include "trench_finder/sim/contour.h"

namespace trench_finder::sim {
namespace {

constexpr core::Box2 kZone{200.0, 200.0, 2000.0, 1600.0};  // the core's default search zone

// How many seeds a many-seed test draws: all of them in optimised builds; a tenth (at least 5)
// in sanitizer builds, where one generated world takes seconds (200 seeds took over 10 min of
// CI). Every property is still asserted on every world drawn.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr std::uint64_t seeds(std::uint64_t n) { return n / 10 < 5 ? (n < 5 ? n : 5) : n / 10; }
#else
constexpr std::uint64_t seeds(std::uint64_t n) { return n; }
#endif

bool identical(const Bathymetry& a, const Bathymetry& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && a.data().size() == b.data().size() &&
         std::memcmp(a.data().data(), b.data().data(), a.data().size() * sizeof(float)) == 0;
}

// Steepest slope [m/m] between 4- and 8-neighbour cell centres, both in water.
double maxGridSlope(const Bathymetry& b) {
  double worst = 0.0;
  const double cell = b.cellSize_m();
  for (int r = 0; r < b.rows(); ++r) {
    for (int c = 0; c < b.cols(); ++c) {
      const double z = b.at(r, c);
      if (!std::isfinite(z)) continue;
      const int dr[] = {0, 1, 1, 1};
      const int dc[] = {1, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        const int rr = r + dr[k];
        const int cc = c + dc[k];
        if (rr >= b.rows() || cc < 0 || cc >= b.cols()) continue;
        const double w = b.at(rr, cc);
        if (!std::isfinite(w)) continue;
        const double dist = (dr[k] != 0 && dc[k] != 0) ? cell * std::sqrt(2.0) : cell;
        worst = std::max(worst, std::abs(w - z) / dist);
      }
    }
  }
  return worst;
}

double lengthInZone(const std::vector<Polyline>& lines) {
  double total = 0.0;
  for (const Polyline& l : lines) {
    for (std::size_t i = 1; i < l.size(); ++i) {
      if (kZone.contains(0.5 * (l[i] + l[i - 1]))) total += (l[i] - l[i - 1]).norm();
    }
  }
  return total;
}

double distanceToAxis(const core::Point2& p, const std::vector<core::Point2>& axis) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < axis.size(); ++i) {
    const core::Point2 ab = axis[i + 1] - axis[i];
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - axis[i]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (axis[i] + t * ab - p).norm());
  }
  return best;
}

// Distance [m] from `from` along `dir` to where the (bilinear) depth first falls below the
// level; NaN when it never does within `max_m`.
double distanceToLevel(const Bathymetry& b, const core::Point2& from, const core::Point2& dir,
                       double level, double max_m) {
  double prev = b.depth(from) - level;
  for (double t = 0.5; t <= max_m; t += 0.5) {
    const double cur = b.depth(from + t * dir) - level;
    if (!std::isfinite(cur)) return std::numeric_limits<double>::quiet_NaN();
    if (prev >= 0.0 && cur < 0.0) return t - 0.5 + 0.5 * prev / (prev - cur);
    prev = cur;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// Widths at the level measured across each trench's regular stretches (away from the caps
// and saddles), every 50 m of axis.
struct WidthSample {
  double measured_m;
  double design_m;
};
std::vector<WidthSample> measureWidths(const ProceduralWorld& w, double level) {
  std::vector<WidthSample> out;
  for (const ProceduralTrench& t : w.layout.trenches) {
    const double h = 0.5 * t.width_m;
    double s = 0.0;
    for (std::size_t i = 1; i + 1 < t.axis_m.size(); ++i) {
      s += (t.axis_m[i] - t.axis_m[i - 1]).norm();
      if (i % 5 != 0 || s < h + 20.0 || s > t.length_m - h - 20.0) continue;
      bool regular = true;
      for (const ProceduralSaddle& sd : t.saddles) {
        regular = regular && std::abs(s - sd.centre_s_m) > 0.5 * sd.flat_m + sd.ramp_m + h + 20.0;
      }
      if (!regular) continue;
      const core::Point2 tangent = (t.axis_m[i + 1] - t.axis_m[i - 1]).normalized();
      const core::Point2 normal(-tangent.y(), tangent.x());
      const double left = distanceToLevel(w.bathymetry, t.axis_m[i], normal, level, 400.0);
      const double right = distanceToLevel(w.bathymetry, t.axis_m[i], -normal, level, 400.0);
      out.push_back({left + right, t.width_m});
    }
  }
  return out;
}

TEST(ProceduralWorld, GivenSameParamsAndSeedThenGridIsBitIdentical) {
  const ProceduralWorld a = makeProceduralWorld({}, 42);
  const ProceduralWorld b = makeProceduralWorld({}, 42);
  ASSERT_EQ(a.bathymetry.rows(), 180);
  ASSERT_EQ(a.bathymetry.cols(), 220);
  EXPECT_TRUE(identical(a.bathymetry, b.bathymetry));
  EXPECT_EQ(a.bathymetry.name(), "procedural_42");
}

TEST(ProceduralWorld, GivenDifferentSeedsThenWorldsDiffer) {
  std::vector<ProceduralWorld> worlds;
  for (std::uint64_t seed = 1; seed <= seeds(8); ++seed)
    worlds.push_back(makeProceduralWorld({}, seed));
  for (std::size_t i = 0; i < worlds.size(); ++i) {
    for (std::size_t j = i + 1; j < worlds.size(); ++j) {
      EXPECT_FALSE(identical(worlds[i].bathymetry, worlds[j].bathymetry)) << i + 1 << " " << j + 1;
    }
  }
}

TEST(ProceduralWorld, GivenManySeedsThenSlopesStayWithinTheCap) {
  double worst = 0.0;
  for (std::uint64_t seed = 1; seed <= seeds(60); ++seed) {
    const ProceduralWorld w = makeProceduralWorld({}, seed);
    const double s = maxGridSlope(w.bathymetry);
    EXPECT_LE(s, 0.1 + 1e-3) << "seed " << seed;
    worst = std::max(worst, s);
  }
  // The cap is used, not just respected: trenches and banks are steep somewhere.
  EXPECT_GT(worst, 0.06);
  ProceduralWorldParams steep;
  steep.max_slope_m_per_m = 0.05;
  for (std::uint64_t seed = 1; seed <= seeds(10); ++seed) {
    EXPECT_LE(maxGridSlope(makeProceduralWorld(steep, seed).bathymetry), 0.05 + 1e-3);
  }
}

TEST(ProceduralWorld, GivenManySeedsThenFloorIsDrawnInRangeAndStaysShallowOfTheLevel) {
  double lo = 1e9;
  double hi = -1e9;
  const ProceduralWorldParams p;
  const double cap = p.level_m - p.floor_clearance_m - p.roughness_m;
  for (std::uint64_t seed = 1; seed <= seeds(200); ++seed) {
    const ProceduralWorld w = makeProceduralWorld(p, seed);
    const double f = w.layout.floor_depth_m;
    ASSERT_GE(f, 2.0) << seed;
    ASSERT_LE(f, std::min(6.0, cap)) << seed;
    lo = std::min(lo, f);
    hi = std::max(hi, f);
    if (seed > 20) continue;
    // Away from every trench the bottom is floor + texture or shallower (banks).
    const Bathymetry& b = w.bathymetry;
    int far_cells = 0;
    for (int r = 0; r < b.rows(); r += 3) {
      for (int c = 0; c < b.cols(); c += 3) {
        const double z = b.at(r, c);
        if (!std::isfinite(z)) continue;
        bool far = true;
        for (const ProceduralTrench& t : w.layout.trenches) {
          far = far && distanceToAxis(b.cellCentre(r, c), t.axis_m) >= t.radius_m;
        }
        if (!far) continue;
        ++far_cells;
        ASSERT_LE(z, f + p.roughness_m + 1e-4) << "seed " << seed;
        ASSERT_LE(z, p.level_m - p.floor_clearance_m + 1e-4) << "seed " << seed;
      }
    }
    EXPECT_GT(far_cells, 500) << seed;
  }
  EXPECT_LT(lo, 2.0 + 0.2);  // the whole range is drawn
  EXPECT_GT(hi, cap - 0.2);
}

TEST(ProceduralWorld, GivenManySeedsThenTrenchWidthsAtTheLevelAreInRange) {
  int samples = 0;
  double narrowest = 1e9;
  double widest = 0.0;
  for (std::uint64_t seed = 1; seed <= seeds(60); ++seed) {
    const ProceduralWorld w = makeProceduralWorld({}, seed);
    ASSERT_GE(w.layout.trenches.size(), 1u);
    ASSERT_LE(w.layout.trenches.size(), 3u);
    for (const WidthSample& s : measureWidths(w, 7.0)) {
      ++samples;
      ASSERT_TRUE(std::isfinite(s.measured_m)) << "seed " << seed;
      EXPECT_NEAR(s.measured_m, s.design_m, 5.0) << "seed " << seed;
      EXPECT_GE(s.measured_m, 60.0 - 5.0) << "seed " << seed;
      EXPECT_LE(s.measured_m, 200.0 + 5.0) << "seed " << seed;
      narrowest = std::min(narrowest, s.measured_m);
      widest = std::max(widest, s.measured_m);
    }
  }
  // About ten width samples per world (measured: 134 over 6 worlds, > 500 over 60); the floor
  // scales with the worlds drawn so a sanitizer build, which draws a tenth, checks the same rate.
  EXPECT_GT(samples, 8 * static_cast<int>(seeds(60)));
  EXPECT_LT(narrowest, 80.0);
  EXPECT_GT(widest, 180.0);
}

TEST(ProceduralWorld, GivenTwoHundredSeedsThenTheLevelHasAContourInsideTheMostlyWetZone) {
  const core::GridGeometry zone_grid(kZone, 10.0);
  for (std::uint64_t seed = 1; seed <= seeds(200); ++seed) {
    const ProceduralWorld w = makeProceduralWorld({}, seed);
    const double inside = lengthInZone(contourLines(w.bathymetry, 7.0));
    EXPECT_GT(inside, 300.0) << "seed " << seed;
    const std::vector<std::uint8_t> cells = contourCells(w.bathymetry, zone_grid, 7.0);
    EXPECT_GT(std::count(cells.begin(), cells.end(), 1), 30) << "seed " << seed;
    // Mostly water: land (islands) covers < 5 % of the zone.
    int land = 0;
    int all = 0;
    for (int i = 0; i < zone_grid.cellCount(); ++i) {
      ++all;
      if (w.bathymetry.isLand(zone_grid.cellCentre(zone_grid.cellOf(i)))) ++land;
    }
    EXPECT_LT(land, all / 20) << "seed " << seed;
  }
}

TEST(ProceduralWorld, GivenSaddlesAndPitsThenTheAxisDepthsAreWhereTheLayoutSays) {
  int splits = 0;
  int waists = 0;
  int pits = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const ProceduralWorld w = makeProceduralWorld({}, seed);
    for (const ProceduralTrench& t : w.layout.trenches) {
      const double regular = 7.0 + t.axis_excess_m;
      for (const ProceduralSaddle& s : t.saddles) {
        // The axis point at the saddle's centre, by arc length.
        double acc = 0.0;
        core::Point2 p = t.axis_m.front();
        for (std::size_t i = 1; i < t.axis_m.size(); ++i) {
          acc += (t.axis_m[i] - t.axis_m[i - 1]).norm();
          if (acc >= s.centre_s_m) {
            p = t.axis_m[i];
            break;
          }
        }
        const double z = w.bathymetry.depth(p);
        EXPECT_NEAR(z, 7.0 + s.axis_excess_m, 0.05) << "seed " << seed;
        if (s.axis_excess_m < 0.0) {
          ++splits;
          EXPECT_LT(z, 7.0) << "seed " << seed;
        } else {
          ++waists;
          EXPECT_GT(z, 7.0) << "seed " << seed;
        }
      }
      for (const ProceduralPit& pit : t.pits) {
        ++pits;
        // Bilinear sampling on 10 m cells flattens a bowl of ~20 m radius a little.
        const double z = w.bathymetry.depth(pit.centre_m);
        EXPECT_GE(z, regular + 0.5 * pit.extra_depth_m) << "seed " << seed;
        EXPECT_LE(z, regular + pit.extra_depth_m + 0.01) << "seed " << seed;
        EXPECT_GT(pit.extra_depth_m, 0.05);
      }
    }
  }
  EXPECT_GT(splits, 5);
  EXPECT_GT(waists, 5);
  EXPECT_GT(pits, 60);
}

TEST(ProceduralWorld, GivenCoastsAndIslandsThenLandWhereAskedAndNoneOtherwise) {
  int with_islands = 0;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const ProceduralWorld w = makeProceduralWorld({}, seed);
    const Bathymetry& b = w.bathymetry;
    // Coasts: land on every edge of the domain.
    EXPECT_TRUE(std::isnan(b.at(0, b.cols() / 2)));
    EXPECT_TRUE(std::isnan(b.at(b.rows() - 1, b.cols() / 3)));
    EXPECT_TRUE(std::isnan(b.at(b.rows() / 2, 0)));
    EXPECT_TRUE(std::isnan(b.at(b.rows() / 3, b.cols() - 1)));
    if (!w.layout.islands.empty()) ++with_islands;
    for (const ProceduralIsland& is : w.layout.islands) {
      EXPECT_TRUE(b.isLand(is.centre_m)) << "seed " << seed;
      EXPECT_TRUE(kZone.contains(is.centre_m));
      // The zone centre stays water.
      EXPECT_FALSE(b.isLand(core::Point2(1100.0, 900.0)));
    }
  }
  EXPECT_GE(with_islands, 45);
  ProceduralWorldParams bare;
  bare.coasts = false;
  bare.islands = false;
  for (std::uint64_t seed = 1; seed <= seeds(10); ++seed) {
    const ProceduralWorld w = makeProceduralWorld(bare, seed);
    EXPECT_TRUE(w.layout.islands.empty());
    EXPECT_EQ(std::count_if(w.bathymetry.data().begin(), w.bathymetry.data().end(),
                            [](float v) { return std::isnan(v); }),
              0);
    // Switching islands and coasts off leaves the trenches as drawn.
    const ProceduralWorld full = makeProceduralWorld({}, seed);
    ASSERT_EQ(full.layout.trenches.size(), w.layout.trenches.size());
    EXPECT_EQ(full.layout.trenches.front().axis_m, w.layout.trenches.front().axis_m);
  }
}

TEST(ProceduralWorld, GivenOtherLevelsThenEverythingFollowsTheLevel) {
  for (const double level : {3.0, 20.0}) {
    ProceduralWorldParams p;
    p.level_m = level;
    for (std::uint64_t seed = 1; seed <= seeds(30); ++seed) {
      const ProceduralWorld w = makeProceduralWorld(p, seed);
      ASSERT_GT(w.bathymetry.rows(), 0) << level;
      EXPECT_LE(w.layout.floor_depth_m, level - p.floor_clearance_m - p.roughness_m + 1e-9);
      EXPECT_GT(lengthInZone(contourLines(w.bathymetry, level)), 300.0)
          << "level " << level << " seed " << seed;
      EXPECT_LE(maxGridSlope(w.bathymetry), 0.1 + 1e-3) << "level " << level << " seed " << seed;
      for (const WidthSample& s : measureWidths(w, level)) {
        EXPECT_NEAR(s.measured_m, s.design_m, 5.0) << "level " << level << " seed " << seed;
      }
    }
  }
}

TEST(ProceduralWorld, GivenNarrowRangesThenDrawsStayInThem) {
  ProceduralWorldParams p;
  p.trench_count_min = 3;
  p.trench_count_max = 3;
  p.trench_width_min_m = 100.0;
  p.trench_width_max_m = 120.0;
  p.floor_depth_min_m = 4.0;
  p.floor_depth_max_m = 4.5;
  p.islands = false;
  int three = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const ProceduralWorld w = makeProceduralWorld(p, seed);
    EXPECT_GE(w.layout.floor_depth_m, 4.0);
    EXPECT_LE(w.layout.floor_depth_m, 4.5);
    EXPECT_LE(w.layout.trenches.size(), 3u);
    if (w.layout.trenches.size() == 3) ++three;
    for (const ProceduralTrench& t : w.layout.trenches) {
      EXPECT_GE(t.width_m, 100.0);
      EXPECT_LE(t.width_m, 120.0);
    }
    for (const WidthSample& s : measureWidths(w, 7.0)) EXPECT_NEAR(s.measured_m, s.design_m, 5.0);
  }
  EXPECT_GE(three, 15);  // three trenches fit in most worlds (every seed: a count over 20)
}

TEST(ProceduralWorld, GivenInvalidParamsThenTheFieldIsNamedAndTheGridIsEmpty) {
  ProceduralWorldParams p;
  p.floor_depth_min_m = 5.0;
  p.floor_depth_max_m = 4.0;
  EXPECT_EQ(checkProceduralWorldParams(p).rfind("floor_depth_min_m:", 0), 0u);
  EXPECT_EQ(makeProceduralWorld(p, 1).bathymetry.rows(), 0);
  p = {};
  p.level_m = 1.0;  // no room for a floor 1 m shallower than the level
  EXPECT_EQ(checkProceduralWorldParams(p).rfind("level_m:", 0), 0u);
  p = {};
  p.trench_count_max = 0;
  EXPECT_EQ(checkProceduralWorldParams(p).rfind("trench_count_min:", 0), 0u);
  p = {};
  p.feature_margin_m = 1000.0;
  EXPECT_EQ(checkProceduralWorldParams(p).rfind("feature_margin_m:", 0), 0u);
  EXPECT_EQ(checkProceduralWorldParams({}), "");
}

}  // namespace
}  // namespace trench_finder::sim
