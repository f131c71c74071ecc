# Issue 11: the behaviors on 100 generated worlds (config/missions/procedural.yaml with world
# seeds 1-100: 1-3 trenches 60-200 m wide at 7 m, pits, saddles, floor 2-6 m, coasts, islands),
# one random start per world 200-1000 m from the world's true 7 m contour, simulation seed 1,
# 10 h. Each world's start is shared by every behavior. A behavior is one line under
# axes.behavior (a name and its mission overrides).
# Run: build/default/trench_finder_batch --sweep config/sweeps/procedural.yaml --jobs 2
# (docs/SWEEPS.md). Measured at the tracker's three hole-filling rules (medians over the 100 worlds; first detection over the
# runs that detected; tracking rate: tracking_rate_cells_per_h, docs/METRICS.md), with the
# library's defaults for the predictive tracker (hole filling, 200 m search laps, the shallow-water
# defaults) and the paper's planner and search (Table I's ~99 m laps) for trench_finder:
#   paper planner: first detection 1.13 h (1 never), coverage 5 h 0.29, 10 h 0.61, 0 grounded,
#                  29.2 contour cells/h; from 500-700 m (14 runs) 2.21 h;
#   predictive:    0.72 h (1 never), 0.95, 0.97, 0 grounded, 117.1 cells/h; 1.27 h;
#   lawnmower:     3.47 h (28 never), 0.00, 0.04, 0 grounded, 4.1 cells/h.
# Before those rules (far candidates wait for the holes, direct hole crossing, one retry; fe7b0db):
# 0.73 h, 0.95, 0.97, 114.0 cells/h. Before the tracker's repeat-detection rule and the 15 m lost distance (67cb284), predictive:
# 0.72 h, 0.94, 0.96, 117.1 cells/h. Before the hole filling and the 200 m laps (ddfde64): 1.13 h, 0.81, 0.93, 119.9
# cells/h; before the shallow-water defaults (e071e43): 1.30 h; 0.28 / 0.79 / 0.00 at 5 h;
# 1 / 2 / 2 grounded.
# 300 runs in 1m05s on 2 threads.
name: procedural
description: >-
  The paper's planner vs the predictive tracker vs a lawnmower survey on 100 generated worlds, one random start each
  200-1000 m from the 7 m contour, 10 h, perfect navigation.
missions:
  gen: {mission: config/missions/procedural.yaml, world_seeds: {first: 1, count: 100}}
duration_s: 36000            # 10 h
coverage_step_h: 0.1
starts:
  mode: random
  count: 1
  seed: 7
  min_depth_m: 1.5           # in water, off the coast and island banks
  min_contour_distance_m: 200
  max_contour_distance_m: 1000
seeds: [1]
axes:
  behavior:
    trench_finder: {behavior.overrides.planner.tracking: paper, behavior.overrides.search.feature_size_m: 0}  # the paper's planner and search
    predictive: {}                           # the library default (planner.tracking: predictive)
    lawnmower: {behavior.overrides.adaptive.kind: lawnmower}
