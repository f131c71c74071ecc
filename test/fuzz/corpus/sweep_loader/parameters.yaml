name: parameters
description: >-
  trench_finder parameter sensitivity on the basin, one parameter at a time: cell size, LOOKUP vs
  COST (alpha, beta grid), search mode, adjacency radius, altimeter filter window, and the
  seek-new-features rule (the paper's, or open feature ends first); 20 random starts, 10 h.
missions:
  basin: config/missions/mission1.yaml
duration_s: 36000
coverage_step_h: 0.1
starts:
  mode: random
  count: 20
  seed: 7
  min_depth_m: 3.0
seeds: [1]
axes:
  parameter:
    default: {}
    cell_5m: {behavior.overrides.mission.cell_size_m: 5.0}
    cell_20m: {behavior.overrides.mission.cell_size_m: 20.0}
    cost_a1_b0:
      behavior.overrides.planner.method: cost
      behavior.overrides.planner.cost_alpha_per_m: 1.0
      behavior.overrides.planner.cost_beta_per_rad: 0.0
    cost_a1_b1:
      behavior.overrides.planner.method: cost
      behavior.overrides.planner.cost_alpha_per_m: 1.0
      behavior.overrides.planner.cost_beta_per_rad: 1.0
    cost_a1_b10:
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
    filter_3: {behavior.overrides.sensor.filter_window_samples: 3}
    seek_ends_first: {behavior.overrides.search.seek: ends_first}
