// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/run_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <unordered_map>

#include "trench_finder/mission/output_writers.h"

namespace trench_finder::mission {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kMaxErrors = 20;
constexpr std::size_t kMaxGridPoints = 2001;

double sampleCoverageTime(const RunRecord& r, double level) {
  const auto& c = r.metrics.coverage_over_time;
  if (c.empty()) return kNaN;
  for (const CoverageAt& s : c) {
    if (s.contour_coverage >= level) return s.t_h * 3600.0;
  }
  return kInf;
}

Quartiles quartilesOfSorted(const std::vector<double>& sorted);

double quantileOfSorted(const std::vector<double>& x, double p) {
  if (x.empty() || !(p >= 0.0 && p <= 1.0)) return kNaN;
  const double h = (static_cast<double>(x.size()) - 1.0) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const double frac = h - static_cast<double>(lo);
  if (lo + 1 >= x.size() || frac == 0.0) return x[lo];
  const double a = x[lo];
  const double b = x[lo + 1];
  if (std::isinf(a) || std::isinf(b)) return a == b ? a : (std::isinf(b) ? b : a);
  return a + frac * (b - a);
}

std::vector<double> sortedFinite(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double d) { return std::isnan(d); }), v.end());
  std::sort(v.begin(), v.end());
  return v;
}

Quartiles quartilesOfSorted(const std::vector<double>& sorted) {
  Quartiles q;
  q.n = static_cast<int>(sorted.size());
  if (sorted.empty()) return q;
  q.q1 = quantileOfSorted(sorted, 0.25);
  q.median = quantileOfSorted(sorted, 0.5);
  q.q3 = quantileOfSorted(sorted, 0.75);
  return q;
}

}  // namespace

// ---------------------------------------------------------------------------
// Records.
// ---------------------------------------------------------------------------

std::string RunRecord::axis(const std::string& name) const {
  for (const auto& [k, v] : axes) {
    if (k == name) return v;
  }
  return "";
}

std::string RunRecord::behavior() const {
  const std::string a = axis("behavior");
  if (!a.empty()) return a;
  if (adaptive_behavior == "reactive_baseline") return "reactive";
  if (adaptive_behavior == "sclc_baseline") return "sclc";
  if (adaptive_behavior == "lawnmower_survey") return "lawnmower";
  if (!adaptive_behavior.empty()) return adaptive_behavior;
  return "unknown";
}

bool RunRecord::detected() const { return std::isfinite(firstDetection_s()); }

double RunRecord::firstDetection_s() const {
  const double t = metrics.time_to_first_detection_s;
  if (!ok() || !std::isfinite(t) || t < 0.0) return kInf;
  return t;
}

double RunRecord::timeToCoverage_s(double level) const {
  if (!ok()) return kInf;
  for (const auto& [l, t] : time_to_coverage_s) {
    if (std::abs(l - level) < 1e-9) return t;
  }
  return sampleCoverageTime(*this, level);
}

double RunRecord::coverageAt(double t_h) const {
  const auto& c = metrics.coverage_over_time;
  if (!ok() || c.empty() || !std::isfinite(t_h)) return kNaN;
  double limit_h = c.back().t_h;
  if (std::isfinite(duration_s)) {
    limit_h = duration_s / 3600.0;
  } else if (metrics.grounded) {
    limit_h = kInf;
  }
  if (t_h > limit_h + 1e-6) return kNaN;
  double v = 0.0;
  for (const CoverageAt& s : c) {
    if (s.t_h > t_h + 1e-9) break;
    v = s.contour_coverage;
  }
  return v;
}

