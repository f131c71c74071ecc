# The real-data counterpart of the paper's mission: Merimbula Lake (NSW, Australia), from the
# ANUGA package's mesh (data/bathymetry/README.md for provenance and licence), whose 7 m contour is
# one closed ~3.5 km loop in a 2000 x 1600 m window. 10 h, starting ~400 m west of the loop.
name: merimbula
description: >-
  Merimbula Lake, real grid (ANUGA, Apache-2.0), 7 m contour, perfect navigation, 10 h,
  start ~400 m from the contour.
world:
  type: grid
  path: data/bathymetry/merimbula_anuga_10m_crop2000x1600/merimbula_anuga_10m_crop2000x1600.yaml
  origin: lower_left        # local metres: x = East - 756200, y = North - 5911800
behavior:
  config: config/trench_finder.yaml
  overrides:
    mission:
      # 30 m inside the 2000 x 1600 m grid, with no operating margin (safety.region_margin_m
      # below): off the grid is "no data", i.e. land, so a vehicle that left the zone by the
      # default 200 m margin grounded there (the reactive baseline in 71 of 100 random starts).
      # The turn back at the zone edge overshoots by about one turning diameter (~10 m).
      zone: {west_m: 30.0, south_m: 30.0, east_m: 1970.0, north_m: 1570.0}
      search_origin: {north_m: 800, east_m: 650}
      vehicle_depth_m: 1.0
    # The paper's cost function, eq. (1) (alpha 1/m, beta 10/rad), instead of Table I's LOOKUP:
    # on this basin LOOKUP strands candidates and sends the vehicle into the shallow entrance
    # channel (5 seeds: 0.34 at 5 h, 0.64 at 10 h, 1 grounding); COST gave 0.41 / 0.80, none.
    # With detections placed where the depth passes 7 m (not where it leaves
    # the dead band), the safety margin below and the default 5-ping filter:
    # 0.42 / 0.82 (seeds 1-5), 0.41 / 0.83 (seeds 1-20), no grounding. Limits
    # then: ~5000 s of spiral search from 400 m; loop done at 9-9.6 h; ~0.85 of
    # the contour cells hold a crossing (the zig-zag never crosses the rest);
    # in ~1 seed in 6 a tracking front dies and C empties early. The filter
    # below lifts that to 0.43 / 0.86.
    # The paper's planner: this mission is the real-data counterpart of the paper's comparison
    # (docs/RESULTS.md, the floors in docs/MISSIONS.md). The library default, the predictive
    # tracker: --set behavior.overrides.planner.tracking=predictive (docs/CONFIG.md).
    planner:
      tracking: paper
      method: cost
    search:
      feature_size_m: 0   # the paper's Table I interval: spiral laps ~99 m apart
    # Table I's "moving window" has no length; the default is 5 pings (1 s at 5 Hz).
    # Here 3: the shortest window whose output noise (0.03 m / sqrt(3) = 0.017 m)
    # stays inside the +/-0.02 m dead band. It also reports the 7 m level where
    # the track passes within a centimetre or two of depth of it (slopes at the
    # contour 0.004-0.03 m/m, median 0.011: within a few metres of the line), so
    # the zig-zag's near misses map their cells too. 10 h means over seeds 1-20
    # by window: 2: 0.875 (one seed 0.665; precision 0.997: 0.021 m of noise
    # chatters in the band), 3: 0.860, 4: 0.849, 5: 0.822, 9: 0.832; never
    # grounded. Seeds 1-5 with 3: 0.433 at 5 h, 0.859 at 10 h (docs/MISSIONS.md).
    sensor:
      filter_window_samples: 3
    # The lake's banks slope up to ~0.1 m/m (e.g. east of the loop at 1400E
    # 1150N) and the vehicle runs 1 m deep: with the default 1.0 m minimum
    # altitude (bottom 2 m) the turn away carries it to within 0.1-0.2 m of
    # the bottom, and 2 of 15 further seeds grounded. 1.5 m (bottom 2.5 m)
    # keeps >= 0.6 m (seeds 1-20); the 7 m contour is far deeper.
    # One constant depth (the paper's): with the depth envelope (safety.depth_envelope, the
    # library default) the vehicle rises to 0.5 m over the flats and turns away only where the
    # bottom is shallower than 2.0 m instead of 2.5 m; seeds 1-5 then gave 0.430 at 5 h and
    # 0.842 at 10 h (seed 1: 0.794), against 0.433 / 0.859 without, both never grounded.
    safety:
      min_altitude_m: 1.5
      min_altitude_release_m: 2.0
      region_margin_m: 0.0
      depth_envelope: false
      learned_shallow: false   # the paper's skip-ahead only (docs/CONFIG.md)
      shoaling_lookahead_s: 0  # the paper's reflex: at the minimum altitude itself
      # The minimum-altitude escape (safety.escape, docs/CONFIG.md): the library default, the
      # reciprocal, so the speed fraction below matters only with --set ...safety.escape=retrace.
      # Measured while retrace was the library's default: at cruise speed (below); slowed to half
      # speed (the default fraction) it gave, seeds 1-5, 0.357 at 5 h
      # and 0.846 at 10 h; at cruise 0.435 / 0.864 (the reciprocal before it: 0.433 / 0.859).
      # 100 random starts x paper / predictive / reactive, 10 h: no grounding either way (the
      # reciprocal: 1, the predictive tracker into a bay); mean coverage at cruise 0.853 / 0.872
      # / 0.551, at half speed 0.855 / 0.870 / 0.494 (reciprocal 0.857 / 0.871 / 0.529). The
      # lake's banks (<= ~0.1 m/m) leave room for the 5 m turning radius.
      escape_speed_fraction: 1.0
start: {north_m: 800, east_m: 650, compass_heading_deg: 90}
duration_s: 36000          # 10 h
seed: 1
navigation: {}
current: {north_mps: 0.0, east_mps: 0.0}
altimeter:
  sample_rate_hz: 5.0
  noise_sigma_m: 0.03
output:
  coverage_times_h: [1, 2, 3, 5, 8, 10]
