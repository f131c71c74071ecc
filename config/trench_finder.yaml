# trench_finder configuration: the paper's Table I (Bennett & Leonard 2000,
# Appendix) and documented engineering defaults where the paper gives none.
# Every key is optional (the built-in default applies), but every key present
# must be known: a misspelled key, a wrong type, an out-of-range value or a
# contradiction is an error naming this file, the line and the key.
# Reference: docs/CONFIG.md (unit, default, range and meaning of each key).
#
# Positions in the paper's notation: {north_m, east_m}. The zone edges are in
# the core frame (x = East, y = North), as Table I writes them.

arbiter:
  tick_rate_hz: 10.0             # [Hz] fixed behavior/arbiter rate, (0, 1000]

sensor:                          # Table I "Data filtering: moving window"
  filter_window_samples: 5       # [samples] moving-average window, 1..64
  min_valid_altitude_m: 0.1      # [m] altimeter samples below are rejected
  max_valid_altitude_m: 50.0     # [m] samples above are rejected (ST500-class range)
  max_sample_gap_s: 5.0          # [s] a longer dropout restarts the filter
  # Not in the paper: an altitude farther than this from the median of the last
  # outlier_window_samples (a false return, a fish) is rejected before the moving average;
  # one 1 % of spikes otherwise costs most of the map (docs/RESULTS.md, faults). 0: off.
  outlier_gate_m: 1.0            # [m]
  outlier_window_samples: 5      # [samples] 3..15
  # Not in the paper: a navigation position farther than this plus the path its speed allows
  # from the last accepted one is a jump (a glitch), rejected unless nav_jump_confirm_samples in
  # a row agree (a position fix: accepted, the filter restarted). 0: off.
  nav_jump_gate_m: 10.0          # [m]
  nav_jump_confirm_samples: 3    # [samples]

detection:
  type: scalar                   # Table I "Detection type": scalar | gradient
  mode: contour                  # Table I "Contour vs. region search": contour | range | region
  threshold: 7.0                 # Table I "Detection threshold" [m bottom depth, positive down; gradient: m/m]
  dead_band: 0.02                # Table I "Deadband" +/- [threshold unit], hysteresis, >= 0
  range_min: 6.5                 # [threshold unit] mode range: lower bound (< range_max)
  range_max: 7.5                 # [threshold unit] mode range: upper bound
  region_side: above             # mode region: above (deeper than threshold) | below (shallower)
  gradient_baseline_m: 10.0      # [m] type gradient: path distance the slope is taken over, > 0

