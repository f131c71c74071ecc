// Copyright 2026 trench_finder developers. Apache-2.0.

#include "trench_finder/core/validate.h"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "trench_finder/core/moving_average.h"

namespace trench_finder::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string dump(const std::vector<ConfigError>& errors) {
  std::string out;
  for (const ConfigError& e : errors) out += "  " + e.key + ": " + e.message + "\n";
  return out;
}

bool hasKey(const std::vector<ConfigError>& errors, const std::string& key) {
  for (const ConfigError& e : errors) {
    if (e.key == key) return true;
  }
  return false;
}

std::string messageFor(const std::vector<ConfigError>& errors, const std::string& key) {
  for (const ConfigError& e : errors) {
    if (e.key == key) return e.message;
  }
  return "";
}

std::vector<ConfigError> validateWith(const std::function<void(TrenchFinderConfig&)>& change) {
  TrenchFinderConfig c;
  change(c);
  return validate(c);
}

// ---------------------------------------------------------------------------
// Defaults and the paper's Table I
// ---------------------------------------------------------------------------

TEST(Validate, GivenDefaultConfigWhenValidatedThenNoErrors) {
  const std::vector<ConfigError> errors = validate(TrenchFinderConfig{});
  EXPECT_TRUE(errors.empty()) << dump(errors);
}

TEST(Validate, GivenEveryAlternativeModeWithDefaultsWhenValidatedThenNoErrors) {
  for (SearchMode m : {SearchMode::kSpiral, SearchMode::kLawnmower, SearchMode::kBox,
                       SearchMode::kWagonWheel, SearchMode::kReactive}) {
    const auto errors = validateWith([&](TrenchFinderConfig& c) { c.search.mode = m; });
    EXPECT_TRUE(errors.empty()) << static_cast<int>(m) << "\n" << dump(errors);
  }
  for (FeatureMode m : {FeatureMode::kContour, FeatureMode::kRange, FeatureMode::kRegion}) {
    for (DetectionType t : {DetectionType::kScalar, DetectionType::kGradient}) {
      const auto errors = validateWith([&](TrenchFinderConfig& c) {
        c.detection.mode = m;
        c.detection.type = t;
      });
      EXPECT_TRUE(errors.empty()) << dump(errors);
    }
  }
  const auto cost = validateWith([](TrenchFinderConfig& c) {
    c.planner.method = RankingMethod::kCost;
    c.planner.lookup.frame = LookupFrame::kVehicle;
    c.survey.pattern = SurveyPattern::kLawnmower;
    c.mission.has_search_origin = false;
  });
  EXPECT_TRUE(cost.empty()) << dump(cost);
}

// ---------------------------------------------------------------------------
// Each rule fires, with its key, and only that key
// ---------------------------------------------------------------------------

struct RuleCase {
  const char* name;
  void (*change)(TrenchFinderConfig&);
  const char* key;
  const char* value_in_message;  ///< the offending value as printed, "" to skip
};

class ValidateRule : public ::testing::TestWithParam<RuleCase> {};

TEST_P(ValidateRule, GivenOneBadValueWhenValidatedThenItsKeyAndValueAreReported) {
  const RuleCase& rc = GetParam();
  const std::vector<ConfigError> errors = validateWith(rc.change);
  ASSERT_FALSE(errors.empty()) << rc.name;
  for (const ConfigError& e : errors) {
    EXPECT_EQ(e.key, rc.key) << "unexpected extra error:\n" << dump(errors);
  }
  if (rc.value_in_message[0] != '\0') {
    EXPECT_NE(messageFor(errors, rc.key).find(rc.value_in_message), std::string::npos)
        << dump(errors);
  }
}

