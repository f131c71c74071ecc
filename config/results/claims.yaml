# The paper's claims that docs/RESULTS.md tests, their verdict rules and thresholds, and the
# report's fixed definitions (scripts/results/make_results.py reads this file; the rules are
# fixed in advance: change them here, never to fit a result).
#
# Paper: A. A. Bennett and J. J. Leonard, "A behavior-based approach to adaptive feature
# detection and following with autonomous underwater vehicles", IEEE J. Oceanic Eng. 25(2), 2000.
#
# Texts and expressions are jinja2. In a claim's expressions and texts:
#   - scope "world" (once per world of the behavior comparison: the main and lawnmower runs at
#     the nominal value of their other axes): one name per behavior (trench_finder, reactive,
#     sclc, lawnmower, ...), None when the world has no runs of it;
#   - scope "navigation_level" (once per world and navigation-error level after the first, the
#     trench_finder runs of the navigation sweep): `level` and `reference` (the first level);
#   - `world`, the claim's `thresholds` and `nan`.
# A behavior / level offers: key, runs, tracking and search (rates: successes, total, failures,
# value), revisit, features_lost, final_coverage (quartiles: n, q1, median, q3) and
# time_to(level) (median_s, reached, runs). Text helpers: percent(f), rate(r), quart(q, decimals
# [, scale]), time_text(t), fmt(v, decimals).
#
# A claim is "not tested" when a behavior of `requires` has no runs (texts `missing`), or
# when `testable` is false (verdict `untestable`). Otherwise it "agrees" when every test of
# `agrees_when` holds, else "does not agree: " and the `otherwise` texts of the failed tests
# joined by "; "; "not tested against ..." when a behavior of `compared_with` has no runs.
# Fewer than `few_runs` runs (expression `runs`) add " (few runs: n)".

few_runs: 10

definitions:
  # Tracking success: coverage >= tracking_coverage within tracking_window_h after the first
  # detection. Search success: at least one detection.
  tracking_coverage: 0.8
  tracking_window_h: 8
  # The report's tables.
  coverage_times_h: [1, 2, 5, 10]
  after_detection_h: [1, 2, 5, 8]
  coverage_levels: [0.5, 0.8, 0.9]
  start_distance_edges_m: [0, 100, 250, 500, 1000, .inf]

# How the report names the sweeps it expects (config/sweeps/<name>.yaml) and the commands it
# quotes ({sweep}, {runs_dir}).
expected_sweeps: [main, lawnmower, navigation, parameters]
commands:
  batch: "build/default/trench_finder_batch --sweep config/sweeps/{sweep}.yaml --out {runs_dir} --jobs $(nproc)"
  mission_runner: build/default/trench_finder_mission_runner

quotes:
  battery: >-
    "The duration of the missions was restricted to 5 h to simulate a limited battery life."
    (Sec. VI)
  parameters: >-
    "Additional simulations which illustrate different cost function weightings, cell sizes,
    and variation of other parameters are contained in [8]." (Sec. VI)

