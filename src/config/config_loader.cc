// Copyright 2026 trench_finder developers. Apache-2.0.
//
// YAML -> TrenchFinderConfig. The YAML layout mirrors the structs of
// core/config.h; the schema below is the one list of accepted keys. Every
// problem is collected (not just the first) as "source:line:column: key:
// message"; core::validate() runs on the result and its errors are placed at
// the line of the offending key when the file has it. yaml-cpp throws; no
// exception leaves the public functions.

#include "trench_finder/config/config_loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "trench_finder/config/config_yaml.h"
#include "trench_finder/core/frames.h"
#include "trench_finder/core/validate.h"

namespace trench_finder::config {
namespace {

// ---------------------------------------------------------------------------
// Messages
// ---------------------------------------------------------------------------

/// Optimal string alignment distance (Levenshtein plus adjacent transposition).
int editDistance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[n][m];
}

constexpr int kMaxSuggestionDistance = 2;

/// The closest of `allowed` within kMaxSuggestionDistance of `word`, or "".
std::string closest(const std::string& word, const std::vector<std::string>& allowed) {
  std::string best;
  int best_d = kMaxSuggestionDistance + 1;
  for (const std::string& a : allowed) {
    const int d = editDistance(word, a);
    if (d < best_d) {
      best_d = d;
      best = a;
    }
  }
  return best;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

/// "unknown <what> 'x'; did you mean 'y'?" or "...; expected one of a, b, c".
std::string unknownMessage(const char* what, const std::string& word,
                           const std::vector<std::string>& allowed) {
  std::string msg = std::string("unknown ") + what + " '" + word + "'";
  const std::string guess = closest(word, allowed);
  if (!guess.empty()) return msg + "; did you mean '" + guess + "'?";
  return msg + "; expected one of: " + joinNames(allowed);
}

bool isQuoted(const YAML::Node& n) { return n.Tag() == "!" || n.Tag() == "tag:yaml.org,2002:str"; }

/// What a node is, for "expected X, got Y".
std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Null:
      return "no value (null)";
    case YAML::NodeType::Scalar:
      return isQuoted(n) ? "the string \"" + n.Scalar() + "\"" : "'" + n.Scalar() + "'";
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

std::string join(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "." + name;
}

// ---------------------------------------------------------------------------
// Scalars (plain YAML 1.2 core-schema numbers; locale-independent)
// ---------------------------------------------------------------------------

bool isDigit(char c) { return c >= '0' && c <= '9'; }

/// [-+]? digits, with at least one digit.
bool isIntegerText(const std::string& s) {
  std::size_t i = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
  if (i == s.size()) return false;
  for (; i < s.size(); ++i) {
    if (!isDigit(s[i])) return false;
  }
  return true;
}

/// [-+]? ( . digits | digits ( . digits? )? ) ( [eE] [-+]? digits )?
bool isDecimalText(const std::string& s) {
  std::size_t i = 0;
  const std::size_t n = s.size();
  if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < n && isDigit(s[i])) ++i, ++digits;
  if (i < n && s[i] == '.') {
    ++i;
    while (i < n && isDigit(s[i])) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t exp_digits = 0;
    while (i < n && isDigit(s[i])) ++i, ++exp_digits;
    if (exp_digits == 0) return false;
  }
  return i == n;
}

/// The text with a leading '+' removed (std::from_chars rejects it).
std::string withoutPlus(const std::string& s) {
  return !s.empty() && s[0] == '+' ? s.substr(1) : s;
}

enum class ParseStatus { kOk, kNotANumber, kOutOfRange };

ParseStatus parseDouble(const std::string& s, double* out) {
  if (s == ".nan" || s == ".NaN" || s == ".NAN") {
    *out = std::numeric_limits<double>::quiet_NaN();
    return ParseStatus::kOk;
  }
  for (const char* inf : {".inf", ".Inf", ".INF"}) {
    if (s == inf || s == std::string("+") + inf) {
      *out = std::numeric_limits<double>::infinity();
      return ParseStatus::kOk;
    }
    if (s == std::string("-") + inf) {
      *out = -std::numeric_limits<double>::infinity();
      return ParseStatus::kOk;
    }
  }
  if (!isDecimalText(s)) return ParseStatus::kNotANumber;
  const std::string t = withoutPlus(s);
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec == std::errc::result_out_of_range) return ParseStatus::kOutOfRange;
  if (ec != std::errc() || ptr != t.data() + t.size()) return ParseStatus::kNotANumber;
  *out = v;
  return ParseStatus::kOk;
}

