// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Every range and cross-parameter rule of a TrenchFinderConfig, in one place.
// Setup only (allocates the error list); standard library only, no exceptions.

#include "trench_finder/core/validate.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "trench_finder/core/breadcrumbs.h"
#include "trench_finder/core/contour_tracker.h"
#include "trench_finder/core/depth_envelope.h"
#include "trench_finder/core/frames.h"
#include "trench_finder/core/map_history.h"
#include "trench_finder/core/moving_average.h"

namespace trench_finder::core {
namespace {

/// Largest grid accepted (cells of one map); keeps both maps in a few tens of MB.
constexpr double kMaxCells = 4.0e6;
constexpr double kMaxTickRateHz = 1000.0;
constexpr int kMaxDriftSamples = 1 << 20;
constexpr double kMaxDriftCurrentMps = 2.0;
constexpr double kMaxCruiseSpeedMps = 5.0;
constexpr int kMinAdjacencyRadius = 1;
constexpr int kMaxAdjacencyRadius = 10;
constexpr int kMinLookupHalfWidth = 1;
constexpr int kMaxLookupHalfWidth = 20;
constexpr int kMinSpokes = 3;
constexpr int kMaxSpokes = 64;
constexpr double kMinSurveyFactor = 10.0;
constexpr double kMaxSurveyFactor = 100.0;

/// A number as a person would write it: 2100, 15.75, 0.02, nan, inf.
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string num(int v) { return std::to_string(v); }

/// "5 m", or "5" when the quantity has no unit.
std::string withUnit(const std::string& value, const char* unit) {
  return unit[0] == '\0' ? value : value + " " + unit;
}

class Checker {
 public:
  explicit Checker(std::vector<ConfigError>* out) : out_(out) {}

  void fail(const char* key, std::string message) { out_->push_back({key, std::move(message)}); }

  /// False (and an error) when `v` is NaN or infinite.
  bool finite(const char* key, const char* what, double v) {
    if (std::isfinite(v)) return true;
    fail(key, std::string(what) + " is " + num(v) + ", expected a finite number");
    return false;
  }

  /// Finite and > 0 (strict) or >= 0. Returns whether the value passed.
  bool positive(const char* key, const char* what, const char* unit, double v) {
    if (!finite(key, what, v)) return false;
    if (v > 0.0) return true;
    fail(key, std::string(what) + " is " + withUnit(num(v), unit) + ", must be > 0");
    return false;
  }
  bool nonNegative(const char* key, const char* what, const char* unit, double v) {
    if (!finite(key, what, v)) return false;
    if (v >= 0.0) return true;
    fail(key, std::string(what) + " is " + withUnit(num(v), unit) + ", must be >= 0");
    return false;
  }

  /// Finite and inside [lo, hi], or (lo, hi] when `lo_open`.
  bool range(const char* key, const char* what, const char* unit, double v, double lo, bool lo_open,
             double hi) {
    if (!finite(key, what, v)) return false;
    const bool low_ok = lo_open ? v > lo : v >= lo;
    if (low_ok && v <= hi) return true;
    fail(key, std::string(what) + " is " + withUnit(num(v), unit) + ", must be in " +
                  (lo_open ? "(" : "[") + num(lo) + ", " + num(hi) + "]" +
                  (unit[0] == '\0' ? "" : std::string(" ") + unit));
    return false;
  }
  bool intRange(const char* key, const char* what, const char* unit, int v, int lo, int hi) {
    if (v >= lo && v <= hi) return true;
    fail(key, std::string(what) + " is " + withUnit(num(v), unit) + ", must be in [" + num(lo) +
                  ", " + num(hi) + "]");
    return false;
  }

  /// Enum read from outside (a firmware build, a cast): its value must be a known one.
  template <typename E>
  bool enumerator(const char* key, const char* what, E v, E last) {
    const int i = static_cast<int>(v);
    if (i >= 0 && i <= static_cast<int>(last)) return true;
    fail(key, std::string("unknown ") + what + " " + num(i));
    return false;
  }

