// Copyright 2026 trench_finder developers. Apache-2.0.
//
// trench_finder_mission_runner: runs one simulated mission headless and
// writes its outputs. Usage: --help.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "trench_finder/mission/figures.h"
#include "trench_finder/mission/mission_config.h"
#include "trench_finder/mission/mission_runner.h"
#include "trench_finder/mission/output_writers.h"
#include "trench_finder/mission/report.h"
#include "trench_finder/sim/contour.h"

namespace {

namespace fs = std::filesystem;
using namespace trench_finder;  // NOLINT(google-build-using-namespace): a main file

constexpr const char* kUsage =
    "usage: trench_finder_mission_runner --mission FILE [--out DIR] [--seed N]\n"
    "                                    [--set key.path=value]... [--quiet]\n"
    "  --mission FILE   mission file (config/missions/*.yaml; keys: docs/MISSIONS.md)\n"
    "  --out DIR        output folder (default: out/<mission name>)\n"
    "  --seed N         random seed (overrides the file's seed)\n"
    "  --set K=V        override one key of the mission file, e.g.\n"
    "                   --set duration_s=3600 --set behavior.overrides.search.mode=lawnmower\n"
    "  --quiet          no progress bar\n";

int fail(const std::string& message) {
  std::fprintf(stderr, "trench_finder_mission_runner: %s\n", message.c_str());
  return 1;
}

struct Args {
  std::string mission;
  std::string out;
  std::vector<std::pair<std::string, std::string>> overrides;
  bool quiet = false;
};

bool parseArgs(int argc, char** argv, Args* args, std::string* error) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string* out) {
      if (i + 1 >= argc) {
        *error = a + " needs a value";
        return false;
      }
      *out = argv[++i];
      return true;
    };
    std::string v;
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else if (a == "--mission") {
      if (!value(&args->mission)) return false;
    } else if (a == "--out") {
      if (!value(&args->out)) return false;
    } else if (a == "--seed") {
      if (!value(&v)) return false;
      args->overrides.emplace_back("seed", v);
    } else if (a == "--set") {
      if (!value(&v)) return false;
      const auto eq = v.find('=');
      if (eq == std::string::npos || eq == 0) {
        *error = "--set expects key.path=value, got '" + v + "'";
        return false;
      }
      args->overrides.emplace_back(v.substr(0, eq), v.substr(eq + 1));
    } else if (a == "--quiet") {
      args->quiet = true;
    } else {
      *error = "unknown argument '" + a + "'\n" + kUsage;
      return false;
    }
  }
  if (args->mission.empty()) {
    *error = std::string("--mission is required\n") + kUsage;
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  std::string error;
  if (!parseArgs(argc, argv, &args, &error)) return fail(error);

  const mission::MissionLoadResult loaded = mission::loadMission(args.mission, args.overrides);
  if (!loaded.ok()) {
    for (const auto& e : loaded.errors) std::fprintf(stderr, "%s\n", e.c_str());
    return fail(std::to_string(loaded.errors.size()) + " error(s) in the mission configuration");
  }
  const mission::MissionConfig& cfg = loaded.config;
  sim::Bathymetry world;
  if (!mission::loadWorld(cfg.world, &world, &error)) return fail(error);

  const std::string out = args.out.empty() ? "out/" + cfg.name : args.out;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) return fail("cannot create output folder " + out + ": " + ec.message());

  // Progress bar on a terminal only.
  const bool bar = !args.quiet && isatty(STDERR_FILENO) != 0;
  auto progress = [&](double f) {
    const int width = 40;
    const int filled = static_cast<int>(f * width + 0.5);
    std::fprintf(stderr, "\r%s [%s%s] %3d%%  %.1f / %.1f h", cfg.name.c_str(),
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), ' ').c_str(),
                 static_cast<int>(f * 100.0 + 0.5), f * cfg.duration_s / 3600.0,
                 cfg.duration_s / 3600.0);
    if (f >= 1.0) std::fputc('\n', stderr);
  };

  mission::MissionRunner runner(cfg, world);
  mission::MissionResult result =
      bar ? runner.run(progress) : runner.run(std::function<void(double)>());
  if (!result.ok) return fail(result.error);
  const mission::Metrics& m = result.metrics;
  // Maps and state of whichever behavior held the adaptive slot; the
  // candidate list exists only for trench_finder.
  const core::BehaviorStack& stack = runner.stack();
  const bool is_trench_finder = stack.kind() == core::BehaviorKind::kTrenchFinder;
  const core::TrenchFinderBehavior& tf = stack.trenchFinder();
  const core::FeatureMaps& maps = stack.adaptive().adaptiveMaps();
  const core::AdaptiveStatus adaptive_status = stack.adaptive().adaptiveStatus();
  const core::Box2& zone = cfg.behavior.mission.zone;
  const double level = cfg.output.target_level_m;

  // Outputs. Every writer reports its own error; one failure does not stop the others,
  // so that as much mission data as possible is kept.
  int failures = 0;
  auto check = [&](bool ok) {
    if (!ok) {
      std::fprintf(stderr, "trench_finder_mission_runner: %s\n", error.c_str());
      ++failures;
    }
  };
  const std::string dir = out + "/";
  check(mission::writeTrackCsv(dir + "track.csv", result.record, &error));
  check(mission::writeEventsCsv(dir + "events.csv", result.record, &error));
  check(mission::writeMapCsv(dir + "feature_map.csv", maps, mission::MapLayer::kFeatures, &error));
  check(mission::writeMapCsv(dir + "visitation_map.csv", maps, mission::MapLayer::kVisits, &error));

  const std::vector<sim::Polyline> true_contour = sim::contourLines(world, level);
  const std::vector<sim::Polyline> estimated =
      mission::estimatedContour(result.record, maps.geometry(), level);
  mission::GeoJsonOptions geo;
  geo.properties.push_back(mission::JsonField::ofString("name", cfg.name + " estimated contour"));
  geo.properties.push_back(mission::JsonField::ofNumber("level_m", level));
  geo.properties.push_back(mission::JsonField::ofString(
      "source", "measured depths at the navigation estimate (the paper's Fig. 27)"));
  if (world.nativeOffset_m().norm() > 0.0) geo.native_offset_m = -world.nativeOffset_m();
  check(mission::writeGeoJson(dir + "estimated_contour.geojson", estimated, geo, &error));

  std::vector<int> candidates;
  if (is_trench_finder) {
    for (int i = 0; i < tf.candidates().size(); ++i) {
      candidates.push_back(tf.candidates().indexAt(i));
    }
  }

  mission::TrackFigureOptions track_options;
  track_options.title = cfg.name + ": vehicle path over the bathymetry";
  track_options.target_level_m = level;
  check(mission::drawTrackFigure(dir + "track.png", world, zone, true_contour, result.record,
                                 track_options, &error));
  check(mission::drawMapFigure(dir + "feature_map.png", maps, mission::MapFigureKind::kFeature,
                               zone, cfg.name + ": feature map", candidates, &error));
  check(mission::drawMapFigure(dir + "visitation_map.png", maps,
                               mission::MapFigureKind::kVisitation, zone,
                               cfg.name + ": visitation map", candidates, &error));
  check(mission::drawMapFigure(dir + "overlay_map.png", maps, mission::MapFigureKind::kOverlay,
                               zone, cfg.name + ": feature map over the visitation map", candidates,
                               &error));
  check(mission::drawContourFigure(dir + "estimated_contour.png", estimated, true_contour, zone,
                                   cfg.name + ": contour estimated from the mission data", &error));

  mission::JsonFields extra;
  extra.push_back(mission::JsonField::ofString("mission", cfg.name));
  extra.push_back(mission::JsonField::ofString("world", world.name()));
  extra.push_back(mission::JsonField::ofInteger("seed", static_cast<std::int64_t>(cfg.seed)));
  extra.push_back(mission::JsonField::ofString("adaptive_behavior", stack.adaptive().name()));
  extra.push_back(mission::JsonField::ofString("final_state", adaptive_status.state));
  extra.push_back(mission::JsonField::ofInteger(
      "features_lost", static_cast<std::int64_t>(adaptive_status.features_lost)));
  extra.push_back(
      mission::JsonField::ofInteger("turns", static_cast<std::int64_t>(adaptive_status.turns)));
  extra.push_back(mission::JsonField::ofInteger(
      "state_transitions", static_cast<std::int64_t>(adaptive_status.transitions)));
  extra.push_back(mission::JsonField::ofNumber("contour_coverage_zone", result.zone_coverage));
  extra.push_back(
      mission::JsonField::ofNumber("contour_length_zone_m", result.zone_contour_length_m));
  extra.push_back(mission::JsonField::ofString(
      "target", cfg.output.target_near_m ? "the contour loop nearest output.target_near"
                                         : "every contour in the zone"));
  extra.push_back(mission::JsonField::ofInteger("candidates_left",
                                                static_cast<std::int64_t>(candidates.size())));
  extra.push_back(mission::JsonField::ofInteger(
      "abandoned_candidates",
      is_trench_finder ? static_cast<std::int64_t>(tf.status().abandoned_candidates) : 0));
  check(mission::writeMetricsJson(dir + "metrics.json", m, extra, &error));

  mission::ReportInput report;
  report.mission_name = cfg.name;
  report.description = cfg.description;
  report.mission_file = cfg.source_path;
  report.world = world.name();
  report.seed = cfg.seed;
  report.duration_s = cfg.duration_s;
  report.metrics = m;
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
                     "the true contour (cf. Fig. 27)"}};
  check(mission::writeReport(dir + "report.md", report, &error));

  std::printf(
      "%s: coverage %.3f (%d/%d cells), precision %.3f, first detection %.0f s, "
      "path %.1f km, nav error %.0f m, %s, %.1f h sim in %.2f s (x%.0f)%s\n",
      cfg.name.c_str(), m.contour_coverage, m.contour_cells_mapped, m.contour_cells,
      m.feature_precision, m.time_to_first_detection_s, m.path_length_m / 1000.0,
      m.nav_error_final_m, m.grounded ? "GROUNDED" : "not grounded", m.sim_time_s / 3600.0,
      m.wall_time_s, m.real_time_factor, failures > 0 ? " (some outputs failed)" : "");
  return failures > 0 ? 2 : (m.grounded ? 3 : 0);
}
