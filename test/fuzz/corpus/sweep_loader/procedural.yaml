name: procedural
description: >-
  The paper's planner vs the predictive tracker vs a lawnmower survey on 100 generated worlds, one random start each
  200-1000 m from the 7 m contour, 10 h, perfect navigation.
missions:
  gen: {mission: config/missions/procedural.yaml, world_seeds: {first: 1, count: 100}}
duration_s: 36000
coverage_step_h: 0.1
starts:
  mode: random
  count: 1
  seed: 7
  min_depth_m: 1.5
  min_contour_distance_m: 200
  max_contour_distance_m: 1000
seeds: [1]
axes:
  behavior:
    trench_finder: {behavior.overrides.planner.tracking: paper, behavior.overrides.search.feature_size_m: 0}
    predictive: {}
    lawnmower: {behavior.overrides.adaptive.kind: lawnmower}
