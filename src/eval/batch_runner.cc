// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/eval/batch_runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <thread>

#include "trench_finder/core/frames.h"
#include "trench_finder/mission/mission_outputs.h"
#include "trench_finder/mission/mission_runner.h"
#include "trench_finder/mission/output_writers.h"
#include "trench_finder/mission/target_contour.h"
#include "trench_finder/sim/sim_random.h"

namespace trench_finder::eval {
namespace {

namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRadToDeg = 180.0 / core::kPi;

/// The coverage levels of time_to_coverage_s, with their JSON keys.
struct CoverageLevel {
  double level;
  const char* key;
};
constexpr CoverageLevel kCoverageLevels[] = {{0.5, "0.5"}, {0.8, "0.8"}, {0.9, "0.9"}};

double distanceToSegment(const core::Point2& p, const core::Point2& a, const core::Point2& b) {
  const core::Point2 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// The first time [s] coverage_over_time reached `level`; NaN: never.
double timeToCoverage(const std::vector<mission::CoverageAt>& coverage, double level) {
  for (const mission::CoverageAt& c : coverage) {
    if (c.contour_coverage >= level) return c.t_h * 3600.0;
  }
  return kNaN;
}

std::string csvNumber(double value) {
  if (!std::isfinite(value)) return "";
  return mission::jsonNumber(value);
}

std::string csvValue(const mission::Json& v) {
  if (v.is_string()) return mission::csvField(v.get<std::string>());
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer()) return std::to_string(v.get<std::int64_t>());
  if (v.is_number()) return csvNumber(v.get<double>());
  return "";
}

std::string formatDuration(double s) {
  const std::int64_t total = std::llround(std::max(0.0, s));
  char buf[48];
  if (total >= 3600) {
    std::snprintf(buf, sizeof(buf), "%" PRId64 "h%02" PRId64 "m%02" PRId64 "s", total / 3600,
                  (total / 60) % 60, total % 60);
  } else if (total >= 60) {
    std::snprintf(buf, sizeof(buf), "%" PRId64 "m%02" PRId64 "s", total / 60, total % 60);
  } else {
    std::snprintf(buf, sizeof(buf), "%" PRId64 "s", total);
  }
  return buf;
}

StartPose startOf(const core::Pose2& pose) {
  StartPose s;
  const Eigen::Vector2d ne = core::toNorthEast(pose.position_m);
  s.north_m = ne.x();
  s.east_m = ne.y();
  double deg = core::compassFromYaw(pose.heading_rad) * kRadToDeg;
  deg = std::fmod(deg, 360.0);
  if (deg < 0.0) deg += 360.0;
  s.compass_heading_deg = deg;
  return s;
}

// One world of the shard: loaded once, read by every thread.
struct WorldState {
  bool needed = false;
  std::string error;  // non-empty: every run of this world fails with it
  sim::Bathymetry world;
  std::vector<StartPose> starts;
};

void prepareWorld(const SweepConfig& sweep, int index, WorldState* w) {
  const SweepWorld& sw = sweep.worlds[static_cast<std::size_t>(index)];
  const mission::MissionLoadResult base = mission::loadMission(sw.resolved_path, sw.overrides);
  if (!base.ok()) {
    w->error = "mission file " + sw.mission_file + ": " + base.errors.front();
    return;
  }
  std::string error;
  if (!mission::loadWorld(base.config.world, &w->world, &error)) {
    w->error = "world of " + sw.mission_file + ": " + error;
    return;
  }
  if (sweep.starts.mode == SweepStarts::Mode::kMission) {
    w->starts.push_back(startOf(base.config.start));
    return;
  }
  std::vector<sim::Polyline> target;
  if (sweep.starts.constrainsContourDistance()) {
    target = mission::selectTarget(sim::contourLines(w->world, base.config.output.target_level_m),
                                   base.config.output.target_near_m);
  }
  if (!drawRandomStarts(base.config.behavior.mission.zone, w->world, sweep.starts, index,
                        &w->starts, &error, target)) {
    w->error = "world " + sw.name + ": " + error;
    w->starts.clear();
  }
}

// Runs one mission; never throws.
RunOutcome runOne(const SweepConfig& sweep, const SweepRun& run, const WorldState& w,
                  std::atomic<double>* fraction) {
  RunOutcome out;
  out.run = run;
  out.start_distance_to_contour_m = kNaN;
  if (!w.error.empty()) {
    out.error = w.error;
    return out;
  }
  if (run.start_index < 0 || static_cast<std::size_t>(run.start_index) >= w.starts.size()) {
    out.error = "no start " + std::to_string(run.start_index);
    return out;
  }
  const StartPose& start = w.starts[static_cast<std::size_t>(run.start_index)];
  out.start = start;
  try {
    Overrides overrides = missionOverrides(sweep, run);
    if (sweep.starts.mode == SweepStarts::Mode::kRandom) {
      overrides.emplace_back(
          "start", "{north_m: " + yamlNumber(start.north_m) +
                       ", east_m: " + yamlNumber(start.east_m) +
                       ", compass_heading_deg: " + yamlNumber(start.compass_heading_deg) + "}");
      if (sweep.starts.search_origin_at_start) {
        overrides.emplace_back("behavior.overrides.mission.search_origin",
                               "{north_m: " + yamlNumber(start.north_m) +
                                   ", east_m: " + yamlNumber(start.east_m) + "}");
      }
    }
    const SweepWorld& sw = sweep.worlds[static_cast<std::size_t>(run.world_index)];
    const mission::MissionLoadResult loaded = mission::loadMission(sw.resolved_path, overrides);
    if (!loaded.ok()) {
      std::string all;
      for (const std::string& e : loaded.errors) all += (all.empty() ? "" : "; ") + e;
      out.error = "mission configuration: " + all;
      return out;
    }
    mission::MissionRunner runner(loaded.config, w.world);
    mission::MissionResult result = runner.run([fraction](double f) { fraction->store(f); });
    if (!result.ok) {
      out.error = result.error.empty() ? "the mission did not run" : result.error;
      return out;
    }
    out.start_distance_to_contour_m =
        distanceToLines(core::fromNorthEast(start.north_m, start.east_m), result.target_contour);
    mission::Metrics m = std::move(result.metrics);
    // coverage_over_time: every step, plus the end.
    const double end_h = m.sim_time_s / 3600.0;
    if (m.coverage_over_time.empty() || m.coverage_over_time.back().t_h < end_h - 1e-9) {
      m.coverage_over_time.push_back({end_h, m.contour_coverage});
    }
    const mission::BehaviorProducts p = mission::productsOf(runner.stack());
    out.adaptive_behavior = p.adaptive_behavior;
    out.features_lost = p.features_lost;
    out.turns = p.turns;
    out.state_transitions = p.state_transitions;
    out.metrics = std::move(m);
  } catch (const std::exception& e) {
    out.metrics.reset();
    out.error = std::string("internal error: ") + e.what();
  } catch (...) {
    out.metrics.reset();
    out.error = "internal error";
  }
  return out;
}

std::string axisValueName(const SweepConfig& sweep, const SweepRun& run, std::size_t a) {
  if (a >= run.axis_values.size()) return "";
  const auto v = static_cast<std::size_t>(run.axis_values[a]);
  return v < sweep.axes[a].values.size() ? sweep.axes[a].values[v].name : "";
}

}  // namespace

bool drawRandomStarts(const core::Box2& zone, const sim::Bathymetry& world,
                      const SweepStarts& starts, int world_index, std::vector<StartPose>* out,
                      std::string* error, const std::vector<sim::Polyline>& target_contour) {
  out->clear();
  if (!(zone.width_m() > 0.0) || !(zone.height_m() > 0.0)) {
    *error = "the search zone is empty";
    return false;
  }
  const bool by_distance = starts.constrainsContourDistance();
  if (by_distance && target_contour.empty()) {
    *error = "no target contour to place random starts at a distance from";
    return false;
  }
  sim::Random rng(starts.seed, static_cast<std::uint64_t>(world_index));
  for (int i = 0; i < starts.count; ++i) {
    bool found = false;
    for (int tries = 0; tries < kMaxStartTries && !found; ++tries) {
      StartPose s;
      s.east_m = rng.uniform(zone.west_m, zone.east_m);
      s.north_m = rng.uniform(zone.south_m, zone.north_m);
      s.compass_heading_deg = rng.uniform(0.0, 360.0);
      const core::Point2 p = core::fromNorthEast(s.north_m, s.east_m);
      const double depth = world.depth(p);
      if (!std::isfinite(depth) || depth < starts.min_depth_m) continue;
      if (by_distance) {
        const double d = distanceToLines(p, target_contour);
        if (!(d >= starts.min_contour_distance_m && d <= starts.max_contour_distance_m)) continue;
      }
      out->push_back(s);
      found = true;
    }
    if (!found) {
      char buf[300];
      if (by_distance) {
        std::snprintf(buf, sizeof(buf),
                      "no random start %d in water at least %g m deep inside the zone and %g-%g m "
                      "from the target contour after %d tries",
                      i, starts.min_depth_m, starts.min_contour_distance_m,
                      starts.max_contour_distance_m, kMaxStartTries);
      } else {
        std::snprintf(buf, sizeof(buf),
                      "no random start %d in water at least %g m deep inside the zone after %d "
                      "tries",
                      i, starts.min_depth_m, kMaxStartTries);
      }
      *error = buf;
      return false;
    }
  }
  return true;
}

double distanceToLines(const core::Point2& p, const std::vector<sim::Polyline>& lines) {
  double best = kNaN;
  for (const sim::Polyline& line : lines) {
    for (std::size_t i = 0; i < line.size(); ++i) {
      const double d =
          i + 1 < line.size() ? distanceToSegment(p, line[i], line[i + 1]) : (line[i] - p).norm();
      if (!(d >= best)) best = d;  // also replaces NaN
    }
  }
  return best;
}

RunRecord runRecord(const SweepConfig& sweep, const RunOutcome& o) {
  const SweepRun& r = o.run;
  RunRecord rec;
  rec.run_index = r.run_index;
  rec.run_id = r.run_id;
  rec.sweep = sweep.name;
  if (r.world_index >= 0 && static_cast<std::size_t>(r.world_index) < sweep.worlds.size()) {
    const SweepWorld& w = sweep.worlds[static_cast<std::size_t>(r.world_index)];
    rec.world = w.name;
    rec.mission_file = w.name.empty() ? "" : w.mission_file;
  }
  for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
    rec.axes.emplace_back(sweep.axes[a].name, axisValueName(sweep, r, a));
  }
  rec.overrides = r.overrides;
  rec.seed = r.seed;
  rec.start_index = r.start_index;
  if (o.start) {
    rec.start_north_m = o.start->north_m;
    rec.start_east_m = o.start->east_m;
    rec.start_compass_heading_deg = o.start->compass_heading_deg;
    rec.start_distance_to_contour_m = o.start_distance_to_contour_m;
  }
  rec.duration_s = sweep.duration_s;
  if (!o.metrics || !o.error.empty()) {
    rec.error = o.error.empty() ? "no metrics" : o.error;
    return rec;
  }
  rec.metrics = *o.metrics;
  rec.adaptive_behavior = o.adaptive_behavior;
  rec.features_lost = o.features_lost;
  rec.turns = o.turns;
  rec.state_transitions = o.state_transitions;
  for (const CoverageLevel& level : kCoverageLevels) {
    const double t_s = timeToCoverage(o.metrics->coverage_over_time, level.level);
    rec.time_to_coverage_s.emplace_back(level.level, std::isnan(t_s) ? kInf : t_s);
  }
  return rec;
}

