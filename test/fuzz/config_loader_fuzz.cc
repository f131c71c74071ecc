// Copyright 2026 trench_finder developers. Apache-2.0.
//
// libFuzzer target: the behavior YAML config loader (config/config_loader.h). The input is a
// behavior config file; its "#set key=value" lines (fuzz_support.h) are applied as overrides
// (applyYamlOverride, as a node's override list) before loadConfigNode. Properties: nothing
// throws, crashes or trips a sanitizer; a failed load names the source in every message; a
// successful load passes core::validate() (the loader's promise); a file (loadConfigFile) gets
// the verdict and the error count of the same text (loadConfigString).
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_support.h"
#include "trench_finder/config/config_loader.h"
#include "trench_finder/config/config_yaml.h"
#include "trench_finder/core/validate.h"

namespace tf = trench_finder;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz.yaml";
  const auto overrides = tf::fuzz::setLines(text);
  if (overrides.empty()) {
    const tf::config::LoadResult r = tf::config::loadConfigString(text, source);
    tf::fuzz::requireErrorsNamed(r.errors, source);
    if (r.ok()) tf::fuzz::require(tf::core::validate(r.config).empty(), "accepted but invalid");
    // The file route (for one input in four, to keep the executions fast): same verdict.
    if (size % 4 != 0) return 0;
    const std::string path = tf::fuzz::writeScratch("config.yaml", text);
    const tf::config::LoadResult f = tf::config::loadConfigFile(path);
    tf::fuzz::requireErrorsNamed(f.errors, path);
    tf::fuzz::require(f.ok() == r.ok(), "loadConfigFile and loadConfigString disagree");
    tf::fuzz::require(f.errors.size() == r.errors.size(),
                      "loadConfigFile and loadConfigString report different errors");
    return 0;
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception&) {
    return 0;  // the syntax errors are the loadConfigString route's
  }
  if (!root.IsMap()) return 0;
  std::vector<tf::config::ValueOrigin> origins;
  for (const auto& [key, value] : overrides) {
    std::string error;
    if (!tf::config::applyYamlOverride(root, key, value, "--set", &error)) {
      tf::fuzz::require(error.compare(0, 5, "--set") == 0, "an override error without --set");
      return 0;
    }
    origins.push_back({key, "--set " + key + "=" + value, false});
  }
  const tf::config::LoadResult r = tf::config::loadConfigNode(root, source, origins);
  tf::fuzz::requireErrorsNamed(r.errors, source);
  if (r.ok()) tf::fuzz::require(tf::core::validate(r.config).empty(), "accepted but invalid");
  return 0;
}
