// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/json.h"

#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>

#include "trench_finder/mission/output_writers.h"

namespace trench_finder::mission {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMaxExactInteger = 9.0e15;  // below 2^53: every integer is a double
constexpr int kMillimetreDecimals = 3;

std::string numberText(double v, JsonNumbers numbers) {
  if (!std::isfinite(v)) return "null";
  switch (numbers) {
    case JsonNumbers::kSignificant6:
      return jsonNumber(v);
    case JsonNumbers::kExact:
      return jsonNumberExact(v);
    case JsonNumbers::kMillimetres:
      return fixedOrEmpty(v, kMillimetreDecimals);
  }
  return "null";
}

JsonNumbers numbersFor(const std::string& key, JsonNumbers inherited, const JsonLayout& layout) {
  for (const auto& [k, n] : layout.numbers_by_key) {
    if (k == key) return n;
  }
  return inherited;
}

void dumpValue(const Json& v, int depth, JsonNumbers numbers, const JsonLayout& layout,
               std::string* out) {
  switch (v.type()) {
    case Json::value_t::object:
    case Json::value_t::array: {
      const bool object = v.is_object();
      *out += object ? '{' : '[';
      if (v.empty()) {
        *out += object ? '}' : ']';
        return;
      }
      const bool expanded = depth < layout.expanded_depth;
      const std::string indent(expanded ? static_cast<std::size_t>(2 * (depth + 1)) : 0, ' ');
      bool first = true;
      for (auto it = v.begin(); it != v.end(); ++it) {
        if (!first) *out += expanded ? "," : ", ";
        if (expanded) *out += "\n" + indent;
        first = false;
        if (object) {
          *out += jsonString(it.key()) + ": ";
          dumpValue(it.value(), depth + 1, numbersFor(it.key(), numbers, layout), layout, out);
        } else {
          dumpValue(it.value(), depth + 1, numbers, layout, out);
        }
      }
      if (expanded) *out += "\n" + std::string(static_cast<std::size_t>(2 * depth), ' ');
      *out += object ? '}' : ']';
      return;
    }
    case Json::value_t::string:
      *out += jsonString(v.get_ref<const std::string&>());
      return;
    case Json::value_t::boolean:
      *out += v.get<bool>() ? "true" : "false";
      return;
    case Json::value_t::number_integer:
      *out += std::to_string(v.get<std::int64_t>());
      return;
    case Json::value_t::number_unsigned:
      *out += std::to_string(v.get<std::uint64_t>());
      return;
    case Json::value_t::number_float:
      *out += numberText(v.get<double>(), numbers);
      return;
    case Json::value_t::null:
    case Json::value_t::binary:
    case Json::value_t::discarded:
      *out += "null";
      return;
  }
}

// "[json.exception.parse_error.101] parse error at line 1, column 9: syntax error ..." ->
// "syntax error ...".
std::string parseMessage(const std::string& what) {
  const std::size_t at = what.find("parse error");
  const std::size_t colon = at == std::string::npos ? at : what.find(": ", at);
  return colon == std::string::npos ? what : what.substr(colon + 2);
}

}  // namespace

std::string dumpJson(const Json& value, const JsonLayout& layout) {
  std::string out;
  dumpValue(value, 0, layout.numbers, layout, &out);
  return out;
}

void appendMember(Json* object, const std::string& key, Json value) {
  if (!object->is_object()) *object = Json::object();
  // ordered_json's object is a vector of (key, value): push_back keeps a repeated key.
  object->get_ref<Json::object_t&>().push_back({key, std::move(value)});
}

bool parseJson(const std::string& text, Json* out, std::string* error) {
  try {
    *out = Json::parse(text);
    return true;
  } catch (const Json::parse_error& e) {
    if (error != nullptr) *error = "col " + std::to_string(e.byte) + ": " + parseMessage(e.what());
  } catch (const std::exception& e) {  // allocation failure
    if (error != nullptr) *error = std::string("col 1: cannot parse: ") + e.what();
  }
  return false;
}

// ---------------------------------------------------------------------------
// Record fields.
// ---------------------------------------------------------------------------

JsonFields::JsonFields(const Json& object, const std::string& not_object_message)
    : object_(object) {
  if (!object.is_object()) throw JsonRecordError(not_object_message);
}

void JsonFields::fail(const std::string& key, const std::string& message) {
  throw JsonRecordError("key '" + key + "': " + message);
}

const Json* JsonFields::get(const std::string& key, bool required) const {
  const auto it = object_.find(key);
  if (it != object_.end()) return &*it;
  if (required) fail(key, "missing");
  return nullptr;
}

void JsonFields::number(const std::string& key, bool required, double* out) const {
  const Json* v = get(key, required);
  if (v == nullptr) return;
  if (v->is_null()) {
    *out = kNaN;
  } else if (v->is_number()) {
    *out = v->get<double>();
  } else {
    fail(key, "expected a number or null");
  }
}

void JsonFields::integer(const std::string& key, bool required, std::int64_t* out) const {
  const Json* v = get(key, required);
  if (v == nullptr) return;
  if (!v->is_number_integer() || std::abs(v->get<double>()) > kMaxExactInteger) {
    fail(key, "expected an integer");
  }
  *out = v->is_number_unsigned() ? static_cast<std::int64_t>(v->get<std::uint64_t>())
                                 : v->get<std::int64_t>();
}

void JsonFields::count(const std::string& key, bool required, int* out) const {
  std::int64_t v = *out;
  integer(key, required, &v);
  *out = static_cast<int>(v);
}

void JsonFields::text(const std::string& key, bool required, std::string* out) const {
  const Json* v = get(key, required);
  if (v == nullptr) return;
  if (!v->is_string()) fail(key, "expected a string");
  *out = v->get<std::string>();
}

void JsonFields::boolean(const std::string& key, bool required, bool* out) const {
  const Json* v = get(key, required);
  if (v == nullptr) return;
  if (!v->is_boolean()) fail(key, "expected true or false");
  *out = v->get<bool>();
}

void JsonFields::scalarMap(const std::string& key, bool required,
                           std::vector<std::pair<std::string, std::string>>* out) const {
  const Json* v = get(key, required);
  if (v == nullptr) return;
  if (!v->is_object()) fail(key, "expected an object");
  out->clear();
  for (auto it = v->begin(); it != v->end(); ++it) {
    const Json& item = it.value();
    std::string s;
    if (item.is_string()) {
      s = item.get<std::string>();
    } else if (item.is_number()) {
      char buf[64];
      std::snprintf(buf, sizeof(buf), "%.10g", item.get<double>());
      s = buf;
    } else if (item.is_boolean()) {
      s = item.get<bool>() ? "true" : "false";
    } else if (item.is_null()) {
      s = "null";
    } else {
      fail(key, "member '" + it.key() + "' is not a string, number, bool or null");
    }
    out->emplace_back(it.key(), s);
  }
}

}  // namespace trench_finder::mission