std::string jsonLine(const SweepConfig& sweep, const RunOutcome& o) {
  return runJsonLine(runRecord(sweep, o));
}

std::string csvHeader(const SweepConfig& sweep) {
  std::string h = "run_index,run_id,sweep,world,mission_file";
  for (const SweepAxis& a : sweep.axes) h += ",axis_" + a.name;
  h += ",seed,start_index,start_north_m,start_east_m,start_compass_heading_deg,"
       "start_distance_to_contour_m,duration_s";
  for (const mission::MetricEntry& e : mission::metricEntries(mission::Metrics{})) h += "," + e.key;
  h += ",adaptive_behavior,features_lost,turns,state_transitions";
  for (const CoverageLevel& level : kCoverageLevels) {
    h += std::string(",time_to_coverage_") + level.key + "_s";
  }
  h += ",error";
  return h;
}

std::string csvRow(const SweepConfig& sweep, const RunOutcome& o) {
  const SweepRun& r = o.run;
  const bool has_world =
      r.world_index >= 0 && static_cast<std::size_t>(r.world_index) < sweep.worlds.size();
  std::string row = std::to_string(r.run_index) + "," + mission::csvField(r.run_id) + "," +
                    mission::csvField(sweep.name) + ",";
  if (has_world) {
    const SweepWorld& w = sweep.worlds[static_cast<std::size_t>(r.world_index)];
    row += mission::csvField(w.name) + "," + mission::csvField(w.mission_file);
  } else {
    row += ",";
  }
  for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
    row += "," + mission::csvField(axisValueName(sweep, r, a));
  }
  row += "," + std::to_string(r.seed) + "," + std::to_string(r.start_index);
  if (o.start) {
    row += "," + mission::jsonNumberExact(o.start->north_m) + "," +
           mission::jsonNumberExact(o.start->east_m) + "," +
           mission::jsonNumberExact(o.start->compass_heading_deg) + "," +
           csvNumber(o.start_distance_to_contour_m);
  } else {
    row += ",,,,";
  }
  row += "," + csvNumber(sweep.duration_s);
  const bool ran = o.metrics && o.error.empty();
  const std::vector<mission::MetricEntry> entries =
      mission::metricEntries(ran ? *o.metrics : mission::Metrics{});
  for (const mission::MetricEntry& e : entries)
    row += "," + (ran ? csvValue(e.value) : std::string());
  if (ran) {
    row += "," + mission::csvField(o.adaptive_behavior) + "," + std::to_string(o.features_lost) +
           "," + std::to_string(o.turns) + "," + std::to_string(o.state_transitions);
    for (const CoverageLevel& level : kCoverageLevels) {
      row += "," + csvNumber(timeToCoverage(o.metrics->coverage_over_time, level.level));
    }
    row += ",";
  } else {
    row += ",,,,";
    for (std::size_t i = 0; i < std::size(kCoverageLevels); ++i) row += ",";
    row += "," + mission::csvField(o.error.empty() ? "no metrics" : o.error);
  }
  return row;
}

