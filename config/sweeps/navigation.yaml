# Issue 5, navigation errors: trench_finder on both worlds from 30 random starts, 10 h, at four
# levels of dead-reckoning error. The Mission 3 keys are those of mission3*.yaml (compass and
# speed-sensor biases, an unsensed current); docs/PAPER_NOTES.md on the printed 0.11 m/s current.
name: navigation
description: >-
  trench_finder under navigation error: perfect, Mission 3 with 0.011 m/s E current, Mission 3 as
  printed (0.11 m/s E), and half of every Mission 3 error (biases and weak current); 30 random
  starts per world, 10 h.
missions:
  basin: config/missions/mission1.yaml
  merimbula: config/missions/merimbula.yaml
duration_s: 36000            # 10 h
coverage_step_h: 0.1
starts:
  mode: random
  count: 30
  seed: 7                    # the first 30 starts of main.yaml
  min_depth_m: 3.0
seeds: [1]
axes:
  navigation:
    perfect: {}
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
    half_bias:               # half of every Mission 3 error (biases and the weak current):
      navigation.heading_bias_deg: -0.55   # about half the drift. (Halving the biases alone
      navigation.speed_bias_mps: -0.025    # under the full weak current gives about the same
      current.north_mps: 0.002             # ~400 m error as mission3_weak: part of the
      current.east_mps: 0.0055             # biases' drift offsets the current's.)