// clang-format off
constexpr RuleCase kRules[] = {
    {"TickRateZero", [](TrenchFinderConfig& c) { c.arbiter.tick_rate_hz = 0.0; }, "arbiter.tick_rate_hz", "0 Hz"},
    {"TickRateNegative", [](TrenchFinderConfig& c) { c.arbiter.tick_rate_hz = -10.0; }, "arbiter.tick_rate_hz", "-10"},
    {"TickRateAbove1000", [](TrenchFinderConfig& c) { c.arbiter.tick_rate_hz = 1000.5; }, "arbiter.tick_rate_hz", "1000.5"},
    {"FilterWindowZero", [](TrenchFinderConfig& c) { c.sensor.filter_window_samples = 0; }, "sensor.filter_window_samples", "0"},
    {"FilterWindowAboveMax", [](TrenchFinderConfig& c) { c.sensor.filter_window_samples = kMaxFilterWindow + 1; }, "sensor.filter_window_samples", "65"},
    {"MinValidAltitudeNegative", [](TrenchFinderConfig& c) { c.sensor.min_valid_altitude_m = -0.5; }, "sensor.min_valid_altitude_m", "-0.5"},
    {"MaxValidAltitudeNegative", [](TrenchFinderConfig& c) { c.sensor.max_valid_altitude_m = -1.0; }, "sensor.max_valid_altitude_m", "-1"},
    {"MinValidNotBelowMaxValid", [](TrenchFinderConfig& c) { c.sensor.min_valid_altitude_m = 60.0; }, "sensor.min_valid_altitude_m", "60"},
    {"MinValidEqualsMaxValid", [](TrenchFinderConfig& c) { c.sensor.min_valid_altitude_m = 50.0; }, "sensor.min_valid_altitude_m", "50"},
    {"SampleGapZero", [](TrenchFinderConfig& c) { c.sensor.max_sample_gap_s = 0.0; }, "sensor.max_sample_gap_s", "0 s"},
    {"DeadBandNegative", [](TrenchFinderConfig& c) { c.detection.dead_band = -0.02; }, "detection.dead_band", "-0.02"},
    {"RangeInverted", [](TrenchFinderConfig& c) { c.detection.mode = FeatureMode::kRange; c.detection.range_min = 7.5; c.detection.range_max = 6.5; }, "detection.range_min", "7.5"},
    {"RangeEmpty", [](TrenchFinderConfig& c) { c.detection.mode = FeatureMode::kRange; c.detection.range_min = 7.0; c.detection.range_max = 7.0; }, "detection.range_min", "7"},
    {"GradientBaselineZero", [](TrenchFinderConfig& c) { c.detection.type = DetectionType::kGradient; c.detection.gradient_baseline_m = 0.0; }, "detection.gradient_baseline_m", "0 m"},
    {"DetectionTypeUnknown", [](TrenchFinderConfig& c) { c.detection.type = static_cast<DetectionType>(7); }, "detection.type", "7"},
    {"FeatureModeUnknown", [](TrenchFinderConfig& c) { c.detection.mode = static_cast<FeatureMode>(-1); }, "detection.mode", "-1"},
    {"RegionSideUnknown", [](TrenchFinderConfig& c) { c.detection.region_side = static_cast<RegionSide>(2); }, "detection.region_side", "2"},
    {"AdjacencyRadiusZero", [](TrenchFinderConfig& c) { c.planner.adjacency_radius_cells = 0; }, "planner.adjacency_radius_cells", "0"},
    {"AdjacencyRadiusEleven", [](TrenchFinderConfig& c) { c.planner.adjacency_radius_cells = 11; }, "planner.adjacency_radius_cells", "11"},
    {"RankingMethodUnknown", [](TrenchFinderConfig& c) { c.planner.method = static_cast<RankingMethod>(2); }, "planner.method", "2"},
    {"LookupFrameUnknown", [](TrenchFinderConfig& c) { c.planner.lookup.frame = static_cast<LookupFrame>(5); }, "planner.lookup.frame", "5"},
    {"LookupHalfWidthZero", [](TrenchFinderConfig& c) { c.planner.lookup.half_width_cells = 0; }, "planner.lookup.half_width_cells", "0"},
    {"LookupHalfWidth21", [](TrenchFinderConfig& c) { c.planner.lookup.half_width_cells = 21; }, "planner.lookup.half_width_cells", "21"},
    {"LookupRanksTooFew", [](TrenchFinderConfig& c) { c.planner.lookup.ranks.assign(80, 1); }, "planner.lookup.ranks", "80"},
    {"LookupRanksForOtherHalfWidth", [](TrenchFinderConfig& c) { c.planner.lookup.ranks.assign(81, 1); c.planner.lookup.half_width_cells = 3; }, "planner.lookup.ranks", "49"},
    {"CostAlphaNegative", [](TrenchFinderConfig& c) { c.planner.cost_alpha_per_m = -1.0; }, "planner.cost_alpha_per_m", "-1"},
    {"CostBetaNegative", [](TrenchFinderConfig& c) { c.planner.cost_beta_per_rad = -0.5; }, "planner.cost_beta_per_rad", "-0.5"},
    {"CostWeightsBothZero", [](TrenchFinderConfig& c) { c.planner.cost_alpha_per_m = 0.0; c.planner.cost_beta_per_rad = 0.0; }, "planner.cost_alpha_per_m", "both 0"},
    {"WaypointTimeoutZero", [](TrenchFinderConfig& c) { c.planner.waypoint_timeout_s = 0.0; }, "planner.waypoint_timeout_s", "0 s"},
    {"TrackingModeUnknown", [](TrenchFinderConfig& c) { c.planner.tracking = static_cast<TrackingMode>(4); }, "planner.tracking", "4"},
    {"TrackerHistoryOne", [](TrenchFinderConfig& c) { c.planner.predictive.history = 1; }, "planner.predictive.history", "1"},
    {"TrackerHistory17", [](TrenchFinderConfig& c) { c.planner.predictive.history = 17; }, "planner.predictive.history", "17"},
    {"TrackerSpacingZero", [](TrenchFinderConfig& c) { c.planner.predictive.min_spacing_m = 0.0; }, "planner.predictive.min_spacing_m", "0 m"},
    {"TrackerHorizonBelowSpacing", [](TrenchFinderConfig& c) { c.planner.predictive.horizon_m = 5.0; }, "planner.predictive.horizon_m", "shorter than min_spacing_m"},
    {"TrackerHorizonHuge", [](TrenchFinderConfig& c) { c.planner.predictive.horizon_m = 500.0; }, "planner.predictive.horizon_m", "500 m"},
    {"TrackerOvershootInverted", [](TrenchFinderConfig& c) { c.planner.predictive.overshoot_max_m = 2.0; }, "planner.predictive.overshoot_max_m", "below overshoot_min_m"},
    {"TrackerLostNaN", [](TrenchFinderConfig& c) { c.planner.predictive.lost_distance_m = std::nan(""); }, "planner.predictive.lost_distance_m", "lost distance"},
    {"TrackerJumpNegative", [](TrenchFinderConfig& c) { c.planner.predictive.max_jump_m = -1.0; }, "planner.predictive.max_jump_m", "-1"},
    {"SearchModeUnknown", [](TrenchFinderConfig& c) { c.search.mode = static_cast<SearchMode>(9); }, "search.mode", "9"},
    {"SearchIntervalZero", [](TrenchFinderConfig& c) { c.search.interval_m = 0.0; }, "search.interval_m", "0 m"},
    {"SearchMaxRadiusNegative", [](TrenchFinderConfig& c) { c.search.max_radius_m = -5.0; }, "search.max_radius_m", "-5"},
    {"SpokesTwo", [](TrenchFinderConfig& c) { c.search.wagon_wheel_spokes = 2; }, "search.wagon_wheel_spokes", "2"},
    {"Spokes65", [](TrenchFinderConfig& c) { c.search.wagon_wheel_spokes = 65; }, "search.wagon_wheel_spokes", "65"},
    {"LookaheadZero", [](TrenchFinderConfig& c) { c.search.lookahead_m = 0.0; }, "search.lookahead_m", "0 m"},
    {"SeekUnknown", [](TrenchFinderConfig& c) { c.search.seek = static_cast<SeekMode>(2); }, "search.seek", "2"},
    {"EndLeadNegative", [](TrenchFinderConfig& c) { c.search.end_lead_m = -1.0; }, "search.end_lead_m", "-1"},
    {"EndLapZero", [](TrenchFinderConfig& c) { c.search.end_lap_m = 0.0; }, "search.end_lap_m", "0 m"},
    {"EndRadiusNegative", [](TrenchFinderConfig& c) { c.search.end_radius_m = -60.0; }, "search.end_radius_m", "-60"},
    {"SurveyPatternUnknown", [](TrenchFinderConfig& c) { c.survey.pattern = static_cast<SurveyPattern>(3); }, "survey.pattern", "3"},
    {"SurveyFactorBelowTen", [](TrenchFinderConfig& c) { c.survey.pattern = SurveyPattern::kSpiral; c.survey.interval_factor = 9.5; }, "survey.interval_factor", "9.5"},
    {"SurveyFactorAboveHundred", [](TrenchFinderConfig& c) { c.survey.pattern = SurveyPattern::kLawnmower; c.survey.interval_factor = 101.0; }, "survey.interval_factor", "101"},
    {"ZoneWestEastOfEast", [](TrenchFinderConfig& c) { c.mission.zone.west_m = 2100.0; }, "mission.zone.west_m", "2100"},
    {"ZoneWestOnEast", [](TrenchFinderConfig& c) { c.mission.zone.west_m = 2000.0; }, "mission.zone.west_m", "on the east edge"},
    {"ZoneSouthNorthOfNorth", [](TrenchFinderConfig& c) { c.mission.zone.south_m = 1700.0; }, "mission.zone.south_m", "1700"},
    {"ZoneNorthInfinite", [](TrenchFinderConfig& c) { c.mission.zone.north_m = kInf; }, "mission.zone.north_m", "inf"},
    {"CellSizeZero", [](TrenchFinderConfig& c) { c.mission.cell_size_m = 0.0; }, "mission.cell_size_m", "0 m"},
    {"CellSizeNegative", [](TrenchFinderConfig& c) { c.mission.cell_size_m = -10.0; }, "mission.cell_size_m", "-10"},
    {"CellWiderThanZone", [](TrenchFinderConfig& c) { c.mission.cell_size_m = 1500.0; }, "mission.cell_size_m", "1400"},
    {"TooManyCells", [](TrenchFinderConfig& c) { c.mission.cell_size_m = 0.5; }, "mission.cell_size_m", "10080000"},
    {"SearchOriginWestOfZone", [](TrenchFinderConfig& c) { c.mission.search_origin_m = {100.0, 800.0}; }, "mission.search_origin", "[800N, 100E]"},
    {"SearchOriginNorthOfZone", [](TrenchFinderConfig& c) { c.mission.search_origin_m = {700.0, 1600.5}; }, "mission.search_origin", "1600.5N"},
    {"SearchOriginEastNaN", [](TrenchFinderConfig& c) { c.mission.search_origin_m = {kNaN, 800.0}; }, "mission.search_origin.east_m", "nan"},
    {"SearchOriginNorthNaN", [](TrenchFinderConfig& c) { c.mission.search_origin_m = {700.0, kNaN}; }, "mission.search_origin.north_m", "nan"},
    {"VehicleDepthNegative", [](TrenchFinderConfig& c) { c.mission.vehicle_depth_m = -1.0; }, "mission.vehicle_depth_m", "-1"},
    {"CruiseSpeedZero", [](TrenchFinderConfig& c) { c.mission.cruise_speed_mps = 0.0; }, "mission.cruise_speed_mps", "0 m/s"},
    {"CruiseSpeedAboveFive", [](TrenchFinderConfig& c) { c.mission.cruise_speed_mps = 5.5; }, "mission.cruise_speed_mps", "5.5"},
    {"DelayNegative", [](TrenchFinderConfig& c) { c.mission.delay_s = -1.0; }, "mission.delay_s", "-1"},
    {"FollowPassNegative", [](TrenchFinderConfig& c) { c.mission.follow_pass_distance_m = -2.0; }, "mission.follow_pass_distance_m", "-2"},
    {"ArrivalRadiusZero", [](TrenchFinderConfig& c) { c.mission.arrival_radius_m = 0.0; }, "mission.arrival_radius_m", "0 m"},
    {"MinAltitudeNegative", [](TrenchFinderConfig& c) { c.safety.min_altitude_m = -1.0; }, "safety.min_altitude_m", "-1"},
    {"MinAltitudeNotBelowRelease", [](TrenchFinderConfig& c) { c.safety.min_altitude_m = 1.5; }, "safety.min_altitude_m", "1.5"},
    {"MinAltitudeBelowSensorMin", [](TrenchFinderConfig& c) { c.safety.min_altitude_m = 0.05; }, "safety.min_altitude_m", "0.05"},
    {"ReleaseBeyondSensorMax", [](TrenchFinderConfig& c) { c.safety.min_altitude_release_m = 50.0; }, "safety.min_altitude_release_m", "50"},
    {"TurnAwayHoldNegative", [](TrenchFinderConfig& c) { c.safety.turn_away_hold_s = -1.0; }, "safety.turn_away_hold_s", "-1"},
    {"RegionMarginNegative", [](TrenchFinderConfig& c) { c.safety.region_margin_m = -10.0; }, "safety.region_margin_m", "-10"},
    {"MissionTimeLimitZero", [](TrenchFinderConfig& c) { c.safety.mission_time_limit_s = 0.0; }, "safety.mission_time_limit_s", "0 s"},
    {"MinVehicleDepthNegative", [](TrenchFinderConfig& c) { c.safety.min_vehicle_depth_m = -0.1; }, "safety.min_vehicle_depth_m", "-0.1"},
    {"MinVehicleDepthBelowOperatingDepth", [](TrenchFinderConfig& c) { c.safety.min_vehicle_depth_m = 2.5; }, "safety.min_vehicle_depth_m", "2.5 m is deeper than the operating depth 2 m"},
    {"EscapeSpeedFractionZero", [](TrenchFinderConfig& c) { c.safety.escape_speed_fraction = 0.0; }, "safety.escape_speed_fraction", "0, must be in (0, 1]"},
    {"EscapeSpeedFractionAboveOne", [](TrenchFinderConfig& c) { c.safety.escape_speed_fraction = 1.5; }, "safety.escape_speed_fraction", "1.5"},
    {"FeatureSizeNegative", [](TrenchFinderConfig& c) { c.search.feature_size_m = -5.0; }, "search.feature_size_m", "-5 m, must be in [0, 1000]"},
    {"ShoalingLookaheadNegative", [](TrenchFinderConfig& c) { c.safety.shoaling_lookahead_s = -1.0; }, "safety.shoaling_lookahead_s", "-1 s, must be in [0, 60]"},
    {"ShoalingLookaheadAboveAMinute", [](TrenchFinderConfig& c) { c.safety.shoaling_lookahead_s = 90.0; }, "safety.shoaling_lookahead_s", "90 s"},
    {"CriticalAltitudeFractionOne", [](TrenchFinderConfig& c) { c.safety.critical_altitude_fraction = 1.0; }, "safety.critical_altitude_fraction", "1, must be in [0, 1)"},
    {"CriticalAltitudeFractionNegative", [](TrenchFinderConfig& c) { c.safety.critical_altitude_fraction = -0.1; }, "safety.critical_altitude_fraction", "-0.1"},
    {"BreadcrumbSpacingZero", [](TrenchFinderConfig& c) { c.safety.breadcrumb_spacing_m = 0.0; }, "safety.breadcrumb_spacing_m", "0 m"},
    {"BreadcrumbCountOne", [](TrenchFinderConfig& c) { c.safety.breadcrumb_count = 1; }, "safety.breadcrumb_count", "1, must be in [2, 100000]"},
    {"BreadcrumbCountHuge", [](TrenchFinderConfig& c) { c.safety.breadcrumb_count = 100001; }, "safety.breadcrumb_count", "100001"},
    {"EscapeOutOfRange", [](TrenchFinderConfig& c) { c.safety.escape = static_cast<EscapeMode>(7); }, "safety.escape", "7"},
    // Without the depth envelope the feature must be reachable at the operating depth ...
    {"ContourInsideSafetyAltitude", [](TrenchFinderConfig& c) { c.safety.depth_envelope = false; c.detection.threshold = 2.5; }, "detection.threshold", "2.5"},
    {"ContourAboveVehicle", [](TrenchFinderConfig& c) { c.safety.depth_envelope = false; c.mission.vehicle_depth_m = 8.0; }, "detection.threshold", "-1 m"},
    {"ContourBeyondAltimeter", [](TrenchFinderConfig& c) { c.safety.depth_envelope = false; c.detection.threshold = 60.0; }, "detection.threshold", "58"},
    {"RangeDeepestInsideSafetyAltitude", [](TrenchFinderConfig& c) { c.safety.depth_envelope = false; c.detection.mode = FeatureMode::kRange; c.detection.range_min = 2.1; c.detection.range_max = 2.9; }, "detection.range_max", "2.9"},
    // ... with it (the default), at the envelope's minimum depth.
    {"ContourInsideSafetyAltitudeAtMinimumDepth", [](TrenchFinderConfig& c) { c.detection.threshold = 1.4; }, "detection.threshold", "0.9 m below the minimum vehicle depth 0.5 m (safety.min_vehicle_depth_m)"},
    {"ContourInsideSafetyAltitudeAtRaisedMinimumDepth", [](TrenchFinderConfig& c) { c.safety.min_vehicle_depth_m = 2.0; c.detection.threshold = 2.5; }, "detection.threshold", "0.5 m below the minimum vehicle depth 2 m"},
    {"ContourBeyondAltimeterWithEnvelope", [](TrenchFinderConfig& c) { c.detection.threshold = 60.0; }, "detection.threshold", "58 m below the depth 2 m the depth envelope holds"},
    {"RangeDeepestInsideSafetyAltitudeAtMinimumDepth", [](TrenchFinderConfig& c) { c.detection.mode = FeatureMode::kRange; c.detection.range_min = 1.0; c.detection.range_max = 1.4; }, "detection.range_max", "1.4"},
};
// clang-format on

