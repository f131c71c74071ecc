arbiter:
  tick_rate_hz: 10.0
sensor:
  filter_window_samples: 5
  min_valid_altitude_m: 0.1
  max_valid_altitude_m: 50.0
  max_sample_gap_s: 5.0
detection:
  type: scalar
  mode: contour
  threshold: 7.0
  dead_band: 0.02
  range_min: 6.5
  range_max: 7.5
  region_side: above
  gradient_baseline_m: 10.0
planner:
  adjacency_radius_cells: 2
  method: lookup
  lookup:
    frame: world
    half_width_cells: 4
    ranks:
      - [79, 75, 67, 55, 44, 48, 60, 68, 76]
      - [74, 59, 43, 35, 24, 28, 36, 56, 69]
      - [66, 42, 23, 19,  8, 12, 20, 37, 61]
      - [54, 34, 18,  7,  0,  4, 13, 29, 49]
      - [47, 27, 11,  3, -1,  1,  9, 25, 45]
      - [53, 33, 17,  6,  2,  5, 14, 30, 50]
      - [65, 41, 22, 16, 10, 15, 21, 38, 62]
      - [73, 58, 40, 32, 26, 31, 39, 57, 70]
      - [78, 72, 64, 52, 46, 51, 63, 71, 77]
  cost_alpha_per_m: 1.0
  cost_beta_per_rad: 10.0
  waypoint_timeout_s: 600.0
  tracking: predictive
  predictive:
    history: 6
    min_spacing_m: 6.0
    horizon_m: 40.0
    overshoot_min_m: 3.0
    overshoot_max_m: 20.0
    lost_distance_m: 15.0
    max_jump_m: 25.0
    prune_candidates: true
search:
  mode: spiral
  interval_m: 15.75
  feature_size_m: 200.0
  max_radius_m: 0.0
  wagon_wheel_spokes: 8
  lookahead_m: 15.0
  random_seed: 1
  seek: regions
  end_lead_m: 20.0
  end_lap_m: 20.0
  end_radius_m: 60.0
survey:
  pattern: none
  interval_factor: 20.0
mission:
  zone:
    west_m: 200.0
    south_m: 200.0
    east_m: 2000.0
    north_m: 1600.0
  search_origin:
    north_m: 800.0
    east_m: 700.0
  vehicle_depth_m: 2.0
  cruise_speed_mps: 1.0
  delay_s: 10.0
  cell_size_m: 10.0
  follow_pass_distance_m: 10.0
  arrival_radius_m: 5.0
safety:
  min_altitude_m: 1.0
  min_altitude_release_m: 1.5
  turn_away_hold_s: 30.0
  region_margin_m: 200.0
  mission_time_limit_s: 18000.0
  depth_envelope: true
  min_vehicle_depth_m: 0.5
  escape: reciprocal
  escape_speed_fraction: 0.5
  critical_altitude_fraction: 0.5
  breadcrumb_spacing_m: 5.0
  breadcrumb_count: 256
  learned_shallow: true
  shoaling_lookahead_s: 10.0
  on_zone_exhausted: hold
adaptive:
  kind: trench_finder
  reactive:
    lost_distance_m: 50.0
    turn_timeout_s: 120.0
  sclc:
    lost_timeout_s: 60.0
