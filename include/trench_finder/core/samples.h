// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Raw inputs of sensor processing, as the vehicle (or the simulator, or the
// ROS node) delivers them. Positions and headings are the navigation
// system's ESTIMATES: no behavior ever sees ground truth.
#pragma once

#include "trench_finder/core/geometry.h"
#include "trench_finder/core/time.h"

namespace trench_finder::core {

/// One altimeter ping: height of the vehicle above the bottom, Z(k).
struct AltimeterSample {
  Time stamp;
  double altitude_m = 0.0;  ///< [m] NaN, negative or out of range samples are rejected
  bool valid = true;        ///< false: the sensor reported a dropout (no bottom return)
};

/// One navigation estimate (dead reckoning or fixes) and the depth sensor.
struct NavigationSample {
  Time stamp;
  Pose2 pose;                  ///< estimated (x_hat, y_hat, psi_hat)
  double vehicle_depth_m = 0;  ///< [m] measured vehicle depth z, positive down
  double speed_mps = 0.0;      ///< [m/s] estimated speed through the water
};

}  // namespace trench_finder::core
