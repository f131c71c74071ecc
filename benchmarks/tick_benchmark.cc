// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Per-tick cost of the layered-control stack (sensor processing, arbiter,
// trench_finder and the safety behaviors) on the paper's 180 x 140 cell map
// (Table I zone, 10 m cells), mid-mission with a populated feature map.
// Run: build/default/tick_benchmark
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "support/closed_loop.h"
#include "trench_finder/core/behavior_stack.h"
#include "trench_finder/core/drift_estimator.h"
#include "trench_finder/core/unmapped_region.h"

namespace {

using trench_finder::core::Box2;
using trench_finder::core::Point2;
using trench_finder::core::Pose2;
using trench_finder::core::RankedCandidate;
using trench_finder::core::TrenchFinderConfig;
using trench_finder::test::ClosedLoop;
using trench_finder::test::StraightTrench;

TrenchFinderConfig paperConfig() {
  TrenchFinderConfig c;  // Table I: zone [200 200; 2000 1600], 10 m cells -> 180 x 140
  c.mission.vehicle_depth_m = 1.0;
  c.safety.mission_time_limit_s = 1e9;
  c.planner.tracking = trench_finder::core::TrackingMode::kPaper;
  return c;
}

TrenchFinderConfig predictiveConfig() {
  TrenchFinderConfig c = paperConfig();
  c.planner.tracking = trench_finder::core::TrackingMode::kPredictive;  // the library default
  return c;
}

StraightTrench paperTrench() {
  StraightTrench t;
  t.axis_x_m = 800.0;  // contour lines near x = 729 m and 871 m, 80 m East of the origin
  return t;
}

// Warm up for one simulated hour, so that the maps and candidate list are
// populated, then time each further control cycle (the plant step is
// included; BM_PlantOnly gives its share).
void stackTickMidMission(benchmark::State& state, const TrenchFinderConfig& cfg) {
  const StraightTrench trench = paperTrench();
  ClosedLoop<StraightTrench> loop(cfg, trench, Pose2{cfg.mission.search_origin_m, 0.0}, 1);
  for (int i = 0; i < 36000; ++i) (void)loop.step();
  const auto& st = loop.stack.trenchFinder().status();
  state.counters["feature_cells_at_start"] = st.feature_cells;
  state.counters["candidates_at_start"] = st.candidate_count;
  double worst_us = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(loop.step());
    const double us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    worst_us = std::max(worst_us, us);
  }
  state.counters["feature_cells_at_end"] = st.feature_cells;
  state.counters["map_cells"] = loop.stack.trenchFinder().geometry().cellCount();
  state.counters["worst_tick_us"] = worst_us;  // plant step and clock reads included
}
void BM_StackTickMidMission(benchmark::State& state) { stackTickMidMission(state, paperConfig()); }
void BM_StackTickMidMissionPredictive(benchmark::State& state) {
  stackTickMidMission(state, predictiveConfig());
}
// A fixed second hour of mission, so that the figure is mid-mission.
BENCHMARK(BM_StackTickMidMission)->Unit(benchmark::kMicrosecond)->Iterations(36000)->Repetitions(5);
BENCHMARK(BM_StackTickMidMissionPredictive)
    ->Unit(benchmark::kMicrosecond)
    ->Iterations(36000)
    ->Repetitions(5);