template <typename T>
ParseStatus parseInteger(const std::string& s, T* out) {
  if (!isIntegerText(s)) return ParseStatus::kNotANumber;
  const std::string t = withoutPlus(s);
  T v{};
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec == std::errc::result_out_of_range) return ParseStatus::kOutOfRange;
  if (ec != std::errc() || ptr != t.data() + t.size()) return ParseStatus::kNotANumber;
  *out = v;
  return ParseStatus::kOk;
}

// ---------------------------------------------------------------------------
// The walker
// ---------------------------------------------------------------------------

class Loader;
/// Reads one key's value. `key` is the dotted path, `mark` the key's position.
using Handler = std::function<void(Loader&, const YAML::Node& value, const std::string& key,
                                   const YAML::Mark&)>;
struct Field {
  std::string name;
  Handler read;
};
using Schema = std::vector<Field>;

class Loader {
 public:
  explicit Loader(std::string source) : source_(std::move(source)) {}

  [[nodiscard]] std::string where(const YAML::Mark& m) const {
    if (m.is_null() || m.line < 0) return source_;
    return source_ + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
  }

  void error(const YAML::Mark& m, const std::string& key, const std::string& message) {
    errors_.push_back(where(m) + ": " + (key.empty() ? std::string("(top level)") : key) + ": " +
                      message);
    if (!key.empty()) failed_keys_.insert(key);
  }
  void fileError(const std::string& message) { errors_.push_back(source_ + ": " + message); }

  /// Walks a map against `schema`. A null node (an empty section) is accepted.
  void readMap(const YAML::Node& node, const std::string& prefix, const YAML::Mark& mark,
               const Schema& schema) {
    if (node.IsNull()) return;
    if (!node.IsMap()) {
      error(mark, prefix, "expected a map, got " + describe(node));
      return;
    }
    std::vector<std::string> allowed;
    allowed.reserve(schema.size());
    for (const Field& f : schema) allowed.push_back(f.name);
    std::map<std::string, YAML::Mark> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      // Copies: the iterator yields a temporary pair of node handles.
      const YAML::Node k = it->first;
      const YAML::Node value = it->second;
      if (!k.IsScalar()) {
        error(k.Mark(), prefix, "a key must be a plain name, got " + describe(k));
        continue;
      }
      const std::string& name = k.Scalar();
      const std::string dotted = join(prefix, name);
      const auto dup = seen.find(name);
      if (dup != seen.end()) {
        error(k.Mark(), dotted,
              "duplicate key (first at line " + std::to_string(dup->second.line + 1) + ")");
        continue;
      }
      seen.emplace(name, k.Mark());
      const auto field = std::find_if(schema.begin(), schema.end(),
                                      [&](const Field& f) { return f.name == name; });
      if (field == schema.end()) {
        error(k.Mark(), dotted, unknownMessage("key", name, allowed));
        continue;
      }
      marks_[dotted] = k.Mark();
      field->read(*this, value, dotted, k.Mark());
    }
  }

  bool scalarFor(const YAML::Node& v, const std::string& key, const YAML::Mark& mark,
                 const char* expected) {
    if (v.IsScalar()) return true;
    error(mark, key, std::string("expected ") + expected + ", got " + describe(v));
    return false;
  }

  bool readDouble(const YAML::Node& v, const std::string& key, const YAML::Mark& mark,
                  double* out) {
    if (!scalarFor(v, key, mark, "a number")) return false;
    if (isQuoted(v)) {
      error(mark, key, "expected a number, got " + describe(v));
      return false;
    }
    switch (parseDouble(v.Scalar(), out)) {
      case ParseStatus::kOk:
        return true;
      case ParseStatus::kOutOfRange:
        error(mark, key, "number " + v.Scalar() + " is out of range");
        return false;
      case ParseStatus::kNotANumber:
        break;
    }
    error(mark, key, "expected a number, got " + describe(v));
    return false;
  }

  template <typename T>
  bool readInteger(const YAML::Node& v, const std::string& key, const YAML::Mark& mark, T* out,
                   const char* expected) {
    if (!scalarFor(v, key, mark, expected)) return false;
    if (isQuoted(v)) {
      error(mark, key, std::string("expected ") + expected + ", got " + describe(v));
      return false;
    }
    switch (parseInteger(v.Scalar(), out)) {
      case ParseStatus::kOk:
        return true;
      case ParseStatus::kOutOfRange:
        error(mark, key, "integer " + v.Scalar() + " is out of range");
        return false;
      case ParseStatus::kNotANumber:
        break;
    }
    error(mark, key, std::string("expected ") + expected + ", got " + describe(v));
    return false;
  }

  /// Validation errors, each at the line of its key (or the nearest enclosing key).
  void addValidationErrors(const std::vector<core::ConfigError>& errors) {
    for (const core::ConfigError& e : errors) {
      if (failed_keys_.count(e.key) != 0) continue;  // already reported as unreadable
      error(markFor(e.key), e.key, e.message);
    }
  }

  [[nodiscard]] const std::vector<std::string>& errors() const { return errors_; }

 private:
  [[nodiscard]] YAML::Mark markFor(std::string key) const {
    while (!key.empty()) {
      const auto it = marks_.find(key);
      if (it != marks_.end()) return it->second;
      const std::size_t dot = key.rfind('.');
      if (dot == std::string::npos) break;
      key.erase(dot);
    }
    return YAML::Mark::null_mark();
  }

  std::string source_;
  std::vector<std::string> errors_;
  std::set<std::string> failed_keys_;
  std::map<std::string, YAML::Mark> marks_;
};