INSTANTIATE_TEST_SUITE_P(EveryRule, ValidateRule, ::testing::ValuesIn(kRules),
                         [](const ::testing::TestParamInfo<RuleCase>& param_info) {
                           return std::string(param_info.param.name);
                         });

// ---------------------------------------------------------------------------
// Rules that apply only in one mode, and the accepted extremes
// ---------------------------------------------------------------------------

TEST(Validate, GivenBehaviorKindOutOfRangeWhenValidatedThenError) {
  TrenchFinderConfig c;
  c.adaptive.kind = static_cast<BehaviorKind>(7);
  const std::vector<ConfigError> e = validate(c);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].key, "adaptive.kind");
  EXPECT_NE(e[0].message.find("unknown adaptive behavior kind 7"), std::string::npos)
      << e[0].message;
}

TEST(Validate, GivenNonFiniteOrNonPositiveBaselineParametersWhenValidatedThenOneErrorEach) {
  TrenchFinderConfig c;
  c.adaptive.reactive.lost_distance_m = 0.0;
  c.adaptive.reactive.turn_timeout_s = std::numeric_limits<double>::quiet_NaN();
  c.adaptive.sclc.lost_timeout_s = -5.0;
  const std::vector<ConfigError> e = validate(c);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].key, "adaptive.reactive.lost_distance_m");
  EXPECT_EQ(e[1].key, "adaptive.reactive.turn_timeout_s");
  EXPECT_EQ(e[2].key, "adaptive.sclc.lost_timeout_s");
}

