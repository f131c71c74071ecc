# The simulator's progress, once per simulation step. In lockstep mode it also tells the
# behavior node that every sensor message of the step has been published.
Header header                # stamp: the sim time of this step
uint64 step                  # k, 1-based
uint64 total_steps           # steps in the mission duration
bool lockstep                # true: the simulator waits for the command of each step
bool altimeter_published     # an altimeter message with this stamp was published
bool finished                # the mission is over (duration, mission timer or grounding)
bool grounded
float64 contour_coverage     # coverage of the true target contour so far (docs/METRICS.md)
float64 nav_error_m          # [m] |true - estimated position|
float64 real_time_factor     # sim time / wall time since the first step