// ---------------------------------------------------------------------------
// Field readers
// ---------------------------------------------------------------------------

Handler number(double* out) {
  return [out](Loader& l, const YAML::Node& v, const std::string& key, const YAML::Mark& m) {
    l.readDouble(v, key, m, out);
  };
}

Handler integer(int* out) {
  return [out](Loader& l, const YAML::Node& v, const std::string& key, const YAML::Mark& m) {
    l.readInteger(v, key, m, out, "an integer");
  };
}

Handler boolean(bool* out) {
  return [out](Loader& l, const YAML::Node& v, const std::string& key, const YAML::Mark& m) {
    if (!l.scalarFor(v, key, m, "true or false")) return;
    const std::string& t = v.Scalar();
    if (!isQuoted(v) && (t == "true" || t == "false")) {
      *out = t == "true";
      return;
    }
    l.error(m, key, "expected true or false, got " + describe(v));
  };
}

Handler unsigned64(std::uint64_t* out) {
  return [out](Loader& l, const YAML::Node& v, const std::string& key, const YAML::Mark& m) {
    l.readInteger(v, key, m, out, "a non-negative integer");
  };
}

template <typename E>
Handler enumeration(E* out, std::vector<std::pair<std::string, E>> names) {
  return [out, names = std::move(names)](Loader& l, const YAML::Node& v, const std::string& key,
                                         const YAML::Mark& m) {
    std::vector<std::string> allowed;
    for (const auto& [name, value] : names) allowed.push_back(name);
    if (!l.scalarFor(v, key, m, ("one of " + joinNames(allowed)).c_str())) return;
    for (const auto& [name, value] : names) {
      if (v.Scalar() == name) {
        *out = value;
        return;
      }
    }
    l.error(m, key, unknownMessage("value", v.Scalar(), allowed));
  };
}

Handler section(Schema schema) {
  return [schema = std::move(schema)](Loader& l, const YAML::Node& v, const std::string& key,
                                      const YAML::Mark& m) { l.readMap(v, key, m, schema); };
}

/// `auto`, or {north_m, east_m} (the paper's notation), both required.
Handler searchOrigin(core::MissionConfig* mission) {
  return [mission](Loader& l, const YAML::Node& v, const std::string& key, const YAML::Mark& m) {
    constexpr const char* kExpected = "'auto' or {north_m: <m>, east_m: <m>}";
    if (v.IsScalar()) {
      if (v.Scalar() == "auto") {
        mission->has_search_origin = false;
        return;
      }
      std::string msg = std::string("expected ") + kExpected + ", got " + describe(v);
      if (editDistance(v.Scalar(), "auto") <= kMaxSuggestionDistance) {
        msg += "; did you mean 'auto'?";
      }
      l.error(m, key, msg);
      return;
    }
    if (!v.IsMap()) {
      l.error(m, key, std::string("expected ") + kExpected + ", got " + describe(v));
      return;
    }
    double north = 0.0;
    double east = 0.0;
    bool has_north = false;
    bool has_east = false;
    const Schema schema{
        {"north_m", [&](Loader& ll, const YAML::Node& vv, const std::string& k,
                        const YAML::Mark& mm) { has_north = ll.readDouble(vv, k, mm, &north); }},
        {"east_m", [&](Loader& ll, const YAML::Node& vv, const std::string& k,
                       const YAML::Mark& mm) { has_east = ll.readDouble(vv, k, mm, &east); }},
    };
    l.readMap(v, key, m, schema);
    if (!v["north_m"]) l.error(m, key, "missing north_m (or write `auto` for the zone centre)");
    if (!v["east_m"]) l.error(m, key, "missing east_m (or write `auto` for the zone centre)");
    if (has_north && has_east) {
      mission->has_search_origin = true;
      mission->search_origin_m = core::fromNorthEast(north, east);
    }
  };
}