void BM_PlantOnly(benchmark::State& state) {
  trench_finder::test::KinematicVehicle v;
  v.pose.position_m = Point2(700.0, 800.0);
  const StraightTrench trench = paperTrench();
  double sum = 0.0;
  for (auto _ : state) {
    v.step(trench_finder::core::Command{0.3, 1.0, 1.0}, 0.1);
    sum += trench.depth(v.pose.position_m);
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_PlantOnly)->Unit(benchmark::kMicrosecond);

// Full re-rank of the candidate list (what a display asks for), mid-mission.
void BM_RankAllCandidates(benchmark::State& state) {
  const TrenchFinderConfig cfg = paperConfig();
  const StraightTrench trench = paperTrench();
  ClosedLoop<StraightTrench> loop(cfg, trench, Pose2{cfg.mission.search_origin_m, 0.0}, 1);
  for (int i = 0; i < 36000; ++i) (void)loop.step();
  static RankedCandidate out[4096];
  for (auto _ : state) {
    benchmark::DoNotOptimize(loop.stack.trenchFinder().rank(loop.vehicle.pose, out, 4096));
  }
  state.counters["candidates"] = loop.stack.trenchFinder().candidates().size();
}
BENCHMARK(BM_RankAllCandidates)->Unit(benchmark::kMicrosecond);

// The seek-new-features distance transform over the whole 180 x 140 map.
void BM_LargestUnmappedRegion(benchmark::State& state) {
  const TrenchFinderConfig cfg = paperConfig();
  const StraightTrench trench = paperTrench();
  ClosedLoop<StraightTrench> loop(cfg, trench, Pose2{cfg.mission.search_origin_m, 0.0}, 1);
  for (int i = 0; i < 36000; ++i) (void)loop.step();
  trench_finder::core::UnmappedRegionFinder finder;
  finder.init(loop.stack.trenchFinder().geometry());
  trench_finder::core::UnmappedRegion region;
  for (auto _ : state) {
    benchmark::DoNotOptimize(finder.find(loop.stack.trenchFinder().maps(), 10.0, &region));
  }
}
BENCHMARK(BM_LargestUnmappedRegion)->Unit(benchmark::kMicrosecond);

}  // namespace

// The drift estimator alone (issue 14), as the stack calls it every tick: a sample and an
// update() (a fit when due, every drift.update_interval_s; a global search until locked and
// at each recheck). 8 h of 1 m/s legs between waypoints in a 600 m square over a rolling
// bottom, in a 0.011 m/s current; every tick is timed. mean_tick_us and worst_tick_us over
// the whole mission; worst_at_h: when the worst came.
void BM_DriftEstimatorTicks(benchmark::State& state) {
  for (auto _ : state) {
    trench_finder::core::DriftEstimator e;
    e.init(trench_finder::core::DriftConfig{}, trench_finder::core::Time());
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> box(0.0, 600.0);
    std::normal_distribution<double> noise(0.0, 0.02);
    Point2 dr(300.0, 300.0);
    Point2 truth = dr;
    Point2 goal(box(rng), box(rng));
    const Point2 current(0.011, 0.004);
    double total_us = 0.0;
    double worst_us = 0.0;
    double worst_at_s = 0.0;
    const int ticks = 8 * 36000;
    for (int k = 1; k <= ticks; ++k) {
      if ((goal - dr).norm() < 5.0) goal = Point2(box(rng), box(rng));
      const Point2 h = (goal - dr).normalized();
      dr += h * 0.1;
      truth += (h + current) * 0.1;
      const auto t = trench_finder::core::Time::fromNanoseconds(100'000'000LL * k);
      const double z =
          8.0 + 3.0 * std::sin(truth.x() / 80.0) * std::cos(truth.y() / 60.0) + noise(rng);
      const auto t0 = std::chrono::steady_clock::now();
      e.addSample(t, dr, z);
      benchmark::DoNotOptimize(e.update(t));
      const double us =
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
      total_us += us;
      if (us > worst_us) {
        worst_us = us;
        worst_at_s = t.seconds();
      }
    }
    state.counters["mean_tick_us"] = total_us / ticks;
    state.counters["worst_tick_us"] = worst_us;
    state.counters["worst_at_h"] = worst_at_s / 3600.0;
    state.counters["searches"] = static_cast<double>(e.estimate().searches);
    state.counters["fits"] = static_cast<double>(e.estimate().updates);
    state.counters["error_mps"] = (e.estimate().current_mps - current).norm();
  }
}
BENCHMARK(BM_DriftEstimatorTicks)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
