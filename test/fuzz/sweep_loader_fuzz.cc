// Copyright 2026 trench_finder developers. Apache-2.0.
//
// libFuzzer target: the sweep file loader (eval::loadSweep, eval/sweep_config.h): without the
// check of the axis values' overrides, then, for a small sweep (at most 8 mission loads), with
// it (the mission files it names resolve beside the scratch file, then in the source tree:
// `config/missions/mission1.yaml` is the project's); then expandSweep() and shardOf() of an
// accepted sweep. Properties: nothing
// throws, crashes, hangs or trips a sanitizer; no error message is empty; the run list of an
// accepted sweep has worlds x starts x seeds x axis combinations runs, indexed in order, and
// its shards partition it.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_support.h"
#include "trench_finder/eval/sweep_config.h"

namespace tf = trench_finder;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string path = tf::fuzz::writeScratch("sweep.yaml", text);
  tf::eval::SweepLoadResult r = tf::eval::loadSweep(path, /*check_overrides=*/false);
  for (const std::string& e : r.errors) tf::fuzz::require(!e.empty(), "an empty error message");
  if (!r.ok()) return 0;
  std::size_t combos = 1;
  std::size_t values = 0;
  for (const auto& axis : r.config.axes) combos *= axis.values.size(), values += axis.values.size();
  // The overrides' check loads the mission files (worlds x (1 + values + combos) times): only
  // for small sweeps, so that an execution stays in milliseconds.
  if (r.config.worlds.size() * (1 + values + combos) <= 8) {
    const bool was_ok = r.ok();
    r = tf::eval::loadSweep(path, /*check_overrides=*/true);
    for (const std::string& e : r.errors) tf::fuzz::require(!e.empty(), "an empty error message");
    tf::fuzz::require(!r.ok() || was_ok, "accepted with the overrides' check, not without");
    if (!r.ok()) return 0;
  }
  const tf::eval::SweepConfig& s = r.config;
  const std::size_t starts = s.starts.mode == tf::eval::SweepStarts::Mode::kRandom
                                 ? static_cast<std::size_t>(s.starts.count)
                                 : 1;
  const std::size_t expected = s.worlds.size() * starts * s.seeds.size() * combos;
  if (expected > 100000) return 0;  // the run list itself is not what this target tests
  const std::vector<tf::eval::SweepRun> runs = tf::eval::expandSweep(s);
  tf::fuzz::require(runs.size() == expected, "the run list's size is not the product");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    tf::fuzz::require(runs[i].run_index == static_cast<int>(i), "run indices out of order");
  }
  for (int n : {1, 3}) {
    std::size_t total = 0;
    for (int k = 1; k <= n; ++k) total += tf::eval::shardOf(runs, k, n).size();
    tf::fuzz::require(total == runs.size(), "the shards do not partition the runs");
  }
  return 0;
}
