// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Loads a TrenchFinderConfig from YAML (yaml-cpp). Not part of the core
// target: firmware builds fill the structs their own way and call
// core::validate().
//
// Every key is optional (the struct default applies) but every key present
// must be known: an unknown or misspelled key, a wrong type, an out-of-range
// value or a contradiction is an error naming the file, line and key.
// Positions are written in the paper's notation, {north_m, east_m}, and
// converted with core/frames.h; `mission.search_origin: auto` means the zone
// centre. Keys, units and ranges: docs/CONFIG.md. To read a section of a
// larger YAML file, see config_yaml.h. Setup only; never throws.
#pragma once

#include <string>
#include <vector>

#include "trench_finder/core/config.h"

namespace trench_finder::config {

struct LoadResult {
  core::TrenchFinderConfig config;
  /// "file:line:column: key: message" for each problem (line and column
  /// 1-based, at the key; "file: key: message" when the file has no such
  /// key), "path: cannot open file", or "file:line:column: YAML syntax
  /// error: ..."; empty on success. All problems, not just the first.
  std::vector<std::string> errors;
  [[nodiscard]] bool ok() const { return errors.empty(); }
};

/// Reads `path`. A missing or unparsable file is an error, not an exception.
[[nodiscard]] LoadResult loadConfigFile(const std::string& path);
/// Parses YAML text; `source_name` stands for the file name in messages.
[[nodiscard]] LoadResult loadConfigString(const std::string& yaml, const std::string& source_name);

}  // namespace trench_finder::config