/// A list of rows, each a list of ints, flattened row-major; the table must be square.
Handler lookupRanks(std::vector<int>* out) {
  return [out](Loader& l, const YAML::Node& v, const std::string& key, const YAML::Mark& m) {
    out->clear();
    if (v.IsNull()) return;
    constexpr const char* kExpected = "a list of rows, each a list of integers";
    if (!v.IsSequence()) {
      l.error(m, key, std::string("expected ") + kExpected + ", got " + describe(v));
      return;
    }
    const std::size_t rows = v.size();
    std::vector<int> flat;
    bool ok = true;
    for (std::size_t r = 0; r < rows; ++r) {
      const YAML::Node row = v[r];
      const std::string row_key = key + "[" + std::to_string(r) + "]";
      if (!row.IsSequence()) {
        l.error(row.Mark(), row_key, "expected a row (a list of integers), got " + describe(row));
        ok = false;
        continue;
      }
      if (row.size() != rows) {
        l.error(row.Mark(), row_key,
                "row has " + std::to_string(row.size()) +
                    (row.size() == 1 ? " entry" : " entries") + ", expected " +
                    std::to_string(rows) + " (the table must be square: one entry per row)");
        ok = false;
      }
      for (std::size_t c = 0; c < row.size(); ++c) {
        int rank = 0;
        const std::string cell_key = row_key + "[" + std::to_string(c) + "]";
        if (l.readInteger(row[c], cell_key, row[c].Mark(), &rank, "an integer rank")) {
          flat.push_back(rank);
        } else {
          ok = false;
        }
      }
    }
    if (ok) *out = std::move(flat);
  };
}

