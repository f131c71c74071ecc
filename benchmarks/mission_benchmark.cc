// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Wall time of whole headless missions (simulator + core, outputs excluded):
// the paper's 5 h Mission 1 and the 10 h Merimbula mission.
// Run: build/default/mission_benchmark
#include <benchmark/benchmark.h>

#include <string>

#include "trench_finder/mission/mission_runner.h"

namespace {

using trench_finder::mission::loadMission;
using trench_finder::mission::loadWorld;
using trench_finder::mission::MissionRunner;

void runMission(benchmark::State& state, const std::string& file) {
  const auto loaded =
      loadMission(std::string(TRENCH_FINDER_SOURCE_DIR) + "/config/missions/" + file);
  if (!loaded.ok()) {
    state.SkipWithError(loaded.errors.front().c_str());
    return;
  }
  trench_finder::sim::Bathymetry world;
  std::string error;
  if (!loadWorld(loaded.config.world, &world, &error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  double sim_s = 0.0;
  for (auto _ : state) {
    MissionRunner runner(loaded.config, world);
    const auto result = runner.run();
    sim_s = result.metrics.sim_time_s;
    benchmark::DoNotOptimize(result.metrics.contour_coverage);
  }
  state.counters["sim_h"] = sim_s / 3600.0;
  state.counters["real_time_factor"] = benchmark::Counter(
      sim_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Mission1FiveHours(benchmark::State& state) { runMission(state, "mission1.yaml"); }
BENCHMARK(BM_Mission1FiveHours)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_MerimbulaTenHours(benchmark::State& state) { runMission(state, "merimbula.yaml"); }
BENCHMARK(BM_MerimbulaTenHours)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
