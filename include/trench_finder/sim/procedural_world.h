// Copyright 2026 trench_finder developers. Apache-2.0.
//
// A procedural, SYNTHETIC world generator: from a parameter set and a seed,
// a basin with 1-3 meandering trenches (pits and saddles along them), coasts
// and islands, every part built relative to one contour level (the level
// the mission judges, 7 m by default). The same parameters and seed always
// give the same grid, bit for bit (sim::Random streams only, no clock, no
// std:: distributions); different seeds give different worlds.
//
// Construction (src/sim/procedural_world.cc; x = East, y = North, metres;
// depths sampled at the cell centres, row 0 = north, as Bathymetry; L = the
// level, S = max_slope_m_per_m, every random draw from
// Random(seed, stream) with one stream per part, so that switching islands
// off leaves the trenches as they were):
//  - Floor: one depth F drawn uniformly in [floor_depth_min_m,
//    floor_depth_max_m], both first capped at L - floor_clearance_m -
//    roughness_m so that the floor, texture included, stays at least
//    floor_clearance_m shallower than the level: no contour at the level
//    away from trenches. Texture: four plane sines (random direction,
//    wavelength 150-600 m, phase), amplitudes summing to roughness_m.
//  - Trenches (count drawn in [trench_count_min, trench_count_max]): each a
//    smooth random curve (the axis, 10 m steps, heading integrated from a
//    curvature that is a sum of two sines, |curvature| <= 1 / (1.5 R)) of
//    length drawn in [trench_length_min_m, trench_length_max_m], placed so
//    that every axis point lies >= feature_margin_m inside the domain (and,
//    with coasts, >= 100 m + 1.05 L / (0.8 S) + half the width + 10 m, so
//    that the coast's bank is deeper than L wherever the trench's level line
//    passes) and its level line keeps >= 100 m from every other trench's
//    (200 placements per try; a trench that does not fit is dropped, the
//    first is shortened by 15 % per try until it fits). Depth across the
//    axis, d the
//    distance to the axis (round caps at its ends), s the arc length of the
//    nearest axis point:
//        T = F + (G + E(s)) * P(d / R),  P(u) = (1 - u^2)^2 (u < 1), else 0,
//    G = L - F, so T = L where P = G / (G + E): the width at the level,
//    drawn in [trench_width_min_m, trench_width_max_m], sets R for the
//    trench's nominal axis excess E_n (how far the axis lies below L):
//    E_n is 0.4-0.8 of the largest excess whose radial slope
//    (G + E) * max|P'| / R stays within 0.8 S (max|P'| = 8 / (3 sqrt 3)).
//    Narrow trenches over a shallow floor are therefore shallow: with
//    S = 0.1, a 60 m wide trench over a 2 m floor lies < 0.8 m below 7 m.
//  - Saddles (saddle_count_min..max per trench): stretches where E(s) falls
//    from E_n to E_s = +-(0.1..0.4) m (a random sign; a waist needs E_n above
//    E_s + 0.05 m, else it becomes a split): the axis lies just
//    below the level (the loop pinches to a waist) or just above it (the
//    loop splits in two). E(s) ramps (smoothstep) over max(1.5 (E_n - E_s)
//    / (0.25 S), half the width) metres, so the slope along the axis stays
//    <= 0.25 S.
//  - Pits (pit_count_min..max per trench): bowls on the trench floor,
//    depth e * P(r / rho) added, rho = 0.7 * the half width, centred on the
//    axis away from saddles, so they deepen the trench without moving its
//    level line; e is 0.5-1 of what the slope budget leaves.
//  - Coasts (`coasts`): per domain edge a shore line 40-80 m from the edge
//    (+- up to 20 m, a sine along the edge), land (NaN) beyond it; banks
//    deepen from 0 m at the shore at 0.8 S (the min over the four edges).
//  - Islands (`islands`; count in [island_count_min, island_count_max]):
//    wobbly discs of radius island_radius_min_m..max_m, land inside, banks
//    at 0.8 S, centres >= 250 m inside the domain, clear of every trench's
//    influence (R) by the bank's reach and of the domain centre by
//    island_centre_clearance_m (so a mission may start at the centre of the
//    zone for any seed); an island that does not fit is dropped.
//  - Depth = min(banks, max(floor + texture, each trench with its pits));
//    land where the banks reach 0 m. max/min keep every slope within S.
// With the default parameters (2200 x 1800 m, margin 300 m) every trench's
// level line lies inside the default search zone [200..2000 E] x
// [200..1600 N], which is water apart from the islands.
// Invalid parameters (checkProceduralWorldParams) give an empty grid.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "trench_finder/core/geometry.h"
#include "trench_finder/sim/bathymetry.h"

