// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The one place where a configuration is checked: every range and every
// cross-parameter rule (a zone whose west edge is east of its east edge, a
// cell larger than the zone, a search origin outside the zone, ...).
// Used by the YAML loader, the ROS node and firmware builds alike.
// Setup only: allocates the error list.
#pragma once

#include <string>
#include <vector>

#include "trench_finder/core/config.h"

namespace trench_finder::core {

struct ConfigError {
  /// Dotted path as written in the YAML file, e.g. "mission.zone.west_m".
  /// The search origin is "mission.search_origin" (outside the zone) or
  /// "mission.search_origin.north_m" / ".east_m" (not finite). A rule tying
  /// two keys together reports the first one named in its message.
  std::string key;
  std::string message;  ///< what is wrong, with the offending value
};

/// Every problem found, in a stable order (struct order, then the
/// cross-section rules); empty when the config is usable. The rules and
/// their ranges are listed in docs/CONFIG.md.
[[nodiscard]] std::vector<ConfigError> validate(const TrenchFinderConfig& config);

}  // namespace trench_finder::core