/// The one list of accepted keys, bound to the fields of `c`.
Schema makeSchema(core::TrenchFinderConfig* c) {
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
  return {
      {"arbiter", section({{"tick_rate_hz", number(&c->arbiter.tick_rate_hz)}})},
      {"sensor", section({
                     {"filter_window_samples", integer(&c->sensor.filter_window_samples)},
                     {"min_valid_altitude_m", number(&c->sensor.min_valid_altitude_m)},
                     {"max_valid_altitude_m", number(&c->sensor.max_valid_altitude_m)},
                     {"max_sample_gap_s", number(&c->sensor.max_sample_gap_s)},
                 })},
      {"detection",
       section({
           {"type", enumeration(&c->detection.type, {{"scalar", DetectionType::kScalar},
                                                     {"gradient", DetectionType::kGradient}})},
           {"mode", enumeration(&c->detection.mode, {{"contour", FeatureMode::kContour},
                                                     {"range", FeatureMode::kRange},
                                                     {"region", FeatureMode::kRegion}})},
           {"threshold", number(&c->detection.threshold)},
           {"dead_band", number(&c->detection.dead_band)},
           {"range_min", number(&c->detection.range_min)},
           {"range_max", number(&c->detection.range_max)},
           {"region_side", enumeration(&c->detection.region_side, {{"above", RegionSide::kAbove},
                                                                   {"below", RegionSide::kBelow}})},
           {"gradient_baseline_m", number(&c->detection.gradient_baseline_m)},
       })},
      {"planner",
       section({
           {"tracking",
            enumeration(&c->planner.tracking, {{"paper", TrackingMode::kPaper},
                                               {"predictive", TrackingMode::kPredictive}})},
           {"predictive",
            section({
                {"history", integer(&c->planner.predictive.history)},
                {"min_spacing_m", number(&c->planner.predictive.min_spacing_m)},
                {"horizon_m", number(&c->planner.predictive.horizon_m)},
                {"overshoot_min_m", number(&c->planner.predictive.overshoot_min_m)},
                {"overshoot_max_m", number(&c->planner.predictive.overshoot_max_m)},
                {"lost_distance_m", number(&c->planner.predictive.lost_distance_m)},
                {"max_jump_m", number(&c->planner.predictive.max_jump_m)},
                {"prune_candidates", boolean(&c->planner.predictive.prune_candidates)},
            })},
           {"adjacency_radius_cells", integer(&c->planner.adjacency_radius_cells)},
           {"method", enumeration(&c->planner.method, {{"lookup", RankingMethod::kLookup},
                                                       {"cost", RankingMethod::kCost}})},
           {"lookup", section({
                          {"frame", enumeration(&c->planner.lookup.frame,
                                                {{"world", LookupFrame::kWorld},
                                                 {"vehicle", LookupFrame::kVehicle}})},
                          {"half_width_cells", integer(&c->planner.lookup.half_width_cells)},
                          {"ranks", lookupRanks(&c->planner.lookup.ranks)},
                      })},
           {"cost_alpha_per_m", number(&c->planner.cost_alpha_per_m)},
           {"cost_beta_per_rad", number(&c->planner.cost_beta_per_rad)},
           {"waypoint_timeout_s", number(&c->planner.waypoint_timeout_s)},
       })},
      {"search",
       section({
           {"mode", enumeration(&c->search.mode, {{"spiral", SearchMode::kSpiral},
                                                  {"lawnmower", SearchMode::kLawnmower},
                                                  {"box", SearchMode::kBox},
                                                  {"wagon_wheel", SearchMode::kWagonWheel},
                                                  {"reactive", SearchMode::kReactive}})},
           {"interval_m", number(&c->search.interval_m)},
           {"feature_size_m", number(&c->search.feature_size_m)},
           {"max_radius_m", number(&c->search.max_radius_m)},
           {"wagon_wheel_spokes", integer(&c->search.wagon_wheel_spokes)},
           {"lookahead_m", number(&c->search.lookahead_m)},
           {"random_seed", unsigned64(&c->search.random_seed)},
           {"seek", enumeration(&c->search.seek, {{"regions", SeekMode::kRegions},
                                                  {"ends_first", SeekMode::kEndsFirst}})},
           {"end_lead_m", number(&c->search.end_lead_m)},
           {"end_lap_m", number(&c->search.end_lap_m)},
           {"end_radius_m", number(&c->search.end_radius_m)},
       })},
      {"survey",
       section({
           {"pattern", enumeration(&c->survey.pattern, {{"none", SurveyPattern::kNone},
                                                        {"spiral", SurveyPattern::kSpiral},
                                                        {"lawnmower", SurveyPattern::kLawnmower}})},
           {"interval_factor", number(&c->survey.interval_factor)},
       })},
      {"mission", section({
                      {"zone", section({
                                   {"west_m", number(&c->mission.zone.west_m)},
                                   {"south_m", number(&c->mission.zone.south_m)},
                                   {"east_m", number(&c->mission.zone.east_m)},
                                   {"north_m", number(&c->mission.zone.north_m)},
                               })},
                      {"search_origin", searchOrigin(&c->mission)},
                      {"vehicle_depth_m", number(&c->mission.vehicle_depth_m)},
                      {"cruise_speed_mps", number(&c->mission.cruise_speed_mps)},
                      {"delay_s", number(&c->mission.delay_s)},
                      {"cell_size_m", number(&c->mission.cell_size_m)},
                      {"follow_pass_distance_m", number(&c->mission.follow_pass_distance_m)},
                      {"arrival_radius_m", number(&c->mission.arrival_radius_m)},
                  })},
      {"safety",
       section({
           {"min_altitude_m", number(&c->safety.min_altitude_m)},
           {"min_altitude_release_m", number(&c->safety.min_altitude_release_m)},
           {"turn_away_hold_s", number(&c->safety.turn_away_hold_s)},
           {"region_margin_m", number(&c->safety.region_margin_m)},
           {"mission_time_limit_s", number(&c->safety.mission_time_limit_s)},
           {"depth_envelope", boolean(&c->safety.depth_envelope)},
           {"learned_shallow", boolean(&c->safety.learned_shallow)},
           {"shoaling_lookahead_s", number(&c->safety.shoaling_lookahead_s)},
           {"min_vehicle_depth_m", number(&c->safety.min_vehicle_depth_m)},
           {"escape", enumeration(&c->safety.escape, {{"retrace", EscapeMode::kRetrace},
                                                      {"reciprocal", EscapeMode::kReciprocal}})},
           {"escape_speed_fraction", number(&c->safety.escape_speed_fraction)},
           {"critical_altitude_fraction", number(&c->safety.critical_altitude_fraction)},
           {"breadcrumb_spacing_m", number(&c->safety.breadcrumb_spacing_m)},
           {"breadcrumb_count", integer(&c->safety.breadcrumb_count)},
           {"on_zone_exhausted",
            enumeration(&c->safety.on_zone_exhausted, {{"hold", ZoneExhaustedAction::kHold},
                                                       {"end", ZoneExhaustedAction::kEnd}})},
       })},
      {"adaptive",
       section({
           {"kind", enumeration(&c->adaptive.kind, {{"trench_finder", BehaviorKind::kTrenchFinder},
                                                    {"reactive", BehaviorKind::kReactive},
                                                    {"sclc", BehaviorKind::kSclc},
                                                    {"lawnmower", BehaviorKind::kLawnmower}})},
           {"reactive", section({
                            {"lost_distance_m", number(&c->adaptive.reactive.lost_distance_m)},
                            {"turn_timeout_s", number(&c->adaptive.reactive.turn_timeout_s)},
                        })},
           {"sclc", section({{"lost_timeout_s", number(&c->adaptive.sclc.lost_timeout_s)}})},
       })},
  };
}