namespace trench_finder::sim {

struct ProceduralWorldParams {
  double width_m = 2200.0;    ///< domain East extent (x in [0, width])
  double height_m = 1800.0;   ///< domain North extent (y in [0, height])
  double cell_size_m = 10.0;  ///< the grid covers ceil(width / cell) x ceil(height / cell) cells
  double level_m = 7.0;       ///< the contour level everything is built around
  double floor_depth_min_m = 2.0;  ///< basin floor drawn in [min, max] (after the clearance cap)
  double floor_depth_max_m = 6.0;
  double floor_clearance_m = 1.0;  ///< floor + texture stays this much shallower than level_m
  double roughness_m = 0.15;       ///< peak amplitude of the floor texture
  double max_slope_m_per_m = 0.1;  ///< steepest bottom slope anywhere (banks, trenches)
  int trench_count_min = 1;
  int trench_count_max = 3;
  double trench_width_min_m = 60.0;  ///< width at level_m of the trench's regular stretches
  double trench_width_max_m = 200.0;
  double trench_length_min_m = 600.0;  ///< axis length
  double trench_length_max_m = 1400.0;
  int saddle_count_min = 0;  ///< per trench
  int saddle_count_max = 2;
  int pit_count_min = 1;  ///< per trench
  int pit_count_max = 3;
  double feature_margin_m = 300.0;  ///< trench axes keep this far inside the domain edges
  bool coasts = true;
  bool islands = true;
  int island_count_min = 1;
  int island_count_max = 3;
  double island_radius_min_m = 30.0;
  double island_radius_max_m = 90.0;
  double island_centre_clearance_m = 250.0;  ///< islands' land keeps this far from the centre
};

/// "" when the parameters are usable, else "<field>: <problem>" (the field named as in
/// ProceduralWorldParams, which mission files use as their keys).
[[nodiscard]] std::string checkProceduralWorldParams(const ProceduralWorldParams& params);

/// The layout the generator drew (for tests, reports and documentation).
struct ProceduralSaddle {
  double centre_s_m = 0.0;     ///< arc length along the axis
  double flat_m = 0.0;         ///< length at E_s
  double ramp_m = 0.0;         ///< length of each ramp from E_n to E_s
  double axis_excess_m = 0.0;  ///< E_s: axis depth - level (negative: above the level)
};
struct ProceduralPit {
  core::Point2 centre_m{0.0, 0.0};
  double centre_s_m = 0.0;
  double radius_m = 0.0;       ///< rho
  double extra_depth_m = 0.0;  ///< e, below the trench floor
};
struct ProceduralTrench {
  std::vector<core::Point2> axis_m;  ///< 10 m steps (the last step may be shorter)
  double length_m = 0.0;
  double width_m = 0.0;        ///< at the level, on the regular stretches
  double axis_excess_m = 0.0;  ///< E_n: axis depth - level on the regular stretches
  double radius_m = 0.0;       ///< R: the trench reaches the floor this far from the axis
  std::vector<ProceduralSaddle> saddles;
  std::vector<ProceduralPit> pits;
};
struct ProceduralIsland {
  core::Point2 centre_m{0.0, 0.0};
  double radius_m = 0.0;  ///< mean shore radius (the shore wobbles by up to 15 %)
};
struct ProceduralLayout {
  double floor_depth_m = 0.0;
  std::vector<ProceduralTrench> trenches;
  std::vector<ProceduralIsland> islands;
  bool coasts = false;
};

struct ProceduralWorld {
  Bathymetry bathymetry;  ///< named "procedural_<seed>"; empty when the parameters are invalid
  ProceduralLayout layout;
};

[[nodiscard]] ProceduralWorld makeProceduralWorld(const ProceduralWorldParams& params,
                                                  std::uint64_t seed);

}  // namespace trench_finder::sim