TEST(Validate, GivenEveryBehaviorKindWhenValidatedThenNoErrors) {
  for (BehaviorKind k : {BehaviorKind::kTrenchFinder, BehaviorKind::kReactive, BehaviorKind::kSclc,
                         BehaviorKind::kLawnmower}) {
    TrenchFinderConfig c;
    c.adaptive.kind = k;
    EXPECT_TRUE(validate(c).empty()) << static_cast<int>(k);
  }
}

TEST(Validate, GivenDepthEnvelopeThenAContourTooShallowForTheOperatingDepthIsReachable) {
  // 2.5 m: 0.5 m below the operating depth (inside the 1 m minimum altitude), but 2 m
  // below the envelope's 0.5 m minimum depth.
  const auto errors = validateWith([](TrenchFinderConfig& c) { c.detection.threshold = 2.5; });
  EXPECT_TRUE(errors.empty()) << dump(errors);
}

TEST(Validate, GivenDepthEnvelopeOffThenMinimumVehicleDepthDeeperThanOperatingIsAccepted) {
  const auto errors = validateWith([](TrenchFinderConfig& c) {
    c.safety.depth_envelope = false;
    c.safety.min_vehicle_depth_m = 3.0;
  });
  EXPECT_TRUE(errors.empty()) << dump(errors);
}

