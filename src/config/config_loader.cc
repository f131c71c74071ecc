// Copyright 2026 trench_finder developers. Apache-2.0.
//
// YAML -> TrenchFinderConfig. The YAML layout mirrors the structs of
// core/config.h; makeSchema() below declares every accepted key once (type,
// unit, range, default, doc: docs/CONFIG.md's tables are generated from it)
// and the schema layer (yaml_schema.h) checks a file against it, collecting
// every problem as "source:line:column: key: message"; core::validate() runs
// on the result and its errors are placed at the line of the offending key
// when the file has it. yaml-cpp throws; no exception leaves the public
// functions.

#include "trench_finder/config/config_loader.h"

#include <yaml-cpp/yaml.h>

#include <exception>
#include <filesystem>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "trench_finder/config/config_yaml.h"
#include "trench_finder/config/input_file.h"
#include "trench_finder/config/yaml_schema.h"
#include "trench_finder/core/frames.h"
#include "trench_finder/core/validate.h"

namespace trench_finder::config {
namespace {

using schema::Context;
using schema::describe;

/// `auto`, or {north_m, east_m} (the paper's notation), both required.
schema::Key searchOrigin(std::string name, core::MissionConfig* mission) {
  return schema::custom(std::move(name), [mission](Context& ctx, const YAML::Node& v,
                                                   const std::string& key, const YAML::Mark& m) {
    constexpr const char* kExpected = "'auto' or {north_m: <m>, east_m: <m>}";
    if (v.IsScalar()) {
      if (v.Scalar() == "auto") {
        mission->has_search_origin = false;
        return true;
      }
      std::string msg = std::string("expected ") + kExpected + ", got " + describe(v);
      if (schema::editDistance(v.Scalar(), "auto") <= 2) msg += "; did you mean 'auto'?";
      ctx.error(m, key, msg);
      return false;
    }
    if (!v.IsMap()) {
      ctx.error(m, key, std::string("expected ") + kExpected + ", got " + describe(v));
      return false;
    }
    double north = 0.0;
    double east = 0.0;
    const schema::Key point =
        schema::section("", {schema::number("north_m", &north), schema::number("east_m", &east)})
            .requireAll({"north_m", "east_m"},
                        "missing {key} (or write `auto` for the zone centre)");
    if (!schema::checkAt(point, v, key, m, &ctx)) return false;
    mission->has_search_origin = true;
    mission->search_origin_m = core::fromNorthEast(north, east);
    return true;
  });
}

/// A list of rows, each a list of ints, flattened row-major; the table must be square.
schema::Key lookupRanks(std::string name, std::vector<int>* out) {
  return schema::custom(std::move(name), [out](Context& ctx, const YAML::Node& v,
                                               const std::string& key, const YAML::Mark& m) {
    out->clear();
    if (v.IsNull()) return true;
    constexpr const char* kExpected = "a list of rows, each a list of integers";
    if (!v.IsSequence()) {
      ctx.error(m, key, std::string("expected ") + kExpected + ", got " + describe(v));
      return false;
    }
    const std::size_t rows = v.size();
    std::vector<int> flat;
    bool ok = true;
    for (std::size_t r = 0; r < rows; ++r) {
      const YAML::Node row = v[r];
      const std::string row_key = key + "[" + std::to_string(r) + "]";
      if (!row.IsSequence()) {
        ctx.error(row.Mark(), row_key, "expected a row (a list of integers), got " + describe(row));
        ok = false;
        continue;
      }
      if (row.size() != rows) {
        ctx.error(row.Mark(), row_key,
                  "row has " + std::to_string(row.size()) +
                      (row.size() == 1 ? " entry" : " entries") + ", expected " +
                      std::to_string(rows) + " (the table must be square: one entry per row)");
        ok = false;
      }
      for (std::size_t c = 0; c < row.size(); ++c) {
        int rank = 0;
        const std::string cell_key = row_key + "[" + std::to_string(c) + "]";
        if (schema::readInt(ctx, row[c], cell_key, row[c].Mark(), &rank, "an integer rank")) {
          flat.push_back(rank);
        } else {
          ok = false;
        }
      }
    }
    if (ok) *out = std::move(flat);
    return ok;
  });
}

/// The one list of accepted keys, bound to the fields of `c` (their values now are the
/// documented defaults). Order: docs/CONFIG.md's tables.
schema::Key makeSchema(core::TrenchFinderConfig* c) {
  using core::BehaviorKind;
  using core::DetectionType;
  using core::EscapeMode;
  using core::FeatureMode;
  using core::LookupFrame;
  using core::RankingMethod;
  using core::RegionSide;
  using core::SearchMode;
  using core::SeekMode;
  using core::SurveyPattern;
  using core::TrackingMode;
  using core::ZoneExhaustedAction;
  using schema::boolean;
  using schema::enumeration;
  using schema::integer;
  using schema::number;
  using schema::section;
  using schema::unsigned64;
  return section(
      "",
      {
          section("arbiter", {number("tick_rate_hz", &c->arbiter.tick_rate_hz)
                                  .unit("Hz")
                                  .range("(0, 1000]")
                                  .doc("fixed rate at which every behavior and the arbiter run")}),
          section("sensor",
                  {
                      integer("filter_window_samples", &c->sensor.filter_window_samples)
                          .unit("samples")
                          .range("[1, 64] (`kMaxFilterWindow`)")
                          .doc("moving-average window over the altimeter samples")
                          .ref("\"Data filtering: moving window\""),
                      number("min_valid_altitude_m", &c->sensor.min_valid_altitude_m)
                          .unit("m")
                          .range(">= 0, < `max_valid_altitude_m`")
                          .doc("samples below are rejected as out of range"),
                      number("max_valid_altitude_m", &c->sensor.max_valid_altitude_m)
                          .unit("m")
                          .range(">= 0")
                          .doc("samples above are rejected (ST500-class range)"),
                      number("max_sample_gap_s", &c->sensor.max_sample_gap_s)
                          .unit("s")
                          .range("> 0")
                          .doc("a longer gap between samples (a dropout) restarts the filter"),
                      number("outlier_gate_m", &c->sensor.outlier_gate_m)
                          .unit("m")
                          .range(">= 0 (0: off)")
                          .doc("an altitude farther than this from the median of the last "
                               "`outlier_window_samples` is rejected as an outlier"),
                      integer("outlier_window_samples", &c->sensor.outlier_window_samples)
                          .unit("samples")
                          .range("[3, 15] (`kMaxOutlierWindow`)")
                          .doc("the outlier gate's median window"),
                      number("nav_jump_gate_m", &c->sensor.nav_jump_gate_m)
                          .unit("m")
                          .range(">= 0 (0: off)")
                          .doc("a navigation position this much farther than its speed allows "
                               "from the last is a jump, rejected unless confirmed"),
                      integer("nav_jump_confirm_samples", &c->sensor.nav_jump_confirm_samples)
                          .unit("samples")
                          .range("[1, 1000]")
                          .doc("jumped samples in a row, agreeing, that are accepted as a fix"),
                  }),
          section(
              "detection",
              {
                  enumeration(
                      "type", &c->detection.type,
                      {{"scalar", DetectionType::kScalar}, {"gradient", DetectionType::kGradient}})
                      .range("`scalar`, `gradient`")
                      .doc("compare the filtered bottom depth, or its along-path slope, with the "
                           "threshold")
                      .ref("\"Detection type (scalar, gradient)\""),
                  enumeration("mode", &c->detection.mode,
                              {{"contour", FeatureMode::kContour},
                               {"range", FeatureMode::kRange},
                               {"region", FeatureMode::kRegion}})
                      .range("`contour`, `range`, `region`")
                      .doc("the feature is the threshold crossing; the signal inside [`range_min`, "
                           "`range_max`]; or the signal on one side of the threshold")
                      .ref("\"Contour vs. region search\""),
                  number("threshold", &c->detection.threshold)
                      .unit("m (scalar: bottom depth, positive down); m/m (gradient)")
                      .range("finite")
                      .doc("the contour value")
                      .ref("\"Detection threshold\""),
                  number("dead_band", &c->detection.dead_band)
                      .unit("threshold unit")
                      .range(">= 0")
                      .doc("± hysteresis band around the threshold")
                      .ref("\"Deadband\" (± 0.02 m)"),
                  number("range_min", &c->detection.range_min)
                      .unit("threshold unit")
                      .range("finite; < `range_max` when `mode: range`")
                      .doc("lower bound of a range search"),
                  number("range_max", &c->detection.range_max)
                      .unit("threshold unit")
                      .range("finite")
                      .doc("upper bound of a range search"),
                  enumeration("region_side", &c->detection.region_side,
                              {{"above", RegionSide::kAbove}, {"below", RegionSide::kBelow}})
                      .range("`above`, `below`")
                      .doc("`mode: region`: `above` = signal greater than the threshold (deeper, "
                           "for a scalar depth); `below` = shallower"),
                  number("gradient_baseline_m", &c->detection.gradient_baseline_m)
                      .unit("m")
                      .range("> 0 when `type: gradient`, else finite")
                      .doc("path distance over which the slope is taken"),
              }),
          section(
              "planner",
              {
                  integer("adjacency_radius_cells", &c->planner.adjacency_radius_cells)
                      .unit("cells")
                      .range("[1, 10]")
                      .doc("candidates: unvisited cells within this Chebyshev radius of a feature "
                           "cell")
                      .ref("\"Waypoint adjacency search radius\""),
                  enumeration("method", &c->planner.method,
                              {{"lookup", RankingMethod::kLookup}, {"cost", RankingMethod::kCost}})
                      .range("`lookup`, `cost`")
                      .doc("rank candidates with the lookup table (Fig. 12) or with eq. (1)")
                      .ref("\"Waypoint search method\""),
                  section("lookup",
                          {
                              enumeration("frame", &c->planner.lookup.frame,
                                          {{"world", LookupFrame::kWorld},
                                           {"vehicle", LookupFrame::kVehicle}})
                                  .range("`world`, `vehicle`")
                                  .doc("`world`: rows run North..South, columns West..East "
                                       "(heading-independent); `vehicle`: rows run ahead..astern, "
                                       "columns left..right (the table turns with the vehicle)")
                                  .ref("\"precompiled lookup tables (heading-dependent or "
                                       "-independent)\""),
                              integer("half_width_cells", &c->planner.lookup.half_width_cells)
                                  .unit("cells")
                                  .range("[1, 20]")
                                  .doc("the table is (2h+1) x (2h+1) cells, the vehicle's cell at "
                                       "its centre"),
                              lookupRanks("ranks", &c->planner.lookup.ranks)
                                  .range("list of 2h+1 rows of 2h+1 integers")
                                  .doc("lower rank is visited first; a negative entry is \"not in "
                                       "the table\" (ranked after every table entry, by distance). "
                                       "Empty: generated by distance rings")
                                  .ref("Fig. 12b")
                                  .def("`[]` (generated)"),
                          }),
                  number("cost_alpha_per_m", &c->planner.cost_alpha_per_m)
                      .unit("1/m")
                      .range(">= 0; not both weights 0")
                      .doc("eq. (1) alpha: weight of the distance to the candidate")
                      .ref("eq. (1)"),
                  number("cost_beta_per_rad", &c->planner.cost_beta_per_rad)
                      .unit("1/rad")
                      .range(">= 0")
                      .doc("eq. (1) beta: weight of the heading change, folded into [0, pi]")
                      .ref("eq. (1)"),
                  number("waypoint_timeout_s", &c->planner.waypoint_timeout_s)
                      .unit("s")
                      .range("> 0")
                      .doc("a candidate not reached by then is abandoned"),
                  enumeration(
                      "tracking", &c->planner.tracking,
                      {{"predictive", TrackingMode::kPredictive}, {"paper", TrackingMode::kPaper}})
                      .range("`predictive`, `paper`")
                      .doc("how a found contour is followed: the predictive tracker below (beyond "
                           "the paper; the library default), or the paper's candidate re-ranking "
                           "(the paper's missions and `merimbula.yaml` select it)"),
                  section(
                      "predictive",
                      {
                          integer("history", &c->planner.predictive.history)
                              .unit("detections")
                              .range("[2, 16]")
                              .doc("detections in the tracker's line fit (weighted 0.7 per "
                                   "detection of age; a quadratic from 4 on)"),
                          number("min_spacing_m", &c->planner.predictive.min_spacing_m)
                              .unit("m")
                              .range("> 0")
                              .doc("shortest step along the predicted contour between two aimed "
                                   "crossings"),
                          number("horizon_m", &c->planner.predictive.horizon_m)
                              .unit("m")
                              .range("[`min_spacing_m`, 200]")
                              .doc(
                                  "how far ahead along the predicted contour the next unmapped "
                                  "contour cell is sought; none: tracking ends (\"mapped ahead\")"),
                          number("overshoot_min_m", &c->planner.predictive.overshoot_min_m)
                              .unit("m")
                              .range("> 0")
                              .doc("aim at least this far past the predicted line"),
                          number("overshoot_max_m", &c->planner.predictive.overshoot_max_m)
                              .unit("m")
                              .range(">= `overshoot_min_m`")
                              .doc("... and at most this far (the overshoot adapts: 1.5 x the mean "
                                   "distance past the line at which detections fire + 3 m; +50 % "
                                   "when an aim is reached without a crossing)"),
                          number("lost_distance_m", &c->planner.predictive.lost_distance_m)
                              .unit("m")
                              .range("> 0")
                              .doc("an aim point reached without a crossing: the vehicle heads "
                                   "across the line this far, then the line is lost (the paper's "
                                   "candidates take over until the next detection). 15 against the "
                                   "earlier 30: Merimbula seeds 1-20 0.942 / 0.951 at 5 / 10 h "
                                   "against 0.920 / 0.945, 109 against 101 cells/h; the generated "
                                   "worlds (3 x 100 starts) unchanged within 0.01 (10 m grounded "
                                   "one Merimbula seed)"),
                          number("max_jump_m", &c->planner.predictive.max_jump_m)
                              .unit("m")
                              .range("> 0")
                              .doc("a detection farther than this from the predicted line (another "
                                   "contour, a junction) restarts the line from it"),
                          boolean("prune_candidates", &c->planner.predictive.prune_candidates)
                              .range("`true`, `false`")
                              .doc(
                                  "a tracked crossing removes the waypoint candidates around the "
                                  "previous crossing (not the latest one's: the fallback), so the "
                                  "paper's planner does not go back over a stretch already mapped"),
                      }),
              }),
          section(
              "search",
              {
                  enumeration("mode", &c->search.mode,
                              {{"spiral", SearchMode::kSpiral},
                               {"lawnmower", SearchMode::kLawnmower},
                               {"box", SearchMode::kBox},
                               {"wagon_wheel", SearchMode::kWagonWheel},
                               {"reactive", SearchMode::kReactive}})
                      .range("`spiral`, `lawnmower`, `box`, `wagon_wheel`, `reactive`")
                      .doc("pattern flown while no waypoint candidate exists")
                      .ref("\"Search mode\""),
                  number("interval_m", &c->search.interval_m)
                      .unit("m")
                      .range("> 0")
                      .doc("lawnmower: lap spacing; spiral: 1/(2 pi) of the lap spacing, the `a` "
                           "of r = a theta (laps about 99 m apart)")
                      .ref("\"Search Interval\""),
                  number("feature_size_m", &c->search.feature_size_m)
                      .unit("m")
                      .range("[0, 1000]")
                      .doc(
                          "beyond the paper: the smallest feature worth finding; > 0 puts the "
                          "spiral's laps (its `a` = this / 2π) and the box's this far apart, so "
                          "the time to reach a feature d away scales as d² / this; the lawnmower's "
                          "lanes stay `interval_m` apart; 0: `interval_m` (Table I's ~99 m laps; "
                          "the paper's missions set 0). A feature narrower than this across, or a "
                          "trench shorter than this, can fall between two laps: set it to the "
                          "smallest feature of your survey. Measured with the predictive tracker "
                          "on the 100 worlds of `config/sweeps/procedural.yaml` x start seeds 7, "
                          "11 and 12 (300 runs, 10 h, 200-1000 m from the contour): median first "
                          "detection 0 / 150 / 200 / 250 m: 1.28 / 0.91 / 0.79 / 0.70 h, from "
                          "500-700 m (52 runs) 2.30 / 1.54 / 1.29 / 1.14 h; median 5 h coverage "
                          "0.771 / 0.923 / 0.945 / 0.943; mean 10 h coverage 0.950 / 0.953 / 0.954 "
                          "/ 0.941; never detected 2 / 2 / 2 / 5 runs; tracking success 96 / 97 / "
                          "98 / 96 %; none grounded (100 m is Table I's spacing: no change). "
                          "Merimbula (seeds 1-20, first detection ~3550 s instead of ~4150 s): "
                          "0.909 at 5 h, 0.935 at 10 h, none grounded. Mission 2 (seeds 1-3): "
                          "first detection 2608 s against 6454 s, coverage 0.94-0.96 either way"),
                  number("max_radius_m", &c->search.max_radius_m)
                      .unit("m")
                      .range(">= 0")
                      .doc("extent of a spiral, box or wagon wheel; 0 = until the zone is covered"),
                  integer("wagon_wheel_spokes", &c->search.wagon_wheel_spokes)
                      .range("[3, 64]")
                      .doc("legs radiating from the centre"),
                  number("lookahead_m", &c->search.lookahead_m)
                      .unit("m")
                      .range("> 0")
                      .doc("carrot distance along a pattern's path"),
                  unsigned64("random_seed", &c->search.random_seed)
                      .range("unsigned 64-bit")
                      .doc("seed of the reactive search's headings"),
                  enumeration("seek", &c->search.seek,
                              {{"regions", SeekMode::kRegions},
                               {"ends_first", SeekMode::kEndsFirst}})
                      .range("`regions`, `ends_first`")
                      .doc("when the candidate list is empty (\"seek new features\"): `regions` is "
                           "the paper's rule, the centre of the largest unmapped region first; "
                           "`ends_first` (beyond the paper) first goes past each open end of the "
                           "feature map, nearest first, and spirals there to re-acquire a feature "
                           "whose tracking front died, then follows the paper's rule (below)"),
                  number("end_lead_m", &c->search.end_lead_m)
                      .unit("m")
                      .range(">= 0")
                      .doc("`ends_first`: the re-acquisition spiral is centred this far past the "
                           "end, away from the chain of feature cells"),
                  number("end_lap_m", &c->search.end_lap_m)
                      .unit("m")
                      .range("> 0")
                      .doc("`ends_first`: lap spacing of that spiral (any search `mode`)"),
                  number("end_radius_m", &c->search.end_radius_m)
                      .unit("m")
                      .range("> 0")
                      .doc("`ends_first`: its extent"),
              }),
          section("survey",
                  {
                      enumeration("pattern", &c->survey.pattern,
                                  {{"none", SurveyPattern::kNone},
                                   {"spiral", SurveyPattern::kSpiral},
                                   {"lawnmower", SurveyPattern::kLawnmower}})
                          .range("`none`, `spiral`, `lawnmower`")
                          .doc("optional coarse survey before the search")
                          .ref("— (Sec. V)"),
                      number("interval_factor", &c->survey.interval_factor)
                          .range("[10, 100] when `pattern` is not `none`, else finite")
                          .doc("survey interval = this x `search.interval_m`")
                          .ref("— (Sec. V: 10-100x)"),
                  }),
          section(
              "mission",
              {
                  section("zone",
                          {
                              number("west_m", &c->mission.zone.west_m)
                                  .unit("m (x, East)")
                                  .range("finite, < `zone.east_m`")
                                  .doc("west edge of the search zone")
                                  .ref("\"search zone boundaries\" X_west"),
                              number("south_m", &c->mission.zone.south_m)
                                  .unit("m (y, North)")
                                  .range("finite, < `zone.north_m`")
                                  .doc("south edge")
                                  .ref("Y_south"),
                              number("east_m", &c->mission.zone.east_m)
                                  .unit("m")
                                  .range("finite")
                                  .doc("east edge")
                                  .ref("X_east"),
                              number("north_m", &c->mission.zone.north_m)
                                  .unit("m")
                                  .range("finite")
                                  .doc("north edge")
                                  .ref("Y_north"),
                          }),
                  searchOrigin("search_origin", &c->mission)
                      .unit("m")
                      .range("`auto`, or both `north_m` and `east_m`, finite and inside the zone "
                             "(edges included)")
                      .doc("where the transit goes and the search starts; `auto` = the zone centre")
                      .ref("\"Search origin\" [800N, 700E]")
                      .def("`{north_m: 800, east_m: 700}`"),
                  number("vehicle_depth_m", &c->mission.vehicle_depth_m)
                      .unit("m")
                      .range(">= 0")
                      .doc("constant operating depth z"),
                  number("cruise_speed_mps", &c->mission.cruise_speed_mps)
                      .unit("m/s")
                      .range("(0, 5]")
                      .doc("commanded speed (Odyssey II)"),
                  number("delay_s", &c->mission.delay_s)
                      .unit("s")
                      .range(">= 0")
                      .doc("time in the delay state while the filters settle"),
                  number("cell_size_m", &c->mission.cell_size_m)
                      .unit("m")
                      .range("> 0, <= zone width and height; at most 4,000,000 cells")
                      .doc("side of the square map cells (visitation and feature maps)")
                      .ref("\"Map cell size\" 10 x 10 m"),
                  number("follow_pass_distance_m", &c->mission.follow_pass_distance_m)
                      .unit("m")
                      .range(">= 0")
                      .doc("follow: the course is held this far past the detection"),
                  number("arrival_radius_m", &c->mission.arrival_radius_m)
                      .unit("m")
                      .range("> 0")
                      .doc("a point waypoint counts as reached inside this"),
              }),
          section(
              "safety",
              {
                  number("min_altitude_m", &c->safety.min_altitude_m)
                      .unit("m")
                      .range(">= 0, < `min_altitude_release_m`, >= `sensor.min_valid_altitude_m`")
                      .doc(
                          "below this altitude the vehicle turns away (shallow water, banks); with "
                          "`depth_envelope`, the altitude it would have at `min_vehicle_depth_m`"),
                  number("min_altitude_release_m", &c->safety.min_altitude_release_m)
                      .unit("m")
                      .range("finite, < `sensor.max_valid_altitude_m`")
                      .doc("the turn-away is released above this altitude ..."),
                  number("turn_away_hold_s", &c->safety.turn_away_hold_s)
                      .unit("s")
                      .range(">= 0")
                      .doc("... and after the new heading was held this long"),
                  number("region_margin_m", &c->safety.region_margin_m)
                      .unit("m")
                      .range(">= 0")
                      .doc("the operating box is the zone inflated by this margin"),
                  number("mission_time_limit_s", &c->safety.mission_time_limit_s)
                      .unit("s")
                      .range("> 0")
                      .doc("mission timer (5 h battery, Sec. VI)"),
                  enumeration(
                      "on_zone_exhausted", &c->safety.on_zone_exhausted,
                      {{"hold", ZoneExhaustedAction::kHold}, {"end", ZoneExhaustedAction::kEnd}})
                      .range("`hold`, `end`")
                      .doc("once trench_finder has searched every unmapped region (the paper is "
                           "silent on what then): `hold` at the zone centre until the mission "
                           "timer, or `end` the mission there (the timer's surface command wins "
                           "from the next tick; the mission runner and the ROS simulator stop)"),
                  boolean("depth_envelope", &c->safety.depth_envelope)
                      .range("`true`, `false`")
                      .doc("beyond the paper: over shoaling ground the commanded depth rises to "
                           "keep `min_altitude_m` + 0.25 m of altitude (below), so the vehicle "
                           "rises instead of turning away; `false`: one constant depth, "
                           "`mission.vehicle_depth_m`, as the paper's vehicle (the paper's "
                           "missions, `config/missions/mission*.yaml`, set it)"),
                  number("min_vehicle_depth_m", &c->safety.min_vehicle_depth_m)
                      .unit("m")
                      .range(">= 0; <= `mission.vehicle_depth_m` when `depth_envelope` is true")
                      .doc("the shallowest depth the envelope commands; the turn-away then acts "
                           "only where the bottom is shallower than this + `min_altitude_m` (and "
                           "releases where it is deeper than this + `min_altitude_release_m`)"),
                  enumeration(
                      "escape", &c->safety.escape,
                      {{"retrace", EscapeMode::kRetrace}, {"reciprocal", EscapeMode::kReciprocal}})
                      .range("`retrace`, `reciprocal`")
                      .doc(
                          "how the minimum-altitude reflex leaves shallow water (below): `retrace` "
                          "steers back along its breadcrumbs to the most recent point whose bottom "
                          "was safely deep, slowed, with a last-resort stop; `reciprocal` latches "
                          "the reciprocal heading and turns a further 90° while the bottom keeps "
                          "shoaling (the reflex before the breadcrumbs; the paper's missions "
                          "`mission*.yaml` set it). **Default `reciprocal`**: `retrace` steers at "
                          "breadcrumbs kept in the navigation frame, and under an unsensed current "
                          "it grounds (Merimbula, Mission 3 as printed, 0.11 m/s: 30 of 30 starts "
                          "grounded within 0.4-0.9 h, `reciprocal` 4 of 30); with perfect "
                          "navigation `retrace` grounded in none of 300 runs (100 generated worlds "
                          "x 3 behaviors) where `reciprocal` grounded in 5. Against the current's "
                          "strength (Merimbula, predictive tracker, Mission 3's heading and speed "
                          "biases, unsensed current 0.004 m/s N and this E, seeds 1-10): 0.011 "
                          "m/s, `retrace` 0 of 10 grounded, `reciprocal` 0; 0.03 m/s, 4 and 0; "
                          "0.05 m/s, 10 and 0. The crumbs' navigation-frame positions drift from "
                          "where the water was deep, and the last-resort stop (speed 0) lets the "
                          "current carry the vehicle onto the bank"),
                  number("escape_speed_fraction", &c->safety.escape_speed_fraction)
                      .range("(0, 1]")
                      .doc("`retrace`: the speed, as a fraction of `mission.cruise_speed_mps`, "
                           "while the reflex is engaged and the altitude is below `min_altitude_m` "
                           "or the vehicle is still turning onto the escape heading (more than 45° "
                           "off; the turning radius scales with speed: half speed, half the turn's "
                           "excursion)"),
                  number("critical_altitude_fraction", &c->safety.critical_altitude_fraction)
                      .range("[0, 1)")
                      .doc("`retrace`, last resort: when the vehicle's own filtered altitude falls "
                           "below this × `min_altitude_m` (or no valid altitude while the reflex "
                           "is engaged), speed 0 for 10 s, then on along the breadcrumbs at the "
                           "slow speed, and rise to min(`min_vehicle_depth_m`, "
                           "`mission.vehicle_depth_m`) until released, whatever the depth "
                           "envelope; 0: only on a lost altitude"),
                  number("breadcrumb_spacing_m", &c->safety.breadcrumb_spacing_m)
                      .unit("m")
                      .range("> 0")
                      .doc("`retrace`: a breadcrumb (position, measured bottom depth) every this "
                           "much track; the retrace steers at a crumb at least twice this far "
                           "ahead"),
                  integer("breadcrumb_count", &c->safety.breadcrumb_count)
                      .range("[2, 100000]")
                      .doc("`retrace`: the breadcrumbs kept (a ring allocated at start-up), so "
                           "count × spacing metres of track (1.28 km by default)"),
                  boolean("learned_shallow", &c->safety.learned_shallow)
                      .range("`true`, `false`")
                      .doc("beyond the paper: the learned shallow layer (below). Where the "
                           "reflex's condition holds, the 3 × 3 map cells around the vehicle are "
                           "remembered as shallow, and trench_finder's search pattern skips "
                           "stretches of its path whose straight leg from the vehicle crosses "
                           "them; `false`: the paper's skip-ahead only (the paper's missions and "
                           "`merimbula.yaml` set it)"),
                  number("shoaling_lookahead_s", &c->safety.shoaling_lookahead_s)
                      .unit("s")
                      .range("[0, 60]")
                      .doc("beyond the paper: the reflex acts when the judged altitude less the "
                           "bottom's shoaling rate (over the last 10 s) × this is below "
                           "`min_altitude_m`, i.e. this long before a bank met at the present rate "
                           "reaches the minimum (below); 0: at the minimum itself, as the paper's "
                           "(the paper's missions and `merimbula.yaml` set 0)"),
              }),
          section(
              "adaptive",
              {
                  enumeration("kind", &c->adaptive.kind,
                              {{"trench_finder", BehaviorKind::kTrenchFinder},
                               {"reactive", BehaviorKind::kReactive},
                               {"sclc", BehaviorKind::kSclc},
                               {"lawnmower", BehaviorKind::kLawnmower}})
                      .range("`trench_finder`, `reactive`, `sclc`, `lawnmower`")
                      .doc("`trench_finder`: the adaptive behavior; `reactive`: follow + "
                           "alternating turn, no memory (`reactive_baseline_behavior.h`); `sclc`: "
                           "transit, spiral search, follow + turn, spiral again when lost "
                           "(`sclc_baseline_behavior.h`); `lawnmower`: a full lawnmower survey of "
                           "the zone at `search.interval_m`, no adaptation "
                           "(`lawnmower_survey_behavior.h`)")
                      .ref("Sec. V, Figs. 5, 8"),
                  section("reactive",
                          {
                              number("lost_distance_m", &c->adaptive.reactive.lost_distance_m)
                                  .unit("m")
                                  .range("> 0")
                                  .doc("reactive: path after a turn without a detection that "
                                       "counts as losing the feature (the vehicle then wanders)"),
                              number("turn_timeout_s", &c->adaptive.reactive.turn_timeout_s)
                                  .unit("s")
                                  .range("> 0")
                                  .doc("reactive and SCLC: a turn not done by then (a safety "
                                       "behavior holds the helm) is given up"),
                          }),
                  section("sclc",
                          {number("lost_timeout_s", &c->adaptive.sclc.lost_timeout_s)
                               .unit("s")
                               .range("> 0")
                               .doc("SCLC: no detection this long while following: the feature is "
                                    "lost, a new spiral starts where the vehicle is")
                               .ref("Fig. 9")}),
              }),
          section(
              "drift",
              {
                  boolean("enabled", &c->drift.enabled)
                      .range("`true`, `false`")
                      .doc("beyond the paper: estimate the current the dead reckoning cannot "
                           "sense from where the track crosses itself (the bottom must read the "
                           "same depth there) and correct the positions every behavior, map "
                           "and zone check uses (`drift_estimator.h`); `false` (the default until "
                           "the closed loop gains from it: issue 14): positions as the "
                           "navigation gives them"),
                  number("sample_spacing_m", &c->drift.sample_spacing_m)
                      .unit("m")
                      .range("> 0")
                      .doc("path between the bottom depths the estimator stores"),
                  integer("max_samples", &c->drift.max_samples)
                      .unit("samples")
                      .range("[16, 1048576]")
                      .doc("the store, allocated at start-up; when full every other sample is "
                           "dropped (the whole mission kept at half the density)"),
                  number("min_separation_s", &c->drift.min_separation_s)
                      .unit("s")
                      .range("> 0")
                      .doc("crossovers only between passes at least this far apart in time"),
                  number("min_slope", &c->drift.min_slope)
                      .unit("m/m")
                      .range(">= 0")
                      .doc("crossovers on flatter bottom are not judged (they say nothing)"),
                  number("update_interval_s", &c->drift.update_interval_s)
                      .unit("s")
                      .range("> 0")
                      .doc("between fits of the estimate"),
                  number("max_current_mps", &c->drift.max_current_mps)
                      .unit("m/s")
                      .range("(0, 2]")
                      .doc("the search for the current covers +/- this per axis"),
                  number("observable_sigma_mps", &c->drift.observable_sigma_mps)
                      .unit("m/s")
                      .range("> 0")
                      .doc("a component of the current known at least this well is corrected; "
                           "others (a flat bottom, along a straight trench) are left alone"),
                  integer("map_history_records", &c->drift.map_history_records)
                      .unit("records")
                      .range("[0, 4194304]")
                      .doc("the map's history (`map_history.h`, 32 bytes a record, allocated at "
                           "start-up): every detection and a visit record every half cell of "
                           "track, so that a new estimate moves the cells mapped before it (the "
                           "maps and the candidates are rebuilt); when full the visit records "
                           "are thinned; 0: no history, a correction places new samples only"),
              }),
      });
}

LoadResult load(const YAML::Node& root, const std::string& source_name,
                const std::vector<ValueOrigin>& origins) {
  LoadResult result;
  Context ctx(source_name);
  for (const ValueOrigin& o : origins) ctx.addOrigin(o.key, o.label, o.with_marks, o.mark);
  if (!root.IsDefined()) {
    ctx.fileError("no configuration: the node is undefined (section missing?)");
  } else if (!root.IsNull() && !root.IsMap()) {
    ctx.error(root.Mark(), "", "expected a map of sections, got " + describe(root));
  } else {
    const schema::Key keys = makeSchema(&result.config);
    (void)schema::check(keys, root, "", &ctx);
    // Validation errors, each at the line of its key (or the nearest enclosing key).
    for (const core::ConfigError& e : core::validate(result.config)) {
      if (ctx.failed(e.key)) continue;  // already reported as unreadable
      ctx.error(ctx.markFor(e.key), e.key, e.message);
    }
  }
  result.errors = ctx.errors();
  return result;
}

LoadResult failure(const std::string& message) {
  LoadResult r;
  r.errors.push_back(message);
  return r;
}

std::string syntaxError(const std::string& source, const YAML::ParserException& e) {
  std::string where = source;
  if (!e.mark.is_null()) {
    where += ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1);
  }
  return where + ": YAML syntax error: " + e.msg;
}

}  // namespace