std::string outputStem(const std::string& out_dir, const SweepConfig& sweep, int shard_k,
                       int shard_n) {
  std::string stem = (fs::path(out_dir) / sweep.name).string();
  if (shard_n > 1) {
    stem += ".shard-" + std::to_string(shard_k) + "-of-" + std::to_string(shard_n);
  }
  return stem;
}

namespace {

std::vector<std::string> splitLines(const std::string& text, bool* last_complete) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      out.push_back(text.substr(start));
      *last_complete = false;
      return out;
    }
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  *last_complete = true;
  return out;
}

bool readWhole(const std::string& path, std::string* out) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) return false;
  char buf[65536];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f.get())) > 0;) out->append(buf, n);
  return std::ferror(f.get()) == 0;
}

// The runs a previous batch of this sweep and shard wrote: the longest prefix of `runs` that
// both files hold whole, as the text to keep (CSV with its header), and how many of those runs
// failed or grounded. False with `*error` when a file holds something else.
bool resumablePrefix(const SweepConfig& sweep, const std::vector<SweepRun>& runs,
                     const std::string& jsonl_path, const std::string& csv_path,
                     std::string* keep_jsonl, std::string* keep_csv, int* count, int* failed,
                     int* grounded, std::string* error) {
  *count = 0;
  *failed = 0;
  *grounded = 0;
  keep_jsonl->clear();
  *keep_csv = csvHeader(sweep) + "\n";
  std::string jsonl;
  std::string csv;
  const bool have_jsonl = readWhole(jsonl_path, &jsonl);
  const bool have_csv = readWhole(csv_path, &csv);
  if (!have_jsonl || !have_csv) return true;  // nothing to resume: a fresh batch
  bool jsonl_complete = true;
  bool csv_complete = true;
  std::vector<std::string> jl = splitLines(jsonl, &jsonl_complete);
  std::vector<std::string> cl = splitLines(csv, &csv_complete);
  if (!jsonl_complete) jl.pop_back();  // cut by a kill while writing
  if (!csv_complete) cl.pop_back();
  if (cl.empty()) return true;
  if (cl.front() != csvHeader(sweep)) {
    *error = "--resume: " + csv_path + " has another header than this sweep's (axes changed?)";
    return false;
  }
  cl.erase(cl.begin());
  std::vector<RunRecord> kept(jl.size());
  for (std::size_t k = 0; k < jl.size(); ++k) {
    mission::Json line;
    std::string why;
    const bool read = mission::parseJson(jl[k], &line, &why) && runFromJson(line, &kept[k], &why);
    if (!read || k >= runs.size() || kept[k].run_index != runs[k].run_index ||
        kept[k].run_id != runs[k].run_id) {
      *error = "--resume: line " + std::to_string(k + 1) + " of " + jsonl_path + " is not run " +
               (k < runs.size() ? "'" + runs[k].run_id + "'" : std::string("(none)")) +
               " of this sweep and shard" + (read ? std::string() : " (" + why + ")") +
               "; remove the files or run without --resume";
      return false;
    }
  }
  for (std::size_t k = 0; k < cl.size() && k < jl.size(); ++k) {
    const std::string expected =
        std::to_string(runs[k].run_index) + "," + mission::csvField(runs[k].run_id) + ",";
    if (cl[k].rfind(expected, 0) != 0) {
      *error = "--resume: row " + std::to_string(k + 1) + " of " + csv_path + " is not run '" +
               runs[k].run_id + "'; remove the files or run without --resume";
      return false;
    }
  }
  // A kill between the two writes of a run leaves one more JSON line than CSV rows.
  const std::size_t n = std::min(jl.size(), cl.size());
  for (std::size_t k = 0; k < n; ++k) {
    *keep_jsonl += jl[k] + "\n";
    *keep_csv += cl[k] + "\n";
  }
  *count = static_cast<int>(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (!kept[k].ok()) ++*failed;
    if (kept[k].ok() && kept[k].metrics.grounded) ++*grounded;
  }
  return true;
}

}  // namespace