TEST(Validate, GivenMinimumVehicleDepthEqualToOperatingDepthThenAccepted) {
  const auto errors =
      validateWith([](TrenchFinderConfig& c) { c.safety.min_vehicle_depth_m = 2.0; });
  EXPECT_TRUE(errors.empty()) << dump(errors);
}

TEST(Validate, GivenInvertedRangeWhenModeIsContourThenAccepted) {
  const auto errors = validateWith([](TrenchFinderConfig& c) {
    c.detection.range_min = 7.5;
    c.detection.range_max = 6.5;
  });
  EXPECT_TRUE(errors.empty()) << dump(errors);
}

TEST(Validate, GivenZeroGradientBaselineWhenTypeIsScalarThenAccepted) {
  const auto errors =
      validateWith([](TrenchFinderConfig& c) { c.detection.gradient_baseline_m = 0.0; });
  EXPECT_TRUE(errors.empty()) << dump(errors);
}

TEST(Validate, GivenSurveyFactorOutOfRangeWhenNoSurveyThenAccepted) {
  const auto errors = validateWith([](TrenchFinderConfig& c) { c.survey.interval_factor = 5.0; });
  EXPECT_TRUE(errors.empty()) << dump(errors);
}

TEST(Validate, GivenOriginOutsideZoneWhenOriginIsAutomaticThenAccepted) {
  const auto errors = validateWith([](TrenchFinderConfig& c) {
    c.mission.has_search_origin = false;
    c.mission.search_origin_m = {-1.0e6, kNaN};
  });
  EXPECT_TRUE(errors.empty()) << dump(errors);
}

