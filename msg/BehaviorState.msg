# The trench_finder behavior's state, once per control tick.
Header header                # stamp: the control tick; frame_id: the map frame of the grids (odom)
string state                 # state of the adaptive behavior (trench_finder: initialize, delay, transit,
                             # survey, search, follow, waypoint, boundary; the baselines: their own)
string search_mode           # the configured search pattern: spiral, lawnmower, box, wagon_wheel, reactive
string search_phase          # the phase of the running search ("" when not searching)
bool has_waypoint
geometry_msgs/Point waypoint # [m] where the behavior is steering (odom), valid when has_waypoint
uint32 candidate_count       # |C|, unvisited cells next to feature cells
uint32 feature_cells         # |F|
uint32 visited_cells         # |V|
uint64 abandoned_candidates
string adaptive_behavior     # the behavior in the adaptive slot: trench_finder, reactive, sclc, lawnmower
string winner                # the behavior that won this tick's arbitration ("" if none)
int32 winner_priority
string[] transitions         # state changes at this tick, "from -> to: reason"
bool filter_ready            # the altimeter moving window is full
float64 bottom_depth_m       # [m] filtered bottom depth (valid when filter_ready)
bool mission_complete        # the mission timer has expired
FeatureDetection[] detections  # new at this tick
SensedDepth[] sensed           # valid filtered samples at this tick
# Inputs rejected since start, by reason (never fed to the maps).
uint64 rejected_stale        # older than max_sample_age_s at the tick
uint64 rejected_out_of_order # older than the previous message of its topic
uint64 rejected_not_finite   # NaN or infinite field
uint64 rejected_wrong_frame  # frame_id is not the configured one
uint64 rejected_by_core      # refused by sensor processing (out of range, dropout, ...)
uint64 accepted_samples
# Predictive contour tracking (planner.tracking: predictive; core/contour_tracker.h). All false,
# "" or 0 when the adaptive behavior is not trench_finder or the planner is the paper's.
bool tracker_enabled         # trench_finder with planner.tracking predictive
bool tracking                # the tracker steers at this tick (follow and waypoint states)
bool tracker_filling_hole    # ... and its aim is a skipped cell being crossed again
string tracker_last_end      # why tracking last ended: none, lost, mapped_ahead, zone_edge, jump, shallow
uint32 tracker_holes         # skipped contour cells remembered for hole filling
# The tracker's counters since start (metrics.json tracker_*, docs/METRICS.md).
uint64 tracker_lines_started
uint64 tracker_aims
uint64 tracker_tracked_crossings
uint64 tracker_aims_overrun
uint64 tracker_repeat_detections
uint64 tracker_lost
uint64 tracker_mapped_ahead
uint64 tracker_zone_edge
uint64 tracker_jumps
uint64 tracker_holes_found
uint64 tracker_holes_dropped
uint64 tracker_holes_visited
uint64 tracker_holes_filled
# The learned shallow layer (safety.learned_shallow, trench_finder only) and the reflex's
# shoaling anticipation (safety.shoaling_lookahead_s > 0), as metrics.json reports them
# (docs/METRICS.md); false and 0 when off.
bool learned_shallow
uint32 shallow_cells             # map cells learned shallow
uint64 shallow_skips             # 10 m search-pattern stretches skipped for them
bool shoaling_anticipation
uint64 min_altitude_triggers     # the minimum-altitude reflex took control
uint64 min_altitude_anticipated  # ... of those, brought forward by the anticipation
# Checkpoints (~checkpoint_path; README "trench_finder_behavior"): a node that was restarted
# resumes the mission from the last checkpoint; false and 0 without checkpoints.
bool resumed                     # this node restored a checkpoint at its first tick
float64 resumed_from_s           # [s] the time of that checkpoint (its last tick), when resumed
uint64 checkpoints_written       # by this node since it started
uint64 checkpoint_failures       # writes that failed (each logged, throttled, as ROS_ERROR)
# Drift estimation (drift.enabled; core/drift_estimator.h, docs/CONFIG.md "drift"): the
# unsensed current the behavior estimates from where its track crosses itself, and the
# correction it adds to the navigation's position (odom, REP 103: x east, y north); false and
# 0 when off. metrics.json's drift_* report the same at the end of a run.
bool drift_enabled
bool drift_locked                # the search found a minimum that stands out (the fits run)
uint8 drift_observable_directions  # 0 (a flat bottom: nothing corrected), 1 or 2
geometry_msgs/Vector3 drift_current   # [m/s] x east, y north (z 0)
float64 drift_sigma_mps          # [m/s] the standard deviation along the weakest direction
geometry_msgs/Vector3 position_correction  # [m] added to the navigation's position (z 0)
uint64 drift_searches            # global searches started
uint64 drift_fits                # Gauss-Newton fits made
uint64 drift_map_rebuilds        # the maps rebuilt under a new estimate (drift.map_history_records)