 private:
  std::vector<ConfigError>* out_;
};

void checkArbiter(const ArbiterConfig& c, Checker* k) {
  k->range("arbiter.tick_rate_hz", "tick rate", "Hz", c.tick_rate_hz, 0.0, true, kMaxTickRateHz);
}

void checkDrift(const DriftConfig& c, Checker* k) {
  k->positive("drift.sample_spacing_m", "drift sample spacing", "m", c.sample_spacing_m);
  k->intRange("drift.max_samples", "drift store", "samples", c.max_samples, 16, kMaxDriftSamples);
  k->positive("drift.min_separation_s", "drift crossover separation", "s", c.min_separation_s);
  k->nonNegative("drift.min_slope", "drift minimum slope", "m/m", c.min_slope);
  k->positive("drift.update_interval_s", "drift update interval", "s", c.update_interval_s);
  k->range("drift.max_current_mps", "drift search range", "m/s", c.max_current_mps, 0.0, true,
           kMaxDriftCurrentMps);
  k->positive("drift.observable_sigma_mps", "drift observability", "m/s", c.observable_sigma_mps);
  k->intRange("drift.map_history_records", "drift map history", "records", c.map_history_records, 0,
              kMaxMapHistoryRecords);
}

void checkSensor(const SensorConfig& c, Checker* k) {
  k->intRange("sensor.filter_window_samples", "filter window", "samples", c.filter_window_samples,
              1, kMaxFilterWindow);
  const bool min_ok = k->nonNegative("sensor.min_valid_altitude_m", "minimum valid altitude", "m",
                                     c.min_valid_altitude_m);
  const bool max_ok = k->nonNegative("sensor.max_valid_altitude_m", "maximum valid altitude", "m",
                                     c.max_valid_altitude_m);
  if (min_ok && max_ok && !(c.min_valid_altitude_m < c.max_valid_altitude_m)) {
    k->fail("sensor.min_valid_altitude_m", "minimum valid altitude " + num(c.min_valid_altitude_m) +
                                               " m is not below the maximum valid altitude " +
                                               num(c.max_valid_altitude_m) +
                                               " m: every sample would be rejected");
  }
  k->positive("sensor.max_sample_gap_s", "maximum sample gap", "s", c.max_sample_gap_s);
  k->nonNegative("sensor.outlier_gate_m", "outlier gate", "m", c.outlier_gate_m);
  k->intRange("sensor.outlier_window_samples", "outlier window", "samples",
              c.outlier_window_samples, 3, kMaxOutlierWindow);
  k->nonNegative("sensor.nav_jump_gate_m", "navigation jump gate", "m", c.nav_jump_gate_m);
  k->intRange("sensor.nav_jump_confirm_samples", "navigation jump confirmation", "samples",
              c.nav_jump_confirm_samples, 1, 1000);
}

void checkDetection(const DetectionConfig& c, Checker* k) {
  k->enumerator("detection.type", "detection type", c.type, DetectionType::kGradient);
  k->enumerator("detection.mode", "detection mode", c.mode, FeatureMode::kRegion);
  k->enumerator("detection.region_side", "region side", c.region_side, RegionSide::kBelow);
  k->finite("detection.threshold", "detection threshold", c.threshold);
  k->nonNegative("detection.dead_band", "dead band", "", c.dead_band);
  const bool min_ok = k->finite("detection.range_min", "range minimum", c.range_min);
  const bool max_ok = k->finite("detection.range_max", "range maximum", c.range_max);
  if (c.mode == FeatureMode::kRange && min_ok && max_ok && !(c.range_min < c.range_max)) {
    k->fail("detection.range_min", "range minimum " + num(c.range_min) +
                                       " is not below the range maximum " + num(c.range_max) +
                                       " (mode: range)");
  }
  if (c.type == DetectionType::kGradient) {
    k->positive("detection.gradient_baseline_m", "gradient baseline", "m", c.gradient_baseline_m);
  } else {
    k->finite("detection.gradient_baseline_m", "gradient baseline", c.gradient_baseline_m);
  }
}

void checkPlanner(const PlannerConfig& c, Checker* k) {
  k->intRange("planner.adjacency_radius_cells", "adjacency radius", "cells",
              c.adjacency_radius_cells, kMinAdjacencyRadius, kMaxAdjacencyRadius);
  k->enumerator("planner.method", "ranking method", c.method, RankingMethod::kCost);
  k->enumerator("planner.lookup.frame", "lookup table frame", c.lookup.frame,
                LookupFrame::kVehicle);
  const bool hw_ok =
      k->intRange("planner.lookup.half_width_cells", "lookup table half width", "cells",
                  c.lookup.half_width_cells, kMinLookupHalfWidth, kMaxLookupHalfWidth);
  if (hw_ok && !c.lookup.ranks.empty()) {
    const int side = 2 * c.lookup.half_width_cells + 1;
    const std::size_t expected = static_cast<std::size_t>(side) * static_cast<std::size_t>(side);
    if (c.lookup.ranks.size() != expected) {
      k->fail("planner.lookup.ranks", "lookup table has " + std::to_string(c.lookup.ranks.size()) +
                                          " entries, expected " + std::to_string(expected) + " (" +
                                          num(side) + " x " + num(side) + " for half_width_cells " +
                                          num(c.lookup.half_width_cells) + ")");
    }
  }
  const bool alpha_ok =
      k->nonNegative("planner.cost_alpha_per_m", "cost weight alpha", "1/m", c.cost_alpha_per_m);
  const bool beta_ok =
      k->nonNegative("planner.cost_beta_per_rad", "cost weight beta", "1/rad", c.cost_beta_per_rad);
  if (alpha_ok && beta_ok && c.cost_alpha_per_m == 0.0 && c.cost_beta_per_rad == 0.0) {
    k->fail("planner.cost_alpha_per_m",
            "cost weights alpha and beta are both 0: every candidate would cost the same");
  }
  k->positive("planner.waypoint_timeout_s", "waypoint timeout", "s", c.waypoint_timeout_s);
  k->enumerator("planner.tracking", "tracking mode", c.tracking, TrackingMode::kPredictive);
  const PredictiveTrackingConfig& p = c.predictive;
  k->intRange("planner.predictive.history", "tracker history", "detections", p.history, 2,
              kMaxTrackHistory);
  k->positive("planner.predictive.min_spacing_m", "tracker crossing spacing", "m", p.min_spacing_m);
  if (k->positive("planner.predictive.horizon_m", "tracker horizon", "m", p.horizon_m) &&
      p.horizon_m < p.min_spacing_m) {
    k->fail("planner.predictive.horizon_m", "tracker horizon " + num(p.horizon_m) +
                                                " m is shorter than min_spacing_m " +
                                                num(p.min_spacing_m) + " m");
  }
  if (p.horizon_m > kMaxTrackHorizonM) {
    k->fail("planner.predictive.horizon_m", "tracker horizon " + num(p.horizon_m) +
                                                " m is over the " + num(kMaxTrackHorizonM) +
                                                " m the walk along the line is bounded to");
  }
  const bool lo_ok = k->positive("planner.predictive.overshoot_min_m", "tracker minimum overshoot",
                                 "m", p.overshoot_min_m);
  if (k->positive("planner.predictive.overshoot_max_m", "tracker maximum overshoot", "m",
                  p.overshoot_max_m) &&
      lo_ok && p.overshoot_max_m < p.overshoot_min_m) {
    k->fail("planner.predictive.overshoot_max_m", "overshoot_max_m " + num(p.overshoot_max_m) +
                                                      " m is below overshoot_min_m " +
                                                      num(p.overshoot_min_m) + " m");
  }
  k->positive("planner.predictive.lost_distance_m", "tracker lost distance", "m",
              p.lost_distance_m);
  k->positive("planner.predictive.max_jump_m", "tracker jump distance", "m", p.max_jump_m);
}

void checkSearch(const SearchConfig& c, Checker* k) {
  k->enumerator("search.mode", "search mode", c.mode, SearchMode::kReactive);
  k->positive("search.interval_m", "search interval", "m", c.interval_m);
  k->range("search.feature_size_m", "smallest feature size", "m", c.feature_size_m, 0.0, false,
           1000.0);
  k->nonNegative("search.max_radius_m", "maximum search radius", "m", c.max_radius_m);
  k->intRange("search.wagon_wheel_spokes", "wagon wheel spoke count", "", c.wagon_wheel_spokes,
              kMinSpokes, kMaxSpokes);
  k->positive("search.lookahead_m", "lookahead distance", "m", c.lookahead_m);
  k->enumerator("search.seek", "seek mode", c.seek, SeekMode::kEndsFirst);
  k->nonNegative("search.end_lead_m", "feature end lead", "m", c.end_lead_m);
  k->positive("search.end_lap_m", "feature end spiral lap spacing", "m", c.end_lap_m);
  k->positive("search.end_radius_m", "feature end spiral radius", "m", c.end_radius_m);
}

void checkSurvey(const SurveyConfig& c, Checker* k) {
  k->enumerator("survey.pattern", "survey pattern", c.pattern, SurveyPattern::kLawnmower);
  if (c.pattern != SurveyPattern::kNone) {
    k->range("survey.interval_factor", "survey interval factor", "", c.interval_factor,
             kMinSurveyFactor, false, kMaxSurveyFactor);
  } else {
    k->finite("survey.interval_factor", "survey interval factor", c.interval_factor);
  }
}

void checkMission(const MissionConfig& c, Checker* k) {
  const Box2& z = c.zone;
  const bool west_ok = k->finite("mission.zone.west_m", "west edge", z.west_m);
  const bool south_ok = k->finite("mission.zone.south_m", "south edge", z.south_m);
  const bool east_ok = k->finite("mission.zone.east_m", "east edge", z.east_m);
  const bool north_ok = k->finite("mission.zone.north_m", "north edge", z.north_m);
  bool zone_ok = west_ok && south_ok && east_ok && north_ok;
  if (west_ok && east_ok && !(z.west_m < z.east_m)) {
    k->fail("mission.zone.west_m", "west edge " + num(z.west_m) + " m is " +
                                       (z.west_m == z.east_m ? "on" : "east of") +
                                       " the east edge " + num(z.east_m) + " m");
    zone_ok = false;
  }
  if (south_ok && north_ok && !(z.south_m < z.north_m)) {
    k->fail("mission.zone.south_m", "south edge " + num(z.south_m) + " m is " +
                                        (z.south_m == z.north_m ? "on" : "north of") +
                                        " the north edge " + num(z.north_m) + " m");
    zone_ok = false;
  }

  if (k->positive("mission.cell_size_m", "cell size", "m", c.cell_size_m) && zone_ok) {
    bool cell_fits = true;
    if (c.cell_size_m > z.width_m()) {
      k->fail("mission.cell_size_m", "cell size " + num(c.cell_size_m) +
                                         " m is larger than the zone width (west-east) " +
                                         num(z.width_m()) + " m");
      cell_fits = false;
    }
    if (c.cell_size_m > z.height_m()) {
      k->fail("mission.cell_size_m", "cell size " + num(c.cell_size_m) +
                                         " m is larger than the zone height (south-north) " +
                                         num(z.height_m()) + " m");
      cell_fits = false;
    }
    if (cell_fits) {
      const double cols = std::ceil(z.width_m() / c.cell_size_m);
      const double rows = std::ceil(z.height_m() / c.cell_size_m);
      if (cols * rows > kMaxCells) {
        k->fail("mission.cell_size_m", "cell size " + num(c.cell_size_m) + " m gives " + num(cols) +
                                           " x " + num(rows) + " = " + num(cols * rows) +
                                           " cells, more than the limit of " + num(kMaxCells));
      }
    }
  }

  if (c.has_search_origin) {
    const Eigen::Vector2d ne = toNorthEast(c.search_origin_m);
    bool origin_ok = k->finite("mission.search_origin.north_m", "search origin north", ne.x());
    origin_ok =
        k->finite("mission.search_origin.east_m", "search origin east", ne.y()) && origin_ok;
    if (origin_ok && zone_ok && !z.contains(c.search_origin_m)) {
      k->fail("mission.search_origin", "search origin [" + num(ne.x()) + "N, " + num(ne.y()) +
                                           "E] is outside the zone " + "(west " + num(z.west_m) +
                                           ", south " + num(z.south_m) + ", east " + num(z.east_m) +
                                           ", north " + num(z.north_m) + " m)");
    }
  }

  k->nonNegative("mission.vehicle_depth_m", "vehicle depth", "m", c.vehicle_depth_m);
  k->range("mission.cruise_speed_mps", "cruise speed", "m/s", c.cruise_speed_mps, 0.0, true,
           kMaxCruiseSpeedMps);
  k->nonNegative("mission.delay_s", "delay", "s", c.delay_s);
  k->nonNegative("mission.follow_pass_distance_m", "follow pass distance", "m",
                 c.follow_pass_distance_m);
  k->positive("mission.arrival_radius_m", "arrival radius", "m", c.arrival_radius_m);
}

void checkSafety(const SafetyConfig& c, Checker* k) {
  const bool min_ok =
      k->nonNegative("safety.min_altitude_m", "minimum altitude", "m", c.min_altitude_m);
  const bool rel_ok = k->finite("safety.min_altitude_release_m", "minimum altitude release",
                                c.min_altitude_release_m);
  if (min_ok && rel_ok && !(c.min_altitude_m < c.min_altitude_release_m)) {
    k->fail("safety.min_altitude_m", "minimum altitude " + num(c.min_altitude_m) +
                                         " m is not below its release altitude " +
                                         num(c.min_altitude_release_m) + " m");
  }
  k->nonNegative("safety.turn_away_hold_s", "turn-away hold time", "s", c.turn_away_hold_s);
  k->nonNegative("safety.region_margin_m", "operating region margin", "m", c.region_margin_m);
  k->positive("safety.mission_time_limit_s", "mission time limit", "s", c.mission_time_limit_s);
  k->enumerator("safety.escape", "minimum-altitude escape", c.escape, EscapeMode::kReciprocal);
  k->range("safety.escape_speed_fraction", "escape speed fraction", "", c.escape_speed_fraction,
           0.0, true, 1.0);
  if (k->finite("safety.critical_altitude_fraction", "critical altitude fraction",
                c.critical_altitude_fraction) &&
      !(c.critical_altitude_fraction >= 0.0 && c.critical_altitude_fraction < 1.0)) {
    k->fail("safety.critical_altitude_fraction",
            "critical altitude fraction is " + num(c.critical_altitude_fraction) +
                ", must be in [0, 1) (of safety.min_altitude_m)");
  }
  k->range("safety.shoaling_lookahead_s", "shoaling lookahead", "s", c.shoaling_lookahead_s, 0.0,
           false, 60.0);
  k->positive("safety.breadcrumb_spacing_m", "breadcrumb spacing", "m", c.breadcrumb_spacing_m);
  k->intRange("safety.breadcrumb_count", "breadcrumb count", "", c.breadcrumb_count, 2,
              kMaxBreadcrumbs);
}

/// The depth envelope's shallowest depth lies within the operating depth (checked when enabled).
void checkDepthEnvelope(const SafetyConfig& f, const MissionConfig& m, Checker* k) {
  const bool min_ok = k->nonNegative("safety.min_vehicle_depth_m", "minimum vehicle depth", "m",
                                     f.min_vehicle_depth_m);
  if (f.depth_envelope && min_ok && std::isfinite(m.vehicle_depth_m) && m.vehicle_depth_m >= 0.0 &&
      f.min_vehicle_depth_m > m.vehicle_depth_m) {
    k->fail("safety.min_vehicle_depth_m",
            "minimum vehicle depth " + num(f.min_vehicle_depth_m) +
                " m is deeper than the operating depth " + num(m.vehicle_depth_m) +
                " m (mission.vehicle_depth_m) while safety.depth_envelope is true");
  }
}

void checkAdaptive(const AdaptiveConfig& c, Checker* k) {
  k->enumerator("adaptive.kind", "adaptive behavior kind", c.kind, BehaviorKind::kLawnmower);
  k->positive("adaptive.reactive.lost_distance_m", "reactive lost distance", "m",
              c.reactive.lost_distance_m);
  k->positive("adaptive.reactive.turn_timeout_s", "reactive turn timeout", "s",
              c.reactive.turn_timeout_s);
  k->positive("adaptive.sclc.lost_timeout_s", "SCLC lost timeout", "s", c.sclc.lost_timeout_s);
}

/// Rules that tie sections together. Only run on values that are finite.
void checkCrossSection(const TrenchFinderConfig& c, Checker* k) {
  const SensorConfig& s = c.sensor;
  const SafetyConfig& f = c.safety;
  const bool sensor_ok = std::isfinite(s.min_valid_altitude_m) &&
                         std::isfinite(s.max_valid_altitude_m) &&
                         s.min_valid_altitude_m < s.max_valid_altitude_m;
  if (!sensor_ok || !std::isfinite(f.min_altitude_m) || !std::isfinite(f.min_altitude_release_m)) {
    return;
  }
  // The minimum-altitude safety sees only altitudes the sensor accepts.
  if (f.min_altitude_m < s.min_valid_altitude_m) {
    k->fail("safety.min_altitude_m",
            "minimum altitude " + num(f.min_altitude_m) +
                " m is below the minimum valid altitude " + num(s.min_valid_altitude_m) +
                " m (sensor.min_valid_altitude_m): the safety could never trigger");
  }
  if (f.min_altitude_release_m >= s.max_valid_altitude_m) {
    k->fail("safety.min_altitude_release_m",
            "minimum altitude release " + num(f.min_altitude_release_m) +
                " m is not below the maximum valid altitude " + num(s.max_valid_altitude_m) +
                " m (sensor.max_valid_altitude_m): the safety could never release");
  }

  // Scalar bathymetry, CONTOUR or RANGE: the feature's bottom depth must be
  // reachable at the operating depth, i.e. its altitude lies above the
  // minimum-altitude safety and within the altimeter's valid range (RANGE:
  // its deepest value). REGION is not checked: one side may still be reachable.
  // With the depth envelope the safety judges the altitude at the envelope's
  // shallowest depth, and over the feature the vehicle may be held as shallow
  // as the envelope settles there.
  const DetectionConfig& d = c.detection;
  const double z = c.mission.vehicle_depth_m;
  if (d.type != DetectionType::kScalar || d.mode == FeatureMode::kRegion || !std::isfinite(z)) {
    return;
  }
  const bool envelope = f.depth_envelope && std::isfinite(f.min_vehicle_depth_m) &&
                        f.min_vehicle_depth_m >= 0.0 && f.min_vehicle_depth_m <= z;
  if (f.depth_envelope && !envelope) return;  // reported at safety.min_vehicle_depth_m
  const bool range_mode = d.mode == FeatureMode::kRange;
  const char* key = range_mode ? "detection.range_max" : "detection.threshold";
  const char* what = range_mode ? "range maximum depth" : "contour depth";
  const double depth = range_mode ? d.range_max : d.threshold;
  if (!std::isfinite(depth)) return;
  if (envelope) {
    const double shallowest = f.min_vehicle_depth_m;
    const double altitude = depth - shallowest;
    const double settled = DepthEnvelope(f, c.mission).settledLimitOver_m(depth);
    if (altitude <= f.min_altitude_m) {
      k->fail(key, std::string(what) + " " + num(depth) + " m is " + num(altitude) +
                       " m below the minimum vehicle depth " + num(shallowest) +
                       " m (safety.min_vehicle_depth_m), not above the minimum altitude " +
                       num(f.min_altitude_m) +
                       " m (safety.min_altitude_m): the vehicle would be turned away first");
    } else if (depth - settled > s.max_valid_altitude_m) {
      k->fail(key, std::string(what) + " " + num(depth) + " m is " + num(depth - settled) +
                       " m below the depth " + num(settled) +
                       " m the depth envelope holds over it, beyond the maximum valid altitude " +
                       num(s.max_valid_altitude_m) + " m (sensor.max_valid_altitude_m)");
    }
    return;
  }
  const double altitude = depth - z;
  if (altitude <= f.min_altitude_m) {
    k->fail(key, std::string(what) + " " + num(depth) + " m is " + num(altitude) +
                     " m below the vehicle depth " + num(z) +
                     " m (mission.vehicle_depth_m), not above the minimum altitude " +
                     num(f.min_altitude_m) +
                     " m (safety.min_altitude_m): the vehicle would be turned away first");
  } else if (altitude > s.max_valid_altitude_m) {
    k->fail(key, std::string(what) + " " + num(depth) + " m is " + num(altitude) +
                     " m below the vehicle depth " + num(z) +
                     " m, beyond the maximum valid altitude " + num(s.max_valid_altitude_m) +
                     " m (sensor.max_valid_altitude_m)");
  }
}

}  // namespace

std::vector<ConfigError> validate(const TrenchFinderConfig& config) {
  std::vector<ConfigError> errors;
  Checker k(&errors);
  checkArbiter(config.arbiter, &k);
  checkDrift(config.drift, &k);
  checkSensor(config.sensor, &k);
  checkDetection(config.detection, &k);
  checkPlanner(config.planner, &k);
  checkSearch(config.search, &k);
  checkSurvey(config.survey, &k);
  checkMission(config.mission, &k);
  checkSafety(config.safety, &k);
  checkDepthEnvelope(config.safety, config.mission, &k);
  checkAdaptive(config.adaptive, &k);
  checkCrossSection(config, &k);
  return errors;
}

}  // namespace trench_finder::core
