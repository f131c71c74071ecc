# Issue 14: drift estimation off and on (drift.enabled; docs/CONFIG.md "drift") under the
# navigation sweep's levels of dead-reckoning error: perfect, Mission 3's heading and speed
# biases alone (no current: what no crossover analysis can see, docs/CONFIG.md "drift"), the
# biases with the weak 0.011 m/s current, and Mission 3 as printed (0.11 m/s); the navigation
# sweep's missions (the paper's planner) from its first 10 random starts per world, 10 h.
# Run: build/default/trench_finder_batch --sweep config/sweeps/drift.yaml --jobs 2
# (docs/SWEEPS.md; about 50 s of CPU per run with drift on, 0.6 s off).
name: drift
description: >-
  trench_finder with drift estimation off and on under navigation error: perfect, Mission 3's
  biases with no current, Mission 3 with 0.011 m/s E current, Mission 3 as printed (0.11 m/s E);
  10 random starts per world, 10 h.
missions:
  basin: config/missions/mission1.yaml
  merimbula: config/missions/merimbula.yaml
duration_s: 36000            # 10 h
coverage_step_h: 0.1
starts:
  mode: random
  count: 10
  seed: 7                    # the first 10 starts of navigation.yaml
  min_depth_m: 3.0
seeds: [1]
axes:
  navigation:
    perfect: {}
    biases_only:             # Mission 3's heading and speed biases, no current
      navigation.heading_bias_deg: -1.1
      navigation.speed_bias_mps: -0.05
      current.north_mps: 0.0
      current.east_mps: 0.0
    mission3_weak:           # mission3_weak_current.yaml
      navigation.heading_bias_deg: -1.1
      navigation.speed_bias_mps: -0.05
      current.north_mps: 0.004
      current.east_mps: 0.011
    mission3_printed:        # mission3.yaml, as printed
      navigation.heading_bias_deg: -1.1
      navigation.speed_bias_mps: -0.05
      current.north_mps: 0.004
      current.east_mps: 0.11
  drift:
    off:
      behavior.overrides.drift.enabled: false
    on:
      behavior.overrides.drift.enabled: true
