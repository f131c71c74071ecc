// Copyright 2026 trench_finder developers. Apache-2.0.
//
// JSON of the mission and evaluation layers (never the core): nlohmann-json's
// ordered_json (members in insertion order) is the data model; each record
// type has one to_json / from_json (metrics.json: output_writers.h, the run
// records: eval/run_table.h); dumpJson() writes the project's layouts.
//
// Why a printer of our own on nlohmann's tree: nlohmann's dump() writes
// "a":1 (no spaces), doubles as the shortest round-trip text ("3600.0",
// "0.12345678901") and expands every container or none, while the outputs
// keep their historical bytes: ", " and ": " separators, numbers "%.6g"
// (jsonNumber) except where a value must read back exactly (jsonNumberExact)
// or is a coordinate in millimetres (3 decimals), and only the outer
// containers one member a line. Strings are escaped by jsonString().
//
// Not real-time code: everything here allocates.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace trench_finder::mission {

using Json = nlohmann::ordered_json;

/// How dumpJson() writes a floating-point number. Integers (and booleans) are always
/// written as such; NaN and inf as null.
enum class JsonNumbers {
  kSignificant6,  ///< jsonNumber(): printf "%.6g", -0 as 0
  kExact,         ///< jsonNumberExact(): the shortest text that reads back the same double
  kMillimetres,   ///< printf "%.3f" (metres to the millimetre), -0.000 as 0.000
};

struct JsonLayout {
  /// Containers less deep than this (the root is depth 0) get one member a line, indented
  /// by two spaces a level; deeper ones are written on one line: {"a": 1, "b": [1, 2]}.
  /// 0: the whole value on one line (JSONL).
  int expanded_depth = 0;
  JsonNumbers numbers = JsonNumbers::kSignificant6;
  /// The numbers under a member with one of these keys (at any depth) are written this way.
  std::vector<std::pair<std::string, JsonNumbers>> numbers_by_key;
};

/// `value` as text in `layout` (no trailing newline).
[[nodiscard]] std::string dumpJson(const Json& value, const JsonLayout& layout);

/// Appends member `key` to the object `object` even when it already has one of that name
/// (a record's overrides may set one key twice; the reader keeps the last).
void appendMember(Json* object, const std::string& key, Json value);

/// Parses one JSON text (RFC 8259; white space around it allowed). False with `*error`
/// ("col N: message", N the 1-based byte of `text` where it failed). Never throws.
[[nodiscard]] bool parseJson(const std::string& text, Json* out, std::string* error);

/// What from_json of a record type throws: "key 'name': what is wrong".
class JsonRecordError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The members of one JSON object, read by key for a record's from_json. Every reader throws
/// JsonRecordError naming the key when a required member is missing or has the wrong type;
/// an optional missing member leaves `*out` unchanged.
class JsonFields {
 public:
  /// Throws JsonRecordError(`not_object_message`) when `object` is not an object.
  JsonFields(const Json& object, const std::string& not_object_message);

  /// The member, or nullptr (a missing required member throws).
  [[nodiscard]] const Json* get(const std::string& key, bool required) const;
  /// A number, or null (NaN).
  void number(const std::string& key, bool required, double* out) const;
  /// An integer written without fraction or exponent, |value| <= 9e15.
  void integer(const std::string& key, bool required, std::int64_t* out) const;
  void count(const std::string& key, bool required, int* out) const;
  void text(const std::string& key, bool required, std::string* out) const;
  void boolean(const std::string& key, bool required, bool* out) const;
  /// An object of scalars, values as text (numbers "%.10g", true/false/null spelled out).
  void scalarMap(const std::string& key, bool required,
                 std::vector<std::pair<std::string, std::string>>* out) const;

  /// Throws JsonRecordError("key '<key>': <message>").
  [[noreturn]] static void fail(const std::string& key, const std::string& message);

 private:
  const Json& object_;
};

}  // namespace trench_finder::mission
