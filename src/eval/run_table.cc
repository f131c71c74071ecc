// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/eval/run_table.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "trench_finder/mission/output_writers.h"

namespace trench_finder::eval {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// What a member of a record must hold (strictRunFromJson).
enum class Kind {
  kInteger,
  kUnsigned,
  kText,
  kBoolean,
  kNumber,    // a number (integer or not) or null (NaN)
  kTextMap,   // an object of strings
  kStart,     // {north_m, east_m, compass_heading_deg}: numbers
  kLevels,    // {"0.5": t, "0.8": t, "0.9": t}: numbers or null
  kCoverage,  // [[t_h, coverage], ...]: numbers (coverage may be null)
  kNull,
};

const char* kindName(Kind kind) {
  switch (kind) {
    case Kind::kInteger:
      return "an integer";
    case Kind::kUnsigned:
      return "an unsigned integer";
    case Kind::kText:
      return "a string";
    case Kind::kBoolean:
      return "true or false";
    case Kind::kNumber:
      return "a number or null";
    case Kind::kTextMap:
      return "an object of strings";
    case Kind::kStart:
      return "an object {north_m, east_m, compass_heading_deg} of numbers";
    case Kind::kLevels:
      return "an object of the coverage levels' times (numbers or null)";
    case Kind::kCoverage:
      return "an array of [t_h, coverage] pairs of numbers";
    case Kind::kNull:
      return "null";
  }
  return "?";
}

bool isNumber(const mission::Json& v, bool null_ok) {
  return v.is_number() || (null_ok && v.is_null());
}

bool hasKind(const mission::Json& v, Kind kind) {
  switch (kind) {
    case Kind::kInteger:
      return v.is_number_integer();
    case Kind::kUnsigned:
      return v.is_number_unsigned() || (v.is_number_integer() && v.get<std::int64_t>() >= 0);
    case Kind::kText:
      return v.is_string();
    case Kind::kBoolean:
      return v.is_boolean();
    case Kind::kNumber:
      return isNumber(v, true);
    case Kind::kTextMap:
      return v.is_object() &&
             std::all_of(v.begin(), v.end(), [](const mission::Json& e) { return e.is_string(); });
    case Kind::kStart: {
      if (!v.is_object() || v.size() != 3) return false;
      auto it = v.begin();
      for (const char* key : {"north_m", "east_m", "compass_heading_deg"}) {
        if (it.key() != key || !it.value().is_number()) return false;
        ++it;
      }
      return true;
    }
    case Kind::kLevels: {
      if (!v.is_object() || v.size() != kCoverageLevels.size()) return false;
      auto it = v.begin();
      for (const double level : kCoverageLevels) {
        if (it.key() != mission::jsonNumber(level) || !isNumber(it.value(), true)) return false;
        ++it;
      }
      return true;
    }
    case Kind::kCoverage:
      return v.is_array() && std::all_of(v.begin(), v.end(), [](const mission::Json& p) {
               return p.is_array() && p.size() == 2 && isNumber(p[0], false) &&
                      isNumber(p[1], true);
             });
    case Kind::kNull:
      return v.is_null();
  }
  return false;
}

// The members to_json writes for a record like `j` (with or without a start, an error or
// metrics), in order.
std::vector<std::pair<std::string, Kind>> expectedMembers(const mission::Json& j) {
  std::vector<std::pair<std::string, Kind>> m{
      {"run_index", Kind::kInteger},  {"run_id", Kind::kText},
      {"sweep", Kind::kText},         {"world", Kind::kText},
      {"mission_file", Kind::kText},  {"axes", Kind::kTextMap},
      {"overrides", Kind::kTextMap},  {"seed", Kind::kUnsigned},
      {"start_index", Kind::kInteger}};
  if (j.contains("start")) {
    m.emplace_back("start", Kind::kStart);
    m.emplace_back("start_distance_to_contour_m", Kind::kNumber);
  }
  m.emplace_back("duration_s", Kind::kNumber);
  const auto error = j.find("error");
  if (error != j.end() && error->is_string()) {
    m.emplace_back("error", Kind::kText);
    return m;
  }
  for (const mission::MetricEntry& e : mission::metricEntries(mission::Metrics{})) {
    m.emplace_back(e.key, e.value.is_boolean()          ? Kind::kBoolean
                          : e.value.is_number_integer() ? Kind::kInteger
                                                        : Kind::kNumber);
  }
  m.emplace_back("adaptive_behavior", Kind::kText);
  for (const char* key : {"features_lost", "turns", "state_transitions"}) {
    m.emplace_back(key, Kind::kInteger);
  }
  m.emplace_back("time_to_coverage_s", Kind::kLevels);
  m.emplace_back("coverage_over_time", Kind::kCoverage);
  m.emplace_back("error", Kind::kNull);
  return m;
}

// Empty when `j` has exactly the members of expectedMembers(j), else what is wrong.
std::string schemaError(const mission::Json& j) {
  if (!j.is_object()) return "a run record must be a JSON object";
  const std::vector<std::pair<std::string, Kind>> want = expectedMembers(j);
  std::size_t i = 0;
  for (auto it = j.begin(); it != j.end(); ++it, ++i) {
    const std::string& key = it.key();
    if (i >= want.size() || key != want[i].first) {
      const bool known =
          std::any_of(want.begin(), want.end(), [&key](const auto& w) { return w.first == key; });
      if (!known) return "unknown key '" + key + "'";
      if (i < want.size() && !j.contains(want[i].first)) {
        return "key '" + want[i].first + "' missing";
      }
      return "key '" + key + "' out of order" +
             (i < want.size() ? " (expected '" + want[i].first + "' there)" : std::string());
    }
    if (!hasKind(it.value(), want[i].second)) {
      return "key '" + key + "': expected " + kindName(want[i].second) + ", got " +
             std::string(it.value().type_name());
    }
  }
  if (i < want.size()) return "key '" + want[i].first + "' missing";
  return "";
}

}  // namespace

