name: procedural
description: >-
  Generated world (seed 1): 1-3 trenches 60-200 m wide at the 7 m level, floor 2-6 m, coasts
  and islands; start at the zone centre [900N, 1100E], perfect navigation, 1.0 m/s, 10 h.
  Every 7 m contour in the zone is judged.
world:
  type: procedural
  seed: 1
  floor_depth_min_m: 2.0
  floor_depth_max_m: 6.0
  trench_count_min: 1
  trench_count_max: 3
  trench_width_min_m: 60
  trench_width_max_m: 200
  islands: true
  coasts: true
behavior:
  config: config/trench_finder.yaml
  overrides:
    mission:
      search_origin: {north_m: 900, east_m: 1100}
start: {north_m: 900, east_m: 1100, compass_heading_deg: 90}
duration_s: 36000
seed: 1
navigation: {}
altimeter:
  sample_rate_hz: 5.0
  noise_sigma_m: 0.03
output:
  record_interval_s: 1.0
  coverage_times_h: [1, 2, 3, 5, 10]
