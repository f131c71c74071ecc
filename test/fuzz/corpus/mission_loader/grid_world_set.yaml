#set duration_s=3600
#set behavior.overrides.search.mode=lawnmower
world: {type: grid, path: data/bathymetry/munkholmen_uuvsim_10m/munkholmen_uuvsim_10m.yaml}
behavior:
  config: config/trench_finder.yaml
  overrides: {planner: {tracking: predictive}, detection: {threshold: 5}}
start: {north_m: 0, east_m: 0}
navigation: {heading_bias_deg: 1, fixes: {interval_s: 600, noise_m: 5}}
current: {gyre: {centre_north_m: 0, centre_east_m: 0, radius_m: 500, peak_speed_mps: 0.1}}
output: {target_level_m: 5, coverage_times_h: [0.5, 1]}
