name: mission1
description: >-
  Mission 1: start [800N, 700E] near the main trench, perfect navigation, 1.0 m/s, 5 h
  (battery). Expected: the main trench's 7 m contour is mapped; a few candidate cells remain.
world:
  type: charles_basin
behavior:
  config: config/trench_finder.yaml
  overrides:
    planner:
      tracking: paper
    mission:
      search_origin: {north_m: 800, east_m: 700}
    search:
      feature_size_m: 0
    safety:
      depth_envelope: false
      learned_shallow: false
      shoaling_lookahead_s: 0
      escape: reciprocal
start: {north_m: 800, east_m: 700, compass_heading_deg: 90}
duration_s: 18000
seed: 1
navigation: {}
current: {north_mps: 0.0, east_mps: 0.0}
altimeter:
  sample_rate_hz: 5.0
  noise_sigma_m: 0.03
output:
  target_near: {north_m: 800, east_m: 700}
  record_interval_s: 1.0
  coverage_times_h: [1, 2, 3, 5]
