// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The schema walker (yaml_schema.h). yaml-cpp may throw from its accessors; check() and
// entries() catch everything and report it as an error.

#include "trench_finder/config/yaml_schema.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <system_error>

namespace trench_finder::config::schema {

// ---------------------------------------------------------------------------
// Context
// ---------------------------------------------------------------------------

void Context::addOrigin(const std::string& dotted, const std::string& label, bool with_marks,
                        const YAML::Mark& mark) {
  origins_[dotted] = Origin{label, with_marks, mark};
}

std::string Context::where(const YAML::Mark& mark, const std::string& dotted) const {
  const bool has_mark = !mark.is_null() && mark.line >= 0;
  auto under = [](const std::string& key, const std::string& prefix) {
    return prefix.empty() || key == prefix ||
           (key.size() > prefix.size() && key.compare(0, prefix.size(), prefix) == 0 &&
            key[prefix.size()] == '.');
  };
  // The longest origin the key lies under; else (a node the override created, no mark) the
  // first origin below the key.
  const Origin* found = nullptr;
  std::size_t found_len = 0;
  for (const auto& [key, origin] : origins_) {
    if (under(dotted, key) && (found == nullptr || key.size() >= found_len)) {
      found = &origin;
      found_len = key.size();
    }
  }
  if (found == nullptr && !has_mark) {
    for (const auto& [key, origin] : origins_) {
      if (!dotted.empty() && under(key, dotted)) {
        found = &origin;
        break;
      }
    }
  }
  std::string out = found != nullptr ? found->label : source_;
  YAML::Mark at = mark;
  // An origin's own mark stands for the key it was given for, not for the keys below it.
  if (found != nullptr && !found->mark.is_null() && found_len == dotted.size()) at = found->mark;
  if (!at.is_null() && at.line >= 0 && (found == nullptr || found->with_marks)) {
    out += ":" + std::to_string(at.line + 1) + ":" + std::to_string(at.column + 1);
  }
  return out;
}

void Context::error(const YAML::Mark& mark, const std::string& key, const std::string& message) {
  errors_.push_back(where(mark, key) + ": " + (key.empty() ? top_level_ : key) + ": " + message);
  if (!key.empty()) failed_keys_.insert(key);
}

void Context::fileError(const std::string& message) { errors_.push_back(source_ + ": " + message); }

YAML::Mark Context::markFor(std::string dotted) const {
  while (!dotted.empty()) {
    const auto it = marks_.find(dotted);
    if (it != marks_.end()) return it->second;
    const std::size_t dot = dotted.rfind('.');
    if (dot == std::string::npos) break;
    dotted.erase(dot);
  }
  return YAML::Mark::null_mark();
}

// ---------------------------------------------------------------------------
// Messages
// ---------------------------------------------------------------------------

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

namespace {

constexpr int kMaxSuggestionDistance = 2;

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

bool isQuoted(const YAML::Node& n) { return n.Tag() == "!" || n.Tag() == "tag:yaml.org,2002:str"; }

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

template <typename T>
bool readIntegerAs(Context& ctx, const YAML::Node& v, const std::string& key,
                   const YAML::Mark& mark, T* out, const std::string& what) {
  if (v.IsScalar() && !isQuoted(v)) {
    switch (parseInteger(v.Scalar(), out)) {
      case ParseStatus::kOk:
        return true;
      case ParseStatus::kOutOfRange:
        ctx.error(mark, key, "integer " + v.Scalar() + " is out of range");
        return false;
      case ParseStatus::kNotANumber:
        break;
    }
  }
  ctx.error(mark, key, "expected " + what + ", got " + describe(v));
  return false;
}

/// A documented number: the shortest text that reads back, with ".0" on whole numbers.
std::string formatDefault(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[64];
  const double a = std::fabs(v);
  const bool fixed = a == 0.0 || (a >= 1e-4 && a < 1e15);
  for (int precision = fixed ? 0 : 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, fixed ? "%.*f" : "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::string s = buf;
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

std::string formatBound(double v) {
  std::ostringstream m;
  m << v;
  return m.str();
}

}  // namespace

std::string unknownMessage(const char* what, const std::string& word,
                           const std::vector<std::string>& allowed) {
  std::string msg = std::string("unknown ") + what + " '" + word + "'";
  const std::string guess = closest(word, allowed);
  if (!guess.empty()) return msg + "; did you mean '" + guess + "'?";
  return msg + "; expected one of: " + joinNames(allowed);
}

std::string joinKey(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "." + name;
}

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

bool readNumber(Context& ctx, const YAML::Node& v, const std::string& key, const YAML::Mark& mark,
                double* out) {
  if (v.IsScalar() && !isQuoted(v)) {
    switch (parseDouble(v.Scalar(), out)) {
      case ParseStatus::kOk:
        return true;
      case ParseStatus::kOutOfRange:
        ctx.error(mark, key, "number " + v.Scalar() + " is out of range");
        return false;
      case ParseStatus::kNotANumber:
        break;
    }
  }
  ctx.error(mark, key, "expected a number, got " + describe(v));
  return false;
}

bool readInt(Context& ctx, const YAML::Node& v, const std::string& key, const YAML::Mark& mark,
             int* out, const char* what) {
  return readIntegerAs(ctx, v, key, mark, out, what);
}

bool readUnsigned(Context& ctx, const YAML::Node& v, const std::string& key, const YAML::Mark& mark,
                  std::uint64_t* out) {
  return readIntegerAs(ctx, v, key, mark, out, "a non-negative integer");
}

// ---------------------------------------------------------------------------
// Declarations
// ---------------------------------------------------------------------------

const Key* Key::child(const std::string& name) const {
  for (const Key& k : children_) {
    if (k.name_ == name) return &k;
  }
  return nullptr;
}

Key number(std::string name, double* out) {
  Key k(std::move(name), Kind::kNumber);
  k.default_text_ = formatDefault(*out);
  k.set_number_ = [out](double v) { *out = v; };
  return k;
}

Key integer(std::string name, int* out) {
  Key k(std::move(name), Kind::kInteger);
  k.default_text_ = std::to_string(*out);
  k.set_int_ = [out](long long v) { *out = static_cast<int>(v); };
  return k;
}

Key unsigned64(std::string name, std::uint64_t* out) {
  Key k(std::move(name), Kind::kUnsigned);
  k.default_text_ = std::to_string(*out);
  k.set_unsigned_ = [out](std::uint64_t v) { *out = v; };
  return k;
}

Key boolean(std::string name, bool* out) {
  Key k(std::move(name), Kind::kBoolean);
  k.default_text_ = *out ? "`true`" : "`false`";
  k.set_bool_ = [out](bool v) { *out = v; };
  return k;
}

Key text(std::string name, std::string* out) {
  Key k(std::move(name), Kind::kString);
  k.default_text_ = out->empty() ? "\"\"" : "`" + *out + "`";
  k.set_string_ = [out](const std::string& v) { *out = v; };
  return k;
}

Key section(std::string name, std::vector<Key> children) {
  Key k(std::move(name), Kind::kMap);
  k.children_ = std::move(children);
  return k;
}

Key custom(std::string name, Reader read) {
  Key k(std::move(name), Kind::kCustom);
  k.read_ = std::move(read);
  return k;
}

Key enumerationKey(std::string name, std::vector<std::string> values, const std::string& current,
                   std::function<void(std::size_t)> set) {
  Key k(std::move(name), Kind::kEnum);
  k.default_text_ = current.empty() ? "" : "`" + current + "`";
  k.range_text_.clear();
  for (const std::string& v : values) {
    k.range_text_ += (k.range_text_.empty() ? "`" : ", `") + v + "`";
  }
  k.values_ = std::move(values);
  k.set_enum_ = std::move(set);
  return k;
}

// ---------------------------------------------------------------------------
// The walker
// ---------------------------------------------------------------------------

class Walker {
 public:
  explicit Walker(Context* ctx) : ctx_(*ctx) {}

  bool map(const Key& schema, const YAML::Node& node, const std::string& prefix,
           const YAML::Mark& mark) {
    if (node.IsNull() && schema.accept_null_) return requiredOnNull(schema, prefix, mark);
    if (!node.IsMap()) {
      ctx_.error(mark, prefix, "expected a map, got " + describe(node));
      return false;
    }
    bool ok = true;
    std::vector<std::string> allowed;
    allowed.reserve(schema.children_.size());
    for (const Key& k : schema.children_) allowed.push_back(k.name_);
    std::map<std::string, YAML::Mark> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      // Copies: the iterator yields a temporary pair of node handles.
      const YAML::Node k = it->first;
      const YAML::Node value = it->second;
      if (!k.IsScalar()) {
        ctx_.error(k.Mark(), prefix, "a key must be a plain name, got " + describe(k));
        ok = false;
        continue;
      }
      const std::string& name = k.Scalar();
      const std::string dotted = joinKey(prefix, name);
      const auto dup = seen.find(name);
      if (dup != seen.end()) {
        ctx_.error(k.Mark(), dotted,
                   "duplicate key (first at line " + std::to_string(dup->second.line + 1) + ")");
        ok = false;
        continue;
      }
      seen.emplace(name, k.Mark());
      const Key* field = schema.child(name);
      if (field == nullptr) {
        if (schema.any_key_) {
          ctx_.noteKey(dotted, k.Mark());
          ok = schema.any_key_(ctx_, value, dotted, k.Mark()) && ok;
          continue;
        }
        ctx_.error(k.Mark(), dotted, unknownMessage("key", name, allowed));
        ok = false;
        continue;
      }
      ctx_.noteKey(dotted, k.Mark());
      ok = read(*field, value, dotted, k.Mark()) && ok;
    }
    for (const Key& child : schema.children_) {
      if (child.required_ && seen.count(child.name_) == 0) {
        ctx_.error(mark, joinKey(prefix, child.name_), child.required_message_);
        ok = false;
      }
    }
    for (const Group& g : schema.groups_) {
      std::size_t given = 0;
      for (const std::string& n : g.names) given += seen.count(n);
      if (given == g.names.size() || (given == 0 && !g.all_required)) continue;
      ok = false;
      const std::size_t at = g.message.find("{key}");
      if (at == std::string::npos) {
        ctx_.error(mark, prefix, g.message);
        continue;
      }
      for (const std::string& n : g.names) {
        if (seen.count(n) != 0) continue;
        std::string msg = g.message;
        msg.replace(at, 5, n);
        ctx_.error(mark, prefix, msg);
      }
    }
    return ok;
  }

 private:
  bool requiredOnNull(const Key& schema, const std::string& prefix, const YAML::Mark& mark) {
    bool ok = true;
    for (const Key& child : schema.children_) {
      if (child.required_) {
        ctx_.error(mark, joinKey(prefix, child.name_), child.required_message_);
        ok = false;
      }
    }
    return ok;
  }

  bool inRange(const Key& k, double v, const YAML::Node& value, const std::string& key,
               const YAML::Mark& mark) {
    if (k.finite_ && !std::isfinite(v)) {
      ctx_.error(mark, key, "expected a finite number, got " + describe(value));
      return false;
    }
    if (!k.checked_range_ || (std::isfinite(v) && v >= k.min_ && v <= k.max_)) return true;
    ctx_.error(mark, key,
               "value " + value.Scalar() + " is outside [" + formatBound(k.min_) + ", " +
                   formatBound(k.max_) + "]");
    return false;
  }

  bool read(const Key& k, const YAML::Node& v, const std::string& key, const YAML::Mark& mark) {
    bool ok = false;
    switch (k.kind_) {
      case Kind::kNumber: {
        double d = 0.0;
        ok = readNumber(ctx_, v, key, mark, &d) && inRange(k, d, v, key, mark);
        if (ok) k.set_number_(d);
        break;
      }
      case Kind::kInteger: {
        int i = 0;
        ok = readInt(ctx_, v, key, mark, &i) && inRange(k, i, v, key, mark);
        if (ok) k.set_int_(i);
        break;
      }
      case Kind::kUnsigned: {
        std::uint64_t u = 0;
        ok = readUnsigned(ctx_, v, key, mark, &u) &&
             inRange(k, static_cast<double>(u), v, key, mark);
        if (ok) k.set_unsigned_(u);
        break;
      }
      case Kind::kBoolean:
        if (v.IsScalar() && !isQuoted(v) && (v.Scalar() == "true" || v.Scalar() == "false")) {
          k.set_bool_(v.Scalar() == "true");
          ok = true;
        } else {
          ctx_.error(mark, key, "expected true or false, got " + describe(v));
        }
        break;
      case Kind::kString:
        if (v.IsScalar()) {
          k.set_string_(v.Scalar());
          ok = true;
        } else {
          ctx_.error(mark, key, "expected a string, got " + describe(v));
        }
        break;
      case Kind::kEnum: {
        if (!v.IsScalar()) {
          ctx_.error(mark, key, "expected one of " + joinNames(k.values_) + ", got " + describe(v));
          break;
        }
        const auto it = std::find(k.values_.begin(), k.values_.end(), v.Scalar());
        if (it == k.values_.end()) {
          ctx_.error(mark, key, unknownMessage("value", v.Scalar(), k.values_));
          break;
        }
        k.set_enum_(static_cast<std::size_t>(it - k.values_.begin()));
        ok = true;
        break;
      }
      case Kind::kMap:
        ok = map(k, v, key, mark);
        break;
      case Kind::kCustom:
        ok = k.read_ ? k.read_(ctx_, v, key, mark) : true;
        break;
    }
    if (ok && k.after_) ok = k.after_(ctx_, v, key, mark);
    return ok;
  }

  Context& ctx_;
};

bool check(const Key& schema, const YAML::Node& node, const std::string& prefix, Context* ctx) {
  return checkAt(schema, node, prefix, node.IsDefined() ? node.Mark() : YAML::Mark::null_mark(),
                 ctx);
}

bool checkAt(const Key& schema, const YAML::Node& node, const std::string& prefix,
             const YAML::Mark& mark, Context* ctx) {
  try {
    Walker w(ctx);
    return w.map(schema, node, prefix, mark);
  } catch (const std::exception& e) {
    ctx->fileError(std::string("cannot read: ") + e.what());
  } catch (...) {
    ctx->fileError("cannot read: unknown error");
  }
  return false;
}

std::vector<std::pair<std::string, YAML::Node>> entries(const YAML::Node& map,
                                                        const std::string& prefix, Context* ctx) {
  std::vector<std::pair<std::string, YAML::Node>> out;
  try {
    if (!map.IsMap()) return out;
    std::map<std::string, YAML::Mark> seen;
    for (auto it = map.begin(); it != map.end(); ++it) {
      const YAML::Node k = it->first;
      if (!k.IsScalar()) {
        ctx->error(k.Mark(), prefix, "a key must be a plain name, got " + describe(k));
        continue;
      }
      const std::string dotted = joinKey(prefix, k.Scalar());
      const auto dup = seen.find(k.Scalar());
      if (dup != seen.end()) {
        ctx->error(k.Mark(), dotted,
                   "duplicate key (first at line " + std::to_string(dup->second.line + 1) + ")");
        continue;
      }
      seen.emplace(k.Scalar(), k.Mark());
      ctx->noteKey(dotted, k.Mark());
      out.emplace_back(k.Scalar(), k);
    }
  } catch (const std::exception& e) {
    ctx->fileError(std::string("cannot read: ") + e.what());
  }
  return out;
}

namespace {

// Depth of nesting checkUniqueKeys() follows (deeper: reported, not walked; yaml-cpp's own
// parser limits nesting far below the stack).
constexpr int kMaxUniqueKeysDepth = 256;

bool uniqueKeys(const YAML::Node& node, const std::string& prefix, Context* ctx, int depth) {
  if (depth > kMaxUniqueKeysDepth) {
    ctx->error(node.Mark(), prefix, "nested too deeply");
    return false;
  }
  bool ok = true;
  if (node.IsSequence()) {
    std::size_t i = 0;
    for (const YAML::Node& item : node) {
      ok = uniqueKeys(item, prefix + "[" + std::to_string(i++) + "]", ctx, depth + 1) && ok;
    }
    return ok;
  }
  if (!node.IsMap()) return true;
  std::map<std::string, YAML::Mark> seen;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node k = it->first;
    const YAML::Node v = it->second;
    if (!k.IsScalar()) continue;  // the schema walk reports it
    const std::string dotted = joinKey(prefix, k.Scalar());
    const auto dup = seen.find(k.Scalar());
    if (dup != seen.end()) {
      ctx->error(k.Mark(), dotted,
                 "duplicate key (first at line " + std::to_string(dup->second.line + 1) + ")");
      ok = false;
      continue;
    }
    seen.emplace(k.Scalar(), k.Mark());
    ok = uniqueKeys(v, dotted, ctx, depth + 1) && ok;
  }
  return ok;
}

}  // namespace

bool checkUniqueKeys(const YAML::Node& node, const std::string& prefix, Context* ctx) {
  try {
    return uniqueKeys(node, prefix, ctx, 0);
  } catch (const std::exception& e) {
    ctx->fileError(std::string("cannot read: ") + e.what());
  } catch (...) {
    ctx->fileError("cannot read: unknown error");
  }
  return false;
}

// ---------------------------------------------------------------------------
// Documentation
// ---------------------------------------------------------------------------

namespace {

void docRows(const Key& section, const std::string& prefix, std::string* out) {
  for (const Key& k : section.children()) {
    if (!k.documented()) continue;
    const std::string name = joinKey(prefix, k.name());
    if (k.kind() == Kind::kMap && k.docText().empty()) {
      docRows(k, name, out);
      continue;
    }
    *out += "| `" + name + "` | " + k.unitText() + " | " + k.defaultText() + " | " + k.rangeText() +
            " | " + k.docText() + " | " + (k.refText().empty() ? "—" : k.refText()) + " |\n";
  }
}

}  // namespace

std::string docTable(const Key& section, const std::string& ref_header) {
  std::string out = "| key | unit | default | range | meaning | " + ref_header + " |\n";
  out += "|---|---|---|---|---|---|\n";
  docRows(section, "", &out);
  return out;
}

bool fillGenerated(const std::string& document,
                   const std::function<bool(const std::string&, std::string*)>& tables,
                   std::string* out, std::string* error) {
  static const std::string kBegin = "<!-- generated: ";
  static const std::string kEnd = "<!-- end generated -->";
  std::istringstream in(document);
  std::string line;
  std::string result;
  std::string open;  // the block being replaced
  int line_no = 0;
  int open_line = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!open.empty()) {
      if (line == kEnd) {
        result += line + "\n";
        open.clear();
      }
      continue;
    }
    result += line + "\n";
    if (line.compare(0, kBegin.size(), kBegin) == 0) {
      const std::size_t close = line.find(" -->", kBegin.size());
      if (close == std::string::npos) {
        *error = "line " + std::to_string(line_no) + ": malformed marker";
        return false;
      }
      open = line.substr(kBegin.size(), close - kBegin.size());
      open_line = line_no;
      std::string table;
      if (!tables(open, &table)) {
        *error = "line " + std::to_string(line_no) + ": no generated table named '" + open + "'";
        return false;
      }
      result += table;
    }
  }
  if (!open.empty()) {
    *error = "line " + std::to_string(open_line) + ": '" + open + "' has no " + kEnd;
    return false;
  }
  if (!document.empty() && document.back() != '\n' && !result.empty()) result.pop_back();
  *out = result;
  return true;
}

}  // namespace trench_finder::config::schema
