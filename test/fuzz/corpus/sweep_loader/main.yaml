name: main
description: >-
  trench_finder vs reactive vs SCLC, 100 random starts per world (basin, Merimbula), 10 h,
  perfect navigation.
missions:
  basin: config/missions/mission1.yaml
  merimbula: config/missions/merimbula.yaml
duration_s: 36000
coverage_step_h: 0.1
starts:
  mode: random
  count: 100
  seed: 7
  min_depth_m: 3.0
seeds: [1]
axes:
  behavior:
    trench_finder: {}
    reactive: {behavior.overrides.adaptive.kind: reactive}
    sclc: {behavior.overrides.adaptive.kind: sclc}
