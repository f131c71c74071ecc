# Issue 5, the non-adaptive baseline: a full lawnmower survey of the zone (search.interval_m =
# 15.75 m lanes), from each mission's own start, on the basin (baseline_lawnmower.yaml) and on
# Merimbula (merimbula.yaml with adaptive.kind: lawnmower), 3 simulation seeds. 60 h cap: the
# basin's survey (~160 km of lanes) ends after about 45 h, Merimbula's larger zone after about
# 57 h, so each run reaches whatever coverage the full survey gives (90% if it can).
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