TEST(Validate, GivenOriginOnTheZoneEdgeWhenValidatedThenAccepted) {
  const auto errors = validateWith([](TrenchFinderConfig& c) {
    c.mission.search_origin_m = {200.0, 1600.0};
  });
  EXPECT_TRUE(errors.empty()) << dump(errors);
}

TEST(Validate, GivenAsymmetricRegionThresholdNearVehicleWhenModeIsRegionThenNotChecked) {
  const auto errors = validateWith([](TrenchFinderConfig& c) {
    c.detection.mode = FeatureMode::kRegion;
    c.detection.threshold = 2.5;
  });
  EXPECT_TRUE(errors.empty()) << dump(errors);
}

TEST(Validate, GivenGradientDetectionWhenThresholdIsASlopeThenNoDepthReachabilityCheck) {
  const auto errors = validateWith([](TrenchFinderConfig& c) {
    c.detection.type = DetectionType::kGradient;
    c.detection.threshold = -0.05;
  });
  EXPECT_TRUE(errors.empty()) << dump(errors);
}

TEST(Validate, GivenEveryBoundaryValueWhenValidatedThenAccepted) {
  const auto errors = validateWith([](TrenchFinderConfig& c) {
    c.arbiter.tick_rate_hz = 1000.0;
    c.sensor.filter_window_samples = kMaxFilterWindow;
    c.sensor.min_valid_altitude_m = 0.0;
    c.detection.dead_band = 0.0;
    c.planner.adjacency_radius_cells = 10;
    c.planner.lookup.half_width_cells = 20;
    c.planner.lookup.ranks.assign(std::size_t{41} * 41, -1);
    c.planner.cost_alpha_per_m = 0.0;
    c.search.max_radius_m = 0.0;
    c.search.wagon_wheel_spokes = 64;
    c.survey.pattern = SurveyPattern::kSpiral;
    c.survey.interval_factor = 100.0;
    c.mission.cruise_speed_mps = 5.0;
    c.mission.delay_s = 0.0;
    c.mission.follow_pass_distance_m = 0.0;
    c.safety.turn_away_hold_s = 0.0;
    c.safety.region_margin_m = 0.0;
  });
  EXPECT_TRUE(errors.empty()) << dump(errors);
  const auto low = validateWith([](TrenchFinderConfig& c) {
    c.sensor.filter_window_samples = 1;
    c.planner.adjacency_radius_cells = 1;
    c.planner.lookup.half_width_cells = 1;
    c.planner.cost_beta_per_rad = 0.0;
    c.search.wagon_wheel_spokes = 3;
    c.survey.pattern = SurveyPattern::kLawnmower;
    c.survey.interval_factor = 10.0;
  });
  EXPECT_TRUE(low.empty()) << dump(low);
}

TEST(Validate, GivenExactlyFourMillionCellsWhenValidatedThenAcceptedAndOneMoreRowIsNot) {
  const auto at_limit = validateWith([](TrenchFinderConfig& c) {
    c.mission.zone = {0.0, 0.0, 2000.0, 2000.0};
    c.mission.search_origin_m = {1000.0, 1000.0};
    c.mission.cell_size_m = 1.0;
  });
  EXPECT_TRUE(at_limit.empty()) << dump(at_limit);
  const auto over = validateWith([](TrenchFinderConfig& c) {
    c.mission.zone = {0.0, 0.0, 2000.0, 2000.5};  // ceil -> 2001 rows
    c.mission.search_origin_m = {1000.0, 1000.0};
    c.mission.cell_size_m = 1.0;
  });
  EXPECT_TRUE(hasKey(over, "mission.cell_size_m")) << dump(over);
}

TEST(Validate, GivenCellEqualToTheZoneWhenValidatedThenAccepted) {
  const auto errors = validateWith([](TrenchFinderConfig& c) {
    c.mission.zone = {0.0, 0.0, 100.0, 100.0};
    c.mission.search_origin_m = {50.0, 50.0};
    c.mission.cell_size_m = 100.0;
  });
  EXPECT_TRUE(errors.empty()) << dump(errors);
}