void to_json(Json& j, const RunRecord& r) {
  j = Json::object();
  j["run_index"] = r.run_index;
  j["run_id"] = r.run_id;
  j["sweep"] = r.sweep;
  j["world"] = r.world;
  j["mission_file"] = r.mission_file;
  Json axes = Json::object();
  for (const auto& [k, v] : r.axes) appendMember(&axes, k, v);
  j["axes"] = std::move(axes);
  Json overrides = Json::object();
  for (const auto& [k, v] : r.overrides) appendMember(&overrides, k, v);
  j["overrides"] = std::move(overrides);
  j["seed"] = r.seed;
  j["start_index"] = r.start_index;
  if (!std::isnan(r.start_north_m)) {
    Json start = Json::object();
    start["north_m"] = r.start_north_m;
    start["east_m"] = r.start_east_m;
    start["compass_heading_deg"] = r.start_compass_heading_deg;
    j["start"] = std::move(start);
    j["start_distance_to_contour_m"] = r.start_distance_to_contour_m;
  }
  j["duration_s"] = r.duration_s;
  if (!r.ok()) {
    j["error"] = r.error;
    return;
  }
  for (MetricEntry& e : metricEntries(r.metrics)) j[e.key] = std::move(e.value);
  j["adaptive_behavior"] = r.adaptive_behavior;
  j["features_lost"] = r.features_lost;
  j["turns"] = r.turns;
  j["state_transitions"] = r.state_transitions;
  Json times = Json::object();
  for (const auto& [level, t_s] : r.time_to_coverage_s) times[jsonNumber(level)] = t_s;
  j["time_to_coverage_s"] = std::move(times);
  Json coverage = Json::array();
  for (const CoverageAt& c : r.metrics.coverage_over_time) {
    coverage.push_back(Json::array({c.t_h, c.contour_coverage}));
  }
  j["coverage_over_time"] = std::move(coverage);
  j["error"] = nullptr;
}

void from_json(const Json& j, RunRecord& run) {
  const JsonFields f(j, "a run record must be a JSON object");
  RunRecord r;
  f.integer("run_index", true, &r.run_index);
  f.text("run_id", true, &r.run_id);
  f.text("sweep", true, &r.sweep);
  f.text("world", true, &r.world);
  f.text("mission_file", false, &r.mission_file);
  f.scalarMap("axes", true, &r.axes);
  f.scalarMap("overrides", false, &r.overrides);
  std::int64_t seed = 0;
  f.integer("seed", true, &seed);
  if (seed < 0) JsonFields::fail("seed", "must not be negative");
  r.seed = static_cast<std::uint64_t>(seed);
  f.integer("start_index", false, &r.start_index);
  if (const Json* s = f.get("start", false); s != nullptr && !s->is_null()) {
    if (!s->is_object()) JsonFields::fail("start", "expected an object");
    try {
      const JsonFields sf(*s, "");
      sf.number("north_m", false, &r.start_north_m);
      sf.number("east_m", false, &r.start_east_m);
      sf.number("compass_heading_deg", false, &r.start_compass_heading_deg);
    } catch (const JsonRecordError& e) {
      throw JsonRecordError(std::string("in 'start': ") + e.what());
    }
  }
  f.number("start_distance_to_contour_m", false, &r.start_distance_to_contour_m);
  f.number("duration_s", false, &r.duration_s);
  if (const Json* e = f.get("error", true); !e->is_null()) {
    if (!e->is_string()) JsonFields::fail("error", "expected null or a string");
    r.error = e->get<std::string>();
    if (r.error.empty()) r.error = "error";
  }
  if (!r.ok()) {
    run = std::move(r);
    return;
  }

  Metrics& m = r.metrics;
  readMetricScalars(f, &m);
  f.text("adaptive_behavior", false, &r.adaptive_behavior);
  f.integer("features_lost", false, &r.features_lost);
  f.integer("turns", false, &r.turns);
  f.integer("state_transitions", false, &r.state_transitions);

  if (const Json* t = f.get("time_to_coverage_s", false); t != nullptr) {
    if (!t->is_object()) JsonFields::fail("time_to_coverage_s", "expected an object");
    for (auto it = t->begin(); it != t->end(); ++it) {
      const std::string& key = it.key();
      char* end = nullptr;
      const double level = std::strtod(key.c_str(), &end);
      if (key.empty() || *end != '\0' || !std::isfinite(level)) {
        JsonFields::fail("time_to_coverage_s", "level '" + key + "' is not a number");
      }
      const Json& v = it.value();
      if (v.is_null()) {
        r.time_to_coverage_s.emplace_back(level, kInf);
      } else if (v.is_number()) {
        r.time_to_coverage_s.emplace_back(level, v.get<double>());
      } else {
        JsonFields::fail("time_to_coverage_s", "level '" + key + "': expected a number or null");
      }
    }
  }
  const Json* c = f.get("coverage_over_time", true);
  if (!c->is_array()) JsonFields::fail("coverage_over_time", "expected an array");
  for (std::size_t i = 0; i < c->size(); ++i) {
    const Json& p = (*c)[i];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() ||
        (!p[1].is_number() && !p[1].is_null())) {
      JsonFields::fail("coverage_over_time",
                       "element " + std::to_string(i) + " is not [t_h, coverage]");
    }
    CoverageAt s;
    s.t_h = p[0].get<double>();
    s.contour_coverage = p[1].is_null() ? kNaN : p[1].get<double>();
    if (!m.coverage_over_time.empty() && s.t_h < m.coverage_over_time.back().t_h) {
      JsonFields::fail("coverage_over_time", "times go backwards at element " + std::to_string(i));
    }
    m.coverage_over_time.push_back(s);
  }
  run = std::move(r);
}