// ---------------------------------------------------------------------------
// Records.
// ---------------------------------------------------------------------------

void to_json(mission::Json& j, const RunRecord& r) {
  j = mission::Json::object();
  j["run_index"] = r.run_index;
  j["run_id"] = r.run_id;
  j["sweep"] = r.sweep;
  j["world"] = r.world;
  j["mission_file"] = r.mission_file;
  mission::Json axes = mission::Json::object();
  for (const auto& [k, v] : r.axes) mission::appendMember(&axes, k, v);
  j["axes"] = std::move(axes);
  mission::Json overrides = mission::Json::object();
  for (const auto& [k, v] : r.overrides) mission::appendMember(&overrides, k, v);
  j["overrides"] = std::move(overrides);
  j["seed"] = r.seed;
  j["start_index"] = r.start_index;
  if (!std::isnan(r.start_north_m)) {
    mission::Json start = mission::Json::object();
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
  for (mission::MetricEntry& e : mission::metricEntries(r.metrics)) j[e.key] = std::move(e.value);
  j["adaptive_behavior"] = r.adaptive_behavior;
  j["features_lost"] = r.features_lost;
  j["turns"] = r.turns;
  j["state_transitions"] = r.state_transitions;
  mission::Json times = mission::Json::object();
  for (const auto& [level, t_s] : r.time_to_coverage_s) times[mission::jsonNumber(level)] = t_s;
  j["time_to_coverage_s"] = std::move(times);
  mission::Json coverage = mission::Json::array();
  for (const mission::CoverageAt& c : r.metrics.coverage_over_time) {
    coverage.push_back(mission::Json::array({c.t_h, c.contour_coverage}));
  }
  j["coverage_over_time"] = std::move(coverage);
  j["error"] = nullptr;
}

void from_json(const mission::Json& j, RunRecord& run) {
  const mission::JsonFields f(j, "a run record must be a JSON object");
  RunRecord r;
  f.integer("run_index", true, &r.run_index);
  f.text("run_id", true, &r.run_id);
  f.text("sweep", true, &r.sweep);
  f.text("world", true, &r.world);
  f.text("mission_file", false, &r.mission_file);
  f.scalarMap("axes", true, &r.axes);
  f.scalarMap("overrides", false, &r.overrides);
  // Any unsigned 64-bit seed (the sweep's seeds are), not only those JsonFields::integer reads.
  const mission::Json* seed = f.get("seed", true);
  if (seed->is_number_unsigned()) {
    r.seed = seed->get<std::uint64_t>();
  } else if (seed->is_number_integer()) {
    mission::JsonFields::fail("seed", "must not be negative");
  } else {
    std::int64_t as_integer = 0;
    f.integer("seed", true, &as_integer);  // throws naming what is wrong
  }
  f.integer("start_index", false, &r.start_index);
  if (const mission::Json* s = f.get("start", false); s != nullptr && !s->is_null()) {
    if (!s->is_object()) mission::JsonFields::fail("start", "expected an object");
    try {
      const mission::JsonFields sf(*s, "");
      sf.number("north_m", false, &r.start_north_m);
      sf.number("east_m", false, &r.start_east_m);
      sf.number("compass_heading_deg", false, &r.start_compass_heading_deg);
    } catch (const mission::JsonRecordError& e) {
      throw mission::JsonRecordError(std::string("in 'start': ") + e.what());
    }
  }
  f.number("start_distance_to_contour_m", false, &r.start_distance_to_contour_m);
  f.number("duration_s", false, &r.duration_s);
  if (const mission::Json* e = f.get("error", true); !e->is_null()) {
    if (!e->is_string()) mission::JsonFields::fail("error", "expected null or a string");
    r.error = e->get<std::string>();
    if (r.error.empty()) r.error = "error";
  }
  if (!r.ok()) {
    run = std::move(r);
    return;
  }

  mission::Metrics& m = r.metrics;
  mission::readMetricScalars(f, &m);
  f.text("adaptive_behavior", false, &r.adaptive_behavior);
  f.integer("features_lost", false, &r.features_lost);
  f.integer("turns", false, &r.turns);
  f.integer("state_transitions", false, &r.state_transitions);

  if (const mission::Json* t = f.get("time_to_coverage_s", false); t != nullptr) {
    if (!t->is_object()) mission::JsonFields::fail("time_to_coverage_s", "expected an object");
    for (auto it = t->begin(); it != t->end(); ++it) {
      const std::string& key = it.key();
      char* end = nullptr;
      const double level = std::strtod(key.c_str(), &end);
      if (key.empty() || *end != '\0' || !std::isfinite(level)) {
        mission::JsonFields::fail("time_to_coverage_s", "level '" + key + "' is not a number");
      }
      const mission::Json& v = it.value();
      if (v.is_null()) {
        r.time_to_coverage_s.emplace_back(level, kInf);
      } else if (v.is_number()) {
        r.time_to_coverage_s.emplace_back(level, v.get<double>());
      } else {
        mission::JsonFields::fail("time_to_coverage_s",
                                  "level '" + key + "': expected a number or null");
      }
    }
  }
  const mission::Json* c = f.get("coverage_over_time", true);
  if (!c->is_array()) mission::JsonFields::fail("coverage_over_time", "expected an array");
  for (std::size_t i = 0; i < c->size(); ++i) {
    const mission::Json& p = (*c)[i];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() ||
        (!p[1].is_number() && !p[1].is_null())) {
      mission::JsonFields::fail("coverage_over_time",
                                "element " + std::to_string(i) + " is not [t_h, coverage]");
    }
    mission::CoverageAt s;
    s.t_h = p[0].get<double>();
    s.contour_coverage = p[1].is_null() ? kNaN : p[1].get<double>();
    if (!m.coverage_over_time.empty() && s.t_h < m.coverage_over_time.back().t_h) {
      mission::JsonFields::fail("coverage_over_time",
                                "times go backwards at element " + std::to_string(i));
    }
    m.coverage_over_time.push_back(s);
  }
  run = std::move(r);
}

bool runFromJson(const mission::Json& value, RunRecord* out, std::string* error) {
  if (out == nullptr) return false;
  try {
    from_json(value, *out);
    return true;
  } catch (const std::exception& e) {  // JsonRecordError, nlohmann::json::exception
    if (error != nullptr) *error = e.what();
    return false;
  }
}

bool strictRunFromJson(const mission::Json& value, RunRecord* out, std::string* error) {
  if (out == nullptr) return false;
  try {
    if (std::string why = schemaError(value); !why.empty()) {
      if (error != nullptr) *error = std::move(why);
      return false;
    }
  } catch (const std::exception& e) {  // not reached: every access above is checked
    if (error != nullptr) *error = e.what();
    return false;
  }
  return runFromJson(value, out, error);
}

std::string runJsonLine(const RunRecord& run) {
  // Exact start: the record reproduces its run (--set start.north_m=... and the search origin).
  return mission::dumpJson(
      mission::Json(run),
      mission::JsonLayout{
          0, mission::JsonNumbers::kSignificant6, {{"start", mission::JsonNumbers::kExact}}});
}

}  // namespace trench_finder::eval
