// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Plain configuration structs of the core. Defaults are the paper's Table I
// (Bennett & Leonard 2000, Appendix) where the paper gives a value, and a
// documented engineering choice where it does not. Positions are in the core
// frame (x = East, y = North, see geometry.h); the YAML loader converts the
// paper's [North, East] notation with frames.h.
//
// These structs are filled and checked at setup (validate.h); nothing here is
// touched on the per-tick path except by reading.
#pragma once

#include <cstdint>
#include <vector>

#include "trench_finder/core/geometry.h"

namespace trench_finder::core {

enum class SearchMode { kSpiral, kLawnmower, kBox, kWagonWheel, kReactive };
enum class DetectionType { kScalar, kGradient };
/// CONTOUR: the signal crossing the threshold; RANGE: the signal inside
/// [range_min, range_max]; REGION: the signal on one side of the threshold.
enum class FeatureMode { kContour, kRange, kRegion };
enum class RegionSide { kAbove, kBelow };  ///< signal > threshold, or signal < threshold
enum class RankingMethod { kLookup, kCost };
/// kWorld: table rows run North..South, columns West..East (heading-independent).
/// kVehicle: rows run ahead..astern, columns left..right (heading-dependent).
enum class LookupFrame { kWorld, kVehicle };
enum class SurveyPattern { kNone, kSpiral, kLawnmower };
/// Which behavior holds the adaptive slot (priority 100) of the stack: the
/// paper's trench_finder, or one of the baselines it was compared against
/// (Sec. V: the simple reactive system of Fig. 5, state-configured layered
/// control of Fig. 8) or an operator's plain lawnmower survey of the zone.
enum class BehaviorKind { kTrenchFinder, kReactive, kSclc, kLawnmower };
/// What trench_finder does once it has searched every unmapped region (the paper is silent):
/// hold at the zone centre until the mission timer, or end the mission there and then.
enum class ZoneExhaustedAction { kHold, kEnd };
/// How the minimum-altitude reflex escapes shallow water (min_altitude_behavior.h):
/// kRetrace steers back along its breadcrumbs to the last safely deep point, slowed, with a
/// last-resort stop; kReciprocal latches the reciprocal heading and turns 90 degrees more
/// while the bottom keeps shoaling (the reflex before the breadcrumbs).
enum class EscapeMode { kRetrace, kReciprocal };
/// Seeking new features once the candidate list is empty. kRegions: the
/// paper's rule (the largest unmapped region first). kEndsFirst (beyond the
/// paper): first re-acquire the feature past each open end of the feature
/// map (feature_end.h), then the paper's rule.
enum class SeekMode { kRegions, kEndsFirst };
/// How the behavior follows a feature once found. kPaper: the paper's waypoint
/// candidates re-ranked after every map change (Figs. 11, 12, eq. 1). kPredictive
/// (beyond the paper): the contour's local line is estimated from the recent
/// crossings and a weave aims each crossing at the next unmapped contour cell
/// (contour_tracker.h), with the paper's candidates as the fallback.
enum class TrackingMode { kPaper, kPredictive };

/// Sensor processing (filtering and validity of altimeter samples).
struct SensorConfig {
  int filter_window_samples = 5;       ///< moving-average window [samples], 1..kMaxFilterWindow
  double min_valid_altitude_m = 0.1;   ///< [m] below: rejected as out of range
  double max_valid_altitude_m = 50.0;  ///< [m] above: rejected (beyond the ST500-class max range)
  double max_sample_gap_s = 5.0;       ///< [s] a longer gap restarts the filter (a dropout)
  /// [m] > 0: an altitude farther than this from the median of the last
  /// outlier_window_samples altitudes received (this one and rejected ones included) is
  /// rejected as an outlier (a Hampel-type gate before the moving average); 0: off (the paper)
  double outlier_gate_m = 0.0;
  int outlier_window_samples = 5;  ///< [samples] the gate's median window, 3..kMaxOutlierWindow
  /// [m] > 0: a navigation position farther than this (plus the path its speed allows) from
  /// the last accepted one is a jump, rejected unless nav_jump_confirm_samples in a row agree
  /// with one another (a position fix: then accepted, the filter restarted); 0: off (the paper)
  double nav_jump_gate_m = 0.0;
  int nav_jump_confirm_samples = 3;  ///< [samples] >= 1: in a row to accept a jump as a fix
};

/// The largest outlier-gate window (SensorConfig::outlier_window_samples).
constexpr int kMaxOutlierWindow = 15;

/// Feature detection on the filtered data stream.
struct DetectionConfig {
  DetectionType type = DetectionType::kScalar;
  FeatureMode mode = FeatureMode::kContour;
  /// Scalar: bottom depth [m, positive down]. Gradient: along-path depth slope [m/m].
  double threshold = 7.0;
  double dead_band = 0.02;  ///< same unit as threshold; +/- band of hysteresis (Table I: 0.02 m)
  double range_min = 6.5;   ///< RANGE mode lower bound (signal unit)
  double range_max = 7.5;   ///< RANGE mode upper bound (signal unit)
  RegionSide region_side = RegionSide::kAbove;  ///< REGION: kAbove = deeper than threshold (scalar)
  double gradient_baseline_m = 10.0;            ///< [m] path distance over which the slope is taken
};

/// Waypoint candidates and ranking (Figs. 11, 12, eq. 1).
struct LookupTableConfig {
  LookupFrame frame = LookupFrame::kWorld;
  int half_width_cells = 4;  ///< the table is (2h+1) x (2h+1) cells, vehicle cell at its centre
  /// Row-major ranks, size (2h+1)^2; lower rank = visited first; a negative
  /// entry means "not in the table" (ranked after every table entry, by distance).
  /// Empty: generated by distance rings (Fig. 12b, no preferred direction).
  std::vector<int> ranks;
};

/// planner.predictive: the predictive tracker (contour_tracker.h).
struct PredictiveTrackingConfig {
  int history = 6;                ///< detections in the line fit, 2..kMaxTrackHistory
  double min_spacing_m = 6.0;     ///< [m] shortest along-contour step between aimed crossings
  double horizon_m = 40.0;        ///< [m] how far ahead unmapped contour cells are sought
  double overshoot_min_m = 3.0;   ///< [m] aim at least this far past the predicted line
  double overshoot_max_m = 20.0;  ///< [m] ... and at most this far
  double lost_distance_m = 15.0;  ///< [m] past the aim point without a crossing: lost
  double max_jump_m = 25.0;       ///< [m] a detection farther from the predicted line restarts it
  /// Tracked crossings clear the waypoint candidates around the previous one (they
  /// would send the paper's fallback back over a stretch already mapped).
  bool prune_candidates = true;
};

struct PlannerConfig {
  TrackingMode tracking = TrackingMode::kPredictive;  ///< the library default (beyond the paper)
  PredictiveTrackingConfig predictive;
  int adjacency_radius_cells = 2;  ///< Table I; Chebyshev radius around each feature cell
  RankingMethod method = RankingMethod::kLookup;
  LookupTableConfig lookup;
  double cost_alpha_per_m = 1.0;      ///< eq. (1) alpha [1/m]
  double cost_beta_per_rad = 10.0;    ///< eq. (1) beta [1/rad]
  double waypoint_timeout_s = 600.0;  ///< [s] a candidate not reached by then is abandoned
};

struct SearchConfig {
  SearchMode mode = SearchMode::kSpiral;
  /// [m] Lawnmower: lap spacing. Spiral: 1/(2 pi) of the lap spacing, i.e.
  /// the `a` of r = a * theta (Table I: 15.75 m, laps ~99 m apart).
  double interval_m = 15.75;
  /// [m] The smallest feature worth finding (beyond the paper): > 0 sets the lap spacing of the
  /// expanding patterns, the spiral's (its `a` = this / 2 pi) and the box's, so that the time to
  /// reach a feature d metres away scales as d^2 / this; 0: interval_m (Table I). The lawnmower's
  /// lanes stay interval_m apart. [0, 1000]. Default 200 m (docs/CONFIG.md: on 100 generated
  /// worlds x 3 start sets, from 500-700 m the first detection in 1.29 h instead of 2.30 h).
  double feature_size_m = 200.0;
  double max_radius_m = 0.0;      ///< [m] spiral/box/wheel extent; 0 = until the zone is covered
  int wagon_wheel_spokes = 8;     ///< legs radiating from the centre
  double lookahead_m = 15.0;      ///< [m] carrot distance along a pattern's path
  std::uint64_t random_seed = 1;  ///< reactive search headings
  SeekMode seek = SeekMode::kRegions;  ///< C empty: the paper's rule, or open feature ends first
  double end_lead_m = 20.0;    ///< [m] ends_first: re-acquisition centre this far past the end
  double end_lap_m = 20.0;     ///< [m] ends_first: lap spacing of the re-acquisition spiral
  double end_radius_m = 60.0;  ///< [m] ends_first: extent of that spiral
};

struct SurveyConfig {
  SurveyPattern pattern = SurveyPattern::kNone;  ///< optional coarse survey before search
  double interval_factor = 20.0;  ///< 10..100 times the search interval (paper, Sec. V)
};

/// Mission-level inputs of the behavior.
struct MissionConfig {
  Box2 zone{200.0, 200.0, 2000.0, 1600.0};  ///< Table I search zone [m]
  bool has_search_origin = true;
  Point2 search_origin_m{700.0, 800.0};  ///< Table I [800N, 700E]; else the zone centre
  double vehicle_depth_m = 2.0;          ///< [m] constant operating depth z
  double cruise_speed_mps = 1.0;         ///< [m/s] Odyssey II commanded speed
  double delay_s = 10.0;                 ///< [s] delay state: filters settle
  double cell_size_m = 10.0;             ///< Table I map cell
  double follow_pass_distance_m = 10.0;  ///< [m] follow: course held this far past the detection
  double arrival_radius_m = 5.0;         ///< [m] a point waypoint counts as reached inside this
};

struct SafetyConfig {
  double min_altitude_m = 1.0;            ///< [m] below: turn away (shallow water, banks)
  double min_altitude_release_m = 1.5;    ///< [m] hysteresis: released above this ...
  double turn_away_hold_s = 30.0;         ///< [s] ... and after holding the new heading this long
  double region_margin_m = 200.0;         ///< [m] operating box = zone inflated by this
  double mission_time_limit_s = 18000.0;  ///< [s] mission timer (5 h battery, paper Sec. VI)
  /// kEnd: the mission timer ends the mission (its surface command) once trench_finder has
  /// searched every unmapped region, instead of holding at the zone centre until the limit.
  ZoneExhaustedAction on_zone_exhausted = ZoneExhaustedAction::kHold;
  /// Depth envelope (depth_envelope.h): over shoaling ground the commanded depth rises to keep
  /// the minimum altitude, never shallower than min_vehicle_depth_m, and the minimum-altitude
  /// reflex turns away only where even that depth does not keep it. false: the paper's one
  /// constant depth.
  bool depth_envelope = true;
  double min_vehicle_depth_m = 0.5;  ///< [m] shallowest depth the envelope commands
  /// The minimum-altitude reflex's escape (min_altitude_behavior.h). Default reciprocal:
  /// retrace steers at breadcrumbs in the navigation frame, and under an unsensed current
  /// (Mission 3 as printed, 0.11 m/s) it grounded in 30 of 30 Merimbula starts (reciprocal: 4).
  EscapeMode escape = EscapeMode::kReciprocal;
  double escape_speed_fraction = 0.5;  ///< retrace: x cruise speed below the release, (0, 1]
  double critical_altitude_fraction =
      0.5;  ///< retrace: stop and rise below this x min_altitude_m, [0, 1)
  double breadcrumb_spacing_m = 5.0;  ///< [m] retrace: one breadcrumb per this much track, > 0
  int breadcrumb_count = 256;         ///< retrace: breadcrumbs kept, [2, kMaxBreadcrumbs]
  /// The learned shallow layer (shallow_map.h): where the minimum-altitude reflex acts, the
  /// cells around the vehicle are remembered as shallow, and trench_finder's search pattern
  /// skips stretches of its path whose straight leg from the vehicle crosses them (laps
  /// clipped to the water learned reachable). false: the paper's skip-ahead only.
  bool learned_shallow = true;
  /// [s] The minimum-altitude reflex anticipates shoaling: it acts when the judged altitude
  /// minus (the bottom's shoaling rate over the last kShoalingWindowS) x this is below
  /// min_altitude_m, i.e. this long before a bank met at the present rate would reach it.
  /// 0: at the minimum altitude itself (the paper's reflex). [0, 60]
  double shoaling_lookahead_s = 10.0;
};

/// The dead-reckoning drift estimator (drift_estimator.h): the current the navigation cannot
/// sense, found where the track crosses itself, corrects the positions the behavior uses.
struct DriftConfig {
  /// false: no estimate, positions as the navigation gives them. Off by default until the
  /// closed loop gains from it on every world judged (issue 14; docs/CONFIG.md "drift").
  bool enabled = false;
  double sample_spacing_m = 5.0;       ///< [m] path between stored samples
  int max_samples = 8192;              ///< the store; when full, every other sample is dropped
  double slope_window_m = 10.0;        ///< [m] a sample's along-track slope, over this much path
  double min_separation_s = 400.0;     ///< [s] crossovers only between passes this far apart
  double min_crossing_rad = 0.2;       ///< segments crossing at a smaller angle are not used
  double min_slope = 0.01;             ///< [m/m] crossovers flatter than this are not judged
  double update_interval_s = 120.0;    ///< [s] between fits
  double search_interval_s = 600.0;    ///< [s] between global searches until locked
  double recheck_interval_s = 3600.0;  ///< [s] between global searches once locked
  /// [m] a shift of the track that still keeps the crossovers' depths agreeing: the global
  /// search's grid step is this over the time span of the store
  double basin_m = 15.0;
  int search_half_steps = 25;        ///< the global grid: (2 x this + 1)^2 trial currents at most
  double progress_window_s = 600.0;  ///< [s] the track's net progress, over windows this long
  /// A trial current that leaves the corrected track less than this share of its
  /// dead-reckoned net progress folds the track onto itself and is not believed.
  double min_progress_ratio = 0.35;
  double prior_sigma_mps = 0.3;         ///< [m/s] what an unobservable component is worth
  double max_current_mps = 0.3;         ///< [m/s] the global search covers +/- this per axis
  double observable_sigma_mps = 0.004;  ///< [m/s] a component this well known is corrected
  int min_crossovers = 20;              ///< fewer: a trial current is not judged
  /// The map's history (map_history.h), so that a correction moves the cells mapped before
  /// it: records kept (32 B each; 0: no history, a correction places new samples only).
  int map_history_records = 32768;
};

struct ArbiterConfig {
  double tick_rate_hz = 10.0;  ///< fixed control rate [Hz]
};

/// The simple reactive baseline (reactive_baseline_behavior.h).
struct ReactiveBaselineConfig {
  /// [m] After a turn, this much path without a detection counts as losing
  /// the feature (the vehicle then wanders at random until it finds one).
  double lost_distance_m = 50.0;
  /// [s] A turn not completed in this long (a safety behavior holds the
  /// helm) is given up: the vehicle holds the heading it has.
  double turn_timeout_s = 120.0;
};

/// The state-configured layered control baseline (sclc_baseline_behavior.h).
struct SclcBaselineConfig {
  /// [s] Follow (and turn) with no detection for this long: the feature is
  /// lost and the spiral search phase starts again where the vehicle is.
  double lost_timeout_s = 60.0;
};

/// The behavior in the adaptive slot and the baselines' own parameters
/// (they share detection, search, mission and safety with trench_finder).
struct AdaptiveConfig {
  BehaviorKind kind = BehaviorKind::kTrenchFinder;
  ReactiveBaselineConfig reactive;
  SclcBaselineConfig sclc;
};

/// Everything the trench_finder stack needs.
struct TrenchFinderConfig {
  ArbiterConfig arbiter;
  SensorConfig sensor;
  DetectionConfig detection;
  PlannerConfig planner;
  SearchConfig search;
  SurveyConfig survey;
  MissionConfig mission;
  SafetyConfig safety;
  AdaptiveConfig adaptive;
  DriftConfig drift;
};

}  // namespace trench_finder::core
