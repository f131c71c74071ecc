# The sweep of test/scripts/dask_sweep_test.py (ctest dask_sweep_local_cluster): 12 short runs
# on the basin and two generated worlds, two behaviors, split into shards that do not divide it
# evenly. Mission paths resolve in the source tree (docs/SWEEPS.md).
name: dask_small
missions:
  basin: config/missions/mission1.yaml
  gen: {mission: config/missions/procedural.yaml, world_seeds: {first: 1, count: 2}}
duration_s: 1800
coverage_step_h: 0.05
starts: {mode: random, count: 2, seed: 3, min_depth_m: 1.5}
seeds: [1]
axes:
  behavior:
    trench_finder: {}
    reactive: {behavior.overrides.adaptive.kind: reactive}
