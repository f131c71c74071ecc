#set planner.tracking=paper
#set mission.search_origin={north_m: 800, east_m: 700}
#set safety.escape=retrace
detection:
  threshold: 7.0
  dead_band: 0.02
