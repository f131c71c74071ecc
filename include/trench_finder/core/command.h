// Copyright 2026 trench_finder developers. Apache-2.0.
//
// What a behavior asks of the vehicle. The paper restricts behavior outputs
// to heading, depth and speed (Sec. V).
#pragma once

namespace trench_finder::core {

struct Command {
  double heading_rad = 0.0;  ///< [rad] ENU yaw, CCW from East.
  double speed_mps = 0.0;    ///< [m/s] forward speed through the water.
  double depth_m = 0.0;      ///< [m] vehicle depth below the surface, positive down.
};

}  // namespace trench_finder::core
