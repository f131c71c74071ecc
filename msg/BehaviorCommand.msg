# What the behavior asks of the vehicle (paper Sec. V: heading, speed and depth),
# and which behavior won the arbitration for it. Published once per control tick.
Header header        # stamp: the control tick; frame_id: the frame the heading is in (odom)
float64 heading_rad  # [rad] ENU yaw, counter-clockwise from East (REP 103)
float64 speed_mps    # [m/s] forward speed through the water
float64 depth_m      # [m] vehicle depth below the surface, positive down
string behavior      # the winning behavior: trench_finder, min_altitude, operating_region, mission_timer
int32 priority       # its fixed priority (higher wins)
