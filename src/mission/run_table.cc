// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/run_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <unordered_map>

namespace trench_finder::mission {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kMaxDepth = 64;
constexpr std::size_t kMaxErrors = 20;
constexpr std::size_t kMaxGridPoints = 2001;

// ---------------------------------------------------------------------------
// JSON parser.
// ---------------------------------------------------------------------------

class Parser {
 public:
  explicit Parser(const std::string& text) : s_(text) {}

  bool parse(JsonValue* out, std::string* error) {
    skipSpace();
    if (!value(out, 0)) return fail(error);
    skipSpace();
    if (pos_ != s_.size()) {
      message_ = "unexpected text after the value";
      return fail(error);
    }
    return true;
  }

 private:
  bool fail(std::string* error) const {
    if (error != nullptr) *error = "col " + std::to_string(pos_ + 1) + ": " + message_;
    return false;
  }
  bool bad(const std::string& m) {
    message_ = m;
    return false;
  }
  [[nodiscard]] bool atEnd() const { return pos_ >= s_.size(); }
  [[nodiscard]] char peek() const { return atEnd() ? '\0' : s_[pos_]; }

  void skipSpace() {
    while (!atEnd() &&
           (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r')) {
      ++pos_;
    }
  }

  bool literal(const char* word, JsonValue* out, JsonValue::Type type, bool b) {
    const std::string w(word);
    if (s_.compare(pos_, w.size(), w) != 0) return bad("invalid literal");
    pos_ += w.size();
    out->type = type;
    out->boolean = b;
    return true;
  }

  bool value(JsonValue* out, int depth) {
    if (depth > kMaxDepth) return bad("nesting deeper than 64");
    *out = JsonValue{};
    switch (peek()) {
      case '{':
        return object(out, depth);
      case '[':
        return array(out, depth);
      case '"':
        out->type = JsonValue::Type::kString;
        return string(&out->text);
      case 't':
        return literal("true", out, JsonValue::Type::kBool, true);
      case 'f':
        return literal("false", out, JsonValue::Type::kBool, false);
      case 'n':
        return literal("null", out, JsonValue::Type::kNull, false);
      case '\0':
        if (atEnd()) return bad("unexpected end of line");
        return bad("unexpected character");
      default:
        if (peek() == '-' || (peek() >= '0' && peek() <= '9')) return number(out);
        if (peek() == 'N' || peek() == 'I') return bad("NaN / Infinity are not JSON (use null)");
        return bad(std::string("unexpected character '") + peek() + "'");
    }
  }

  bool object(JsonValue* out, int depth) {
    out->type = JsonValue::Type::kObject;
    ++pos_;  // {
    skipSpace();
    if (peek() == '}') {
      ++pos_;
      return true;
    }
    while (true) {
      skipSpace();
      if (peek() != '"') {
        return bad(atEnd() ? "unterminated object" : "expected a member name in double quotes");
      }
      std::string key;
      if (!string(&key)) return false;
      skipSpace();
      if (peek() != ':') return bad("expected ':' after the member name");
      ++pos_;
      skipSpace();
      JsonValue v;
      if (!value(&v, depth + 1)) return false;
      out->keys.push_back(std::move(key));
      out->items.push_back(std::move(v));
      skipSpace();
      if (peek() == ',') {
        ++pos_;
        skipSpace();
        if (peek() == '}') return bad("trailing comma in an object");
        continue;
      }
      if (peek() == '}') {
        ++pos_;
        return true;
      }
      return bad(atEnd() ? "unterminated object" : "expected ',' or '}' in an object");
    }
  }

  bool array(JsonValue* out, int depth) {
    out->type = JsonValue::Type::kArray;
    ++pos_;  // [
    skipSpace();
    if (peek() == ']') {
      ++pos_;
      return true;
    }
    while (true) {
      skipSpace();
      JsonValue v;
      if (!value(&v, depth + 1)) return false;
      out->items.push_back(std::move(v));
      skipSpace();
      if (peek() == ',') {
        ++pos_;
        skipSpace();
        if (peek() == ']') return bad("trailing comma in an array");
        continue;
      }
      if (peek() == ']') {
        ++pos_;
        return true;
      }
      return bad(atEnd() ? "unterminated array" : "expected ',' or ']' in an array");
    }
  }

  static int hexDigit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  }