planner:
  adjacency_radius_cells: 2      # Table I "Waypoint adjacency search radius" [cells], 1..10
  method: lookup                 # Table I "Waypoint search method": lookup | cost
  lookup:                        # Fig. 12b: pregenerated table of cell offsets and ranks
    frame: world                 # world: rows North..South, columns West..East (heading-independent)
                                 # vehicle: rows ahead..astern, columns left..right (heading-dependent)
    half_width_cells: 4          # [cells] the table is (2h+1) x (2h+1), vehicle cell at the centre, 1..20
    # ranks: (2h+1) rows of (2h+1) ints, lower rank visited first, negative =
    # not in the table (ranked after all entries, by distance); [] = generate.
    # Written out: the generated default (rings of equal Euclidean distance,
    # within a ring clockwise from North starting at North; rank 0 first;
    # centre -1).
    ranks:
      - [79, 75, 67, 55, 44, 48, 60, 68, 76]
      - [74, 59, 43, 35, 24, 28, 36, 56, 69]
      - [66, 42, 23, 19,  8, 12, 20, 37, 61]
      - [54, 34, 18,  7,  0,  4, 13, 29, 49]
      - [47, 27, 11,  3, -1,  1,  9, 25, 45]
      - [53, 33, 17,  6,  2,  5, 14, 30, 50]
      - [65, 41, 22, 16, 10, 15, 21, 38, 62]
      - [73, 58, 40, 32, 26, 31, 39, 57, 70]
      - [78, 72, 64, 52, 46, 51, 63, 71, 77]
  cost_alpha_per_m: 1.0          # eq. (1) alpha [1/m], weight of distance, >= 0
  cost_beta_per_rad: 10.0        # eq. (1) beta [1/rad], weight of |heading change|, >= 0 (not both 0)
  waypoint_timeout_s: 600.0      # [s] a candidate not reached by then is abandoned, > 0
  tracking: predictive           # predictive (beyond the paper: a weave along the line fitted to the
                                 # recent crossings) | paper (candidates re-ranked; the paper's missions)
  predictive:                    # planner.tracking predictive (docs/CONFIG.md)
    history: 6                   # detections in the line fit, 2..16
    min_spacing_m: 6.0           # [m] shortest step along the contour between aimed crossings, > 0
    horizon_m: 40.0              # [m] unmapped contour cells sought this far ahead, min_spacing_m..200
    overshoot_min_m: 3.0         # [m] aim at least this far past the predicted line, > 0
    overshoot_max_m: 20.0        # [m] ... at most this far, >= overshoot_min_m
    lost_distance_m: 15.0        # [m] past the aim without a crossing this far: line lost, > 0
    max_jump_m: 25.0             # [m] a detection farther off the line restarts it, > 0
    prune_candidates: true       # tracked crossings remove the candidates behind them

search:
  mode: spiral                   # Table I "Search mode": spiral | lawnmower | box | wagon_wheel | reactive
  interval_m: 15.75              # Table I "Search Interval" [m]: lawnmower lap spacing; spiral:
                                 # 1/(2 pi) of the lap spacing (r = a * theta, laps ~99 m apart), > 0
  feature_size_m: 200.0          # [m] smallest feature worth finding (beyond the paper): > 0
                                 # puts the spiral's and the box's laps this far apart (spiral
                                 # a = this / 2 pi); 0: interval_m (Table I, the paper's
                                 # missions). Lawnmower lanes: interval_m. [0, 1000]; a feature
                                 # narrower than this across may be missed (docs/CONFIG.md)
  max_radius_m: 0.0              # [m] spiral/box/wagon wheel extent, 0 = until the zone is covered
  wagon_wheel_spokes: 8          # legs radiating from the centre, 3..64
  lookahead_m: 15.0              # [m] carrot distance along a pattern's path, > 0
  random_seed: 1                 # reactive search headings (unsigned 64-bit)
  seek: regions                  # C empty ("seek new features"): regions = the paper (largest
                                 # unmapped region first); ends_first (beyond the paper) = first
                                 # re-acquire the feature past each open end of the feature map
  end_lead_m: 20.0               # [m] ends_first: spiral centre this far past the end, >= 0
  end_lap_m: 20.0                # [m] ends_first: lap spacing of that spiral, > 0
  end_radius_m: 60.0             # [m] ends_first: its extent, > 0

survey:
  pattern: none                  # optional coarse survey before search: none | spiral | lawnmower
  interval_factor: 20.0          # survey interval = factor x search interval, 10..100 (paper Sec. V)

mission:
  zone:                          # Table I "search zone boundaries" [m], core frame
    west_m: 200.0                # X_west
    south_m: 200.0               # Y_south
    east_m: 2000.0               # X_east
    north_m: 1600.0              # Y_north
  search_origin:                 # Table I "Search origin" [800N, 700E]; `auto` = the zone centre
    north_m: 800.0
    east_m: 700.0
  vehicle_depth_m: 2.0           # [m] constant operating depth z, >= 0
  cruise_speed_mps: 1.0          # [m/s] commanded speed (Odyssey II), (0, 5]
  delay_s: 10.0                  # [s] delay state: the filters settle, >= 0
  cell_size_m: 10.0              # Table I "Map cell size" [m], square cells, <= zone extents
  follow_pass_distance_m: 10.0   # [m] follow: course held this far past the detection, >= 0
  arrival_radius_m: 5.0          # [m] a point waypoint counts as reached inside this, > 0