bool runFromJson(const Json& value, RunRecord* out, std::string* error) {
  if (out == nullptr) return false;
  try {
    from_json(value, *out);
    return true;
  } catch (const std::exception& e) {  // JsonRecordError, nlohmann::json::exception
    if (error != nullptr) *error = e.what();
    return false;
  }
}

std::string runJsonLine(const RunRecord& run) {
  // Exact start: the record reproduces its run (--set start.north_m=... and the search origin).
  return dumpJson(Json(run),
                  JsonLayout{0, JsonNumbers::kSignificant6, {{"start", JsonNumbers::kExact}}});
}

bool readRunsJsonl(const std::string& path, std::vector<RunRecord>* out,
                   std::vector<std::string>* errors) {
  std::vector<std::string> local;
  std::vector<std::string>& errs = errors != nullptr ? *errors : local;
  const std::size_t before = errs.size();
  std::size_t bad_lines = 0;
  auto report = [&](const std::string& m) {
    ++bad_lines;
    if (bad_lines <= kMaxErrors) errs.push_back(m);
  };
  try {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      errs.push_back(path + ": cannot open");
      return false;
    }
    std::string line;
    long number = 0;
    while (std::getline(in, line)) {
      ++number;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.find_first_not_of(" \t") == std::string::npos) continue;
      const std::string where = path + ":" + std::to_string(number);
      Json v;
      std::string e;
      if (!parseJson(line, &v, &e)) {
        report(where + ":" + e.substr(4));  // "col N: m" -> "path:line:N: m"
        continue;
      }
      RunRecord r;
      if (!runFromJson(v, &r, &e)) {
        report(where + ": " + e);
        continue;
      }
      r.source = where;
      if (out != nullptr) out->push_back(std::move(r));
    }
    if (in.bad()) {
      errs.push_back(path + ": read error");
      return false;
    }
  } catch (const std::exception& e) {
    errs.push_back(path + ": " + e.what());
    return false;
  }
  if (bad_lines > kMaxErrors) {
    errs.push_back(path + ": ... " + std::to_string(bad_lines - kMaxErrors) +
                   " more malformed lines");
  }
  return errs.size() == before;
}

// ---------------------------------------------------------------------------
// Statistics.
// ---------------------------------------------------------------------------

double quantile(std::vector<double> values, double p) {
  return quantileOfSorted(sortedFinite(std::move(values)), p);
}

Quartiles quartiles(std::vector<double> values) {
  return quartilesOfSorted(sortedFinite(std::move(values)));
}

bool trackingSuccess(const RunRecord& run) {
  if (!run.ok() || !run.detected()) return false;
  const double t = run.timeToCoverage_s(kTrackingCoverage);
  return std::isfinite(t) && t - run.firstDetection_s() <= kTrackingWindow_s + 1e-6;
}

bool trackingCensored(const RunRecord& run) {
  if (!run.ok() || !run.detected() || trackingSuccess(run) || run.metrics.grounded) return false;
  return std::isfinite(run.duration_s) &&
         run.duration_s - run.firstDetection_s() < kTrackingWindow_s - 1e-6;
}

Rate trackingSuccessRate(const RunSet& runs) {
  Rate r;
  for (const RunRecord* run : runs) {
    ++r.total;
    if (trackingSuccess(*run)) ++r.successes;
  }
  return r;
}

Rate searchSuccessRate(const RunSet& runs) {
  Rate r;
  for (const RunRecord* run : runs) {
    ++r.total;
    if (run->ok() && run->detected()) ++r.successes;
  }
  return r;
}

TimeToStats timeToCoverage(const RunSet& runs, double level) {
  TimeToStats s;
  std::vector<double> t;
  for (const RunRecord* run : runs) {
    if (!run->ok()) continue;
    const double v = run->timeToCoverage_s(level);
    if (std::isnan(v)) continue;
    ++s.runs;
    if (std::isfinite(v)) ++s.reached;
    t.push_back(v);
  }
  s.quartiles_s = quartiles(std::move(t));
  return s;
}