BatchResult runBatch(const SweepConfig& sweep, const BatchOptions& options) {
  BatchResult result;
  const auto wall_start = std::chrono::steady_clock::now();
  const std::vector<SweepRun> runs = shardOf(expandSweep(sweep), options.shard_k, options.shard_n);
  if (options.shard_n < 1 || options.shard_k < 1 || options.shard_k > options.shard_n) {
    result.error =
        "bad shard " + std::to_string(options.shard_k) + "/" + std::to_string(options.shard_n);
    return result;
  }
  result.runs = static_cast<int>(runs.size());
  int jobs =
      options.jobs > 0 ? options.jobs : static_cast<int>(std::thread::hardware_concurrency());
  jobs = std::max(1, std::min(jobs, std::max(1, result.runs)));
  result.jobs = jobs;

  // Output files.
  std::error_code ec;
  fs::create_directories(options.out_dir.empty() ? "." : options.out_dir, ec);
  if (ec) {
    result.error = "cannot create output folder " + options.out_dir + ": " + ec.message();
    return result;
  }
  const std::string stem = outputStem(options.out_dir, sweep, options.shard_k, options.shard_n);
  result.jsonl_path = stem + ".jsonl";
  result.csv_path = stem + ".csv";
  std::string keep_jsonl;
  std::string keep_csv = csvHeader(sweep) + "\n";
  int resumed = 0;
  int failed = 0;  // the kept runs count in the summary as if they had run now
  int grounded = 0;
  if (options.resume &&
      !resumablePrefix(sweep, runs, result.jsonl_path, result.csv_path, &keep_jsonl, &keep_csv,
                       &resumed, &failed, &grounded, &result.error)) {
    return result;
  }
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> jsonl(std::fopen(result.jsonl_path.c_str(), "wb"),
                                                        &std::fclose);
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> csv(std::fopen(result.csv_path.c_str(), "wb"),
                                                      &std::fclose);
  if (!jsonl || !csv) {
    result.error = "cannot write " + (jsonl ? result.csv_path : result.jsonl_path);
    return result;
  }
  std::fwrite(keep_jsonl.data(), 1, keep_jsonl.size(), jsonl.get());
  std::fwrite(keep_csv.data(), 1, keep_csv.size(), csv.get());
  std::fflush(jsonl.get());
  std::fflush(csv.get());
  result.resumed = resumed;

  // The worlds this shard needs, each loaded once (read-only afterwards).
  std::vector<WorldState> worlds(sweep.worlds.size());
  for (const SweepRun& r : runs) worlds[static_cast<std::size_t>(r.world_index)].needed = true;
  for (std::size_t w = 0; w < worlds.size(); ++w) {
    if (worlds[w].needed) prepareWorld(sweep, static_cast<int>(w), &worlds[w]);
  }

  // Workers take runs in order; finished outcomes are written in run order.
  std::atomic<int> next{resumed};
  std::vector<std::atomic<double>> fractions(static_cast<std::size_t>(jobs));
  std::vector<int> current(static_cast<std::size_t>(jobs), -1);
  for (auto& f : fractions) f.store(0.0);
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<std::optional<RunOutcome>> pending(runs.size());
  auto next_write = static_cast<std::size_t>(resumed);
  int done = resumed;
  bool write_failed = false;

  const auto stopRequested = [&]() {
    return options.stop != nullptr && options.stop->load(std::memory_order_relaxed);
  };
  auto worker = [&](int slot) {
    for (;;) {
      if (stopRequested()) return;
      const int i = next.fetch_add(1);
      if (i >= result.runs) return;
      {
        std::lock_guard<std::mutex> lock(mutex);
        current[static_cast<std::size_t>(slot)] = i;
        fractions[static_cast<std::size_t>(slot)].store(0.0);
      }
      const SweepRun& run = runs[static_cast<std::size_t>(i)];
      RunOutcome outcome = runOne(sweep, run, worlds[static_cast<std::size_t>(run.world_index)],
                                  &fractions[static_cast<std::size_t>(slot)]);
      std::lock_guard<std::mutex> lock(mutex);
      current[static_cast<std::size_t>(slot)] = -1;
      ++done;
      if (!outcome.error.empty()) ++failed;
      if (outcome.metrics && outcome.metrics->grounded) ++grounded;
      pending[static_cast<std::size_t>(i)] = std::move(outcome);
      while (next_write < pending.size() && pending[next_write]) {
        const std::string line = jsonLine(sweep, *pending[next_write]) + "\n";
        const std::string row = csvRow(sweep, *pending[next_write]) + "\n";
        if (std::fwrite(line.data(), 1, line.size(), jsonl.get()) != line.size() ||
            std::fwrite(row.data(), 1, row.size(), csv.get()) != row.size()) {
          write_failed = true;
        }
        std::fflush(jsonl.get());
        std::fflush(csv.get());
        pending[next_write].reset();
        ++next_write;
      }
      changed.notify_all();
    }
  };

  std::vector<std::thread> threads;
  threads.reserve(static_cast<std::size_t>(jobs));
  for (int j = 0; j < jobs; ++j) threads.emplace_back(worker, j);

  auto report = [&](std::unique_lock<std::mutex>& /*held*/) {
    if (!options.progress) return;
    double in_flight = 0.0;
    for (std::size_t j = 0; j < current.size(); ++j) {
      if (current[j] >= 0) in_flight += std::clamp(fractions[j].load(), 0.0, 1.0);
    }
    const double total = std::max(1, result.runs);
    options.progress(done, result.runs, failed,
                     std::min(1.0, (static_cast<double>(done) + in_flight) / total));
  };
  {
    std::unique_lock<std::mutex> lock(mutex);
    const auto interval =
        std::chrono::duration<double>(std::max(0.01, options.progress_interval_s));
    // Until every run is done, or a stop was asked and the runs under way are done (a
    // worker that took a run just before the stop still finishes it before join()).
    const auto under_way = [&]() {
      return std::count_if(current.begin(), current.end(), [](int c) { return c >= 0; });
    };
    while (done < result.runs && !(stopRequested() && under_way() == 0)) {
      changed.wait_for(lock, interval);
      if (done < result.runs) report(lock);
    }
    report(lock);
  }
  for (std::thread& t : threads) t.join();
  result.done = done;
  result.interrupted = done < result.runs;

  result.failed = failed;
  result.grounded = grounded;
  if (write_failed || std::fflush(jsonl.get()) != 0 || std::fflush(csv.get()) != 0) {
    result.error = "error writing " + result.jsonl_path + " or " + result.csv_path;
  }
  result.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

std::string batchSummary(const SweepConfig& sweep, const BatchOptions& options,
                         const BatchResult& result) {
  std::string s = "sweep " + sweep.name + ": " + std::to_string(result.runs) + " runs";
  if (options.shard_n > 1) {
    s += " (shard " + std::to_string(options.shard_k) + "/" + std::to_string(options.shard_n) + ")";
  }
  if (result.resumed > 0) s += " (" + std::to_string(result.resumed) + " kept from the files)";
  if (result.interrupted) {
    s += " (INTERRUPTED after " + std::to_string(result.done) + ": the rest did not run)";
  }
  s += ", " + std::to_string(result.failed) + " failed, " + std::to_string(result.grounded) +
       " grounded, " + formatDuration(result.wall_s) + " on " + std::to_string(result.jobs) +
       (result.jobs == 1 ? " thread" : " threads") + " -> " + result.jsonl_path + ", " +
       result.csv_path;
  return s;
}

}  // namespace trench_finder::eval