safety:
  min_altitude_m: 1.0            # [m] below: turn away (shallow water, banks), >= 0
  min_altitude_release_m: 1.5    # [m] released above this (> min_altitude_m) ...
  turn_away_hold_s: 30.0         # [s] ... and after holding the new heading this long, >= 0
  region_margin_m: 200.0         # [m] operating box = zone inflated by this, >= 0
  mission_time_limit_s: 18000.0  # [s] mission timer (5 h battery, paper Sec. VI), > 0
  depth_envelope: true           # over shoaling ground rise to keep min_altitude_m (+0.25 m)
                                 # instead of turning away; false: one constant depth (paper)
  min_vehicle_depth_m: 0.5       # [m] shallowest depth the envelope commands, >= 0,
                                 # <= mission.vehicle_depth_m; the turn-away acts only where the
                                 # bottom is shallower than this + min_altitude_m
  escape: reciprocal             # min-altitude escape: reciprocal (latch the reciprocal heading,
                                 # +90 deg while shoaling) | retrace (steer back along the
                                 # breadcrumbs to the last safely deep point; perfect navigation
                                 # only: under drift it grounds, docs/CONFIG.md)
  escape_speed_fraction: 0.5     # retrace: x cruise while below min_altitude_m or turning, (0, 1]
  critical_altitude_fraction: 0.5  # retrace: own altitude below this x min_altitude_m: stop 10 s,
                                 # rise to min_vehicle_depth_m, creep back (last resort), [0, 1)
  breadcrumb_spacing_m: 5.0      # [m] retrace: one breadcrumb per this much track, > 0
  breadcrumb_count: 256          # retrace: breadcrumbs kept (x spacing = track remembered),
                                 # [2, 100000]
  learned_shallow: true          # remember where the turn-away acted (the cells around it) and
                                 # skip search-pattern stretches whose leg crosses them; false:
                                 # the paper's skip-ahead only
  shoaling_lookahead_s: 10.0     # [s] turn away this long before the minimum altitude at the
                                 # bottom's present shoaling rate (last 10 s); 0: at the
                                 # minimum altitude itself (paper), [0, 60]
  on_zone_exhausted: hold        # every unmapped region searched: hold at the zone centre until
                                 # the timer (hold) or end the mission there (end); paper: silent

adaptive:                        # the behavior in the adaptive slot (priority 100) of the stack
  kind: trench_finder            # trench_finder (the paper's, Sec. V) | reactive (Fig. 5 baseline)
                                 # | sclc (Fig. 8 baseline) | lawnmower (full survey, no adaptation)
  reactive:                      # simple reactive system: follow + alternating turn
    lost_distance_m: 50.0        # [m] path after a turn with no detection: feature lost, > 0
    turn_timeout_s: 120.0        # [s] a turn not done by then is given up (also SCLC), > 0
  sclc:                          # state-configured layered control
    lost_timeout_s: 60.0         # [s] no detection this long while following: spiral again, > 0

drift:                           # beyond the paper: dead-reckoning drift estimation (issue 14)
  enabled: false                 # correct the positions by the estimated current; off until the
                                 # closed loop gains from it (docs/CONFIG.md, drift_estimator.h)
  sample_spacing_m: 5.0          # [m] path between stored bottom depths, > 0
  max_samples: 8192              # the store (allocated at start-up), [16, 1048576]
  min_separation_s: 400.0        # [s] crossovers only between passes this far apart, > 0
  min_slope: 0.01                # [m/m] flatter crossovers are not judged, >= 0
  update_interval_s: 120.0       # [s] between fits, > 0
  max_current_mps: 0.3           # [m/s] the search covers +/- this per axis, (0, 2]
  observable_sigma_mps: 0.004    # [m/s] components known this well are corrected, > 0
