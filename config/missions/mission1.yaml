# Paper Sec. VI, Mission 1 (Figs. 14-18) on the bundled SYNTHETIC Charles basin:
# start near the main trench at [800N, 700E], perfect navigation, 1.0 m/s, 5 h.
name: mission1
description: >-
  Mission 1: start [800N, 700E] near the main trench, perfect navigation, 1.0 m/s, 5 h
  (battery). Expected: the main trench's 7 m contour is mapped; a few candidate cells remain.
world:
  type: charles_basin
behavior:
  config: config/trench_finder.yaml   # Table I
  overrides:
    planner:
      tracking: paper         # the paper's planner (the library default is predictive)
    mission:
      search_origin: {north_m: 800, east_m: 700}
    search:
      feature_size_m: 0   # the paper's Table I interval: spiral laps ~99 m apart
    safety:
      depth_envelope: false   # the paper's vehicle held one depth (docs/CONFIG.md)
      learned_shallow: false  # the paper's skip-ahead only, no learned shallow layer
      shoaling_lookahead_s: 0  # the paper's reflex: at the minimum altitude itself
      escape: reciprocal      # the paper-era reflex: reciprocal heading (docs/CONFIG.md)
start: {north_m: 800, east_m: 700, compass_heading_deg: 90}
duration_s: 18000          # 5 h; also the mission timer
seed: 1
navigation: {}             # perfect navigation
current: {north_mps: 0.0, east_mps: 0.0}
altimeter:
  sample_rate_hz: 5.0
  noise_sigma_m: 0.03
output:
  target_near: {north_m: 800, east_m: 700}   # judge the main trench (the paper: "maps the entire main trench")
  record_interval_s: 1.0
  coverage_times_h: [1, 2, 3, 5]