schema::Key behaviorConfigSchema(core::TrenchFinderConfig* bind) { return makeSchema(bind); }

bool behaviorConfigDocTable(const std::string& name, std::string* table) {
  core::TrenchFinderConfig defaults;
  const schema::Key keys = makeSchema(&defaults);
  const schema::Key* section = keys.child(name);
  if (section == nullptr || section->kind() != schema::Kind::kMap) return false;
  *table = schema::docTable(*section, name == "adaptive" ? "paper" : "Table I");
  return true;
}

bool loadYamlFile(const std::string& path, YAML::Node* out, std::string* error) {
  try {
    std::string text;
    if (!readInputFile(path, &text, error)) return false;
    *out = YAML::Load(text);
    return true;
  } catch (const YAML::ParserException& e) {
    *error = syntaxError(path, e);
  } catch (const std::exception& e) {
    *error = path + ": cannot read file: " + e.what();
  } catch (...) {
    *error = path + ": cannot read file: unknown error";
  }
  return false;
}

bool applyYamlOverride(YAML::Node root, const std::string& dotted, const std::string& value,
                       const std::string& prefix, std::string* error) {
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    *error = prefix + " " + dotted + "=" + value + ": value is not valid YAML: " + e.what();
    return false;
  }
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(dotted);
  while (std::getline(in, part, '.')) {
    if (part.empty()) {
      *error = prefix + " " + dotted + ": empty key segment";
      return false;
    }
    parts.push_back(part);
  }
  if (parts.empty()) {
    *error = prefix + " needs key=value";
    return false;
  }
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = chain.back()[parts[i]];
    if (next.IsDefined() && !next.IsNull() && !next.IsMap()) {
      *error = prefix + " " + dotted + ": '" + parts[i] + "' is not a map";
      return false;
    }
    if (!next.IsDefined() || next.IsNull())
      chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
    chain.push_back(chain.back()[parts[i]]);
  }
  chain.back()[parts.back()] = parsed;
  return true;
}