LoadResult load(const YAML::Node& root, const std::string& source_name) {
  LoadResult result;
  Loader loader(source_name);
  if (!root.IsDefined()) {
    loader.fileError("no configuration: the node is undefined (section missing?)");
  } else if (!root.IsNull() && !root.IsMap()) {
    loader.error(root.Mark(), "", "expected a map of sections, got " + describe(root));
  } else {
    const Schema schema = makeSchema(&result.config);
    loader.readMap(root, "", root.Mark(), schema);
    loader.addValidationErrors(core::validate(result.config));
  }
  result.errors = loader.errors();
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

bool loadYamlFile(const std::string& path, YAML::Node* out, std::string* error) {
  try {
    std::error_code ec;
    std::ifstream in(path);
    if (std::filesystem::is_directory(path, ec) || !in) {
      *error = path + ": cannot open file";
      return false;
    }
    *out = YAML::Load(in);
    return true;
  } catch (const YAML::ParserException& e) {
    *error = syntaxError(path, e);
  } catch (const std::exception& e) {
    *error = path + ": cannot read file: " + e.what();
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
  const fs::path p(written);
  if (p.is_absolute()) return p.string();
  const fs::path beside = fs::path(file).parent_path() / p;
  for (const fs::path& c :
       {beside, fs::path(TRENCH_FINDER_SOURCE_DIR) / p, fs::current_path() / p}) {
    if (fs::exists(c)) return c.lexically_normal().string();
  }
  return beside.lexically_normal().string();
}

bool loadYamlMapFile(const std::string& path, const std::string& what, YAML::Node* out,
                     std::string* error) {
  if (!loadYamlFile(path, out, error)) return false;
  if (out->IsMap()) return true;
  *error = path + ": a " + what + " must be a YAML map";
  return false;
}

LoadResult loadConfigNode(const YAML::Node& node, const std::string& source_name) {
  try {
    return load(node, source_name);
  } catch (const std::exception& e) {
    return failure(source_name + ": cannot load configuration: " + e.what());
  } catch (...) {
    return failure(source_name + ": cannot load configuration: unknown error");
  }
}

LoadResult loadConfigString(const std::string& yaml, const std::string& source_name) {
  try {
    const YAML::Node root = YAML::Load(yaml);
    return load(root, source_name);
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
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) return failure(path + ": cannot open file");
    std::ifstream in(path, std::ios::binary);
    if (!in.is_open()) return failure(path + ": cannot open file");
    std::ostringstream text;
    if (in.peek() != std::ifstream::traits_type::eof()) text << in.rdbuf();  // empty file: defaults
    if (in.bad() || text.bad()) return failure(path + ": cannot read file");
    return loadConfigString(text.str(), path);
  } catch (const std::exception& e) {
    return failure(path + ": cannot load configuration: " + e.what());
  } catch (...) {
    return failure(path + ": cannot load configuration: unknown error");
  }
}

}  // namespace trench_finder::config
