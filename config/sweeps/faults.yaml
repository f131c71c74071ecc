# Issue 13 item 6: what injected faults cost. trench_finder with the defaults beyond the paper
# (the predictive tracker, the learned shallow layer, the reflex's shoaling anticipation) on
# Merimbula from the mission file's start (400 m west of the contour), simulation seeds 1-5,
# 10 h, perfect navigation; one fault kind at a time at rising rates, and the issue's floor case
# (10 % altimeter dropouts with 1 % outliers). Fault keys: docs/MISSIONS.md (faults:,
# altimeter:); the injector: include/trench_finder/sim/fault_injector.h.
# Run: build/default/trench_finder_batch --sweep config/sweeps/faults.yaml --jobs 2
# (docs/SWEEPS.md); docs/RESULTS.md shows it (scripts/make_results.sh).
name: faults
description: >-
  trench_finder (defaults beyond the paper) on Merimbula under injected faults: altimeter
  dropouts, outliers and NaN readings, navigation jumps and freezes, missed and late control
  ticks; seeds 1-5, 10 h.
missions:
  merimbula: config/missions/merimbula.yaml
duration_s: 36000            # 10 h
coverage_step_h: 0.5
seeds: [1, 2, 3, 4, 5]
axes:
  behavior:
    predictive: {behavior.overrides.planner.tracking: predictive, behavior.overrides.safety.learned_shallow: true, behavior.overrides.safety.shoaling_lookahead_s: 10}
  fault:
    none: {}
    dropout_10_outlier_1: {altimeter.dropout_probability: 0.1, altimeter.outlier_probability: 0.01}
    dropout_20: {altimeter.dropout_probability: 0.2}
    dropout_40: {altimeter.dropout_probability: 0.4}
    outlier_2: {altimeter.outlier_probability: 0.02}
    outlier_5: {altimeter.outlier_probability: 0.05}
    nan_10: {faults.altimeter_nan_probability: 0.1}
    nan_30: {faults.altimeter_nan_probability: 0.3}
    nav_jump_0.1: {faults.nav_jump_probability: 0.001, faults.nav_jump_m: 50}
    nav_jump_1: {faults.nav_jump_probability: 0.01, faults.nav_jump_m: 50}
    nav_stuck_0.05: {faults.nav_stuck_probability: 0.0005, faults.nav_stuck_s: 5}
    nav_stuck_0.2: {faults.nav_stuck_probability: 0.002, faults.nav_stuck_s: 5}
    tick_miss_10: {faults.tick_miss_probability: 0.1}
    tick_miss_30: {faults.tick_miss_probability: 0.3}
    tick_late_10: {faults.tick_late_probability: 0.1}
    tick_late_30: {faults.tick_late_probability: 0.3}