TimeToStats timeToCoverageAfterDetection(const RunSet& runs, double level) {
  TimeToStats s;
  std::vector<double> t;
  for (const RunRecord* run : runs) {
    if (!run->ok() || !run->detected()) continue;
    const double v = run->timeToCoverage_s(level);
    if (std::isnan(v)) continue;
    ++s.runs;
    if (std::isfinite(v)) ++s.reached;
    t.push_back(std::isfinite(v) ? std::max(0.0, v - run->firstDetection_s()) : kInf);
  }
  s.quartiles_s = quartiles(std::move(t));
  return s;
}

Quartiles metricQuartiles(const RunSet& runs,
                          const std::function<double(const RunRecord&)>& metric) {
  std::vector<double> v;
  for (const RunRecord* run : runs) {
    if (run->ok()) v.push_back(metric(*run));
  }
  return quartiles(std::move(v));
}

Quartiles coverageQuartilesAt(const RunSet& runs, double t_h) {
  return metricQuartiles(runs, [t_h](const RunRecord& r) { return r.coverageAt(t_h); });
}

Quartiles coverageAfterDetection(const RunSet& runs, double dt_h) {
  return metricQuartiles(runs, [dt_h](const RunRecord& r) {
    if (!r.detected()) return kNaN;
    return r.coverageAt(r.firstDetection_s() / 3600.0 + dt_h);
  });
}

namespace {
QuantileCurve curveOf(const std::vector<double>& t_h, const std::function<Quartiles(double)>& at) {
  QuantileCurve c;
  for (const double t : t_h) {
    const Quartiles q = at(t);
    c.t_h.push_back(t);
    c.q1.push_back(q.q1);
    c.median.push_back(q.median);
    c.q3.push_back(q.q3);
    c.n.push_back(q.n);
  }
  return c;
}
}  // namespace

QuantileCurve coverageCurve(const RunSet& runs, const std::vector<double>& t_h) {
  return curveOf(t_h, [&runs](double t) { return coverageQuartilesAt(runs, t); });
}

QuantileCurve coverageCurveAfterDetection(const RunSet& runs, const std::vector<double>& dt_h) {
  return curveOf(dt_h, [&runs](double t) { return coverageAfterDetection(runs, t); });
}

std::vector<double> timeGrid(double end_h, double step_h) {
  std::vector<double> g;
  if (!std::isfinite(end_h) || !std::isfinite(step_h) || end_h < 0.0 || step_h <= 0.0) return g;
  step_h = std::max(step_h, end_h / static_cast<double>(kMaxGridPoints - 1));
  for (std::size_t k = 0; k < kMaxGridPoints; ++k) {
    const double t = static_cast<double>(k) * step_h;
    if (t > end_h + 1e-9) break;
    g.push_back(t);
  }
  return g;
}

// ---------------------------------------------------------------------------
// Grouping.
// ---------------------------------------------------------------------------

std::vector<RunGroup> groupBy(const RunSet& runs,
                              const std::function<std::string(const RunRecord&)>& key) {
  std::vector<RunGroup> groups;
  std::unordered_map<std::string, std::size_t> index;
  for (const RunRecord* run : runs) {
    const std::string k = key(*run);
    auto it = index.find(k);
    if (it == index.end()) {
      it = index.emplace(k, groups.size()).first;
      groups.push_back({k, {}});
    }
    groups[it->second].runs.push_back(run);
  }
  return groups;
}

RunSet allRuns(const std::vector<RunRecord>& runs) {
  RunSet s;
  s.reserve(runs.size());
  for (const RunRecord& r : runs) s.push_back(&r);
  return s;
}

RunSet filterRuns(const RunSet& runs, const std::function<bool(const RunRecord&)>& keep) {
  RunSet s;
  for (const RunRecord* r : runs) {
    if (keep(*r)) s.push_back(r);
  }
  return s;
}

std::vector<std::string> axisNames(const RunSet& runs) {
  std::vector<std::string> names;
  for (const RunRecord* r : runs) {
    for (const auto& [k, v] : r->axes) {
      if (std::find(names.begin(), names.end(), k) == names.end()) names.push_back(k);
    }
  }
  return names;
}

}  // namespace trench_finder::mission
