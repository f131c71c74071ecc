// Copyright 2026 trench_finder developers. Apache-2.0.

#include "trench_finder/config/config_loader.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "trench_finder/config/config_yaml.h"

#ifndef TRENCH_FINDER_SOURCE_DIR
#error "TRENCH_FINDER_SOURCE_DIR must be defined (CMake does; or -DTRENCH_FINDER_SOURCE_DIR=...)"
#endif

namespace trench_finder::config {
namespace {

using core::DetectionType;
using core::FeatureMode;
using core::LookupFrame;
using core::RankingMethod;
using core::RegionSide;
using core::SearchMode;
using core::SurveyPattern;

std::string shippedConfig() {
  return std::string(TRENCH_FINDER_SOURCE_DIR) + "/config/trench_finder.yaml";
}

std::string dump(const LoadResult& r) {
  std::string out;
  for (const std::string& e : r.errors) out += "  " + e + "\n";
  return out;
}

/// True when some error contains every one of `parts`.
bool hasError(const LoadResult& r, const std::vector<std::string>& parts) {
  return std::any_of(r.errors.begin(), r.errors.end(), [&](const std::string& e) {
    return std::all_of(parts.begin(), parts.end(),
                       [&](const std::string& p) { return e.find(p) != std::string::npos; });
  });
}

/// The ring table, computed here independently of the ranker and the YAML:
/// rows North..South, columns West..East; ranked by squared Euclidean
/// distance, within a ring clockwise from North starting at North; the
/// first is rank 0 (as the ranker's generator); centre -1.
std::vector<int> ringTable(int h) {
  const int side = 2 * h + 1;
  std::vector<std::tuple<int, double, int>> cells;  // (d^2, compass angle, index)
  for (int r = 0; r < side; ++r) {
    for (int c = 0; c < side; ++c) {
      const int dx = c - h;  // East
      const int dy = h - r;  // North
      if (dx == 0 && dy == 0) continue;
      double compass = std::atan2(static_cast<double>(dx), static_cast<double>(dy));
      if (compass < 0.0) compass += 2.0 * 3.14159265358979323846;
      cells.emplace_back(dx * dx + dy * dy, compass, r * side + c);
    }
  }
  std::sort(cells.begin(), cells.end());
  std::vector<int> table(static_cast<std::size_t>(side * side), -1);
  int rank = 0;
  for (const auto& cell : cells) table[static_cast<std::size_t>(std::get<2>(cell))] = rank++;
  return table;
}

class TempFile {
 public:
  TempFile(const std::string& name, const std::string& text)
      : path_(::testing::TempDir() + "/tf_config_loader_test_" + name) {
    std::ofstream(path_) << text;
  }
  ~TempFile() { std::remove(path_.c_str()); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// ---------------------------------------------------------------------------
// The shipped file: the paper's Table I
// ---------------------------------------------------------------------------

TEST(ConfigLoader, GivenShippedConfigWhenLoadedThenItEqualsTableI) {
  const LoadResult r = loadConfigFile(shippedConfig());
  ASSERT_TRUE(r.ok()) << dump(r);
  const core::TrenchFinderConfig& c = r.config;
  EXPECT_EQ(c.mission.zone.west_m, 200.0);
  EXPECT_EQ(c.mission.zone.south_m, 200.0);
  EXPECT_EQ(c.mission.zone.east_m, 2000.0);
  EXPECT_EQ(c.mission.zone.north_m, 1600.0);
  EXPECT_EQ(c.search.mode, SearchMode::kSpiral);
  EXPECT_EQ(c.search.interval_m, 15.75);
  EXPECT_EQ(c.detection.type, DetectionType::kScalar);
  EXPECT_EQ(c.detection.threshold, 7.0);
  EXPECT_EQ(c.detection.dead_band, 0.02);
  EXPECT_EQ(c.planner.adjacency_radius_cells, 2);
  EXPECT_EQ(c.mission.cell_size_m, 10.0);
  EXPECT_EQ(c.planner.method, RankingMethod::kLookup);
  EXPECT_EQ(c.detection.mode, FeatureMode::kContour);
  ASSERT_TRUE(c.mission.has_search_origin);
  EXPECT_EQ(c.mission.search_origin_m.x(), 700.0);  // [800N, 700E]: x = East
  EXPECT_EQ(c.mission.search_origin_m.y(), 800.0);
}

TEST(ConfigLoader, GivenShippedConfigWhenLoadedThenEveryValueEqualsTheStructDefaults) {
  const LoadResult r = loadConfigFile(shippedConfig());
  ASSERT_TRUE(r.ok()) << dump(r);
  const core::TrenchFinderConfig& c = r.config;
  const core::TrenchFinderConfig d;
  EXPECT_EQ(c.arbiter.tick_rate_hz, d.arbiter.tick_rate_hz);
  EXPECT_EQ(c.sensor.filter_window_samples, d.sensor.filter_window_samples);
  EXPECT_EQ(c.sensor.min_valid_altitude_m, d.sensor.min_valid_altitude_m);
  EXPECT_EQ(c.sensor.max_valid_altitude_m, d.sensor.max_valid_altitude_m);
  EXPECT_EQ(c.sensor.max_sample_gap_s, d.sensor.max_sample_gap_s);
  EXPECT_EQ(c.detection.type, d.detection.type);
  EXPECT_EQ(c.detection.mode, d.detection.mode);
  EXPECT_EQ(c.detection.threshold, d.detection.threshold);
  EXPECT_EQ(c.detection.dead_band, d.detection.dead_band);
  EXPECT_EQ(c.detection.range_min, d.detection.range_min);
  EXPECT_EQ(c.detection.range_max, d.detection.range_max);
  EXPECT_EQ(c.detection.region_side, d.detection.region_side);
  EXPECT_EQ(c.detection.gradient_baseline_m, d.detection.gradient_baseline_m);
  EXPECT_EQ(c.planner.adjacency_radius_cells, d.planner.adjacency_radius_cells);
  EXPECT_EQ(c.planner.method, d.planner.method);
  EXPECT_EQ(c.planner.lookup.frame, d.planner.lookup.frame);
  EXPECT_EQ(c.planner.lookup.half_width_cells, d.planner.lookup.half_width_cells);
  EXPECT_EQ(c.planner.cost_alpha_per_m, d.planner.cost_alpha_per_m);
  EXPECT_EQ(c.planner.cost_beta_per_rad, d.planner.cost_beta_per_rad);
  EXPECT_EQ(c.planner.waypoint_timeout_s, d.planner.waypoint_timeout_s);
  EXPECT_EQ(c.planner.tracking, d.planner.tracking);
  EXPECT_EQ(c.planner.predictive.history, d.planner.predictive.history);
  EXPECT_EQ(c.planner.predictive.min_spacing_m, d.planner.predictive.min_spacing_m);
  EXPECT_EQ(c.planner.predictive.horizon_m, d.planner.predictive.horizon_m);
  EXPECT_EQ(c.planner.predictive.overshoot_min_m, d.planner.predictive.overshoot_min_m);
  EXPECT_EQ(c.planner.predictive.overshoot_max_m, d.planner.predictive.overshoot_max_m);
  EXPECT_EQ(c.planner.predictive.lost_distance_m, d.planner.predictive.lost_distance_m);
  EXPECT_EQ(c.planner.predictive.max_jump_m, d.planner.predictive.max_jump_m);
  EXPECT_EQ(c.planner.predictive.prune_candidates, d.planner.predictive.prune_candidates);
  EXPECT_EQ(c.search.mode, d.search.mode);
  EXPECT_EQ(c.search.interval_m, d.search.interval_m);
  EXPECT_EQ(c.search.max_radius_m, d.search.max_radius_m);
  EXPECT_EQ(c.search.wagon_wheel_spokes, d.search.wagon_wheel_spokes);
  EXPECT_EQ(c.search.lookahead_m, d.search.lookahead_m);
  EXPECT_EQ(c.search.random_seed, d.search.random_seed);
  EXPECT_EQ(c.search.seek, d.search.seek);
  EXPECT_EQ(c.search.end_lead_m, d.search.end_lead_m);
  EXPECT_EQ(c.search.end_lap_m, d.search.end_lap_m);
  EXPECT_EQ(c.search.end_radius_m, d.search.end_radius_m);
  EXPECT_EQ(c.survey.pattern, d.survey.pattern);
  EXPECT_EQ(c.survey.interval_factor, d.survey.interval_factor);
  EXPECT_EQ(c.mission.zone.west_m, d.mission.zone.west_m);
  EXPECT_EQ(c.mission.zone.south_m, d.mission.zone.south_m);
  EXPECT_EQ(c.mission.zone.east_m, d.mission.zone.east_m);
  EXPECT_EQ(c.mission.zone.north_m, d.mission.zone.north_m);
  EXPECT_EQ(c.mission.has_search_origin, d.mission.has_search_origin);
  EXPECT_EQ(c.mission.search_origin_m, d.mission.search_origin_m);
  EXPECT_EQ(c.mission.vehicle_depth_m, d.mission.vehicle_depth_m);
  EXPECT_EQ(c.mission.cruise_speed_mps, d.mission.cruise_speed_mps);
  EXPECT_EQ(c.mission.delay_s, d.mission.delay_s);
  EXPECT_EQ(c.mission.cell_size_m, d.mission.cell_size_m);
  EXPECT_EQ(c.mission.follow_pass_distance_m, d.mission.follow_pass_distance_m);
  EXPECT_EQ(c.mission.arrival_radius_m, d.mission.arrival_radius_m);
  EXPECT_EQ(c.safety.min_altitude_m, d.safety.min_altitude_m);
  EXPECT_EQ(c.safety.min_altitude_release_m, d.safety.min_altitude_release_m);
  EXPECT_EQ(c.safety.turn_away_hold_s, d.safety.turn_away_hold_s);
  EXPECT_EQ(c.safety.region_margin_m, d.safety.region_margin_m);
  EXPECT_EQ(c.safety.mission_time_limit_s, d.safety.mission_time_limit_s);
  EXPECT_EQ(c.safety.depth_envelope, d.safety.depth_envelope);
  EXPECT_EQ(c.safety.min_vehicle_depth_m, d.safety.min_vehicle_depth_m);
  EXPECT_EQ(c.safety.escape, d.safety.escape);
  EXPECT_EQ(c.safety.escape_speed_fraction, d.safety.escape_speed_fraction);
  EXPECT_EQ(c.safety.critical_altitude_fraction, d.safety.critical_altitude_fraction);
  EXPECT_EQ(c.safety.breadcrumb_spacing_m, d.safety.breadcrumb_spacing_m);
  EXPECT_EQ(c.safety.breadcrumb_count, d.safety.breadcrumb_count);
  EXPECT_EQ(c.adaptive.kind, d.adaptive.kind);
  EXPECT_EQ(c.adaptive.reactive.lost_distance_m, d.adaptive.reactive.lost_distance_m);
  EXPECT_EQ(c.adaptive.reactive.turn_timeout_s, d.adaptive.reactive.turn_timeout_s);
  EXPECT_EQ(c.adaptive.sclc.lost_timeout_s, d.adaptive.sclc.lost_timeout_s);
}

TEST(ConfigLoader, GivenShippedConfigWhenLoadedThenLookupTableIsTheNineByNineRingTable) {
  const LoadResult r = loadConfigFile(shippedConfig());
  ASSERT_TRUE(r.ok()) << dump(r);
  const std::vector<int>& t = r.config.planner.lookup.ranks;
  ASSERT_EQ(t.size(), 81u);
  EXPECT_EQ(t, ringTable(4));
  // Spot checks (row-major, row 0 = North, column 0 = West; centre index 40).
  EXPECT_EQ(t[40], -1);  // the vehicle cell
  EXPECT_EQ(t[31], 0);   // North neighbour first
  EXPECT_EQ(t[41], 1);   // then East
  EXPECT_EQ(t[49], 2);   // South
  EXPECT_EQ(t[39], 3);   // West
  EXPECT_EQ(t[32], 4);   // North-East diagonal: the next ring
  EXPECT_EQ(t[0], 79);   // North-West corner last
  std::vector<int> sorted(t.begin(), t.end());
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted[0], -1);
  for (int i = 0; i < 80; ++i) EXPECT_EQ(sorted[static_cast<std::size_t>(i) + 1], i);
}

/// Every leaf of the YAML tree as a dotted key (lists are leaves).
void collectKeys(const YAML::Node& n, const std::string& prefix, std::set<std::string>* out) {
  if (!n.IsMap()) {
    out->insert(prefix);
    return;
  }
  for (auto it = n.begin(); it != n.end(); ++it) {
    std::string key = prefix;
    if (!key.empty()) key += '.';
    key += it->first.Scalar();
    collectKeys(it->second, key, out);
  }
}

TEST(ConfigLoader, GivenShippedConfigWhenInspectedThenEveryKeyIsPresent) {
  std::set<std::string> keys;
  collectKeys(YAML::LoadFile(shippedConfig()), "", &keys);
  const std::set<std::string> expected = {
      "arbiter.tick_rate_hz",
      "sensor.filter_window_samples",
      "sensor.min_valid_altitude_m",
      "sensor.max_valid_altitude_m",
      "sensor.max_sample_gap_s",
      "sensor.outlier_gate_m",
      "sensor.outlier_window_samples",
      "sensor.nav_jump_gate_m",
      "sensor.nav_jump_confirm_samples",
      "detection.type",
      "detection.mode",
      "detection.threshold",
      "detection.dead_band",
      "detection.range_min",
      "detection.range_max",
      "detection.region_side",
      "detection.gradient_baseline_m",
      "planner.adjacency_radius_cells",
      "planner.method",
      "planner.lookup.frame",
      "planner.lookup.half_width_cells",
      "planner.lookup.ranks",
      "planner.cost_alpha_per_m",
      "planner.cost_beta_per_rad",
      "planner.waypoint_timeout_s",
      "planner.tracking",
      "planner.predictive.history",
      "planner.predictive.min_spacing_m",
      "planner.predictive.horizon_m",
      "planner.predictive.overshoot_min_m",
      "planner.predictive.overshoot_max_m",
      "planner.predictive.lost_distance_m",
      "planner.predictive.max_jump_m",
      "planner.predictive.prune_candidates",
      "search.mode",
      "search.interval_m",
      "search.feature_size_m",
      "search.max_radius_m",
      "search.wagon_wheel_spokes",
      "search.lookahead_m",
      "search.random_seed",
      "search.seek",
      "search.end_lead_m",
      "search.end_lap_m",
      "search.end_radius_m",
      "survey.pattern",
      "survey.interval_factor",
      "mission.zone.west_m",
      "mission.zone.south_m",
      "mission.zone.east_m",
      "mission.zone.north_m",
      "mission.search_origin.north_m",
      "mission.search_origin.east_m",
      "mission.vehicle_depth_m",
      "mission.cruise_speed_mps",
      "mission.delay_s",
      "mission.cell_size_m",
      "mission.follow_pass_distance_m",
      "mission.arrival_radius_m",
      "safety.min_altitude_m",
      "safety.min_altitude_release_m",
      "safety.turn_away_hold_s",
      "safety.region_margin_m",
      "safety.mission_time_limit_s",
      "safety.depth_envelope",
      "safety.min_vehicle_depth_m",
      "safety.escape",
      "safety.escape_speed_fraction",
      "safety.critical_altitude_fraction",
      "safety.breadcrumb_spacing_m",
      "safety.breadcrumb_count",
      "safety.learned_shallow",
      "safety.shoaling_lookahead_s",
      "safety.on_zone_exhausted",
      "adaptive.kind",
      "adaptive.reactive.lost_distance_m",
      "adaptive.reactive.turn_timeout_s",
      "adaptive.sclc.lost_timeout_s",
      "drift.enabled",
      "drift.sample_spacing_m",
      "drift.max_samples",
      "drift.min_separation_s",
      "drift.min_slope",
      "drift.update_interval_s",
      "drift.max_current_mps",
      "drift.observable_sigma_mps",
  };
  EXPECT_EQ(keys, expected);
}

// ---------------------------------------------------------------------------
// Values and conversions
// ---------------------------------------------------------------------------

TEST(ConfigLoader, GivenTrackingModesAndTheTrackerKeysWhenLoadedThenSelected) {
  const LoadResult r = loadConfigString(
      "planner:\n  tracking: paper\n  predictive:\n    history: 8\n    min_spacing_m: 7.5\n"
      "    horizon_m: 50\n    overshoot_min_m: 2\n    overshoot_max_m: 9\n"
      "    lost_distance_m: 40\n    max_jump_m: 30\n    prune_candidates: false\n",
      "t.yaml");
  ASSERT_TRUE(r.ok()) << dump(r);
  EXPECT_EQ(r.config.planner.tracking, core::TrackingMode::kPaper);
  const core::PredictiveTrackingConfig& p = r.config.planner.predictive;
  EXPECT_EQ(p.history, 8);
  EXPECT_EQ(p.min_spacing_m, 7.5);
  EXPECT_EQ(p.horizon_m, 50.0);
  EXPECT_EQ(p.overshoot_min_m, 2.0);
  EXPECT_EQ(p.overshoot_max_m, 9.0);
  EXPECT_EQ(p.lost_distance_m, 40.0);
  EXPECT_EQ(p.max_jump_m, 30.0);
  EXPECT_FALSE(p.prune_candidates);
  const LoadResult d = loadConfigString("planner:\n  tracking: predictive\n", "t.yaml");
  ASSERT_TRUE(d.ok()) << dump(d);
  EXPECT_EQ(d.config.planner.tracking, core::TrackingMode::kPredictive);
  EXPECT_EQ(core::TrenchFinderConfig{}.planner.tracking, core::TrackingMode::kPredictive)
      << "the library default";
}

TEST(ConfigLoader, GivenBadTrackerValuesWhenLoadedThenErrorsNameFileLineAndKey) {
  const LoadResult r = loadConfigString(
      "planner:\n  tracking: predictve\n  predictive:\n    prune_candidates: yes\n"
      "    horizon_m: 300\n",
      "t.yaml");
  ASSERT_FALSE(r.ok());
  const std::string all = dump(r);
  EXPECT_NE(all.find("t.yaml:2:"), std::string::npos) << all;
  EXPECT_NE(all.find("planner.tracking"), std::string::npos) << all;
  EXPECT_NE(all.find("t.yaml:4:"), std::string::npos) << all;
  EXPECT_NE(all.find("planner.predictive.prune_candidates: expected true or false"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("t.yaml:5:"), std::string::npos) << all;
  EXPECT_NE(all.find("planner.predictive.horizon_m"), std::string::npos) << all;
}

TEST(ConfigLoader, GivenEachBehaviorKindWhenLoadedThenSelected) {
  const std::vector<std::pair<std::string, core::BehaviorKind>> kinds = {
      {"trench_finder", core::BehaviorKind::kTrenchFinder},
      {"reactive", core::BehaviorKind::kReactive},
      {"sclc", core::BehaviorKind::kSclc},
      {"lawnmower", core::BehaviorKind::kLawnmower},
  };
  for (const auto& [name, kind] : kinds) {
    const LoadResult r = loadConfigString("adaptive:\n  kind: " + name + "\n", "k.yaml");
    ASSERT_TRUE(r.ok()) << name << "\n" << dump(r);
    EXPECT_EQ(r.config.adaptive.kind, kind) << name;
  }
}

TEST(ConfigLoader, GivenEachEscapeAndTheRetraceKeysWhenLoadedThenSelected) {
  const LoadResult r = loadConfigString(
      "safety:\n  escape: reciprocal\n  escape_speed_fraction: 0.3\n"
      "  critical_altitude_fraction: 0.25\n  breadcrumb_spacing_m: 2.5\n"
      "  breadcrumb_count: 1000\n",
      "e.yaml");
  ASSERT_TRUE(r.ok()) << dump(r);
  EXPECT_EQ(r.config.safety.escape, core::EscapeMode::kReciprocal);
  EXPECT_EQ(r.config.safety.escape_speed_fraction, 0.3);
  EXPECT_EQ(r.config.safety.critical_altitude_fraction, 0.25);
  EXPECT_EQ(r.config.safety.breadcrumb_spacing_m, 2.5);
  EXPECT_EQ(r.config.safety.breadcrumb_count, 1000);
  const LoadResult retrace = loadConfigString("safety:\n  escape: retrace\n", "e.yaml");
  ASSERT_TRUE(retrace.ok()) << dump(retrace);
  EXPECT_EQ(retrace.config.safety.escape, core::EscapeMode::kRetrace);
}

TEST(ConfigLoader, GivenUnknownEscapeWhenLoadedThenErrorNamesTheKeyAndTheChoices) {
  const LoadResult r = loadConfigString("safety:\n  escape: reverse\n", "e.yaml");
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(hasError(r, {"safety.escape", "'reverse'", "retrace, reciprocal"})) << dump(r);
}

TEST(ConfigLoader, GivenBadRetraceValuesWhenLoadedThenEachKeyIsReported) {
  const LoadResult r = loadConfigString(
      "safety:\n  escape_speed_fraction: 0\n  critical_altitude_fraction: 1\n"
      "  breadcrumb_spacing_m: -1\n  breadcrumb_count: 1\n",
      "e.yaml");
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(hasError(r, {"safety.escape_speed_fraction"})) << dump(r);
  EXPECT_TRUE(hasError(r, {"safety.critical_altitude_fraction"})) << dump(r);
  EXPECT_TRUE(hasError(r, {"safety.breadcrumb_spacing_m"})) << dump(r);
  EXPECT_TRUE(hasError(r, {"safety.breadcrumb_count"})) << dump(r);
}

TEST(ConfigLoader, GivenMisspelledBehaviorKindWhenLoadedThenErrorSuggestsTheRightOne) {
  const LoadResult r = loadConfigString("adaptive:\n  kind: reactiv\n", "k.yaml");
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(hasError(r, {"k.yaml:2:3", "adaptive.kind", "'reactiv'", "did you mean 'reactive'"}))
      << dump(r);
}

TEST(ConfigLoader, GivenUnknownBehaviorKindWhenLoadedThenErrorListsTheKinds) {
  const LoadResult r = loadConfigString("adaptive:\n  kind: planner9000\n", "k.yaml");
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(hasError(r, {"adaptive.kind", "trench_finder, reactive, sclc, lawnmower"}))
      << dump(r);
}

TEST(ConfigLoader, GivenNonPositiveBaselineParametersWhenLoadedThenErrorsAtTheirLines) {
  const LoadResult r = loadConfigString(
      "adaptive:\n  reactive:\n    lost_distance_m: 0\n  sclc:\n    lost_timeout_s: -1\n",
      "k.yaml");
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(hasError(r, {"k.yaml:3:", "adaptive.reactive.lost_distance_m", "must be > 0"}))
      << dump(r);
  EXPECT_TRUE(hasError(r, {"k.yaml:5:", "adaptive.sclc.lost_timeout_s", "must be > 0"})) << dump(r);
}

TEST(ConfigLoader, GivenOnZoneExhaustedWhenLoadedThenHoldByDefaultEndOrAnErrorNamingTheValues) {
  const TempFile none("exhausted_default.yaml", "safety: {min_altitude_m: 1.0}\n");
  const LoadResult d = loadConfigFile(none.path());
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d.config.safety.on_zone_exhausted, core::ZoneExhaustedAction::kHold);
  const TempFile end("exhausted_end.yaml", "safety:\n  on_zone_exhausted: end\n");
  const LoadResult e = loadConfigFile(end.path());
  ASSERT_TRUE(e.ok());
  EXPECT_EQ(e.config.safety.on_zone_exhausted, core::ZoneExhaustedAction::kEnd);
  const TempFile bad("exhausted_bad.yaml", "safety:\n  on_zone_exhausted: stop\n");
  const LoadResult b = loadConfigFile(bad.path());
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.errors.front().find("hold, end"), std::string::npos) << b.errors.front();
}

TEST(ConfigLoader, GivenDepthEnvelopeKeysWhenLoadedThenOnByDefaultOffOrErrorsNamingTheKey) {
  const LoadResult d = loadConfigString("safety: {min_altitude_m: 1.0}\n", "e.yaml");
  ASSERT_TRUE(d.ok()) << dump(d);
  EXPECT_TRUE(d.config.safety.depth_envelope);
  EXPECT_EQ(d.config.safety.min_vehicle_depth_m, 0.5);
  const LoadResult off =
      loadConfigString("safety:\n  depth_envelope: false\n  min_vehicle_depth_m: 1.25\n", "e.yaml");
  ASSERT_TRUE(off.ok()) << dump(off);
  EXPECT_FALSE(off.config.safety.depth_envelope);
  EXPECT_EQ(off.config.safety.min_vehicle_depth_m, 1.25);
  const LoadResult word = loadConfigString("safety:\n  depth_envelope: yes\n", "e.yaml");
  EXPECT_TRUE(hasError(word, {"e.yaml:2:3", "safety.depth_envelope", "true or false"}))
      << dump(word);
  const LoadResult quoted = loadConfigString("safety:\n  depth_envelope: \"false\"\n", "e.yaml");
  EXPECT_TRUE(hasError(quoted, {"e.yaml:2:3", "safety.depth_envelope"})) << dump(quoted);
  // Validation: deeper than the 2 m operating depth, at the key's line.
  const LoadResult deep = loadConfigString("safety:\n  min_vehicle_depth_m: 2.5\n", "e.yaml");
  EXPECT_TRUE(hasError(deep, {"e.yaml:2:3: safety.min_vehicle_depth_m: minimum vehicle depth 2.5 m",
                              "mission.vehicle_depth_m"}))
      << dump(deep);
  const LoadResult negative = loadConfigString("safety:\n  min_vehicle_depth_m: -0.5\n", "e.yaml");
  EXPECT_TRUE(hasError(negative, {"e.yaml:2:3", "safety.min_vehicle_depth_m", "must be >= 0"}))
      << dump(negative);
  // The contour must be reachable at the minimum depth: 1.2 m is 0.7 m below 0.5 m.
  const LoadResult contour =
      loadConfigString("detection: {threshold: 1.2}\nmission: {vehicle_depth_m: 0.5}\n", "e.yaml");
  EXPECT_TRUE(hasError(contour, {"detection.threshold", "safety.min_vehicle_depth_m"}))
      << dump(contour);
}

TEST(ConfigLoader, GivenSeekWhenLoadedThenRegionsByDefaultEndsFirstOrAnErrorNamingTheValues) {
  const TempFile none("seek_default.yaml", "search: {interval_m: 15.75}\n");
  const LoadResult d = loadConfigFile(none.path());
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d.config.search.seek, core::SeekMode::kRegions) << "the paper's rule by default";
  const TempFile ends("seek_ends.yaml",
                      "search:\n  seek: ends_first\n  end_lead_m: 0\n  end_radius_m: 45\n");
  const LoadResult e = loadConfigFile(ends.path());
  ASSERT_TRUE(e.ok());
  EXPECT_EQ(e.config.search.seek, core::SeekMode::kEndsFirst);
  EXPECT_EQ(e.config.search.end_lead_m, 0.0);
  EXPECT_EQ(e.config.search.end_radius_m, 45.0);
  const TempFile bad("seek_bad.yaml", "search:\n  seek: ends\n  end_lap_m: 0\n");
  const LoadResult b = loadConfigFile(bad.path());
  ASSERT_FALSE(b.ok());
  EXPECT_TRUE(hasError(b, {"seek_bad.yaml:2:", "search.seek", "regions, ends_first"})) << dump(b);
  EXPECT_TRUE(hasError(b, {"search.end_lap_m", "0 m"})) << dump(b);
}

TEST(LoadYamlMapFile, GivenAListOrAMissingFileThenFalseNamingTheFileAndWhatWasExpected) {
  const TempFile list("list.yaml", "- a\n- b\n");
  YAML::Node root;
  std::string error;
  EXPECT_FALSE(loadYamlMapFile(list.path(), "mission file", &root, &error));
  EXPECT_EQ(error, list.path() + ": a mission file must be a YAML map");
  EXPECT_FALSE(loadYamlMapFile(list.path() + ".missing", "sweep file", &root, &error));
  EXPECT_EQ(error, list.path() + ".missing: cannot open file");
  const TempFile map("map.yaml", "a: 1\n");
  ASSERT_TRUE(loadYamlMapFile(map.path(), "mission file", &root, &error)) << error;
  EXPECT_EQ(root["a"].as<int>(), 1);
}

TEST(ConfigLoader, GivenEmptyDocumentWhenLoadedThenDefaultsAndNoErrors) {
  const LoadResult r = loadConfigString("", "empty.yaml");
  ASSERT_TRUE(r.ok()) << dump(r);
  EXPECT_EQ(r.config.detection.threshold, 7.0);
  EXPECT_TRUE(r.config.planner.lookup.ranks.empty());
  const LoadResult sections = loadConfigString("arbiter:\nsafety:\n", "sections.yaml");
  EXPECT_TRUE(sections.ok()) << dump(sections);
}

TEST(ConfigLoader, GivenSearchOriginAutoWhenLoadedThenZoneCentreIsUsed) {
  const LoadResult r = loadConfigString("mission:\n  search_origin: auto\n", "auto.yaml");
  ASSERT_TRUE(r.ok()) << dump(r);
  EXPECT_FALSE(r.config.mission.has_search_origin);
}

TEST(ConfigLoader, GivenSearchOriginInNorthEastWhenLoadedThenConvertedToEastNorth) {
  const LoadResult r =
      loadConfigString("mission:\n  search_origin: {north_m: 1500, east_m: 300.5}\n", "o.yaml");
  ASSERT_TRUE(r.ok()) << dump(r);
  EXPECT_TRUE(r.config.mission.has_search_origin);
  EXPECT_EQ(r.config.mission.search_origin_m.x(), 300.5);
  EXPECT_EQ(r.config.mission.search_origin_m.y(), 1500.0);
}

TEST(ConfigLoader, GivenSearchOriginWithoutEastWhenLoadedThenError) {
  const LoadResult r = loadConfigString("mission:\n  search_origin: {north_m: 800}\n", "o.yaml");
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(hasError(r, {"o.yaml:2:3", "mission.search_origin", "missing east_m"})) << dump(r);
}

TEST(ConfigLoader, GivenMisspelledAutoWhenLoadedThenSuggestsAuto) {
  const LoadResult r = loadConfigString("mission:\n  search_origin: atuo\n", "o.yaml");
  EXPECT_TRUE(hasError(r, {"o.yaml:2:3", "mission.search_origin", "did you mean 'auto'"}))
      << dump(r);
}

TEST(ConfigLoader, GivenEveryEnumStringWhenLoadedThenTheMatchingValue) {
  struct Case {
    std::string yaml;
    std::function<bool(const core::TrenchFinderConfig&)> check;
  };
  const std::vector<Case> cases = {
      {"search: {mode: spiral}", [](auto& c) { return c.search.mode == SearchMode::kSpiral; }},
      {"search: {mode: lawnmower}",
       [](auto& c) { return c.search.mode == SearchMode::kLawnmower; }},
      {"search: {mode: box}", [](auto& c) { return c.search.mode == SearchMode::kBox; }},
      {"search: {mode: wagon_wheel}",
       [](auto& c) { return c.search.mode == SearchMode::kWagonWheel; }},
      {"search: {mode: reactive}", [](auto& c) { return c.search.mode == SearchMode::kReactive; }},
      {"detection: {type: gradient}",
       [](auto& c) { return c.detection.type == DetectionType::kGradient; }},
      {"detection: {type: scalar}",
       [](auto& c) { return c.detection.type == DetectionType::kScalar; }},
      {"detection: {mode: range}", [](auto& c) { return c.detection.mode == FeatureMode::kRange; }},
      {"detection: {mode: region}",
       [](auto& c) { return c.detection.mode == FeatureMode::kRegion; }},
      {"detection: {mode: contour}",
       [](auto& c) { return c.detection.mode == FeatureMode::kContour; }},
      {"detection: {region_side: below}",
       [](auto& c) { return c.detection.region_side == RegionSide::kBelow; }},
      {"detection: {region_side: above}",
       [](auto& c) { return c.detection.region_side == RegionSide::kAbove; }},
      {"planner: {method: cost}", [](auto& c) { return c.planner.method == RankingMethod::kCost; }},
      {"planner: {method: lookup}",
       [](auto& c) { return c.planner.method == RankingMethod::kLookup; }},
      {"planner: {lookup: {frame: vehicle}}",
       [](auto& c) { return c.planner.lookup.frame == LookupFrame::kVehicle; }},
      {"planner: {lookup: {frame: world}}",
       [](auto& c) { return c.planner.lookup.frame == LookupFrame::kWorld; }},
      {"survey: {pattern: spiral}",
       [](auto& c) { return c.survey.pattern == SurveyPattern::kSpiral; }},
      {"survey: {pattern: lawnmower}",
       [](auto& c) { return c.survey.pattern == SurveyPattern::kLawnmower; }},
      {"survey: {pattern: none}", [](auto& c) { return c.survey.pattern == SurveyPattern::kNone; }},
  };
  for (const Case& k : cases) {
    const LoadResult r = loadConfigString(k.yaml, "enum.yaml");
    EXPECT_TRUE(r.ok()) << k.yaml << "\n" << dump(r);
    EXPECT_TRUE(k.check(r.config)) << k.yaml;
  }
}

TEST(ConfigLoader, GivenNumbersInYamlNotationsWhenLoadedThenParsedExactly) {
  const LoadResult r = loadConfigString(
      "detection: {threshold: +7.25, dead_band: 2e-2, range_min: -.5, range_max: 8.}\n"
      "search: {random_seed: 18446744073709551615, wagon_wheel_spokes: +12}\n",
      "n.yaml");
  ASSERT_TRUE(r.ok()) << dump(r);
  EXPECT_EQ(r.config.detection.threshold, 7.25);
  EXPECT_EQ(r.config.detection.dead_band, 0.02);
  EXPECT_EQ(r.config.detection.range_min, -0.5);
  EXPECT_EQ(r.config.detection.range_max, 8.0);
  EXPECT_EQ(r.config.search.random_seed, UINT64_MAX);
  EXPECT_EQ(r.config.search.wagon_wheel_spokes, 12);
}

TEST(ConfigLoader, GivenCustomLookupTableWhenLoadedThenFlattenedRowMajor) {
  const LoadResult r = loadConfigString(
      "planner:\n  lookup:\n    frame: vehicle\n    half_width_cells: 1\n"
      "    ranks:\n      - [2, 1, 3]\n      - [5, -1, 6]\n      - [-1, 8, -1]\n",
      "t.yaml");
  ASSERT_TRUE(r.ok()) << dump(r);
  EXPECT_EQ(r.config.planner.lookup.ranks, (std::vector<int>{2, 1, 3, 5, -1, 6, -1, 8, -1}));
  EXPECT_EQ(r.config.planner.lookup.frame, LookupFrame::kVehicle);
}

TEST(ConfigLoader, GivenEmptyRanksListWhenLoadedThenTableIsGenerated) {
  const LoadResult r = loadConfigString("planner: {lookup: {ranks: []}}\n", "t.yaml");
  ASSERT_TRUE(r.ok()) << dump(r);
  EXPECT_TRUE(r.config.planner.lookup.ranks.empty());
}

// ---------------------------------------------------------------------------
// Unknown keys, wrong types, syntax, files
// ---------------------------------------------------------------------------

TEST(ConfigLoader, GivenMisspelledKeyWhenLoadedThenErrorWithLineColumnKeyAndSuggestion) {
  const LoadResult r =
      loadConfigString("detection:\n  type: scalar\n  tresholds: 7.0\n", "mission.yaml");
  ASSERT_EQ(r.errors.size(), 1u) << dump(r);
  EXPECT_EQ(r.errors[0],
            "mission.yaml:3:3: detection.tresholds: unknown key 'tresholds'; did you mean "
            "'threshold'?");
}

TEST(ConfigLoader, GivenUnknownKeyFarFromAnyWhenLoadedThenAllowedKeysAreListed) {
  const LoadResult r = loadConfigString("arbiter:\n  frequency: 10\n", "a.yaml");
  ASSERT_EQ(r.errors.size(), 1u) << dump(r);
  EXPECT_TRUE(hasError(r, {"a.yaml:2:3", "arbiter.frequency", "unknown key", "tick_rate_hz"}))
      << dump(r);
  EXPECT_FALSE(hasError(r, {"did you mean"})) << dump(r);
}

TEST(ConfigLoader, GivenUnknownSectionAndNestedKeyWhenLoadedThenEachIsReported) {
  const LoadResult r = loadConfigString(
      "safty:\n  min_altitude_m: 1\nplanner:\n  lookup:\n    half_width: 4\n", "s.yaml");
  EXPECT_TRUE(hasError(r, {"s.yaml:1:1", "safty", "did you mean 'safety'"})) << dump(r);
  EXPECT_TRUE(hasError(r, {"s.yaml:5:5", "planner.lookup.half_width", "unknown key"})) << dump(r);
  EXPECT_EQ(r.errors.size(), 2u) << dump(r);
}

TEST(ConfigLoader, GivenMisspelledEnumValueWhenLoadedThenSuggestion) {
  const LoadResult r = loadConfigString("search:\n  mode: Sprial\n", "e.yaml");
  EXPECT_TRUE(hasError(r, {"e.yaml:2:3", "search.mode", "'Sprial'", "did you mean 'spiral'"}))
      << dump(r);
  const LoadResult far = loadConfigString("planner:\n  method: astar\n", "e.yaml");
  EXPECT_TRUE(hasError(far, {"planner.method", "lookup, cost"})) << dump(far);
}

TEST(ConfigLoader, GivenStringWhereNumberExpectedWhenLoadedThenErrorNamesKey) {
  const LoadResult r = loadConfigString("detection:\n  threshold: seven\n", "w.yaml");
  ASSERT_EQ(r.errors.size(), 1u) << dump(r);
  EXPECT_EQ(r.errors[0], "w.yaml:2:3: detection.threshold: expected a number, got 'seven'");
  const LoadResult quoted = loadConfigString("detection:\n  threshold: \"7.0\"\n", "w.yaml");
  EXPECT_TRUE(hasError(quoted, {"detection.threshold", "the string \"7.0\""})) << dump(quoted);
  const LoadResult unit = loadConfigString("mission:\n  cell_size_m: 10m\n", "w.yaml");
  EXPECT_TRUE(hasError(unit, {"mission.cell_size_m", "expected a number"})) << dump(unit);
}

TEST(ConfigLoader, GivenMapOrListWhereScalarExpectedWhenLoadedThenErrorNamesKey) {
  const LoadResult map = loadConfigString("arbiter:\n  tick_rate_hz: {hz: 10}\n", "w.yaml");
  EXPECT_TRUE(hasError(map, {"w.yaml:2:3", "arbiter.tick_rate_hz", "got a map"})) << dump(map);
  const LoadResult list = loadConfigString("search:\n  mode: [spiral]\n", "w.yaml");
  EXPECT_TRUE(hasError(list, {"search.mode", "got a list"})) << dump(list);
  const LoadResult null = loadConfigString("search:\n  interval_m:\n", "w.yaml");
  EXPECT_TRUE(hasError(null, {"search.interval_m", "null"})) << dump(null);
  const LoadResult section = loadConfigString("mission:\n  zone: 5\n", "w.yaml");
  EXPECT_TRUE(hasError(section, {"mission.zone", "expected a map"})) << dump(section);
  const LoadResult top = loadConfigString("- arbiter\n", "w.yaml");
  EXPECT_TRUE(hasError(top, {"w.yaml:1:1", "expected a map of sections"})) << dump(top);
}

TEST(ConfigLoader, GivenNonIntegerWhereIntegerExpectedWhenLoadedThenError) {
  const LoadResult r = loadConfigString("planner:\n  adjacency_radius_cells: 2.5\n", "i.yaml");
  EXPECT_TRUE(hasError(
      r, {"i.yaml:2:3", "planner.adjacency_radius_cells", "expected an integer, got '2.5'"}))
      << dump(r);
  const LoadResult big = loadConfigString("sensor: {filter_window_samples: 99999999999}\n", "i");
  EXPECT_TRUE(hasError(big, {"sensor.filter_window_samples", "out of range"})) << dump(big);
  const LoadResult neg = loadConfigString("search: {random_seed: -1}\n", "i.yaml");
  EXPECT_TRUE(hasError(neg, {"search.random_seed", "non-negative integer"})) << dump(neg);
}

TEST(ConfigLoader, GivenUnreadableValueWhenLoadedThenReportedOnceNotAgainByValidation) {
  const LoadResult r = loadConfigString("mission:\n  zone: {west_m: abc, east_m: 100}\n", "u");
  // The default west edge (200) east of 100 would also be a validation error:
  // only the unreadable value is reported for west_m.
  EXPECT_TRUE(hasError(r, {"mission.zone.west_m", "expected a number"})) << dump(r);
  EXPECT_FALSE(hasError(r, {"west edge 200"})) << dump(r);
}

TEST(ConfigLoader, GivenDuplicateKeyWhenLoadedThenErrorPointsAtBothLines) {
  const LoadResult r =
      loadConfigString("safety:\n  min_altitude_m: 1\n  min_altitude_m: 2\n", "d.yaml");
  EXPECT_TRUE(hasError(r, {"d.yaml:3:3", "safety.min_altitude_m", "duplicate", "line 2"}))
      << dump(r);
}

TEST(ConfigLoader, GivenRaggedOrNonIntegerRanksWhenLoadedThenErrorsAtTheRow) {
  const LoadResult ragged = loadConfigString(
      "planner:\n  lookup:\n    half_width_cells: 1\n    ranks:\n      - [1, 2, 3]\n"
      "      - [4, -1]\n      - [5, 6, 7]\n",
      "r.yaml");
  EXPECT_TRUE(hasError(ragged, {"r.yaml:6:9", "planner.lookup.ranks[1]", "2 entries", "3"}))
      << dump(ragged);
  const LoadResult text = loadConfigString(
      "planner:\n  lookup:\n    half_width_cells: 1\n    ranks: [[1, 2, 3], [4, -1, x], [5, 6, "
      "7]]\n",
      "r.yaml");
  EXPECT_TRUE(hasError(text, {"planner.lookup.ranks[1][2]", "expected an integer rank"}))
      << dump(text);
  const LoadResult flat = loadConfigString("planner: {lookup: {ranks: [1, 2, 3]}}\n", "r.yaml");
  EXPECT_TRUE(hasError(flat, {"planner.lookup.ranks[0]", "expected a row"})) << dump(flat);
}

TEST(ConfigLoader, GivenSquareTableOfWrongSizeWhenLoadedThenValidationErrorAtRanksLine) {
  const LoadResult r = loadConfigString(
      "planner:\n  lookup:\n    half_width_cells: 2\n    ranks: [[1, 2, 3], [4, -1, 5], [6, 7, "
      "8]]\n",
      "r.yaml");
  EXPECT_TRUE(hasError(r, {"r.yaml:4:5", "planner.lookup.ranks", "9 entries, expected 25"}))
      << dump(r);
}

TEST(ConfigLoader, GivenNaNInFileWhenLoadedThenErrorNamesKeyAndLine) {
  const LoadResult r = loadConfigString("arbiter:\n  tick_rate_hz: .nan\n", "nan.yaml");
  ASSERT_EQ(r.errors.size(), 1u) << dump(r);
  EXPECT_TRUE(hasError(r, {"nan.yaml:2:3", "arbiter.tick_rate_hz", "nan", "finite"})) << dump(r);
  const LoadResult inf = loadConfigString("mission: {zone: {east_m: .inf}}\n", "inf.yaml");
  EXPECT_TRUE(hasError(inf, {"mission.zone.east_m", "inf"})) << dump(inf);
  const LoadResult huge = loadConfigString("mission: {zone: {east_m: 1e400}}\n", "inf.yaml");
  EXPECT_TRUE(hasError(huge, {"mission.zone.east_m", "out of range"})) << dump(huge);
}

TEST(ConfigLoader, GivenMissingFileWhenLoadedThenCannotOpenError) {
  const std::string path = ::testing::TempDir() + "/tf_no_such_config.yaml";
  const LoadResult r = loadConfigFile(path);
  ASSERT_EQ(r.errors.size(), 1u) << dump(r);
  EXPECT_EQ(r.errors[0], path + ": cannot open file");
  const LoadResult dir = loadConfigFile(::testing::TempDir());
  EXPECT_TRUE(hasError(dir, {"cannot open file"})) << dump(dir);
}

TEST(ConfigLoader, GivenYamlSyntaxErrorWhenLoadedThenErrorWithLine) {
  const TempFile f("syntax.yaml", "arbiter:\n  tick_rate_hz: 10\nsearch:\n  mode: [spiral\n");
  const LoadResult r = loadConfigFile(f.path());
  ASSERT_EQ(r.errors.size(), 1u) << dump(r);
  EXPECT_EQ(r.errors[0].rfind(f.path() + ":", 0), 0u) << dump(r);
  EXPECT_NE(r.errors[0].find("YAML syntax error"), std::string::npos) << dump(r);
  const LoadResult s = loadConfigString("a: b: c\n", "syn.yaml");
  EXPECT_TRUE(hasError(s, {"syn.yaml:1:", "YAML syntax error"})) << dump(s);
}

TEST(ConfigLoader, GivenZoneContradictionInFileWhenLoadedThenValidationErrorCarriesFileAndLine) {
  const TempFile f("zone.yaml",
                   "# a comment\nmission:\n  zone:\n    west_m: 2100\n    east_m: 2000\n"
                   "  search_origin: auto\n");
  const LoadResult r = loadConfigFile(f.path());
  ASSERT_EQ(r.errors.size(), 1u) << dump(r);
  EXPECT_EQ(r.errors[0], f.path() +
                             ":4:5: mission.zone.west_m: west edge 2100 m is east of the east "
                             "edge 2000 m");
}

TEST(ConfigLoader, GivenValidationErrorOnAbsentKeyWhenLoadedThenNearestSectionLineIsUsed) {
  // cell_size_m is absent (default 10 m) but the zone is 5 m wide.
  const LoadResult r = loadConfigString(
      "arbiter: {}\nmission:\n  zone: {west_m: 0, south_m: 0, east_m: 5, north_m: 5}\n"
      "  search_origin: auto\n",
      "c.yaml");
  EXPECT_TRUE(hasError(r, {"c.yaml:2:1: mission.cell_size_m: cell size 10 m is larger"}))
      << dump(r);
  // The key is in the file: its own line and column.
  const LoadResult own = loadConfigString("safety: {min_altitude_m: 0.05}\n", "c.yaml");
  EXPECT_TRUE(hasError(own, {"c.yaml:1:10: safety.min_altitude_m: minimum altitude 0.05 m"}))
      << dump(own);
  // Nothing of the offending section in the file (the default safety altitude
  // conflicts with a sensor setting): the file name alone.
  const LoadResult none = loadConfigString("sensor: {min_valid_altitude_m: 1.2}\n", "c.yaml");
  EXPECT_TRUE(hasError(none, {"c.yaml: safety.min_altitude_m: minimum altitude 1 m"}))
      << dump(none);
}

TEST(ConfigLoader, GivenOriginOutsideZoneWhenLoadedThenErrorAtSearchOriginLine) {
  const LoadResult r = loadConfigString(
      "mission:\n  cell_size_m: 10\n  search_origin:\n    north_m: 100\n    east_m: 700\n", "o");
  EXPECT_TRUE(hasError(r, {"o:3:3: mission.search_origin: search origin [100N, 700E] is outside"}))
      << dump(r);
}

// ---------------------------------------------------------------------------
// Embedding: loadConfigNode
// ---------------------------------------------------------------------------

TEST(ConfigLoader, GivenEmbeddedSectionWhenLoadedFromNodeThenValuesAndOuterFileLines) {
  const YAML::Node mission = YAML::Load(
      "name: charles_river\ntrench_finder:\n  detection:\n    threshold: 7.5\n"
      "    tresholds: 1\n");
  const LoadResult r = loadConfigNode(mission["trench_finder"], "mission.yaml");
  EXPECT_EQ(r.config.detection.threshold, 7.5);
  ASSERT_EQ(r.errors.size(), 1u) << dump(r);
  EXPECT_TRUE(hasError(r, {"mission.yaml:5:5", "detection.tresholds", "'threshold'"})) << dump(r);
}

TEST(ConfigLoader, GivenMissingOrEmptySectionWhenLoadedFromNodeThenErrorOrDefaults) {
  const YAML::Node mission = YAML::Load("name: x\ntrench_finder:\n");
  const LoadResult empty = loadConfigNode(mission["trench_finder"], "m.yaml");
  EXPECT_TRUE(empty.ok()) << dump(empty);
  const LoadResult missing = loadConfigNode(mission["trench_fnder"], "m.yaml");
  ASSERT_FALSE(missing.ok());
  EXPECT_TRUE(hasError(missing, {"m.yaml: ", "undefined"})) << dump(missing);
}

TEST(ConfigLoader, GivenProgrammaticNodeWhenLoadedThenNumbersAreAcceptedWithoutMarks) {
  YAML::Node n;
  n["planner"]["adjacency_radius_cells"] = 3;
  n["detection"]["threshold"] = 6.5;
  n["mission"]["cell_size_m"] = -1.0;
  const LoadResult r = loadConfigNode(n, "<memory>");
  EXPECT_EQ(r.config.planner.adjacency_radius_cells, 3);
  EXPECT_EQ(r.config.detection.threshold, 6.5);
  ASSERT_EQ(r.errors.size(), 1u) << dump(r);
  EXPECT_EQ(r.errors[0].rfind("<memory>: mission.cell_size_m: cell size is -1 m", 0), 0u)
      << dump(r);
}

// Issue 13, "Crashes": a folder, a FIFO or a path component over 255 characters given as the
// config file was an exception (std::ios_failure, std::filesystem_error) or a blocked read.
TEST(ConfigLoader, GivenAFolderAFifoOrALongComponentWhenLoadedThenAnErrorNamingThePath) {
  const std::string fifo = ::testing::TempDir() + "/tf_config_loader_test_fifo";
  std::remove(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string long_path = "/tmp/" + std::string(300, 'c') + "/config.yaml";
  for (const std::string& path : {std::string("/tmp"), fifo, long_path}) {
    const LoadResult r = loadConfigFile(path);
    ASSERT_EQ(r.errors.size(), 1u) << dump(r);
    EXPECT_EQ(r.errors[0].rfind(path + ": cannot open file", 0), 0u) << dump(r);
    YAML::Node node;
    std::string error;
    EXPECT_FALSE(loadYamlFile(path, &node, &error));
    EXPECT_EQ(error.rfind(path + ": cannot open file", 0), 0u) << error;
  }
  EXPECT_NE(loadConfigFile(fifo).errors[0].find("FIFO"), std::string::npos);
  EXPECT_NE(loadConfigFile("/tmp").errors[0].find("folder"), std::string::npos);
  std::remove(fifo.c_str());
}

// fs::exists threw for a candidate it could not stat (a component over 255 characters), and
// fs::current_path for a deleted working folder: each candidate is now one that is not there.
TEST(ResolvePathBeside,
     GivenAPathThatCannotBeExaminedWhenResolvedThenBesideTheFileWithoutThrowing) {
  const std::string written = std::string(300, 'r') + "/world.yaml";
  EXPECT_EQ(resolvePathBeside(written, "/missions/m.yaml"), "/missions/" + written);
  EXPECT_EQ(resolvePathBeside("/abs/" + written, "/missions/m.yaml"), "/abs/" + written);
}

TEST(ResolvePathBeside, GivenADeletedWorkingFolderWhenResolvedThenBesideTheFileWithoutThrowing) {
  char here[4096];
  ASSERT_NE(::getcwd(here, sizeof here), nullptr);
  const std::string gone = ::testing::TempDir() + "/tf_config_loader_test_gone";
  ASSERT_EQ(::mkdir(gone.c_str(), 0700), 0);
  ASSERT_EQ(::chdir(gone.c_str()), 0);
  ASSERT_EQ(::rmdir(gone.c_str()), 0);
  const std::string resolved = resolvePathBeside("no_such_world.yaml", "/missions/m.yaml");
  ASSERT_EQ(::chdir(here), 0);
  EXPECT_EQ(resolved, "/missions/no_such_world.yaml");
}

// The working folder before the source tree: a checkout's (or a user's) own
// config/trench_finder.yaml is the one used, not the one the build was made from (edits in
// a checkout once had no effect); the source tree's stays the fallback.
TEST(ResolvePathBeside,
     GivenTheFileInTheWorkingFolderAndTheSourceTreeWhenResolvedThenTheWorkingOne) {
  char here[4096];
  ASSERT_NE(::getcwd(here, sizeof here), nullptr);
  const std::string cwd =
      std::filesystem::path(::testing::TempDir() + "/tf_config_loader_test_cwd").lexically_normal();
  std::filesystem::create_directories(cwd + "/config");
  std::ofstream(cwd + "/config/trench_finder.yaml") << "sensor: {}\n";
  ASSERT_EQ(::chdir(cwd.c_str()), 0);
  const std::string mine = resolvePathBeside("config/trench_finder.yaml", "/missions/m.yaml");
  const std::string bundled =
      resolvePathBeside("config/missions/mission1.yaml", "/missions/m.yaml");
  ASSERT_EQ(::chdir(here), 0);
  std::filesystem::remove_all(cwd);
  EXPECT_EQ(mine, cwd + "/config/trench_finder.yaml");
  EXPECT_EQ(bundled, std::string(TRENCH_FINDER_SOURCE_DIR) + "/config/missions/mission1.yaml");
}

}  // namespace
}  // namespace trench_finder::config