  bool hex4(unsigned* out) {
    if (pos_ + 4 > s_.size()) return bad("truncated \\u escape");
    unsigned v = 0;
    for (int i = 0; i < 4; ++i) {
      const int d = hexDigit(s_[pos_ + static_cast<std::size_t>(i)]);
      if (d < 0) return bad("invalid \\u escape");
      v = v * 16 + static_cast<unsigned>(d);
    }
    pos_ += 4;
    *out = v;
    return true;
  }

  static void appendUtf8(unsigned cp, std::string* out) {
    if (cp < 0x80) {
      *out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      *out += static_cast<char>(0xC0 | (cp >> 6));
      *out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      *out += static_cast<char>(0xE0 | (cp >> 12));
      *out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      *out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      *out += static_cast<char>(0xF0 | (cp >> 18));
      *out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      *out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      *out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  bool string(std::string* out) {
    ++pos_;  // "
    out->clear();
    while (true) {
      if (atEnd()) return bad("unterminated string");
      const char c = s_[pos_];
      if (c == '"') {
        ++pos_;
        return true;
      }
      if (static_cast<unsigned char>(c) < 0x20) return bad("control character in a string");
      if (c != '\\') {
        *out += c;
        ++pos_;
        continue;
      }
      ++pos_;
      if (atEnd()) return bad("unterminated string");
      const char e = s_[pos_++];
      switch (e) {
        case '"':
        case '\\':
        case '/':
          *out += e;
          break;
        case 'b':
          *out += '\b';
          break;
        case 'f':
          *out += '\f';
          break;
        case 'n':
          *out += '\n';
          break;
        case 'r':
          *out += '\r';
          break;
        case 't':
          *out += '\t';
          break;
        case 'u': {
          unsigned cp = 0;
          if (!hex4(&cp)) return false;
          if (cp >= 0xD800 && cp <= 0xDBFF) {
            if (s_.compare(pos_, 2, "\\u") != 0) return bad("unpaired surrogate in \\u escape");
            pos_ += 2;
            unsigned low = 0;
            if (!hex4(&low)) return false;
            if (low < 0xDC00 || low > 0xDFFF) return bad("unpaired surrogate in \\u escape");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
          } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
            return bad("unpaired surrogate in \\u escape");
          }
          appendUtf8(cp, out);
          break;
        }
        default:
          --pos_;
          return bad(std::string("invalid escape '\\") + e + "'");
      }
    }
  }

  bool number(JsonValue* out) {
    const std::size_t start = pos_;
    bool integral = true;
    if (peek() == '-') ++pos_;
    if (peek() == '0') {
      ++pos_;
    } else if (peek() >= '1' && peek() <= '9') {
      while (peek() >= '0' && peek() <= '9') ++pos_;
    } else {
      return bad("invalid number");
    }
    if (peek() == '.') {
      integral = false;
      ++pos_;
      if (!(peek() >= '0' && peek() <= '9'))
        return bad("invalid number (digit expected after '.')");
      while (peek() >= '0' && peek() <= '9') ++pos_;
    }
    if (peek() == 'e' || peek() == 'E') {
      integral = false;
      ++pos_;
      if (peek() == '+' || peek() == '-') ++pos_;
      if (!(peek() >= '0' && peek() <= '9')) return bad("invalid number (exponent digits)");
      while (peek() >= '0' && peek() <= '9') ++pos_;
    }
    const std::string t = s_.substr(start, pos_ - start);
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end != t.c_str() + t.size()) {
      pos_ = start;
      return bad("invalid number");
    }
    out->type = JsonValue::Type::kNumber;
    out->number = v;
    out->integral = integral;
    return true;
  }

  const std::string& s_;
  std::size_t pos_ = 0;
  std::string message_ = "syntax error";
};

// ---------------------------------------------------------------------------
// Record fields.
// ---------------------------------------------------------------------------

class Fields {
 public:
  Fields(const JsonValue& obj, std::string* error) : obj_(obj), error_(error) {}

  bool bad(const std::string& key, const std::string& m) {
    if (ok_ && error_ != nullptr) *error_ = "key '" + key + "': " + m;
    ok_ = false;
    return false;
  }
  [[nodiscard]] bool ok() const { return ok_; }

  const JsonValue* get(const std::string& key, bool required) {
    const JsonValue* v = obj_.find(key);
    if (v == nullptr && required) bad(key, "missing");
    return v;
  }