// ---------------------------------------------------------------------------
// Messages
// ---------------------------------------------------------------------------

TEST(Validate, GivenWestEdgeEastOfEastEdgeWhenValidatedThenMessageNamesBothEdgesAndValues) {
  const auto errors = validateWith([](TrenchFinderConfig& c) { c.mission.zone.west_m = 2100.0; });
  ASSERT_EQ(errors.size(), 1u) << dump(errors);
  EXPECT_EQ(errors[0].key, "mission.zone.west_m");
  EXPECT_EQ(errors[0].message, "west edge 2100 m is east of the east edge 2000 m");
}

TEST(Validate, GivenSouthEdgeNorthOfNorthEdgeWhenValidatedThenMessageNamesBothEdges) {
  const auto errors = validateWith([](TrenchFinderConfig& c) { c.mission.zone.south_m = 1650.25; });
  ASSERT_EQ(errors.size(), 1u) << dump(errors);
  EXPECT_EQ(errors[0].message, "south edge 1650.25 m is north of the north edge 1600 m");
}

TEST(Validate, GivenBothZoneContradictionsWhenValidatedThenBothAreReported) {
  const auto errors = validateWith([](TrenchFinderConfig& c) {
    c.mission.zone = {2000.0, 1600.0, 200.0, 200.0};
  });
  EXPECT_TRUE(hasKey(errors, "mission.zone.west_m")) << dump(errors);
  EXPECT_TRUE(hasKey(errors, "mission.zone.south_m")) << dump(errors);
  EXPECT_EQ(errors.size(), 2u) << "cell and origin checks need a valid zone:\n" << dump(errors);
}

TEST(Validate, GivenRangeErrorWhenValidatedThenMessageGivesTheAllowedInterval) {
  const auto errors = validateWith([](TrenchFinderConfig& c) { c.arbiter.tick_rate_hz = 2000.0; });
  ASSERT_EQ(errors.size(), 1u) << dump(errors);
  EXPECT_EQ(errors[0].message, "tick rate is 2000 Hz, must be in (0, 1000] Hz");
}

TEST(Validate, GivenSeveralBadValuesWhenValidatedThenAllAreReportedInStructOrder) {
  const auto errors = validateWith([](TrenchFinderConfig& c) {
    c.safety.mission_time_limit_s = -1.0;
    c.arbiter.tick_rate_hz = 0.0;
    c.search.interval_m = -1.0;
  });
  ASSERT_EQ(errors.size(), 3u) << dump(errors);
  EXPECT_EQ(errors[0].key, "arbiter.tick_rate_hz");
  EXPECT_EQ(errors[1].key, "search.interval_m");
  EXPECT_EQ(errors[2].key, "safety.mission_time_limit_s");
}

// ---------------------------------------------------------------------------
// Every number must be finite: NaN and infinity name the key
// ---------------------------------------------------------------------------

struct DoubleField {
  const char* key;
  double& (*field)(TrenchFinderConfig&);
};