std::string resolvePathBeside(const std::string& written, const std::string& file) {
  namespace fs = std::filesystem;
  try {
    const fs::path p(written);
    if (p.is_absolute()) return p.string();
    const fs::path beside = fs::path(file).parent_path() / p;
    // The error_code overloads: a candidate that cannot be examined (a component too long, a
    // folder without search permission, no working folder) is one that does not exist.
    std::error_code ec;
    // Beside the file, then the working folder (a checkout's or a user's own edits win),
    // then the source tree the build came from (the bundled files, from anywhere).
    std::vector<fs::path> candidates{beside};
    const fs::path cwd = fs::current_path(ec);
    if (!ec) candidates.push_back(cwd / p);
    candidates.push_back(fs::path(TRENCH_FINDER_SOURCE_DIR) / p);
    for (const fs::path& c : candidates) {
      if (fs::exists(c, ec) && !ec) return c.lexically_normal().string();
    }
    return beside.lexically_normal().string();
  } catch (const std::exception&) {  // std::bad_alloc
    return written;
  }
}

bool loadYamlMapFile(const std::string& path, const std::string& what, YAML::Node* out,
                     std::string* error) {
  if (!loadYamlFile(path, out, error)) return false;
  if (out->IsMap()) return true;
  *error = path + ": a " + what + " must be a YAML map";
  return false;
}