  // Number or null (NaN).
  void number(const std::string& key, bool required, double* out) {
    const JsonValue* v = get(key, required);
    if (v == nullptr) return;
    if (v->isNull()) {
      *out = kNaN;
    } else if (v->type == JsonValue::Type::kNumber) {
      *out = v->number;
    } else {
      bad(key, "expected a number or null");
    }
  }

  void integer(const std::string& key, bool required, std::int64_t* out) {
    const JsonValue* v = get(key, required);
    if (v == nullptr) return;
    if (v->type != JsonValue::Type::kNumber || !v->integral || std::abs(v->number) > 9.0e15) {
      bad(key, "expected an integer");
      return;
    }
    *out = static_cast<std::int64_t>(v->number);
  }

  void count(const std::string& key, bool required, int* out) {
    std::int64_t v = *out;
    integer(key, required, &v);
    *out = static_cast<int>(v);
  }

  void text(const std::string& key, bool required, std::string* out) {
    const JsonValue* v = get(key, required);
    if (v == nullptr) return;
    if (v->type != JsonValue::Type::kString) {
      bad(key, "expected a string");
      return;
    }
    *out = v->text;
  }

  void boolean(const std::string& key, bool required, bool* out) {
    const JsonValue* v = get(key, required);
    if (v == nullptr) return;
    if (v->type != JsonValue::Type::kBool) {
      bad(key, "expected true or false");
      return;
    }
    *out = v->boolean;
  }

  // Object of scalars, values as text.
  void stringMap(const std::string& key, bool required,
                 std::vector<std::pair<std::string, std::string>>* out) {
    const JsonValue* v = get(key, required);
    if (v == nullptr) return;
    if (v->type != JsonValue::Type::kObject) {
      bad(key, "expected an object");
      return;
    }
    out->clear();
    for (std::size_t i = 0; i < v->keys.size(); ++i) {
      const JsonValue& item = v->items[i];
      std::string s;
      switch (item.type) {
        case JsonValue::Type::kString:
          s = item.text;
          break;
        case JsonValue::Type::kNumber: {
          char buf[64];
          std::snprintf(buf, sizeof(buf), "%.10g", item.number);
          s = buf;
          break;
        }
        case JsonValue::Type::kBool:
          s = item.boolean ? "true" : "false";
          break;
        case JsonValue::Type::kNull:
          s = "null";
          break;
        default:
          bad(key, "member '" + v->keys[i] + "' is not a string, number, bool or null");
          return;
      }
      out->emplace_back(v->keys[i], s);
    }
  }

 private:
  const JsonValue& obj_;
  std::string* error_;
  bool ok_ = true;
};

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
// JSON.
// ---------------------------------------------------------------------------

const JsonValue* JsonValue::find(const std::string& key) const {
  if (type != Type::kObject) return nullptr;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (keys[i] == key) return &items[i];
  }
  return nullptr;
}

bool parseJson(const std::string& text, JsonValue* out, std::string* error) {
  if (out == nullptr) return false;
  try {
    Parser p(text);
    return p.parse(out, error);
  } catch (const std::exception& e) {  // allocation failure
    if (error != nullptr) *error = std::string("cannot parse: ") + e.what();
    return false;
  }
}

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

