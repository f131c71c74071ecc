# Issue 5, the non-adaptive baseline: a full lawnmower survey of the zone (search.interval_m =
# 15.75 m lanes), from each mission's own start, on the basin (baseline_lawnmower.yaml) and on
# Merimbula (merimbula.yaml with adaptive.kind: lawnmower), 3 simulation seeds, capped at 60 h.
# Measured (seeds 1-3): the basin's coverage of the main trench stops rising at ~30 h at 0.21
# (one crossing per lane maps one cell: 90% is out of a lawnmower's reach at this interval);
# Merimbula's at ~50 h at 0.45-0.47 (seeds 2 and 3 ground at ~52 h, leaving the grid's edge).
name: lawnmower
description: >-
  Full lawnmower survey baseline on the basin and Merimbula, mission starts, 3 seeds, up to 60 h.
missions:
  basin: config/missions/baseline_lawnmower.yaml
  merimbula: config/missions/merimbula.yaml
duration_s: 216000           # 60 h cap
coverage_step_h: 0.1
starts:
  mode: mission
seeds: [1, 2, 3]
axes:
  behavior:
    lawnmower: {behavior.overrides.adaptive.kind: lawnmower}