LoadResult loadConfigNode(const YAML::Node& node, const std::string& source_name,
                          const std::vector<ValueOrigin>& origins) {
  try {
    return load(node, source_name, origins);
  } catch (const std::exception& e) {
    return failure(source_name + ": cannot load configuration: " + e.what());
  } catch (...) {
    return failure(source_name + ": cannot load configuration: unknown error");
  }
}

LoadResult loadConfigString(const std::string& yaml, const std::string& source_name) {
  try {
    const YAML::Node root = YAML::Load(yaml);
    return load(root, source_name, {});
  } catch (const YAML::ParserException& e) {
    return failure(syntaxError(source_name, e));
  } catch (const std::exception& e) {
    return failure(source_name + ": cannot load configuration: " + e.what());
  } catch (...) {
    return failure(source_name + ": cannot load configuration: unknown error");
  }
}

LoadResult loadConfigFile(const std::string& path) {
  try {
    std::string text;
    std::string error;
    if (!readInputFile(path, &text, &error)) return failure(error);
    return loadConfigString(text, path);  // an empty file: the defaults
  } catch (const std::exception& e) {
    return failure(path + ": cannot load configuration: " + e.what());
  } catch (...) {
    return failure(path + ": cannot load configuration: unknown error");
  }
}

}  // namespace trench_finder::config