bool runFromJson(const JsonValue& value, RunRecord* out, std::string* error) {
  if (out == nullptr) return false;
  if (value.type != JsonValue::Type::kObject) {
    if (error != nullptr) *error = "a run record must be a JSON object";
    return false;
  }
  RunRecord r;
  Fields f(value, error);
  f.integer("run_index", true, &r.run_index);
  f.text("run_id", true, &r.run_id);
  f.text("sweep", true, &r.sweep);
  f.text("world", true, &r.world);
  f.text("mission_file", false, &r.mission_file);
  f.stringMap("axes", true, &r.axes);
  f.stringMap("overrides", false, &r.overrides);
  std::int64_t seed = 0;
  f.integer("seed", true, &seed);
  if (f.ok() && seed < 0) f.bad("seed", "must not be negative");
  r.seed = static_cast<std::uint64_t>(seed);
  f.integer("start_index", false, &r.start_index);
  if (const JsonValue* s = f.get("start", false); s != nullptr && !s->isNull()) {
    if (s->type != JsonValue::Type::kObject) {
      f.bad("start", "expected an object");
    } else {
      Fields sf(*s, error);
      sf.number("north_m", false, &r.start_north_m);
      sf.number("east_m", false, &r.start_east_m);
      sf.number("compass_heading_deg", false, &r.start_compass_heading_deg);
      if (!sf.ok()) {
        if (error != nullptr) *error = "in 'start': " + *error;
        return false;
      }
    }
  }
  f.number("start_distance_to_contour_m", false, &r.start_distance_to_contour_m);
  f.number("duration_s", false, &r.duration_s);
  if (const JsonValue* e = f.get("error", true); e != nullptr && !e->isNull()) {
    if (e->type != JsonValue::Type::kString) {
      f.bad("error", "expected null or a string");
    } else {
      r.error = e->text.empty() ? "error" : e->text;
    }
  }
  if (!f.ok()) return false;
  if (!r.ok()) {
    *out = std::move(r);
    return true;
  }

  Metrics& m = r.metrics;
  f.number("contour_coverage", true, &m.contour_coverage);
  f.number("feature_precision", false, &m.feature_precision);
  f.number("time_on_target", false, &m.time_on_target);
  f.number("path_length_m", false, &m.path_length_m);
  f.number("revisit_ratio", false, &m.revisit_ratio);
  f.number("time_to_first_detection_s", true, &m.time_to_first_detection_s);
  f.number("nav_error_final_m", false, &m.nav_error_final_m);
  f.number("nav_error_max_m", false, &m.nav_error_max_m);
  f.boolean("grounded", false, &m.grounded);
  f.number("sim_time_s", false, &m.sim_time_s);
  f.number("wall_time_s", false, &m.wall_time_s);
  f.number("real_time_factor", false, &m.real_time_factor);
  f.count("contour_cells", false, &m.contour_cells);
  f.count("contour_cells_mapped", false, &m.contour_cells_mapped);
  f.count("feature_cells", false, &m.feature_cells);
  f.count("visited_cells", false, &m.visited_cells);
  f.number("contour_length_m", false, &m.contour_length_m);
  f.number("time_to_90pct_s", false, &m.time_to_90pct_s);
  f.number("tracking_rate_cells_per_h", false, &m.tracking_rate_cells_per_h);
  f.text("adaptive_behavior", false, &r.adaptive_behavior);
  f.integer("features_lost", false, &r.features_lost);
  f.integer("turns", false, &r.turns);
  f.integer("state_transitions", false, &r.state_transitions);
  if (!f.ok()) return false;

  if (const JsonValue* t = f.get("time_to_coverage_s", false); t != nullptr) {
    if (t->type != JsonValue::Type::kObject)
      return f.bad("time_to_coverage_s", "expected an object");
    for (std::size_t i = 0; i < t->keys.size(); ++i) {
      char* end = nullptr;
      const double level = std::strtod(t->keys[i].c_str(), &end);
      if (t->keys[i].empty() || *end != '\0' || !std::isfinite(level)) {
        return f.bad("time_to_coverage_s", "level '" + t->keys[i] + "' is not a number");
      }
      const JsonValue& v = t->items[i];
      if (v.isNull()) {
        r.time_to_coverage_s.emplace_back(level, kInf);
      } else if (v.type == JsonValue::Type::kNumber) {
        r.time_to_coverage_s.emplace_back(level, v.number);
      } else {
        return f.bad("time_to_coverage_s", "level '" + t->keys[i] + "': expected a number or null");
      }
    }
  }
  if (const JsonValue* c = f.get("coverage_over_time", true); c != nullptr) {
    if (c->type != JsonValue::Type::kArray) return f.bad("coverage_over_time", "expected an array");
    for (std::size_t i = 0; i < c->items.size(); ++i) {
      const JsonValue& p = c->items[i];
      if (p.type != JsonValue::Type::kArray || p.items.size() != 2 ||
          p.items[0].type != JsonValue::Type::kNumber ||
          (p.items[1].type != JsonValue::Type::kNumber && !p.items[1].isNull())) {
        return f.bad("coverage_over_time",
                     "element " + std::to_string(i) + " is not [t_h, coverage]");
      }
      CoverageAt s;
      s.t_h = p.items[0].number;
      s.contour_coverage = p.items[1].isNull() ? kNaN : p.items[1].number;
      if (!m.coverage_over_time.empty() && s.t_h < m.coverage_over_time.back().t_h) {
        return f.bad("coverage_over_time", "times go backwards at element " + std::to_string(i));
      }
      m.coverage_over_time.push_back(s);
    }
  }
  if (!f.ok()) return false;
  *out = std::move(r);
  return true;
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
      JsonValue v;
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
