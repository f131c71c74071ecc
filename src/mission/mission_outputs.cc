// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/mission_outputs.h"

#include <cstdio>

#include "trench_finder/core/trench_finder_state.h"
#include "trench_finder/mission/figures.h"
#include "trench_finder/mission/output_folder.h"
#include "trench_finder/mission/output_writers.h"
#include "trench_finder/mission/provenance.h"
#include "trench_finder/mission/report.h"
#include "trench_finder/sim/contour.h"

namespace trench_finder::mission {

BehaviorProducts productsOf(const core::BehaviorStack& stack) {
  const core::AdaptiveBehavior& adaptive = stack.adaptive();
  const core::AdaptiveStatus status = adaptive.adaptiveStatus();
  BehaviorProducts p;
  p.maps = adaptive.adaptiveMaps();
  p.final_state = status.state;
  p.adaptive_behavior = adaptive.name();
  p.features_lost = static_cast<std::int64_t>(status.features_lost);
  p.turns = static_cast<std::int64_t>(status.turns);
  p.state_transitions = static_cast<std::int64_t>(status.transitions);
  if (stack.kind() == core::BehaviorKind::kTrenchFinder) {
    // The candidate list exists only for trench_finder.
    const core::TrenchFinderBehavior& tf = stack.trenchFinder();
    p.candidates.reserve(static_cast<std::size_t>(tf.candidates().size()));
    for (int i = 0; i < tf.candidates().size(); ++i) {
      p.candidates.push_back(tf.candidates().indexAt(i));
    }
    p.abandoned_candidates = static_cast<std::int64_t>(tf.status().abandoned_candidates);
    p.has_tracker = tf.config().planner.tracking == core::TrackingMode::kPredictive;
    p.tracker = tf.tracker().counters();
    p.has_learned_shallow = tf.config().safety.learned_shallow;
    p.shallow_cells = tf.status().shallow_cells;
    p.shallow_skips = static_cast<std::int64_t>(tf.status().shallow_skips);
  }
  p.has_shoaling_anticipation = stack.trenchFinder().config().safety.shoaling_lookahead_s > 0.0;
  p.min_altitude_triggers = static_cast<std::int64_t>(stack.minAltitude().triggerCount());
  p.min_altitude_anticipated = static_cast<std::int64_t>(stack.minAltitude().anticipatedCount());
  return p;
}

int writeMissionOutputs(const std::string& out, const MissionSpec& cfg,
                        const sim::Bathymetry& world, const MissionResult& result,
                        const BehaviorProducts& behavior, std::vector<std::string>* errors) {
  // Written into a staging folder and moved into place when complete (output_folder.h).
  OutputFolder folder;
  std::string error;
  if (!folder.begin(out, &error)) {
    if (errors != nullptr) errors->push_back(error);
    return 1;
  }
  return writeMissionOutputs(&folder, cfg, world, result, behavior, errors);
}

int writeMissionOutputs(OutputFolder* folder_ptr, const MissionSpec& cfg,
                        const sim::Bathymetry& world, const MissionResult& result,
                        const BehaviorProducts& behavior, std::vector<std::string>* errors) {
  OutputFolder& folder = *folder_ptr;
  const std::string& out = folder.dir();
  int failures = 0;
  std::string error;
  auto check = [&](bool ok) {
    if (!ok) {
      if (errors != nullptr) errors->push_back(error);
      ++failures;
    }
  };
  const Metrics& m = result.metrics;
  const core::FeatureMaps& maps = behavior.maps;
  const core::Box2& zone = cfg.behavior.mission.zone;
  const double level = cfg.output.target_level_m;
  const std::string dir = folder.staging() + "/";

  if (result.streamed) {  // written as the mission ran (record_stream.h)
    error = result.stream_error;
    check(error.empty());
  } else {
    check(writeTrackCsv(dir + "track.csv", result.record, &error));
    check(writeEventsCsv(dir + "events.csv", result.record, &error));
  }
  check(writeMapCsv(dir + "feature_map.csv", maps, MapLayer::kFeatures, &error));
  check(writeMapCsv(dir + "visitation_map.csv", maps, MapLayer::kVisits, &error));
  check(writeCoverageMapCsv(dir + "coverage_map.csv", maps.geometry(), result.true_contour_cells,
                            result.true_feature_cells, result.true_crossed_cells, &error));

  const std::vector<sim::Polyline> true_contour = sim::contourLines(world, level);
  const std::vector<sim::Polyline> estimated =
      estimatedContour(result.record, maps.geometry(), level);
  GeoJsonOptions geo;
  geo.properties["name"] = cfg.name + " estimated contour";
  geo.properties["level_m"] = level;
  geo.properties["source"] = "measured depths at the navigation estimate (the paper's Fig. 27)";
  if (world.nativeOffset_m().norm() > 0.0) geo.native_offset_m = -world.nativeOffset_m();
  check(writeGeoJson(dir + "estimated_contour.geojson", estimated, geo, &error));

  TrackFigureOptions track_options;
  track_options.title = cfg.name + ": vehicle path over the bathymetry";
  track_options.target_level_m = level;
  check(drawTrackFigure(dir + "track.png", world, zone, true_contour, result.record, track_options,
                        &error));
  check(drawMapFigure(dir + "feature_map.png", maps, MapFigureKind::kFeature, zone,
                      cfg.name + ": feature map", behavior.candidates, &error));
  check(drawMapFigure(dir + "visitation_map.png", maps, MapFigureKind::kVisitation, zone,
                      cfg.name + ": visitation map", behavior.candidates, &error));
  check(drawMapFigure(dir + "overlay_map.png", maps, MapFigureKind::kOverlay, zone,
                      cfg.name + ": feature map over the visitation map", behavior.candidates,
                      &error));
  check(drawCoverageFigure(dir + "coverage_map.png", maps.geometry(), result.true_contour_cells,
                           result.true_feature_cells, result.true_crossed_cells,
                           result.target_contour, zone,
                           cfg.name + ": the contour cells judged (true positions)", &error));
  check(drawContourFigure(dir + "estimated_contour.png", estimated, true_contour, zone,
                          cfg.name + ": contour estimated from the mission data", &error));

  Json extra = Json::object();
  extra["mission"] = cfg.name;
  extra["world"] = world.name();
  extra["seed"] = cfg.seed;  // an unsigned 64-bit integer in JSON (not -1 for 2^64 - 1)
  extra["build_version"] = buildVersion();
  Json inputs = Json::array();
  for (const InputFile& f : cfg.inputs) {
    Json entry = {{"role", f.role}, {"path", f.path}, {"sha256", f.sha256}};
    if (!f.error.empty()) entry["error"] = f.error;
    inputs.push_back(entry);
  }
  extra["inputs"] = inputs;
  extra["adaptive_behavior"] = behavior.adaptive_behavior;
  extra["final_state"] = behavior.final_state;
  extra["features_lost"] = static_cast<std::int64_t>(behavior.features_lost);
  extra["turns"] = static_cast<std::int64_t>(behavior.turns);
  extra["state_transitions"] = static_cast<std::int64_t>(behavior.state_transitions);
  extra["contour_coverage_zone"] = result.zone_coverage;
  extra["contour_length_zone_m"] = result.zone_contour_length_m;
  extra["target"] = cfg.output.target_near_m ? "the contour loop nearest output.target_near"
                                             : "every contour in the zone";
  extra["candidates_left"] = static_cast<std::int64_t>(behavior.candidates.size());
  extra["abandoned_candidates"] = static_cast<std::int64_t>(behavior.abandoned_candidates);
  if (behavior.has_tracker) {
    const core::ContourTrackerCounters& k = behavior.tracker;
    auto count = [&](const char* key, std::uint64_t v) {
      extra[key] = static_cast<std::int64_t>(v);
    };
    count("tracker_lines_started", k.lines_started);
    count("tracker_aims", k.aims);
    count("tracker_tracked_crossings", k.tracked_crossings);
    count("tracker_aims_overrun", k.aims_overrun);
    count("tracker_repeat_detections", k.repeat_detections);
    count("tracker_lost", k.lost);
    count("tracker_mapped_ahead", k.mapped_ahead);
    count("tracker_zone_edge", k.zone_edge);
    count("tracker_jumps", k.jumps);
    count("tracker_holes_found", k.holes_found);
    count("tracker_holes_dropped", k.holes_dropped);
    count("tracker_holes_visited", k.holes_visited);
    count("tracker_holes_filled", k.holes_filled);
  }
  if (behavior.has_learned_shallow) {
    extra["shallow_cells"] = static_cast<std::int64_t>(behavior.shallow_cells);
    extra["shallow_skips"] = static_cast<std::int64_t>(behavior.shallow_skips);
  }
  if (behavior.has_shoaling_anticipation) {
    extra["min_altitude_triggers"] = static_cast<std::int64_t>(behavior.min_altitude_triggers);
    extra["min_altitude_anticipated"] =
        static_cast<std::int64_t>(behavior.min_altitude_anticipated);
  }
  if (cfg.faults.any()) {
    const sim::FaultCounters& f = result.faults;
    extra["faults"] = {
        {"altimeter_nan", f.altimeter_nan}, {"nav_jumps", f.nav_jumps},
        {"nav_freezes", f.nav_freezes},     {"nav_frozen_samples", f.nav_frozen_samples},
        {"ticks_missed", f.ticks_missed},   {"ticks_late", f.ticks_late}};
  }
  extra["interrupted"] = result.interrupted;
  if (result.resumed_from_s >= 0.0) {
    extra["resumed_from"] = {{"checkpoint", result.resumed_from},
                             {"time_s", result.resumed_from_s}};
  }
  extra["zone_exhausted_s"] = result.zone_exhausted_s;
  check(writeMetricsJson(dir + "metrics.json", m, extra, &error));

  ReportInput report;
  report.mission_name = cfg.name;
  report.description = cfg.description;
  report.mission_file = cfg.source_path;
  report.world = world.name();
  report.seed = cfg.seed;
  report.duration_s = cfg.duration_s;
  report.metrics = m;
  report.build_version = buildVersion();
  report.inputs = cfg.inputs;
  char line[256];
  std::snprintf(line, sizeof line,
                "Target: %s (%.0f m of contour inside the zone). Coverage of every %.1f m contour "
                "in the zone: %.3f (%.0f m).",
                cfg.output.target_near_m ? "the contour loop nearest output.target_near"
                                         : "every contour in the zone",
                m.contour_length_m, level, result.zone_coverage, result.zone_contour_length_m);
  report.extra_lines.emplace_back(line);
  report.figures = {{"track.png",
                     "True (solid) and estimated (dashed) path over the bathymetry, "
                     "true target contour in red (cf. Figs. 14, 19, 25, 26)"},
                    {"feature_map.png", "Feature map (cf. Figs. 16, 21)"},
                    {"visitation_map.png", "Visitation map (cf. Figs. 17, 22)"},
                    {"overlay_map.png",
                     "Feature map over the visitation map, with the candidate "
                     "cells left (cf. Figs. 18, 23)"},
                    {"estimated_contour.png",
                     "Contour estimated from the mission data against "
                     "the true contour (cf. Fig. 27)"},
                    {"coverage_map.png",
                     "The true contour cells contour_coverage judges: mapped, missed though the "
                     "track crossed them, never crossed; detections off the contour "
                     "(docs/METRICS.md)"}};
  check(writeReport(dir + "report.md", report, &error));
  if (failures == 0) {
    check(folder.commit(&error));
  } else {
    error = "outputs incomplete: the files that could be written are in " + folder.abandon() +
            "; " + out + " was left as it was";
    check(false);
  }
  return failures;
}

std::string summaryLine(const MissionSpec& cfg, const Metrics& m, bool some_outputs_failed) {
  char line[512];
  std::snprintf(line, sizeof line,
                "%s: coverage %.3f (%d/%d cells), precision %.3f, first detection %.0f s, "
                "path %.1f km, nav error %.0f m, %s, %.1f h sim in %.2f s (x%.0f)%s",
                cfg.name.c_str(), m.contour_coverage, m.contour_cells_mapped, m.contour_cells,
                m.feature_precision, m.time_to_first_detection_s, m.path_length_m / 1000.0,
                m.nav_error_final_m, m.grounded ? "GROUNDED" : "not grounded",
                m.sim_time_s / 3600.0, m.wall_time_s, m.real_time_factor,
                some_outputs_failed ? " (some outputs failed)" : "");
  return line;
}

}  // namespace trench_finder::mission
