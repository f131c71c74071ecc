// Copyright 2026 trench_finder developers. Apache-2.0.
//
// libFuzzer target: the mission file loader (mission::loadMission, mission/mission_config.h).
// The input is written to a scratch file and loaded; its "#set key=value" lines
// (fuzz_support.h) are the command line's --set overrides. Relative paths in it resolve as
// the loader resolves them (beside the file, then the source tree: a `behavior.config` of
// `config/trench_finder.yaml` is the project's). Properties: nothing throws, crashes, hangs or
// trips a sanitizer; no error message is empty; an accepted mission's behavior config passes
// core::validate() and its duration is within [1 s, 30 days].
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_support.h"
#include "trench_finder/core/validate.h"
#include "trench_finder/mission/mission_config.h"

namespace tf = trench_finder;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string path = tf::fuzz::writeScratch("mission.yaml", text);
  const tf::mission::MissionLoadResult r = tf::mission::loadMission(path, tf::fuzz::setLines(text));
  for (const std::string& e : r.errors) tf::fuzz::require(!e.empty(), "an empty error message");
  if (r.ok()) {
    tf::fuzz::require(tf::core::validate(r.config.behavior).empty(), "accepted but invalid");
    tf::fuzz::require(r.config.duration_s >= 1.0 && r.config.duration_s <= 30.0 * 86400.0,
                      "accepted a duration out of range");
    tf::fuzz::require(std::isfinite(r.config.start.position_m.x()) &&
                          std::isfinite(r.config.start.position_m.y()),
                      "accepted a non-finite start");
  }
  return 0;
}
