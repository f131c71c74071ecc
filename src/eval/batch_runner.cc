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
#include <set>
#include <thread>

#include "trench_finder/core/frames.h"
#include "trench_finder/eval/output_lock.h"
#include "trench_finder/eval/record_files.h"
#include "trench_finder/eval/sweep_fingerprint.h"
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
  for (const double level : kCoverageLevels) {
    const double t_s = timeToCoverage(o.metrics->coverage_over_time, level);
    rec.time_to_coverage_s.emplace_back(level, std::isnan(t_s) ? kInf : t_s);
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
  for (const double level : kCoverageLevels) {
    h += ",time_to_coverage_" + mission::jsonNumber(level) + "_s";
  }
  h += ",error";
  return h;
}

std::string csvRow(const SweepConfig& sweep, const RunOutcome& o) {
  return csvRow(sweep, runRecord(sweep, o));
}

std::string csvRow(const SweepConfig& sweep, const RunRecord& r) {
  std::string row = std::to_string(r.run_index) + "," + mission::csvField(r.run_id) + "," +
                    mission::csvField(r.sweep) + "," + mission::csvField(r.world) + "," +
                    mission::csvField(r.mission_file);
  for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
    std::string value;
    for (const auto& [name, v] : r.axes) {
      if (name == sweep.axes[a].name) value = v;
    }
    row += "," + mission::csvField(value);
  }
  row += "," + std::to_string(r.seed) + "," + std::to_string(r.start_index);
  if (!std::isnan(r.start_north_m)) {
    row += "," + mission::jsonNumberExact(r.start_north_m) + "," +
           mission::jsonNumberExact(r.start_east_m) + "," +
           mission::jsonNumberExact(r.start_compass_heading_deg) + "," +
           csvNumber(r.start_distance_to_contour_m);
  } else {
    row += ",,,,";
  }
  row += "," + csvNumber(r.duration_s);
  const std::vector<mission::MetricEntry> entries =
      mission::metricEntries(r.ok() ? r.metrics : mission::Metrics{});
  for (const mission::MetricEntry& e : entries) {
    row += "," + (r.ok() ? csvValue(e.value) : std::string());
  }
  if (r.ok()) {
    row += "," + mission::csvField(r.adaptive_behavior) + "," + std::to_string(r.features_lost) +
           "," + std::to_string(r.turns) + "," + std::to_string(r.state_transitions);
    for (const double level : kCoverageLevels) {
      double t_s = kNaN;
      for (const auto& [l, t] : r.time_to_coverage_s) {
        if (l == level) t_s = t;
      }
      row += "," + csvNumber(t_s);
    }
    row += ",";
  } else {
    row += ",,,,";
    for (std::size_t i = 0; i < kCoverageLevels.size(); ++i) row += ",";
    row += "," + mission::csvField(r.error);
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

std::string joined(const std::vector<std::string>& lines, const std::string& indent,
                   std::size_t most) {
  std::string s;
  for (std::size_t i = 0; i < lines.size() && i < most; ++i) s += "\n" + indent + lines[i];
  if (lines.size() > most) {
    s += "\n" + indent + "... and " + std::to_string(lines.size() - most) + " more";
  }
  return s;
}

// The fingerprint file after --resume-changed kept `scan`'s records made under `was` (when
// known): the earlier fingerprints, each with the kept runs it made.
FingerprintFile mixedFingerprint(const SweepFingerprint& now, const FingerprintFile* was,
                                 const std::vector<SweepRun>& runs, const RecordScan& scan) {
  std::set<std::int64_t> kept;
  for (std::size_t p = 0; p < runs.size(); ++p) {
    if (scan.records[p]) kept.insert(runs[p].run_index);
  }
  FingerprintFile file;
  file.current = now;
  if (was != nullptr) {
    for (const EarlierFingerprint& e : was->earlier) {
      EarlierFingerprint still{e.fingerprint, {}};
      for (const std::int64_t i : e.run_indexes) {
        if (kept.erase(i) > 0) still.run_indexes.push_back(i);
      }
      if (!still.run_indexes.empty()) file.earlier.push_back(std::move(still));
    }
  }
  EarlierFingerprint last;
  if (was != nullptr) {
    last.fingerprint = was->current;
  } else {
    last.fingerprint.sweep = now.sweep;
    last.fingerprint.shard = now.shard;
    last.fingerprint.build_version = "unknown (no fingerprint file)";
  }
  last.run_indexes.assign(kept.begin(), kept.end());
  if (!last.run_indexes.empty()) file.earlier.push_back(std::move(last));
  return file;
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
  const std::size_t n = runs.size();

  // The output folder, its lock and the fingerprint of what this batch writes.
  std::error_code ec;
  fs::create_directories(options.out_dir.empty() ? "." : options.out_dir, ec);
  if (ec) {
    result.error = "cannot create output folder " + options.out_dir + ": " + ec.message();
    return result;
  }
  const std::string stem = outputStem(options.out_dir, sweep, options.shard_k, options.shard_n);
  result.jsonl_path = stem + ".jsonl";
  result.csv_path = stem + ".csv";
  const std::string fingerprint_path = fingerprintPath(stem);
  OutputLock lock;
  if (!OutputLock::acquire(stem, &lock, &result.error)) return result;
  const SweepFingerprint now = sweepFingerprint(sweep, runs, options.shard_k, options.shard_n);

  // --resume: the records kept, checked against the fingerprint and the run list.
  const bool resume = options.resume || options.resume_changed;
  RecordScan scan;
  scan.records.resize(n);
  scan.lines.resize(n);
  std::string csv_text;  // the CSV found (--resume)
  std::string csv_state;
  std::optional<FingerprintFile> write_first;  // written before the files are rewritten
  if (resume) {
    std::string text;
    bool exists = false;
    if (!readWholeFile(result.jsonl_path, &text, &exists)) {
      result.error = "--resume: cannot read " + result.jsonl_path;
      return result;
    }
    if (!text.empty()) {
      FingerprintFile was;
      std::string why;
      const bool have = readFingerprintFile(fingerprint_path, &was, &why);
      const std::vector<std::string> changes =
          have ? fingerprintChanges(was.current, now)
               : std::vector<std::string>{
                     "no fingerprint of the records (" + why +
                     "): made by an older trench_finder_batch, or the file was removed"};
      if (!changes.empty() && !options.resume_changed) {
        result.error = "--resume: the sweep changed since the records in " + result.jsonl_path +
                       " were made (their fingerprint: " + fingerprint_path +
                       "):" + joined(changes, "  ", changes.size()) +
                       "\nrun without --resume to start over, or with --resume-changed to keep "
                       "the records all the same";
        return result;
      }
      scan = scanRecords(sweep, runs, text);
      if (!changes.empty()) {
        write_first = mixedFingerprint(now, have ? &was : nullptr, runs, scan);
        if (options.notice) {
          options.notice("--resume-changed: keeping the records of " + result.jsonl_path +
                         " although the sweep changed (the earlier fingerprints and the runs "
                         "they made: " +
                         fingerprint_path + "):" + joined(changes, "  ", changes.size()));
        }
      }
    }
    bool csv_exists = false;
    if (!readWholeFile(result.csv_path, &csv_text, &csv_exists)) csv_text.clear();
    csv_state = csv_exists ? "rebuilt from" : "was missing: regenerated from";
  }
  const bool fingerprint_after_rewrite = scan.kept == 0;

  // The lines to write, by position: the kept records now, the runs as they finish.
  std::vector<std::string> lines(n);
  std::vector<std::string> rows(n);
  std::vector<char> ready(n, 0);
  int failed = 0;  // the kept runs count in the summary as if they had run now
  int grounded = 0;
  std::vector<std::size_t> todo;
  for (std::size_t p = 0; p < n; ++p) {
    if (!scan.records[p]) {
      todo.push_back(p);
      continue;
    }
    lines[p] = scan.lines[p] + "\n";
    rows[p] = csvRow(sweep, *scan.records[p]) + "\n";
    ready[p] = 1;
    if (!scan.records[p]->ok()) ++failed;
    if (scan.records[p]->ok() && scan.records[p]->metrics.grounded) ++grounded;
  }
  scan.records.clear();
  scan.lines.clear();
  result.resumed = scan.kept;
  // A clean resume (the files hold exactly the kept records and their rows) leaves them as
  // they are; otherwise both are written again.
  bool untouched = false;
  if (resume && scan.clean && scan.kept > 0) {
    std::string expected = csvHeader(sweep) + "\n";
    for (std::size_t p = 0; p < scan.prefix; ++p) expected += rows[p];
    untouched = expected == csv_text;
    if (untouched) csv_state = "matches";
  }
  std::string().swap(csv_text);
  if (resume && options.notice) {
    options.notice("--resume: " + result.jsonl_path + ": " + std::to_string(scan.kept) + " kept, " +
                   std::to_string(scan.dropped) + " dropped, " +
                   std::to_string(result.runs - scan.kept) + " of " + std::to_string(result.runs) +
                   " runs to run; " + result.csv_path + " " + csv_state + " the kept records" +
                   joined(scan.drops, "  dropped ", 20));
  }
  int jobs =
      options.jobs > 0 ? options.jobs : static_cast<int>(std::thread::hardware_concurrency());
  jobs = std::max(1, std::min(jobs, std::max<int>(1, static_cast<int>(todo.size()))));
  result.jobs = jobs;

  // The files: rewritten whole (atomically) once every run up to the last kept record is
  // there (at once unless a record in the middle was dropped: the old file stays until its
  // run is done again), then appended in run order.
  const std::size_t rewrite_at = scan.kept_end;
  std::size_t next_write = 0;
  bool appending = false;
  AppendFile jsonl;
  AppendFile csv;
  std::string write_error;
  const auto flushReady = [&]() {  // with `mutex` held, or before the threads start
    if (!write_error.empty()) return;
    const std::size_t from = next_write;
    std::size_t to = from;
    while (to < n && ready[to] != 0) ++to;
    if (!appending && to < rewrite_at) return;
    std::string a;
    std::string b = appending ? std::string() : csvHeader(sweep) + "\n";
    for (std::size_t p = appending ? from : 0; p < to; ++p) {
      a += lines[p];
      b += rows[p];
      std::string().swap(lines[p]);
      std::string().swap(rows[p]);
    }
    next_write = to;
    if (appending) {
      if (jsonl.appendWhole(a, &write_error)) (void)csv.appendWhole(b, &write_error);
      return;
    }
    if (write_first &&
        !replaceFile(fingerprint_path, fingerprintFileText(*write_first), &write_error)) {
      return;
    }
    if (untouched) {  // the files are already what they would be written as
      appending =
          jsonl.open(result.jsonl_path, &write_error) && csv.open(result.csv_path, &write_error);
      return;
    }
    if (!replaceFile(result.jsonl_path, a, &write_error) ||
        !replaceFile(result.csv_path, b, &write_error) ||
        !jsonl.open(result.jsonl_path, &write_error) || !csv.open(result.csv_path, &write_error)) {
      return;
    }
    appending = true;
    if (fingerprint_after_rewrite) {
      // Fresh files (nothing kept): the fingerprint after the old records are gone, so no
      // old record ever stands under the new fingerprint.
      (void)replaceFile(fingerprint_path, fingerprintFileText(FingerprintFile{now, {}}),
                        &write_error);
    }
  };
  flushReady();
  if (!write_error.empty()) {
    result.error = write_error;
    return result;
  }

  // The worlds the runs to do need, each loaded once (read-only afterwards).
  std::vector<WorldState> worlds(sweep.worlds.size());
  for (const std::size_t p : todo)
    worlds[static_cast<std::size_t>(runs[p].world_index)].needed = true;
  for (std::size_t w = 0; w < worlds.size(); ++w) {
    if (worlds[w].needed) prepareWorld(sweep, static_cast<int>(w), &worlds[w]);
  }

  // Workers take the runs to do in order; finished runs are written in run order.
  std::atomic<std::size_t> next{0};
  std::vector<std::atomic<double>> fractions(static_cast<std::size_t>(jobs));
  std::vector<int> current(static_cast<std::size_t>(jobs), -1);
  for (auto& f : fractions) f.store(0.0);
  std::mutex mutex;
  std::condition_variable changed;
  int done = scan.kept;

  const auto stopRequested = [&]() {
    return options.stop != nullptr && options.stop->load(std::memory_order_relaxed);
  };
  auto worker = [&](int slot) {
    for (;;) {
      if (stopRequested()) return;
      {
        std::lock_guard<std::mutex> lock_guard(mutex);
        if (!write_error.empty()) return;  // e.g. disk full: no further run
      }
      const std::size_t t = next.fetch_add(1);
      if (t >= todo.size()) return;
      const std::size_t p = todo[t];
      {
        std::lock_guard<std::mutex> lock_guard(mutex);
        current[static_cast<std::size_t>(slot)] = static_cast<int>(p);
        fractions[static_cast<std::size_t>(slot)].store(0.0);
      }
      const SweepRun& run = runs[p];
      const RunOutcome outcome =
          runOne(sweep, run, worlds[static_cast<std::size_t>(run.world_index)],
                 &fractions[static_cast<std::size_t>(slot)]);
      const RunRecord record = runRecord(sweep, outcome);
      std::string line = runJsonLine(record) + "\n";
      std::string row = csvRow(sweep, record) + "\n";
      std::lock_guard<std::mutex> lock_guard(mutex);
      current[static_cast<std::size_t>(slot)] = -1;
      ++done;
      if (!outcome.error.empty()) ++failed;
      if (outcome.metrics && outcome.metrics->grounded) ++grounded;
      lines[p] = std::move(line);
      rows[p] = std::move(row);
      ready[p] = 1;
      flushReady();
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
    std::unique_lock<std::mutex> lock_guard(mutex);
    const auto interval =
        std::chrono::duration<double>(std::max(0.01, options.progress_interval_s));
    // Until every run is done, or a stop was asked (or a write failed) and the runs under way
    // are done (a worker that took a run just before the stop still finishes it before join()).
    const auto under_way = [&]() {
      return std::count_if(current.begin(), current.end(), [](int c) { return c >= 0; });
    };
    while (done < result.runs && !((stopRequested() || !write_error.empty()) && under_way() == 0)) {
      changed.wait_for(lock_guard, interval);
      if (done < result.runs) report(lock_guard);
    }
    report(lock_guard);
  }
  for (std::thread& t : threads) t.join();
  // The runs done are a prefix of the runs to do, so all are written, unless a dropped
  // record's run stayed undone (stopped first): then the files stay as they were.
  result.done = appending ? static_cast<int>(next_write) : scan.kept;
  result.interrupted = result.done < result.runs;
  result.failed = failed;
  result.grounded = grounded;
  if (!write_error.empty()) result.error = "writing the records: " + write_error;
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
