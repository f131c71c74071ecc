// Copyright 2026 trench_finder developers. Apache-2.0.
//
// A deterministic, SYNTHETIC stand-in for the paper's Charles River basin
// (Bennett & Leonard 2000, Fig. 2), the bundled default world. It is not
// real bathymetry: it is built to match the paper's narrative and Table I.
//  - Domain 0..2200 m East x 0..1800 m North at 10 m; land (no data) in a
//    band around the edge, banks shoaling towards it; basin floor ~4 m.
//  - The search zone [200..2000 E] x [200..1600 N] is water.
//  - The main trench: an elongated, gently curved trench whose 7 m contour
//    is one closed loop of 2.0 to 2.5 km passing within ~50 m of
//    [800N, 700E] (core point (700, 800)).
//  - The north-east trench: two pits joined by a saddle a little deeper than
//    7 m, so that one 7 m loop with a waist goes round both (the paper's
//    vehicle "migrated from the first trench to the second"), in the north-east of the
//    zone, reachable from [1650N, 900E] by a spiral search.
// The same parameters always give the same grid, bit for bit.
//
// Construction (src/sim/charles_basin.cc; x = East, y = North, metres), with
// depths sampled at the cell centres (row 0 = north, as Bathymetry):
//  - land (NaN) where the distance to the domain edge is < 60 m; banks
//    rise smoothly (smoothstep) from 0 m at the land edge to the floor over
//    120 m, so the zone (>= 200 m from every edge) is all floor or trench;
//  - main trench: floor + 6 m * exp(-(d / 90 m)^2), d = distance to the
//    axis polyline (520, 690) (800, 735) (1100, 855) (1380, 925); its 7 m
//    line lies ~75 m from the axis: one loop of ~2.26 km that passes ~5 m
//    from (700, 800), where the depth is ~6.7 m (just outside the edge);
//  - north-east trench: two Gaussian bowls, 5 m amplitude, 100 m width, at
//    (1380, 1380) and (1570, 1295): one 7 m loop round both with a waist,
//    saddle ~7.5 m (measured by test/sim/charles_basin_test.cc);
//  - texture: three fixed sines (<= +-0.15 m in sum) on the floor, faded
//    out where the trenches deepen it, so the 7 m lines are unaffected.
// With the default parameters the zone is >= 3.85 m deep everywhere.
// An invalid cell size (<= 0 or not finite) gives an empty grid.
#pragma once

#include "trench_finder/sim/bathymetry.h"

namespace trench_finder::sim {

struct CharlesBasinParams {
  double cell_size_m =
      10.0;  ///< the domain is covered by ceil(2200 / cell) x ceil(1800 / cell) cells
  double floor_depth_m = 4.0;  ///< basin floor away from trenches and banks
};

[[nodiscard]] Bathymetry makeCharlesBasin(const CharlesBasinParams& params = {});

}  // namespace trench_finder::sim
