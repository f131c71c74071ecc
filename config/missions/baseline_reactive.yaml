# Baseline (issue 5): the paper's simple reactive system (Sec. V, Figs. 5-7): "follow" holds the
# course while the feature is detected, "turn" reverses it, alternately left and right, once the
# feature is passed; no memory. Same basin, start, duration and target as mission1.yaml, so the
# figures compare with trench_finder's. Paper: about half of such missions lose the feature.
name: baseline_reactive
description: >-
  Baseline: simple reactive follow + alternating turn (paper Fig. 5), start [800N, 700E], perfect
  navigation, 1.0 m/s, 5 h. Expected: zigzags along the contour until a turn goes the wrong way.
world:
  type: charles_basin
behavior:
  config: config/trench_finder.yaml
  overrides:
    adaptive:
      kind: reactive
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
