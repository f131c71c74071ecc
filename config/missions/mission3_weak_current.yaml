# Paper Sec. VI, Mission 3 with 0.011 m/s East current instead of the printed 0.11 m/s: over
# 8 h 20 min that is ~330 m of drift, about the dead-reckoning error the paper reports (Fig. 24).
# Everything else as mission3.yaml.
name: mission3_weak_current
description: >-
  Mission 3 with a tenth of the printed East current (0.011 m/s), which gives about the ~350 m dead-reckoning error the paper reports: heading bias -1.1 deg, speed bias -0.05 m/s, current 0.004 m/s N,
  0.011 m/s E, dead reckoning, 8 h 20 min from [700N, 800E].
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
current: {north_mps: 0.004, east_mps: 0.011}
altimeter:
  sample_rate_hz: 5.0
  noise_sigma_m: 0.03
output:
  target_near: {north_m: 800, east_m: 700}   # judge the main trench (the paper: "maps the entire main trench")
  coverage_times_h: [1, 2, 3, 5, 8]
