# Issue 11: the predictive tracker beside the paper's planner and a lawnmower survey on the two
# bundled worlds (the synthetic Charles River basin of Mission 1, Merimbula), 20 random starts
# each 200-1000 m from the world's true 7 m contour, simulation seed 1, 10 h, perfect navigation.
# The mission files pin the paper's planner and safety (so that the paper's missions reproduce
# the paper); the predictive axis sets back what MissionFloors calls the defaults beyond the paper
# (the tracker, the learned shallow layer, the reflex's shoaling anticipation; the mission files'
# world tuning, e.g. Merimbula's COST ranking and 3-ping filter, stays). The generated worlds
# are config/sweeps/procedural.yaml.
# Run: build/default/trench_finder_batch --sweep config/sweeps/beyond_paper.yaml --jobs 2
# (docs/SWEEPS.md); docs/RESULTS.md shows it (scripts/make_results.sh).
name: beyond_paper
description: >-
  The paper's planner vs the predictive tracker vs a lawnmower survey on the bundled basin and
  Merimbula, 20 random starts each 200-1000 m from the 7 m contour, 10 h, perfect navigation.
missions:
  basin: config/missions/mission1.yaml
  merimbula: config/missions/merimbula.yaml
duration_s: 36000            # 10 h
coverage_step_h: 0.1
starts:
  mode: random
  count: 20
  seed: 7
  min_depth_m: 1.5           # in water, off the banks
  min_contour_distance_m: 200
  max_contour_distance_m: 1000
seeds: [1]
axes:
  behavior:
    trench_finder: {}        # the mission files' pins: the paper's planner and search
    predictive: {behavior.overrides.planner.tracking: predictive, behavior.overrides.safety.learned_shallow: true, behavior.overrides.safety.shoaling_lookahead_s: 10}
    lawnmower: {behavior.overrides.adaptive.kind: lawnmower}
