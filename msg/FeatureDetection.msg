# One feature detection: where the filtered altimeter signal met the detection rule
# (for a contour: the interpolated crossing point), in the navigation frame (odom).
time stamp
geometry_msgs/Point position  # [m] x = East, y = North; z unused (0)
float64 signal                # detector input: bottom depth [m] or along-path slope [m/m]
