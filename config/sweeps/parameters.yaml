# Issue 5, parameter sensitivity of trench_finder on the basin (mission1.yaml, Table I defaults:
# 10 m cells, LOOKUP, spiral search, adjacency radius 2), 20 random starts, 10 h. One parameter
# at a time: each value of the single axis changes one Table I entry from the default (keys:
# docs/CONFIG.md, under behavior.overrides).
name: parameters
description: >-
  trench_finder parameter sensitivity on the basin, one parameter at a time: cell size, LOOKUP vs
  COST (alpha, beta grid), search mode, adjacency radius, altimeter filter window, and the
  seek-new-features rule (the paper's, or open feature ends first); 20 random starts, 10 h.
missions:
  basin: config/missions/mission1.yaml
duration_s: 36000            # 10 h
coverage_step_h: 0.1
starts:
  mode: random
  count: 20
  seed: 7                    # the first 20 starts of main.yaml
  min_depth_m: 3.0
seeds: [1]
axes:
  parameter:
    default: {}              # Table I: cell 10 m, lookup, spiral, radius 2
    cell_5m: {behavior.overrides.mission.cell_size_m: 5.0}
    cell_20m: {behavior.overrides.mission.cell_size_m: 20.0}
    # COST, eq. (1): alpha [1/m] weighs the distance, beta [1/rad] the heading change. The
    # ranking depends on beta / alpha only (scaling both changes no choice), so the grid is in
    # that ratio: 0 (distance only), 1, 10 (the paper's), 100 m/rad, and heading only.
    cost_a1_b0:
      behavior.overrides.planner.method: cost
      behavior.overrides.planner.cost_alpha_per_m: 1.0
      behavior.overrides.planner.cost_beta_per_rad: 0.0
    cost_a1_b1:
      behavior.overrides.planner.method: cost
      behavior.overrides.planner.cost_alpha_per_m: 1.0
      behavior.overrides.planner.cost_beta_per_rad: 1.0
    cost_a1_b10:             # the paper's values
      behavior.overrides.planner.method: cost
      behavior.overrides.planner.cost_alpha_per_m: 1.0
      behavior.overrides.planner.cost_beta_per_rad: 10.0
    cost_a1_b100:
      behavior.overrides.planner.method: cost
      behavior.overrides.planner.cost_alpha_per_m: 1.0
      behavior.overrides.planner.cost_beta_per_rad: 100.0
    cost_a0_b10:
      behavior.overrides.planner.method: cost
      behavior.overrides.planner.cost_alpha_per_m: 0.0
      behavior.overrides.planner.cost_beta_per_rad: 10.0
    search_lawnmower: {behavior.overrides.search.mode: lawnmower}
    search_box: {behavior.overrides.search.mode: box}
    search_wagon_wheel: {behavior.overrides.search.mode: wagon_wheel}
    adjacency_1: {behavior.overrides.planner.adjacency_radius_cells: 1}
    adjacency_3: {behavior.overrides.planner.adjacency_radius_cells: 3}
    filter_3: {behavior.overrides.sensor.filter_window_samples: 3}   # default 5 pings
    seek_ends_first: {behavior.overrides.search.seek: ends_first}     # beyond the paper
