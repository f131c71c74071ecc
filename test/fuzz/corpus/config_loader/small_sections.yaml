arbiter: {tick_rate_hz: 10}
sensor: {filter_window_samples: 5, min_valid_altitude_m: 0.1}
detection: {type: gradient, mode: range, range_min: -0.1, range_max: 0.1, gradient_baseline_m: 10}
planner:
  method: lookup
  lookup: {frame: vehicle, half_width_cells: 1, ranks: [[1, 2, 3], [4, -1, 5], [6, 7, 8]]}
mission: {search_origin: auto, zone: {south_m: 0, west_m: 0, north_m: 500, east_m: 500}}
