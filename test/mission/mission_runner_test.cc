// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Closed-loop missions through the whole stack (simulator + core), with the
// floors of the paper's missions. Each 5 h mission takes ~0.2 s here.
#include "trench_finder/mission/mission_runner.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "trench_finder/mission/mission_outputs.h"
#include "trench_finder/mission/output_writers.h"
#include "trench_finder/sim/procedural_world.h"

namespace trench_finder::mission {
namespace {

const std::string kMissions = std::string(TRENCH_FINDER_SOURCE_DIR) + "/config/missions/";

MissionResult runMission(const std::string& name,
                         const std::vector<std::pair<std::string, std::string>>& overrides = {},
                         const std::string& stream_dir = "") {
  const MissionLoadResult loaded = loadMission(kMissions + name + ".yaml", overrides);
  EXPECT_TRUE(loaded.ok()) << (loaded.errors.empty() ? "" : loaded.errors.front());
  sim::Bathymetry world;
  std::string error;
  EXPECT_TRUE(loadWorld(loaded.config.world, &world, &error)) << error;
  MissionRunner runner(loaded.config, world);
  return runner.run({}, nullptr, stream_dir);
}

// A mission from one of the drift sweep's random starts (config/sweeps/drift.yaml: the search
// origin at the start too), drift estimation on, for `duration_s`; `extra` overrides more keys.
MissionResult runFromDriftSweepStart(const std::string& name, const std::string& duration_s,
                                     const std::string& north_m, const std::string& east_m,
                                     const std::string& heading_deg,
                                     std::vector<std::pair<std::string, std::string>> extra = {}) {
  extra.insert(extra.end(), {{"duration_s", duration_s},
                             {"start.north_m", north_m},
                             {"start.east_m", east_m},
                             {"start.compass_heading_deg", heading_deg},
                             {"behavior.overrides.mission.search_origin.north_m", north_m},
                             {"behavior.overrides.mission.search_origin.east_m", east_m},
                             {"behavior.overrides.drift.enabled", "true"}});
  return runMission(name, extra);
}

std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// True-position feature cells within `radius_m` of `centre`.
int featureCellsNear(const MissionResult& r, const core::GridGeometry& g,
                     const core::Point2& centre, double radius_m) {
  int n = 0;
  for (int i = 0; i < g.cellCount(); ++i) {
    if (r.true_feature_cells[static_cast<std::size_t>(i)] == 0) continue;
    if ((g.cellCentre(g.cellOf(i)) - centre).norm() <= radius_m) ++n;
  }
  return n;
}

TEST(MissionRunner, GivenMission1ThenMainTrenchMappedInFiveHours) {
  const MissionResult r = runMission("mission1");
  ASSERT_TRUE(r.ok);
  const Metrics& m = r.metrics;
  EXPECT_GE(m.contour_coverage, 0.80);
  EXPECT_GE(m.feature_precision, 0.95);
  EXPECT_FALSE(m.grounded);
  EXPECT_GT(m.time_to_first_detection_s, 0.0);
  EXPECT_LT(m.time_to_first_detection_s, 600.0) << "the start is ~5 m from the contour";
  EXPECT_GE(m.contour_length_m, 2000.0);
  EXPECT_LE(m.contour_length_m, 2500.0);
  EXPECT_NEAR(m.sim_time_s, 18000.0, 0.2);
  ASSERT_EQ(m.coverage_over_time.size(), 4u);
  for (std::size_t i = 1; i < m.coverage_over_time.size(); ++i) {
    EXPECT_GE(m.coverage_over_time[i].contour_coverage,
              m.coverage_over_time[i - 1].contour_coverage);
  }
  // The path's limit: with the default 5-ping filter a detection is a crossing seen through
  // noise, so the cells the true track crossed bound the mapped ones but for a few
  // noise-placed detections.
  EXPECT_GT(m.contour_cells_crossed, 0);
  EXPECT_LE(m.contour_cells_mapped, m.contour_cells_crossed + m.contour_cells / 20);
  EXPECT_LE(m.contour_crossed, 1.0);
  // Every detection is an event of events.csv, at the true point judged.
  std::vector<const MissionEvent*> detection_events;
  for (const MissionEvent& e : r.record.events) {
    if (e.kind == "detection") detection_events.push_back(&e);
  }
  ASSERT_EQ(detection_events.size(), r.record.detections.size());
  for (std::size_t i = 0; i < detection_events.size(); ++i) {
    EXPECT_DOUBLE_EQ(detection_events[i]->t_s, r.record.detections[i].t_s) << i;
    EXPECT_EQ(detection_events[i]->true_position_m, r.record.detections[i].true_m) << i;
    EXPECT_EQ(detection_events[i]->estimated_position_m, r.record.detections[i].estimated_m) << i;
  }
}

// Streamed (bounded memory, record_stream.h), track.csv and events.csv are byte for byte what
// the whole in-memory record writes; the record keeps no track rows, only recent events, and
// the figures' path: every row up to 65536, then every 2nd row (and the last).
TEST(MissionRunner, GivenAStreamedRunThenTheSameFilesAsTheWholeRecordAndABoundedPath) {
  const std::string dir = ::testing::TempDir() + "tf_stream_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  // 2 h at one row per tick: 72000 rows, more than the path holds.
  const std::vector<std::pair<std::string, std::string>> o = {{"duration_s", "7200"},
                                                              {"output.record_interval_s", "0.1"}};
  const MissionResult whole = runMission("mission1", o);
  const MissionResult streamed = runMission("mission1", o, dir);
  ASSERT_TRUE(whole.ok && streamed.ok) << streamed.error;
  EXPECT_FALSE(whole.streamed);
  EXPECT_TRUE(streamed.streamed);
  EXPECT_EQ(streamed.stream_error, "");
  std::string error;
  ASSERT_TRUE(writeTrackCsv(dir + "/whole_track.csv", whole.record, &error)) << error;
  ASSERT_TRUE(writeEventsCsv(dir + "/whole_events.csv", whole.record, &error)) << error;
  EXPECT_EQ(whole.record.track.size(), 72000U);
  EXPECT_TRUE(fileText(dir + "/track.csv") == fileText(dir + "/whole_track.csv"));
  EXPECT_TRUE(fileText(dir + "/events.csv") == fileText(dir + "/whole_events.csv"));
  EXPECT_TRUE(streamed.record.track.empty());
  EXPECT_LE(streamed.record.events.size(), 512U);
  EXPECT_EQ(streamed.record.events.back().t_s, whole.record.events.back().t_s);
  EXPECT_EQ(streamed.metrics.contour_cells_mapped, whole.metrics.contour_cells_mapped);
  // The path: rows 0, 2, 4, ... 71998 and the last, 71999 (36001 points), the same either way.
  for (const MissionResult* r : {&whole, &streamed}) {
    const std::vector<TrackPoint>& path = r->record.path;
    ASSERT_EQ(path.size(), 36001U);
    for (std::size_t i = 0; i < path.size(); i += 997) {
      EXPECT_EQ(path[i].truth_m, whole.record.track[2 * i].truth.position_m) << i;
    }
    EXPECT_DOUBLE_EQ(path.back().t_s, 7200.0);
  }
  std::filesystem::remove_all(dir);
}

TEST(MissionRunner, GivenSameSeedThenIdenticalRecordAndDifferentSeedDiffers) {
  const auto a = runMission("mission1", {{"duration_s", "1800"}});
  const auto b = runMission("mission1", {{"duration_s", "1800"}});
  const auto c = runMission("mission1", {{"duration_s", "1800"}, {"seed", "2"}});
  ASSERT_EQ(a.record.track.size(), b.record.track.size());
  for (std::size_t i = 0; i < a.record.track.size(); ++i) {
    ASSERT_EQ(a.record.track[i].truth.position_m, b.record.track[i].truth.position_m) << i;
  }
  EXPECT_EQ(a.metrics.contour_cells_mapped, b.metrics.contour_cells_mapped);
  EXPECT_EQ(a.record.detections.size(), b.record.detections.size());
  EXPECT_NE(a.record.track.back().truth.position_m, c.record.track.back().truth.position_m);
}

TEST(MissionRunner, GivenMission3WithATenthOfTheCurrentThenPaperSizedDriftAndFeatureKept) {
  const MissionResult r = runMission("mission3_weak_current");
  ASSERT_TRUE(r.ok);
  EXPECT_GE(r.metrics.nav_error_final_m, 250.0);
  EXPECT_LE(r.metrics.nav_error_final_m, 550.0) << "the paper reports ~350 m";
  EXPECT_GE(r.metrics.contour_coverage, 0.5) << "true-frame coverage";
  EXPECT_FALSE(r.metrics.grounded);
}

TEST(MissionRunner, GivenPerfectNavigationWithDriftEstimationThenNoFalseLockCorrects) {
  const struct {
    const char* why;
    const char* mission;
    const char* duration_s;
    const char* north_m;
    const char* east_m;
    const char* heading_deg;
  } cases[] = {
      // Merimbula from the drift sweep's random start 9: a chance alignment of passes locked
      // at (0.092 E, -0.031 N) m/s in both directions at 5079 s, the 470 m correction sent the
      // vehicle ashore and it grounded at 1.5 h. A lock must explain the crossovers much
      // better than no current does.
      {"Merimbula start 9", "merimbula", "6000", "1003.6005867876521", "1270.0840156887284",
       "148.34330385657674"},
      // The basin from start 0: the spirals and the contour's zig-zag cross their own track
      // only 4 times in 3.7 h (too few to judge no current), and a current of (0.21 E,
      // 0.05 N) m/s folded passes into 41 agreeing crossings and locked at 13268 s; its
      // correction was held to the end (0.84 of the contour against 0.89 without the
      // estimator). The few crossings no current has refuse a minimum that explains its own
      // crossings much worse than they agree.
      {"basin start 0", "mission1", "14000", "590.251721263298", "1461.0376679234412",
       "302.26588627551115"},
  };
  for (const auto& c : cases) {
    const MissionResult r =
        runFromDriftSweepStart(c.mission, c.duration_s, c.north_m, c.east_m, c.heading_deg);
    ASSERT_TRUE(r.ok) << c.why;
    EXPECT_FALSE(r.metrics.grounded) << c.why;
    EXPECT_LT(r.metrics.corrected_nav_error_max_m, 5.0) << c.why;
  }
}

TEST(MissionRunner, GivenAFoldLockedBeforeTheTrackCrossedItselfThenARecheckMovesItToNoCurrent) {
  // The basin from the drift sweep's random start 6 with Mission 3's heading and speed biases
  // and no current: before the track had crossed itself, a current of (-0.233 E, -0.033 N) m/s
  // folded it into 23 crossings agreeing to 0.02 m and locked at 3217 s; the hourly rechecks
  // found no current agreeing as well on 584 crossings and more, but not at half the cost, and
  // the lock and its kilometres of correction were held to the end (0.11 of the contour
  // against 0.81 without the estimator). A minimum no worse on many times the crossovers now
  // replaces the lock; at no current, the lock and its correction are dropped (at 10421 s;
  // the correction then slews back at 1 m/s).
  const MissionResult r = runFromDriftSweepStart(
      "mission1", "13500", "387.18233597352594", "481.6998353863966", "61.71351571859193",
      {{"navigation.heading_bias_deg", "-1.1"}, {"navigation.speed_bias_mps", "-0.05"}});
  ASSERT_TRUE(r.ok);
  EXPECT_FALSE(r.metrics.grounded);
  EXPECT_LT(std::hypot(r.metrics.drift_current_east_mps, r.metrics.drift_current_north_mps), 0.005);
  // The biases alone (unobservable to the crossings: they rotate and scale the track about
  // its start) leave the dead-reckoned error; the correction must not add to it.
  EXPECT_LT(r.metrics.corrected_nav_error_final_m, 1.5 * r.metrics.nav_error_final_m + 5.0);
}

TEST(MissionRunner, GivenMission3AsPrintedThenDriftIsKilometres) {
  const MissionResult r = runMission("mission3");
  ASSERT_TRUE(r.ok);
  // 0.11 m/s of unsensed current: the estimate is off by about 0.11 m/s * t.
  const double t = r.metrics.sim_time_s;
  EXPECT_GT(r.metrics.nav_error_max_m, 0.7 * 0.11 * t);
}

TEST(MissionRunner, GivenMerimbulaThenRealContourIsFoundAndTrackedWithoutGrounding) {
  const MissionResult r = runMission("merimbula");
  ASSERT_TRUE(r.ok);
  const Metrics& m = r.metrics;
  EXPECT_FALSE(m.grounded);
  EXPECT_GE(m.feature_precision, 0.9);
  EXPECT_NEAR(m.contour_length_m, 3524.0, 50.0);
  ASSERT_EQ(m.coverage_over_time.size(), 6u);  // 1, 2, 3, 5, 8, 10 h
  EXPECT_GE(m.coverage_over_time[3].contour_coverage, 0.35) << "at 5 h (measured 0.46)";
  EXPECT_GE(m.coverage_over_time.back().contour_coverage, 0.82) << "at 10 h (measured 0.859)";
}

// Beyond the paper (search.seek: ends_first, docs/CONFIG.md): with the default 5-ping filter,
// seed 1's tracking fronts die on either side of the loop's west branch (~950N and ~1300N)
// while others still have candidates; when C empties at 7.9 h the paper's rule goes to the
// largest unmapped region, far to the west, and the branch stays unmapped. Going back past
// each open end of the feature map first re-acquires it.
TEST(MissionRunner, GivenMerimbulaSeed1FrontDeathWhenSeekEndsFirstThenTheBranchIsReacquired) {
  // The reflex of that time (safety.escape reciprocal): with the retrace escape the seed-1 run
  // searches differently and no front dies (0.854 with the paper's rule alone).
  const std::vector<std::pair<std::string, std::string>> base = {
      {"seed", "1"},
      {"behavior.overrides.sensor.filter_window_samples", "5"},
      {"behavior.overrides.safety.escape", "reciprocal"}};
  const MissionResult paper = runMission("merimbula", base);
  std::vector<std::pair<std::string, std::string>> ends = base;
  ends.emplace_back("behavior.overrides.search.seek", "ends_first");
  const MissionResult recovered = runMission("merimbula", ends);
  ASSERT_TRUE(paper.ok);
  ASSERT_TRUE(recovered.ok);
  EXPECT_LE(paper.metrics.contour_coverage, 0.76) << "the paper's rule, measured 0.741";
  EXPECT_GE(recovered.metrics.contour_coverage, 0.84) << "measured 0.859";
  EXPECT_GE(recovered.metrics.contour_coverage, paper.metrics.contour_coverage + 0.08);
  EXPECT_GE(recovered.metrics.feature_precision, 0.95);
  EXPECT_FALSE(recovered.metrics.grounded);
}

// The floors, as means over seeds 1-5 (docs/MISSIONS.md "Floors").
struct SeedMeans {
  double coverage_at_1h = 0.0;
  double coverage_at_5h = 0.0;
  double coverage_end = 0.0;
  double crossed_end = 0.0;
  double nav_error_final_m = 0.0;
  double tracking_rate_cells_per_h = 0.0;  ///< mean over the seeds (a seed with none: 0)
  double min_precision = 1.0;
  int grounded = 0;
  double earliest_grounding_h = std::numeric_limits<double>::infinity();
};

SeedMeans meansOverSeeds(const std::string& name, int seeds = 5,
                         const std::vector<std::pair<std::string, std::string>>& extra = {},
                         int first_seed = 1) {
  SeedMeans out;
  for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
    std::vector<std::pair<std::string, std::string>> overrides = {{"seed", std::to_string(seed)}};
    overrides.insert(overrides.end(), extra.begin(), extra.end());
    const MissionResult r = runMission(name, overrides);
    EXPECT_TRUE(r.ok) << name << " seed " << seed;
    const Metrics& m = r.metrics;
    for (const CoverageAt& c : m.coverage_over_time) {
      if (std::abs(c.t_h - 1.0) < 1e-9) out.coverage_at_1h += c.contour_coverage / seeds;
      if (std::abs(c.t_h - 5.0) < 1e-9) out.coverage_at_5h += c.contour_coverage / seeds;
    }
    out.coverage_end += m.contour_coverage / seeds;
    out.crossed_end += m.contour_crossed / seeds;
    out.nav_error_final_m += m.nav_error_final_m / seeds;
    out.tracking_rate_cells_per_h += std::max(m.tracking_rate_cells_per_h, 0.0) / seeds;
    out.min_precision = std::min(out.min_precision, m.feature_precision);
    out.grounded += m.grounded ? 1 : 0;
    if (m.grounded)
      out.earliest_grounding_h = std::min(out.earliest_grounding_h, m.sim_time_s / 3600.0);
  }
  return out;
}

/// The means over the seeds of `a` and `b` together (`a` over na seeds, `b` over nb).
SeedMeans pooled(const SeedMeans& a, int na, const SeedMeans& b, int nb) {
  const double wa = static_cast<double>(na) / (na + nb);
  const double wb = 1.0 - wa;
  SeedMeans out;
  out.coverage_at_1h = wa * a.coverage_at_1h + wb * b.coverage_at_1h;
  out.coverage_at_5h = wa * a.coverage_at_5h + wb * b.coverage_at_5h;
  out.coverage_end = wa * a.coverage_end + wb * b.coverage_end;
  out.crossed_end = wa * a.crossed_end + wb * b.crossed_end;
  out.nav_error_final_m = wa * a.nav_error_final_m + wb * b.nav_error_final_m;
  out.tracking_rate_cells_per_h =
      wa * a.tracking_rate_cells_per_h + wb * b.tracking_rate_cells_per_h;
  out.min_precision = std::min(a.min_precision, b.min_precision);
  out.grounded = a.grounded + b.grounded;
  out.earliest_grounding_h = std::min(a.earliest_grounding_h, b.earliest_grounding_h);
  return out;
}

// The predictive tracker (planner.tracking: predictive, the library default; the mission files
// select the paper's planner), from the same starts.
const std::vector<std::pair<std::string, std::string>> kPredictive = {
    {"behavior.overrides.planner.tracking", "predictive"}};

TEST(MissionRunner, GivenThePredictiveTrackerThenItsCountersReachTheOutputsAndThePapersDoNot) {
  for (const bool predictive : {true, false}) {
    const MissionLoadResult loaded =
        loadMission(kMissions + "mission1.yaml",
                    {{"duration_s", "3600"},
                     {"behavior.overrides.planner.tracking", predictive ? "predictive" : "paper"}});
    ASSERT_TRUE(loaded.ok());
    sim::Bathymetry world;
    std::string error;
    ASSERT_TRUE(loadWorld(loaded.config.world, &world, &error)) << error;
    MissionRunner runner(loaded.config, world);
    ASSERT_TRUE(runner.run().ok);
    const BehaviorProducts p = productsOf(runner.stack());
    EXPECT_EQ(p.has_tracker, predictive);
    if (predictive) {
      // One hour of tracking round Mission 1's trench: ~200 crossings, few lines lost.
      EXPECT_GE(p.tracker.tracked_crossings, 100u);
      EXPECT_LE(p.tracker.lost, p.tracker.tracked_crossings / 5);
      EXPECT_GE(p.tracker.aims, p.tracker.tracked_crossings);
    }
  }
}

TEST(MissionFloors, GivenMission1WithThePredictiveTrackerThenThreeTimesThePaperInTheFirstHour) {
  const SeedMeans m = meansOverSeeds("mission1", 5, kPredictive);
  EXPECT_GE(m.coverage_at_1h, 0.70) << "measured 0.81 (the paper's planner: 0.27)";
  // Issue 11's floor. Before the hole retry 0.946 (0.948, 0.940, 0.944, 0.948, 0.948).
  EXPECT_GE(m.coverage_end, 0.95) << "at 5 h, measured 0.952 (0.957, 0.948, 0.961, 0.948, 0.944)";
  EXPECT_GE(m.min_precision, 0.95) << "measured 0.996";
  EXPECT_EQ(m.grounded, 0);
}

TEST(MissionFloors, GivenMerimbulaWithThePredictiveTrackerThenTwiceThePaperAtFiveHours) {
  const SeedMeans m = meansOverSeeds("merimbula", 5, kPredictive);
  EXPECT_GE(m.coverage_at_5h, 0.80) << "measured 0.937 (the paper's planner: 0.433)";
  EXPECT_GE(m.coverage_end, 0.935) << "at 10 h, measured 0.948 (0.949, 0.952, 0.949, 0.941, 0.949)";
  EXPECT_GE(m.min_precision, 0.95);
  // merimbula.yaml pins the paper's reflex (turn away at the minimum altitude, no learned
  // shallow layer): seed 4 grounds at 7.3 h, searching the north-east shallows for new
  // features once the map is done, where the bank rises faster than the turn. Never while
  // mapping; the library's defaults never ground (the next tests).
  EXPECT_LE(m.grounded, 1);
  EXPECT_GT(m.earliest_grounding_h, 5.0);
}

// The library's defaults beyond the paper (the mission files pin the paper's): the predictive
// tracker, the learned shallow layer and the shoaling anticipation of the reflex.
const std::vector<std::pair<std::string, std::string>> kBeyondThePaper = {
    {"behavior.overrides.planner.tracking", "predictive"},
    {"behavior.overrides.safety.learned_shallow", "true"},
    {"behavior.overrides.safety.shoaling_lookahead_s", "10"}};

// Issue 13's fault floor: 10 % altimeter dropouts with 1 % outliers (uniform false ranges)
// cost less than 0.05 coverage on Merimbula at 10 h. Without the outlier gate
// (sensor.outlier_gate_m: 0, the paper's moving average alone) they cost 0.90: a spike moves
// the filtered depth by a fifth of itself for five samples (config/sweeps/faults.yaml).
TEST(MissionFloors, GivenMerimbulaWithSensorFaultsThenLessThanFivePercentCoverageLost) {
  std::vector<std::pair<std::string, std::string>> faulty = kBeyondThePaper;
  faulty.emplace_back("altimeter.dropout_probability", "0.1");
  faulty.emplace_back("altimeter.outlier_probability", "0.01");
  const SeedMeans clean = meansOverSeeds("merimbula", 3, kBeyondThePaper);
  const SeedMeans noisy = meansOverSeeds("merimbula", 3, faulty);
  EXPECT_LT(clean.coverage_end - noisy.coverage_end, 0.05)
      << "clean " << clean.coverage_end << ", faults " << noisy.coverage_end
      << " (seeds 1-5 measured: 0.957 and 0.961)";
  EXPECT_GE(noisy.min_precision, 0.95);
  EXPECT_EQ(noisy.grounded, 0);
  // Navigation glitches, 1 % of the samples 50 m off for one sample: 0.16 lost without the
  // jump gate (sensor.nav_jump_gate_m), 0.008 with it (seeds 1-5).
  std::vector<std::pair<std::string, std::string>> jumpy = kBeyondThePaper;
  jumpy.emplace_back("faults.nav_jump_probability", "0.01");
  jumpy.emplace_back("faults.nav_jump_m", "50");
  const SeedMeans jumped = meansOverSeeds("merimbula", 3, jumpy);
  EXPECT_LT(clean.coverage_end - jumped.coverage_end, 0.05)
      << "clean " << clean.coverage_end << ", jumps " << jumped.coverage_end;
}

TEST(MissionFloors, GivenMerimbulaWithTheDefaultsBeyondThePaperThenNoGroundingOverTwentySeeds) {
  // Seeds 1-20 (issue 11's grounding floor): with the tracker alone seed 7 grounded at 7.0 h
  // in a bay, turned back into it by the paper's reflex.
  const SeedMeans first5 = meansOverSeeds("merimbula", 5, kBeyondThePaper);
  const SeedMeans m = pooled(first5, 5, meansOverSeeds("merimbula", 15, kBeyondThePaper, 6), 15);
  EXPECT_EQ(m.grounded, 0);
  // Issue 11's floors (means over seeds 1-5). Before far candidates waited for the holes, the
  // direct hole crossing and the hole retry: 0.944, 0.953, 107.5 cells/h.
  EXPECT_GE(first5.coverage_at_5h, 0.80) << "measured 0.946";
  EXPECT_GE(first5.coverage_end, 0.95) << "at 10 h, measured 0.957";
  EXPECT_GE(first5.tracking_rate_cells_per_h, 120.0) << "measured 120.8";
  // Seeds 1-20. Before the tracker's repeat-detection rule and the 15 m lost distance: 0.891,
  // 0.936 and 83 cells/h; with the rule alone 0.920, 0.945, 101 cells/h; before the far
  // candidates, the direct hole crossing and the retry 0.942, 0.951, 109.4 cells/h.
  EXPECT_GE(m.coverage_at_5h, 0.935) << "measured 0.946";
  EXPECT_GE(m.coverage_end, 0.95) << "at 10 h, measured 0.959";
  EXPECT_GE(m.tracking_rate_cells_per_h, 112.0) << "measured 117.0";
  EXPECT_GE(m.min_precision, 0.95);
}

TEST(MissionFloors, GivenGeneratedWorldsWhereThePapersReflexGroundsThenTheDefaultsDoNot) {
  // Runs of config/sweeps/procedural.yaml's kind (world seed, the drawn start, exact). With
  // the paper's reflex (no learned shallow layer, no anticipation) and the other defaults as
  // they stand (the predictive tracker, 200 m search laps), 9 of 400 runs ground (start seeds 7,
  // 11, 12, 13); the defaults ground none of those 400. All nine are here: w2 at 1.1 h, w21 at
  // 0.1 h, w22 at 0.5 h, w57 at 0.8 h (start seed 11), w42 at 5.0 h (12), w20 at 1.6 h, w38 at
  // 7.6 h, w44 at 0.5 h and w47 at 6.4 h (13). w82, w13, w24, w91, w9, w38 (another start), w67,
  // w72 and w100 grounded that way under earlier defaults (the paths changed): they stay as runs
  // the defaults must not ground.
  struct Case {
    const char* world_seed;
    const char* north_m;
    const char* east_m;
    const char* heading_deg;
    bool grounds_without;  ///< with safety.learned_shallow false and no anticipation
  };
  const Case cases[] = {
      {"2", "243.70960334613812", "663.0641323327711", "154.68108391805154", true},
      {"21", "441.099744325555", "313.8993843711735", "353.7282667583835", true},
      {"22", "570.3133003187738", "337.71928949368316", "5.727040273714112", true},
      {"57", "242.21612518366416", "671.1737496497399", "260.9963054639256", true},
      {"42", "1414.4422242777318", "338.9421590673504", "54.120395589157226", true},
      {"20", "1586.412192921541", "837.4340139185239", "320.856290926557", true},
      {"38", "1521.985758027209", "1977.8082749766154", "171.41613203365458", true},
      {"44", "519.8410744238032", "1953.874371250935", "334.45719115313324", true},
      {"47", "1215.566472610085", "824.6384278345422", "153.36068758475588", true},
      {"82", "201.77908024266907", "1105.0834531397081", "47.15823582348665", false},
      {"13", "1061.6011284523775", "1845.3900032189251", "166.47664627410344", false},
      {"24", "1032.0279706507763", "294.0932365214989", "15.55712850429856", false},
      {"91", "1362.5161442307103", "219.34237927042707", "185.77432432486503", false},
      {"9", "847.4809643327516", "1462.8967373812925", "355.34591043857756", false},
      {"38", "214.43919953279718", "1444.9888312748908", "157.70690488660898", false},
      {"67", "817.8318876478138", "298.5426188817493", "79.13695355492152", false},
      {"72", "1084.6449308762344", "1429.6026475634512", "312.78824676222274", false},
      {"100", "794.0602914852122", "1745.3348086304397", "263.22529506576404", false},
  };
  for (const Case& c : cases) {
    std::vector<std::pair<std::string, std::string>> o = {
        {"world.seed", c.world_seed},
        {"start.north_m", c.north_m},
        {"start.east_m", c.east_m},
        {"start.compass_heading_deg", c.heading_deg},
        {"behavior.overrides.mission.search_origin",
         std::string("{north_m: ") + c.north_m + ", east_m: " + c.east_m + "}"}};
    const MissionResult with = runMission("procedural", o);
    EXPECT_FALSE(with.metrics.grounded) << "world " << c.world_seed;
    EXPECT_GE(with.metrics.contour_coverage, 0.85) << "world " << c.world_seed;
    if (c.grounds_without) {
      o.emplace_back("behavior.overrides.safety.learned_shallow", "false");
      o.emplace_back("behavior.overrides.safety.shoaling_lookahead_s", "0");
      EXPECT_TRUE(runMission("procedural", o).metrics.grounded) << "world " << c.world_seed;
    }
  }
}

TEST(MissionRunner, GivenAFeatureSizeThenTheSpiralsLapsWidenAndMission2sPitsAreFoundSooner) {
  // search.feature_size_m 150: laps 150 m apart instead of Table I's ~99 m; Mission 2's first
  // detection measured 3875 s against 6454 s (seeds 1-3 alike); 5 h coverage 0.92-0.93 either way.
  auto first = [](const char* feature_size_m) {
    const MissionResult r = runMission(
        "mission2",
        {{"duration_s", "7200"}, {"behavior.overrides.search.feature_size_m", feature_size_m}});
    return r.metrics.time_to_first_detection_s;
  };
  const double table_i = first("0");
  const double wide = first("150");
  ASSERT_GT(table_i, 0.0);
  ASSERT_GT(wide, 0.0);
  EXPECT_LT(wide, 0.7 * table_i) << "Table I " << table_i << " s, 150 m laps " << wide << " s";
}

TEST(MissionFloors, GivenMission1OverFiveSeedsThenMeanCoverageAtLeastPointEightInFiveHours) {
  const SeedMeans m = meansOverSeeds("mission1");
  EXPECT_GE(m.coverage_end, 0.80) << "measured 0.876";
  EXPECT_EQ(m.grounded, 0);
  EXPECT_GE(m.min_precision, 0.95);
}

TEST(MissionFloors, GivenMission2OverFiveSeedsThenEverySeedFindsTheNorthEastTrenchAndBothPits) {
  const core::Point2 pit1(1380.0, 1380.0);
  const core::Point2 pit2(1570.0, 1295.0);
  const core::GridGeometry g(core::Box2{200.0, 200.0, 2000.0, 1600.0}, 10.0);
  for (int seed = 1; seed <= 5; ++seed) {
    const MissionResult r = runMission("mission2", {{"seed", std::to_string(seed)}});
    ASSERT_TRUE(r.ok);
    ASSERT_FALSE(r.record.detections.empty()) << "seed " << seed;
    const core::Point2 first = r.record.detections.front().true_m;
    EXPECT_LT(std::min((first - pit1).norm(), (first - pit2).norm()), 200.0) << "seed " << seed;
    EXPECT_GE(featureCellsNear(r, g, pit1, 130.0), 10) << "seed " << seed;
    EXPECT_GE(featureCellsNear(r, g, pit2, 130.0), 10) << "seed " << seed;
    EXPECT_FALSE(r.metrics.grounded) << "seed " << seed;
    EXPECT_GE(r.metrics.feature_precision, 0.95) << "seed " << seed;
  }
}

TEST(MissionFloors, GivenMission3WeakCurrentOverFiveSeedsThenPaperSizedDriftAndHalfTheContour) {
  const SeedMeans m = meansOverSeeds("mission3_weak_current");
  EXPECT_GE(m.coverage_end, 0.5) << "true-frame coverage, measured 0.753";
  EXPECT_GE(m.nav_error_final_m, 250.0) << "measured 384 m; the paper reports ~350 m";
  EXPECT_LE(m.nav_error_final_m, 550.0);
  EXPECT_EQ(m.grounded, 0);
}

TEST(MissionRunner, GivenMission3WeakCurrentWithDriftEstimationThenTheCurrentFoundAndTheMapTrue) {
  // Issue 14: the estimator on the closed loop. The track's drift rate is the current plus
  // the biases' similarity, (0.0110, 0.0040) m/s in the navigation's frame (measured on the
  // uncorrected track); detections are placed where the vehicle truly was, whatever the
  // correction in force.
  const MissionResult r =
      runMission("mission3_weak_current",
                 {{"duration_s", "21600"}, {"behavior.overrides.drift.enabled", "true"}});
  ASSERT_TRUE(r.ok);
  const Metrics& m = r.metrics;
  EXPECT_TRUE(m.drift_enabled);
  EXPECT_EQ(m.drift_observable_directions, 2);
  EXPECT_NEAR(m.drift_current_east_mps, 0.0110, 0.002) << "measured 0.0105";
  EXPECT_NEAR(m.drift_current_north_mps, 0.0040, 0.002) << "measured 0.0036";
  EXPECT_LT(m.corrected_nav_error_final_m, 0.5 * m.nav_error_final_m)
      << "navigation " << m.nav_error_final_m << " m";
  EXPECT_GE(m.feature_precision, 0.95) << "detections placed at the believed, not true, point";
  EXPECT_FALSE(m.grounded);
  // The maps move with the estimate (map_history.h): the behavior's own map, judged where it
  // believes the features are, measured 0.85 (0.72 with drift.map_history_records 0).
  EXPECT_GE(m.drift_map_rebuilds, 1);
  EXPECT_GE(m.map_precision, 0.8);
  const auto drift_events = std::count_if(r.record.events.begin(), r.record.events.end(),
                                          [](const MissionEvent& e) { return e.kind == "drift"; });
  EXPECT_GE(drift_events, 1);
}

TEST(MissionFloors, GivenMerimbulaOverFiveSeedsThenFloorsAtFiveAndTenHours) {
  const SeedMeans m = meansOverSeeds("merimbula");
  EXPECT_GE(m.coverage_at_5h, 0.35) << "measured 0.433";
  EXPECT_GE(m.coverage_end, 0.85) << "measured 0.859 (0.859, 0.876, 0.839, 0.851, 0.868)";
  EXPECT_GE(m.min_precision, 0.9);
  EXPECT_EQ(m.grounded, 0);
  EXPECT_GE(m.coverage_end, m.crossed_end - 0.05) << "detections lost along the path";
}

TEST(MissionRunner, GivenStopRaisedMidMissionThenEndsAfterThatStepRecordedAsInterrupted) {
  const MissionLoadResult loaded =
      loadMission(kMissions + "mission1.yaml", {{"duration_s", "3600"}});
  ASSERT_TRUE(loaded.ok());
  sim::Bathymetry world;
  std::string error;
  ASSERT_TRUE(loadWorld(loaded.config.world, &world, &error)) << error;
  std::atomic<bool> stop{false};
  MissionRunner runner(loaded.config, world);
  const MissionResult r = runner.run(
      [&](double f) {
        if (f >= 0.3) stop.store(true);
      },
      &stop);
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(r.interrupted);
  EXPECT_NEAR(r.metrics.sim_time_s, 0.3 * 3600.0, 0.02 * 3600.0);
  ASSERT_FALSE(r.record.events.empty());
  EXPECT_EQ(r.record.events.back().kind, "interrupted");
  ASSERT_FALSE(r.record.track.empty());
  EXPECT_DOUBLE_EQ(r.record.track.back().t_s, r.metrics.sim_time_s) << "the last step is a row";
  EXPECT_GT(r.metrics.contour_cells_mapped, 0) << "the part run is kept";

  // Never raised: the mission runs to its end, not interrupted.
  std::atomic<bool> never{false};
  MissionRunner whole(loaded.config, world);
  const MissionResult w = whole.run({}, &never);
  EXPECT_FALSE(w.interrupted);
  EXPECT_NEAR(w.metrics.sim_time_s, 3600.0, 0.2);
}

TEST(MissionRunner, GivenASmallZoneThenItIsExhaustedOnceWithAnEventAndTheTime) {
  // 400 x 400 m around the start: the trench's north edge is tracked across it, the rest is
  // searched region by region until no region is left.
  const MissionResult r =
      runMission("mission1", {{"duration_s", "14400"},
                              {"behavior.overrides.mission.zone",
                               "{west_m: 500, south_m: 600, east_m: 900, north_m: 1000}"}});
  ASSERT_TRUE(r.ok);
  ASSERT_GT(r.zone_exhausted_s, 0.0);
  EXPECT_LT(r.zone_exhausted_s, 14400.0);
  int events = 0;
  for (const MissionEvent& e : r.record.events) {
    if (e.kind != "exhausted") continue;
    ++events;
    EXPECT_DOUBLE_EQ(e.t_s, r.zone_exhausted_s);
  }
  EXPECT_EQ(events, 1) << "reported once, when it happens";
  EXPECT_NEAR(r.metrics.sim_time_s, 14400.0, 0.2) << "on_zone_exhausted: hold (default)";

  // on_zone_exhausted: end stops the mission there, with the same map up to that moment.
  const MissionResult e =
      runMission("mission1", {{"duration_s", "14400"},
                              {"behavior.overrides.mission.zone",
                               "{west_m: 500, south_m: 600, east_m: 900, north_m: 1000}"},
                              {"behavior.overrides.safety.on_zone_exhausted", "end"}});
  ASSERT_TRUE(e.ok);
  EXPECT_DOUBLE_EQ(e.zone_exhausted_s, r.zone_exhausted_s);
  EXPECT_NEAR(e.metrics.sim_time_s, e.zone_exhausted_s, 0.2);
  EXPECT_EQ(e.metrics.contour_cells_mapped, r.metrics.contour_cells_mapped);
  ASSERT_FALSE(e.record.events.empty());
  EXPECT_EQ(e.record.events.back().kind, "end");
  EXPECT_NE(e.record.events.back().detail.find("zone exhausted"), std::string::npos);
  // Mission 1 as shipped never runs out of zone in 5 h.
  EXPECT_LT(runMission("mission1", {{"duration_s", "3600"}}).zone_exhausted_s, 0.0);
}

TEST(MissionRunner, GivenAProceduralWorldThenLoadWorldBuildsTheGeneratorsGrid) {
  const MissionLoadResult loaded =
      loadMission(kMissions + "procedural.yaml", {{"world.seed", "12"}});
  ASSERT_TRUE(loaded.ok()) << loaded.errors.front();
  sim::Bathymetry world;
  std::string error;
  ASSERT_TRUE(loadWorld(loaded.config.world, &world, &error)) << error;
  const sim::Bathymetry direct = sim::makeProceduralWorld({}, 12).bathymetry;
  ASSERT_EQ(world.data().size(), direct.data().size());
  EXPECT_EQ(
      std::memcmp(world.data().data(), direct.data().data(), direct.data().size() * sizeof(float)),
      0);
  EXPECT_EQ(world.name(), "procedural_12");
  WorldConfig bad = loaded.config.world;
  bad.procedural.trench_count_min = 0;
  EXPECT_FALSE(loadWorld(bad, &world, &error));
  EXPECT_NE(error.find("trench_count_min"), std::string::npos) << error;
}

TEST(MissionRunner, GivenTheProceduralMissionThenItFindsAContourFromTheZoneCentre) {
  const MissionResult r = runMission("procedural", {{"duration_s", "10800"}});
  ASSERT_TRUE(r.ok);
  const Metrics& m = r.metrics;
  EXPECT_FALSE(m.grounded);
  EXPECT_GT(m.contour_cells, 100);
  EXPECT_GT(m.time_to_first_detection_s, 0.0);
  EXPECT_GT(m.contour_coverage, 0.2);
  EXPECT_GT(m.tracking_rate_cells_per_h, 0.0);
}

TEST(MissionRunner, GivenMissingGridThenLoadWorldFailsWithThePath) {
  WorldConfig w;
  w.type = WorldConfig::Type::kGrid;
  w.path = "/nonexistent/grid.yaml";
  sim::Bathymetry b;
  std::string error;
  EXPECT_FALSE(loadWorld(w, &b, &error));
  EXPECT_NE(error.find("/nonexistent/grid.yaml"), std::string::npos) << error;
}

TEST(MissionRunner, GivenRasterWorldThenLoadWorldEqualsTheSidecarsGridOrNamesTheProblem) {
  const std::string data = std::string(TRENCH_FINDER_SOURCE_DIR) +
                           "/data/bathymetry/merimbula_anuga_10m_crop2000x1600/"
                           "merimbula_anuga_10m_crop2000x1600";
  WorldConfig grid;
  grid.type = WorldConfig::Type::kGrid;
  grid.path = data + ".yaml";
  WorldConfig raster;
  raster.type = WorldConfig::Type::kRaster;
  raster.path = data + "_depth_f32.tif";
  sim::Bathymetry a;
  sim::Bathymetry b;
  std::string error;
  ASSERT_TRUE(loadWorld(grid, &a, &error)) << error;
  ASSERT_TRUE(loadWorld(raster, &b, &error)) << error;
  ASSERT_EQ(a.data().size(), b.data().size());
  EXPECT_EQ(std::memcmp(a.data().data(), b.data().data(), a.data().size() * sizeof(float)), 0);
  EXPECT_EQ(a.extent().east_m, b.extent().east_m);
  EXPECT_EQ(a.nativeOffset_m(), b.nativeOffset_m());
  // Elevation: the same file read as heights is the negated grid.
  raster.elevation = true;
  ASSERT_TRUE(loadWorld(raster, &b, &error)) << error;
  EXPECT_EQ(b.maxDepth_m(), -a.minDepth_m());
  // A variable the GeoTIFF does not hold.
  raster.variable = "depth";
  EXPECT_FALSE(loadWorld(raster, &b, &error));
  EXPECT_NE(error.find("no subdataset 'depth'"), std::string::npos) << error;
}

}  // namespace
}  // namespace trench_finder::mission
