# Issue 5, the main comparison: trench_finder against the paper's two baselines (simple reactive,
# SCLC) from 100 random starts per world, on the synthetic Charles basin (mission1.yaml: the main
# trench's 7 m contour is judged) and the real Merimbula grid (merimbula.yaml: its 7 m loop),
# 10 h missions, perfect navigation. Each start is shared by the three behaviors.
# Run: build/default/trench_finder_batch --sweep config/sweeps/main.yaml (docs/SWEEPS.md).
name: main
description: >-
  trench_finder vs reactive vs SCLC, 100 random starts per world (basin, Merimbula), 10 h,
  perfect navigation.
missions:
  basin: config/missions/mission1.yaml
  merimbula: config/missions/merimbula.yaml
duration_s: 36000            # 10 h
coverage_step_h: 0.1
starts:
  mode: random
  count: 100
  seed: 7
  min_depth_m: 3.0           # in water, away from the banks
seeds: [1]
axes:
  behavior:
    trench_finder: {}
    reactive: {behavior.overrides.adaptive.kind: reactive}
    sclc: {behavior.overrides.adaptive.kind: sclc}
