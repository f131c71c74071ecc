# Baseline (issue 5): what an operator would do without any adaptive behavior: a full lawnmower
# survey of the search zone (East-West lanes search.interval_m = 15.75 m apart), detections
# changing nothing. Same basin, start and target as mission1.yaml; long enough to finish the
# survey of the zone (about 160 km of lanes), so the coverage of the main trench can be read
# at every hour mark.
name: baseline_lawnmower
description: >-
  Baseline: full lawnmower survey of the zone at the 15.75 m search interval, start
  [800N, 700E], perfect navigation, 1.0 m/s. The battery limit is lifted to let the survey end.
world:
  type: charles_basin
behavior:
  config: config/trench_finder.yaml
  overrides:
    adaptive:
      kind: lawnmower
    mission:
      search_origin: {north_m: 800, east_m: 700}
start: {north_m: 800, east_m: 700, compass_heading_deg: 90}
duration_s: 172800         # 48 h (the survey ends before)
seed: 1
navigation: {}
current: {north_mps: 0.0, east_mps: 0.0}
altimeter:
  sample_rate_hz: 5.0
  noise_sigma_m: 0.03
output:
  target_near: {north_m: 800, east_m: 700}
  record_interval_s: 5.0
  coverage_times_h: [1, 2, 5, 10, 15, 20, 25, 30, 35, 40, 45, 48]