claims:
  - id: reactive
    label: Reactive
    scope: world
    quote: >-
      "The problem with this approach was that it experienced difficulty in re-acquiring the
      feature once it lost track of it. Approximately half of the simulated missions performed
      with the behavior ended unsuccessfully in this way." (Sec. V, reactive system, Figs. 5-7)
    claim: Reactive loses the feature about half the time
    tested_by: reactive tracking failure rate; features lost per run
    thresholds: {low: 0.3, high: 0.7}
    rule: >-
      reactive failure rate (1 - tracking success) within [{{ percent(low) }},
      {{ percent(high) }}] agrees with "about half"
    requires: [reactive]
    missing: {measured: no reactive runs, verdict: not tested}
    measured: >-
      failure {{ percent(1 - reactive.tracking.value) }} ({{ reactive.tracking.failures }}/{{
      reactive.tracking.total }}); features lost {{ quart(reactive.features_lost, 0) }}
    agrees_when:
      - test: 1 - reactive.tracking.value <= high
        otherwise: fails more often than the paper
      - test: 1 - reactive.tracking.value >= low
        otherwise: fails less often than the paper
    runs: reactive.tracking.total

  - id: sclc
    label: SCLC
    scope: world
    quote: >-
      "the vehicle did much better in not losing a feature once it found it, but the actual
      trajectory that resulted was inefficient. The vehicle was prone to repeatedly revisit
      positions of the feature that were previously mapped." (Sec. V, SCLC, Figs. 8-9)
    claim: SCLC keeps the feature but revisits
    tested_by: SCLC vs reactive tracking success; SCLC vs trench_finder revisit ratio
    thresholds: {margin: 0.1}
    rule: >-
      SCLC agrees when its tracking success exceeds reactive's by >= {{ fmt(100 * margin, 0) }}
      points AND its median revisit ratio exceeds trench_finder's
    requires: [sclc, reactive, trench_finder]
    missing: {measured: needs SCLC, reactive and trench_finder runs, verdict: not tested}
    measured: >-
      success SCLC {{ rate(sclc.tracking) }} vs reactive {{ rate(reactive.tracking) }}; revisit
      ratio SCLC {{ quart(sclc.revisit, 2) }} vs trench_finder {{ quart(trench_finder.revisit, 2) }}
    agrees_when:
      - test: sclc.tracking.value >= reactive.tracking.value + margin
        otherwise: SCLC does not keep the feature much better than reactive
      - test: sclc.revisit.median > trench_finder.revisit.median
        otherwise: SCLC does not revisit more than trench_finder
    runs: "[sclc.tracking.total, reactive.tracking.total] | min"

  - id: trench_finder
    label: trench_finder
    scope: world
    quote: >-
      "In this mission, the vehicle can be seen to locate and map the entire main trench."
      (Sec. VI, Mission 1, Fig. 14); "Efforts to perform this task using 'traditional' behaviors
      (without mapping and prediction) were unsuccessful" (Sec. VII)
    claim: trench_finder maps the feature, better than the baselines
    tested_by: tracking success vs reactive and SCLC; median time to {{ fmt(100 * level, 0) }} % vs SCLC
    thresholds: {level: 0.8}
    rule: >-
      trench_finder agrees when its tracking success is >= each of reactive's and SCLC's AND its
      median time to {{ fmt(100 * level, 0) }} % is no later than SCLC's
    requires: [trench_finder]
    missing: {measured: no trench_finder runs, verdict: not tested}
    compared_with: [reactive, sclc]
    not_compared: not tested against the baselines (missing runs)
    measured: >-
      success {{ rate(trench_finder.tracking) }}; time to {{ fmt(100 * level, 0) }} % {{
      time_text(trench_finder.time_to(level)) }}{% if sclc %} (SCLC {{
      time_text(sclc.time_to(level)) }}){% endif %}
    agrees_when:
      - test: >-
          trench_finder.tracking.value >= reactive.tracking.value
          and trench_finder.tracking.value >= sclc.tracking.value
        otherwise: a baseline has a higher tracking success
      - test: trench_finder.time_to(level).median_s <= sclc.time_to(level).median_s
        otherwise: SCLC reaches {{ fmt(100 * level, 0) }} % sooner
    runs: trench_finder.tracking.total

  - id: mission3
    label: Mission 3
    scope: navigation_level
    quote: >-
      "Note that while the dead-reckoner navigation error continued to increase, the
      trench_finder behavior continued to successfully map the feature." (Sec. VI, Mission 3,
      Fig. 26; one run with a -1.1 deg heading bias, -0.05 m/s speed bias and a 0.11 m/s current)
    claim: trench_finder maps the feature despite navigation error ({{ level.key }})
    tested_by: median final coverage vs {{ reference.key }}; tracking success
    thresholds: {fraction: 0.8}
    rule: >-
      Mission 3 agrees when trench_finder's median final coverage under a navigation-error level
      is >= {{ fmt(100 * fraction, 0) }} % of its median with perfect navigation
    testable: level.final_coverage.n > 0 and reference.final_coverage.n > 0
    untestable: not tested (no runs without error)
    measured: >-
      {{ quart(level.final_coverage, 2) }} vs {{ quart(reference.final_coverage, 2) }}; success {{
      rate(level.tracking) }} vs {{ rate(reference.tracking) }}
    agrees_when:
      - test: level.final_coverage.median >= fraction * reference.final_coverage.median
        otherwise: >-
          coverage drops to {{ percent(level.final_coverage.median / reference.final_coverage.median
          if reference.final_coverage.median > 0 else nan) }} of {{ reference.key }}
    runs: level.final_coverage.n

# A row when a scope has nothing to test, and the rows that test nothing.
absent:
  world:
    claim: Reactive / SCLC / trench_finder comparison
    tested_by: needs the main sweep
    measured: no runs
    verdict: not tested (main sweep missing)
  navigation_level:
    claim: trench_finder maps the feature despite navigation error
    tested_by: needs the navigation sweep
    measured: no runs
    verdict: not tested (navigation sweep missing)
references:
  - claim: Lawnmower survey (no claim in the paper)
    tested_by: "a reference: an exhaustive survey's time to coverage"
    measured: see the tables
    verdict: no claim to test
