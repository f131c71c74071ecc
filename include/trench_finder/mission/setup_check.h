// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The whole-setup checks: what a mission file can only be judged against once
// its world is loaded, and the rules across sections. The schema of each file
// checks each key on its own (mission_config.h, config/config_loader.h);
// checkSetup() checks that the parts make a mission that can run and be
// judged, before it runs:
//  - start:   on the world's grid, over water (not land or no data), deeper than
//             the depth the vehicle starts at (a start that would ground at t = 0);
//  - zone:    overlapping the world's valid data, and holding the target contour
//             (output.target_level_m between the zone's shallowest and deepest water);
//  - sensors: altimeter.sample_rate_hz at most the control rate (one sample per tick at
//             most: a faster rate would be capped silently);
//  - control: the control period short against the vehicle's dynamics (half of
//             speed_time_constant_s and yaw_time_constant_s at most: the simulator
//             integrates once per tick) and the path per tick shorter than a map cell
//             (the maps must see every cell the vehicle crosses).
// The headless runner, the batch (through MissionRunner::run) and the ROS
// simulator node run it; each problem is one message naming its keys.
#pragma once

#include <string>
#include <vector>

#include "trench_finder/mission/mission_config.h"
#include "trench_finder/sim/bathymetry.h"

namespace trench_finder::mission {

/// The problems of `spec` on `world`, each "key[, key]: message"; empty when it can run.
[[nodiscard]] std::vector<std::string> checkSetup(const MissionSpec& spec,
                                                  const sim::Bathymetry& world);

/// The problems of checkSetup() joined into one message ("a; b"), "" when none.
[[nodiscard]] std::string setupError(const MissionSpec& spec, const sim::Bathymetry& world);

}  // namespace trench_finder::mission
