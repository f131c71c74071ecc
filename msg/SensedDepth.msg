# One valid, filtered altimeter sample as the behavior mapped it (navigation frame, odom).
time stamp
geometry_msgs/Point position  # [m] x = East, y = North; z unused (0)
float64 bottom_depth_m        # [m] filtered altitude + vehicle depth, positive down