// clang-format off
constexpr DoubleField kDoubles[] = {
    {"arbiter.tick_rate_hz", [](TrenchFinderConfig& c) -> double& { return c.arbiter.tick_rate_hz; }},
    {"sensor.min_valid_altitude_m", [](TrenchFinderConfig& c) -> double& { return c.sensor.min_valid_altitude_m; }},
    {"sensor.max_valid_altitude_m", [](TrenchFinderConfig& c) -> double& { return c.sensor.max_valid_altitude_m; }},
    {"sensor.max_sample_gap_s", [](TrenchFinderConfig& c) -> double& { return c.sensor.max_sample_gap_s; }},
    {"detection.threshold", [](TrenchFinderConfig& c) -> double& { return c.detection.threshold; }},
    {"detection.dead_band", [](TrenchFinderConfig& c) -> double& { return c.detection.dead_band; }},
    {"detection.range_min", [](TrenchFinderConfig& c) -> double& { return c.detection.range_min; }},
    {"detection.range_max", [](TrenchFinderConfig& c) -> double& { return c.detection.range_max; }},
    {"detection.gradient_baseline_m", [](TrenchFinderConfig& c) -> double& { return c.detection.gradient_baseline_m; }},
    {"planner.cost_alpha_per_m", [](TrenchFinderConfig& c) -> double& { return c.planner.cost_alpha_per_m; }},
    {"planner.cost_beta_per_rad", [](TrenchFinderConfig& c) -> double& { return c.planner.cost_beta_per_rad; }},
    {"planner.waypoint_timeout_s", [](TrenchFinderConfig& c) -> double& { return c.planner.waypoint_timeout_s; }},
    {"search.interval_m", [](TrenchFinderConfig& c) -> double& { return c.search.interval_m; }},
    {"search.max_radius_m", [](TrenchFinderConfig& c) -> double& { return c.search.max_radius_m; }},
    {"search.lookahead_m", [](TrenchFinderConfig& c) -> double& { return c.search.lookahead_m; }},
    {"search.end_lead_m", [](TrenchFinderConfig& c) -> double& { return c.search.end_lead_m; }},
    {"search.end_lap_m", [](TrenchFinderConfig& c) -> double& { return c.search.end_lap_m; }},
    {"search.end_radius_m", [](TrenchFinderConfig& c) -> double& { return c.search.end_radius_m; }},
    {"survey.interval_factor", [](TrenchFinderConfig& c) -> double& { return c.survey.interval_factor; }},
    {"mission.zone.west_m", [](TrenchFinderConfig& c) -> double& { return c.mission.zone.west_m; }},
    {"mission.zone.south_m", [](TrenchFinderConfig& c) -> double& { return c.mission.zone.south_m; }},
    {"mission.zone.east_m", [](TrenchFinderConfig& c) -> double& { return c.mission.zone.east_m; }},
    {"mission.zone.north_m", [](TrenchFinderConfig& c) -> double& { return c.mission.zone.north_m; }},
    {"mission.search_origin.east_m", [](TrenchFinderConfig& c) -> double& { return c.mission.search_origin_m.x(); }},
    {"mission.search_origin.north_m", [](TrenchFinderConfig& c) -> double& { return c.mission.search_origin_m.y(); }},
    {"mission.vehicle_depth_m", [](TrenchFinderConfig& c) -> double& { return c.mission.vehicle_depth_m; }},
    {"mission.cruise_speed_mps", [](TrenchFinderConfig& c) -> double& { return c.mission.cruise_speed_mps; }},
    {"mission.delay_s", [](TrenchFinderConfig& c) -> double& { return c.mission.delay_s; }},
    {"mission.cell_size_m", [](TrenchFinderConfig& c) -> double& { return c.mission.cell_size_m; }},
    {"mission.follow_pass_distance_m", [](TrenchFinderConfig& c) -> double& { return c.mission.follow_pass_distance_m; }},
    {"mission.arrival_radius_m", [](TrenchFinderConfig& c) -> double& { return c.mission.arrival_radius_m; }},
    {"safety.min_altitude_m", [](TrenchFinderConfig& c) -> double& { return c.safety.min_altitude_m; }},
    {"safety.min_altitude_release_m", [](TrenchFinderConfig& c) -> double& { return c.safety.min_altitude_release_m; }},
    {"safety.turn_away_hold_s", [](TrenchFinderConfig& c) -> double& { return c.safety.turn_away_hold_s; }},
    {"safety.region_margin_m", [](TrenchFinderConfig& c) -> double& { return c.safety.region_margin_m; }},
    {"safety.mission_time_limit_s", [](TrenchFinderConfig& c) -> double& { return c.safety.mission_time_limit_s; }},
    {"safety.min_vehicle_depth_m", [](TrenchFinderConfig& c) -> double& { return c.safety.min_vehicle_depth_m; }},
    {"safety.escape_speed_fraction", [](TrenchFinderConfig& c) -> double& { return c.safety.escape_speed_fraction; }},
    {"safety.shoaling_lookahead_s", [](TrenchFinderConfig& c) -> double& { return c.safety.shoaling_lookahead_s; }},
    {"search.feature_size_m", [](TrenchFinderConfig& c) -> double& { return c.search.feature_size_m; }},
    {"safety.critical_altitude_fraction", [](TrenchFinderConfig& c) -> double& { return c.safety.critical_altitude_fraction; }},
    {"safety.breadcrumb_spacing_m", [](TrenchFinderConfig& c) -> double& { return c.safety.breadcrumb_spacing_m; }},
};
// clang-format on

TEST(Validate, GivenNaNInAnyNumberWhenValidatedThenAnErrorNamesThatKey) {
  for (const DoubleField& f : kDoubles) {
    TrenchFinderConfig c;
    f.field(c) = kNaN;
    const auto errors = validate(c);
    EXPECT_TRUE(hasKey(errors, f.key)) << f.key << "\n" << dump(errors);
    EXPECT_NE(messageFor(errors, f.key).find("nan"), std::string::npos) << f.key;
    EXPECT_NE(messageFor(errors, f.key).find("finite"), std::string::npos) << f.key;
  }
}

TEST(Validate, GivenInfinityInAnyNumberWhenValidatedThenAnErrorNamesThatKey) {
  for (const DoubleField& f : kDoubles) {
    for (double v : {kInf, -kInf}) {
      TrenchFinderConfig c;
      f.field(c) = v;
      EXPECT_TRUE(hasKey(validate(c), f.key)) << f.key << " = " << v << "\n" << dump(validate(c));
    }
  }
}

TEST(Validate, GivenNaNThresholdWhenValidatedThenExactlyOneErrorAndNoCrossCheckNoise) {
  const auto errors = validateWith([](TrenchFinderConfig& c) { c.detection.threshold = kNaN; });
  ASSERT_EQ(errors.size(), 1u) << dump(errors);
  EXPECT_EQ(errors[0].key, "detection.threshold");
  EXPECT_EQ(errors[0].message, "detection threshold is nan, expected a finite number");
}

}  // namespace
}  // namespace trench_finder::core
