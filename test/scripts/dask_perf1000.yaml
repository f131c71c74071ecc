# 1,000 runs for timing scripts/dask_sweep.py against trench_finder_batch (docs/SWEEPS.md,
# "Distributed sweeps"): a copy of config/sweeps/procedural.yaml with 100 generated worlds x 5 random
# starts x 2 behaviors, 10 h. Not run by ctest.
name: perf1000
missions:
  gen: {mission: config/missions/procedural.yaml, world_seeds: {first: 1, count: 100}}
duration_s: 36000
coverage_step_h: 0.1
starts:
  mode: random
  count: 5
  seed: 7
  min_depth_m: 1.5
  min_contour_distance_m: 200
  max_contour_distance_m: 1000
seeds: [1]
axes:
  behavior:
    predictive: {}
    lawnmower: {behavior.overrides.adaptive.kind: lawnmower}
