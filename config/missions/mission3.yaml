# Paper Sec. VI, Mission 3 (Figs. 24-27) on the bundled SYNTHETIC Charles basin, AS PRINTED:
# heading bias -1.1 deg, speed bias -0.05 m/s, unsensed current 0.004 m/s N and 0.11 m/s E,
# dead reckoning only, 8 h 20 min from [700N, 800E]. 0.11 m/s over 30000 s is ~3.3 km of drift,
# ten times the ~350 m error the paper reports: see mission3_weak_current.yaml (0.011 m/s E).
name: mission3
description: >-
  Mission 3 as printed: heading bias -1.1 deg, speed bias -0.05 m/s, current 0.004 m/s N,
  0.11 m/s E, dead reckoning, 8 h 20 min from [700N, 800E].
world:
  type: charles_basin
behavior:
  config: config/trench_finder.yaml
  overrides:
    planner:
      tracking: paper         # the paper's planner (the library default is predictive)
    mission:
      search_origin: {north_m: 700, east_m: 800}
    search:
      feature_size_m: 0   # the paper's Table I interval: spiral laps ~99 m apart
    safety:
      depth_envelope: false   # the paper's vehicle held one depth (docs/CONFIG.md)
      learned_shallow: false  # the paper's skip-ahead only, no learned shallow layer
      shoaling_lookahead_s: 0  # the paper's reflex: at the minimum altitude itself
      escape: reciprocal      # the paper-era reflex: reciprocal heading (docs/CONFIG.md)
start: {north_m: 700, east_m: 800, compass_heading_deg: 90}
duration_s: 30000          # 8 h 20 min
seed: 1
navigation:
  heading_bias_deg: -1.1
  speed_bias_mps: -0.05
current: {north_mps: 0.004, east_mps: 0.11}
altimeter:
  sample_rate_hz: 5.0
  noise_sigma_m: 0.03
output:
  target_near: {north_m: 800, east_m: 700}   # judge the main trench (the paper: "maps the entire main trench")
  coverage_times_h: [1, 2, 3, 5, 8]
