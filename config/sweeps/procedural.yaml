# Issue 11: the behaviors on 100 generated worlds (config/missions/procedural.yaml with world
# seeds 1-100: 1-3 trenches 60-200 m wide at 7 m, pits, saddles, floor 2-6 m, coasts, islands),
# one random start per world 200-1000 m from the world's true 7 m contour, simulation seed 1,
# 10 h. Each world's start is shared by every behavior. A behavior is one line under
# axes.behavior (a name and its mission overrides).
# Run: build/default/trench_finder_batch --sweep config/sweeps/procedural.yaml --jobs 2
# (docs/SWEEPS.md). Measured at e071e43 (medians over the 100 worlds; first detection over the
# runs that detected; tracking rate: tracking_rate_cells_per_h, docs/METRICS.md):
#   paper planner: first detection 1.30 h (1 never), coverage 5 h 0.28, 10 h 0.59, 1 grounded,
#                  29.8 contour cells/h, 0.9 reached in 1 world;
#   predictive:    1.30 h (1 never), 0.79, 0.93, 2 grounded, 118.9 cells/h, 0.9 in 92;
#   lawnmower:     3.71 h (25 never), 0.00, 0.045, 2 grounded, 4.2 cells/h, 0.9 in none.
# 300 runs in 3m49s on 2 threads (machine shared, load ~7).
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
    trench_finder: {behavior.overrides.planner.tracking: paper}  # the paper's planner
    predictive: {}                           # the library default (planner.tracking: predictive)
    lawnmower: {behavior.overrides.adaptive.kind: lawnmower}
