# Paper Sec. VI, Mission 2 (Figs. 19-23) on the bundled SYNTHETIC Charles basin: launched at
# [1650N, 900E], just north of the zone's north edge; it transits into the zone, spiral-searches
# until it finds the north-east trench (two pits with a saddle) and maps it, migrating from one pit
# to the other. See docs/PAPER_NOTES.md on the paper's coordinate labels.
name: mission2
description: >-
  Mission 2: start [1650N, 900E], spiral search first until the north-east trench is found, 5 h.
world:
  type: charles_basin
behavior:
  config: config/trench_finder.yaml
  overrides:
    planner:
      tracking: paper         # the paper's planner (the library default is predictive)
    mission:
      search_origin: {north_m: 1550, east_m: 900}   # first point inside the zone south of the launch
    search:
      feature_size_m: 0   # the paper's Table I interval: spiral laps ~99 m apart
    safety:
      depth_envelope: false   # the paper's vehicle held one depth (docs/CONFIG.md)
      learned_shallow: false  # the paper's skip-ahead only, no learned shallow layer
      shoaling_lookahead_s: 0  # the paper's reflex: at the minimum altitude itself
      escape: reciprocal      # the paper-era reflex: reciprocal heading (docs/CONFIG.md)
start: {north_m: 1650, east_m: 900, compass_heading_deg: 180}
duration_s: 18000
seed: 1
navigation: {}
current: {north_mps: 0.0, east_mps: 0.0}
altimeter:
  sample_rate_hz: 5.0
  noise_sigma_m: 0.03
output:
  coverage_times_h: [1, 2, 3, 5]
