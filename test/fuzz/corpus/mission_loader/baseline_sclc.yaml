name: baseline_sclc
description: >-
  Baseline: SCLC (paper Fig. 8): transit, spiral search, follow + turn, spiral again when lost;
  start [800N, 700E], perfect navigation, 1.0 m/s, 5 h. Expected: keeps finding the feature but
  revisits parts already mapped.
world:
  type: charles_basin
behavior:
  config: config/trench_finder.yaml
  overrides:
    adaptive:
      kind: sclc
    mission:
      search_origin: {north_m: 800, east_m: 700}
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
