// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The one strict YAML schema layer of the YAML readers here: the behavior config
// (config_loader.h, and through it the ROS behavior node's configuration parameters), mission
// files and sweep files (mission/; their duration_s and behavior section in
// config/mission_behavior.h, which the ROS behavior node's reader of mission files,
// ros/behavior_files.cc, shares), bathymetry sidecars (sim/) and the ROS nodes' own
// parameters (ros/param_yaml.h readParam). Each key is declared once,
// with its type, unit, range, default and a one-line doc; check() walks a node against the
// declarations and collects every problem (not just the first) as
//
//   file:line:column: key: message        (line and column 1-based, at the key)
//   --set key=value: key: message         (a value given on the command line)
//
// Rules: an unknown key is an error (with "did you mean" within edit distance 2); a key given
// twice is an error (yaml-cpp keeps one of them silently: the walk sees both); types are strict
// (plain YAML numbers, `true`/`false`, lower-case enumerations, a quoted "7" is not a number);
// a declared range is checked; required keys and all-or-nothing groups are checked. The
// declarations also generate the key tables of docs/CONFIG.md (docTable()).
//
// yaml-cpp based; setup time only (allocates); no public function throws.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace trench_finder::config::schema {

// ---------------------------------------------------------------------------
// Errors and where a value came from
// ---------------------------------------------------------------------------

/// Collects errors and places them: at the key's line and column in the file, or at the
/// command-line argument (or the embedding file) a value came from.
class Context {
 public:
  explicit Context(std::string source) : source_(std::move(source)) {}

  /// Values at `dotted` (and below it) came from somewhere other than the file: `label` is
  /// written instead of the file name, e.g. "--set duration_s=abc" (with_marks false: the
  /// value's own line and column mean nothing), or "missions/m.yaml" (with_marks true: the
  /// nodes were copied from that file and keep their marks).
  /// `mark`, when not null, is where the value was written in `label` (used instead of the
  /// node's own mark, e.g. for a key merged into another file's tree).
  void addOrigin(const std::string& dotted, const std::string& label, bool with_marks,
                 const YAML::Mark& mark = YAML::Mark::null_mark());

  /// "where: key: message"; `key` empty is "(top level)" (or the label given to
  /// setTopLevelName()).
  void error(const YAML::Mark& mark, const std::string& key, const std::string& message);
  /// "source: message" (nothing to point at).
  void fileError(const std::string& message);
  /// Appends an already formatted message.
  void raw(const std::string& message) { errors_.push_back(message); }

  /// "file:line:col", "file", "--set k=v" or "other.yaml:line:col" for a value at `dotted`.
  [[nodiscard]] std::string where(const YAML::Mark& mark, const std::string& dotted) const;

  /// The name used for an error at the top level ("(top level)" by default).
  void setTopLevelName(std::string name) { top_level_ = std::move(name); }

  [[nodiscard]] const std::vector<std::string>& errors() const { return errors_; }
  [[nodiscard]] std::vector<std::string>& mutableErrors() { return errors_; }
  [[nodiscard]] const std::string& source() const { return source_; }

  /// Where each key that was read stood (dotted -> key mark), and the keys that failed.
  void noteKey(const std::string& dotted, const YAML::Mark& mark) { marks_[dotted] = mark; }
  [[nodiscard]] bool failed(const std::string& dotted) const {
    return failed_keys_.count(dotted) != 0;
  }
  /// The mark of `dotted` or of its nearest enclosing key that was read; null when none.
  [[nodiscard]] YAML::Mark markFor(std::string dotted) const;
  /// Whether the key `dotted` was present (and read) in the node check() walked.
  [[nodiscard]] bool has(const std::string& dotted) const { return marks_.count(dotted) != 0; }

 private:
  struct Origin {
    std::string label;
    bool with_marks = false;
    YAML::Mark mark = YAML::Mark::null_mark();
  };
  std::string source_;
  std::string top_level_ = "(top level)";
  std::vector<std::string> errors_;
  std::set<std::string> failed_keys_;
  std::map<std::string, YAML::Mark> marks_;
  std::map<std::string, Origin> origins_;
};

// ---------------------------------------------------------------------------
// Declarations
// ---------------------------------------------------------------------------

enum class Kind {
  kNumber,    ///< a finite or non-finite double (plain YAML number, .nan, .inf)
  kInteger,   ///< int
  kUnsigned,  ///< std::uint64_t
  kBoolean,   ///< true / false
  kString,    ///< any scalar, as written
  kEnum,      ///< one of `values`
  kMap,       ///< a section: `children`
  kCustom,    ///< read by `read` (lists, `auto`-or-map, ...)
};

class Key;
/// Reads a value (already past the type check for the typed kinds): stores it, or reports
/// through `ctx` and returns false. `key` is the dotted key, `mark` the key's position.
using Reader = std::function<bool(Context& ctx, const YAML::Node& value, const std::string& key,
                                  const YAML::Mark& mark)>;

/// An all-or-nothing group of keys of one map: either none or all of them.
struct Group {
  std::vector<std::string> names;
  /// Reported at the map when some but not all are given (all_required: whenever one is
  /// missing): once, or once per missing key with "{key}" replaced by its name.
  std::string message;
  bool all_required = false;
};

/// One declared key. Built with the functions below and the chained setters.
class Key {
 public:
  Key() = default;
  Key(std::string name, Kind kind) : name_(std::move(name)), kind_(kind) {}

  // Documentation (docs/CONFIG.md's columns).
  Key& unit(std::string u) {
    unit_ = std::move(u), has_unit_ = true;
    return *this;
  }
  Key& range(std::string r) {
    range_text_ = std::move(r);
    return *this;
  }
  Key& doc(std::string d) {
    doc_ = std::move(d);
    return *this;
  }
  Key& ref(std::string r) {
    ref_ = std::move(r);
    return *this;
  }
  /// The default as documented (by default: the bound value at declaration).
  Key& def(std::string d) {
    default_text_ = std::move(d);
    return *this;
  }

  // Checks.
  /// A closed range [min, max] checked by check(): "value X is outside [min, max]" (also for
  /// a non-finite number). Numbers and integers only.
  Key& within(double min, double max) {
    min_ = min, max_ = max, checked_range_ = true;
    return *this;
  }
  /// Numbers: NaN and infinities are errors ("expected a finite number, got .nan").
  Key& finite() {
    finite_ = true;
    return *this;
  }
  /// The key must be present: "<message>" at the enclosing map (default "is required").
  Key& required(std::string message = "is required") {
    required_ = true, required_message_ = std::move(message);
    return *this;
  }
  /// Maps: an all-or-nothing group of this map's keys (default message "missing {key}").
  Key& allOrNothing(std::vector<std::string> names, std::string message = "missing {key}") {
    groups_.push_back({std::move(names), std::move(message), false});
    return *this;
  }
  /// Maps: keys required whenever the map is given (not null).
  Key& requireAll(std::vector<std::string> names, std::string message = "missing {key}") {
    groups_.push_back({std::move(names), std::move(message), true});
    return *this;
  }
  /// Maps: also accept any other key (read by `entry`, duplicates still rejected).
  Key& anyKey(Reader entry) {
    any_key_ = std::move(entry);
    return *this;
  }
  /// Maps: a null value (`key:` alone) is an error rather than an empty section.
  Key& rejectNull() {
    accept_null_ = false;
    return *this;
  }
  /// Hidden from docTable() (e.g. a map documented elsewhere).
  Key& undocumented() {
    documented_ = false;
    return *this;
  }
  /// Runs after the value was read successfully (a cross-check, a conversion).
  Key& then(Reader after) {
    after_ = std::move(after);
    return *this;
  }

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] Kind kind() const { return kind_; }
  [[nodiscard]] const std::vector<Key>& children() const { return children_; }
  [[nodiscard]] const std::string& unitText() const { return unit_; }
  [[nodiscard]] const std::string& rangeText() const { return range_text_; }
  [[nodiscard]] const std::string& docText() const { return doc_; }
  [[nodiscard]] const std::string& refText() const { return ref_; }
  [[nodiscard]] const std::string& defaultText() const { return default_text_; }
  [[nodiscard]] bool documented() const { return documented_; }
  /// A Key of kind kMap named `name` within this map, or nullptr.
  [[nodiscard]] const Key* child(const std::string& name) const;

 private:
  friend class Walker;
  friend Key number(std::string, double*);
  friend Key integer(std::string, int*);
  friend Key unsigned64(std::string, std::uint64_t*);
  friend Key boolean(std::string, bool*);
  friend Key text(std::string, std::string*);
  friend Key section(std::string, std::vector<Key>);
  friend Key custom(std::string, Reader);
  friend Key enumerationKey(std::string, std::vector<std::string>, const std::string&,
                            std::function<void(std::size_t)>);

  std::string name_;
  Kind kind_ = Kind::kCustom;
  std::string unit_ = "—";
  bool has_unit_ = false;
  std::string range_text_;
  std::string doc_;
  std::string ref_;
  std::string default_text_;
  bool documented_ = true;
  double min_ = -std::numeric_limits<double>::infinity();
  double max_ = std::numeric_limits<double>::infinity();
  bool checked_range_ = false;
  bool finite_ = false;
  bool required_ = false;
  std::string required_message_;
  bool accept_null_ = true;
  std::vector<std::string> values_;  // kEnum
  std::function<void(std::size_t)> set_enum_;
  std::function<void(double)> set_number_;
  std::function<void(long long)> set_int_;  // kInteger
  std::function<void(std::uint64_t)> set_unsigned_;
  std::function<void(bool)> set_bool_;
  std::function<void(const std::string&)> set_string_;
  std::vector<Key> children_;  // kMap
  std::vector<Group> groups_;
  Reader any_key_;
  Reader read_;  // kCustom
  Reader after_;
};

/// A number bound to `*out`; the documented default is `*out` now ("10.0", "0.02").
[[nodiscard]] Key number(std::string name, double* out);
/// An int bound to `*out` ("an integer"; 2.5 and "3" are errors).
[[nodiscard]] Key integer(std::string name, int* out);
/// A std::uint64_t bound to `*out` ("a non-negative integer").
[[nodiscard]] Key unsigned64(std::string name, std::uint64_t* out);
/// `true` or `false` bound to `*out`.
[[nodiscard]] Key boolean(std::string name, bool* out);
/// Any scalar, as written, bound to `*out`.
[[nodiscard]] Key text(std::string name, std::string* out);
/// A section (a map of `children`); a null value is an empty section.
[[nodiscard]] Key section(std::string name, std::vector<Key> children);
/// A value read by `read` (no type check before it).
[[nodiscard]] Key custom(std::string name, Reader read);
/// An enumeration over `values`; `set(i)` stores values[i]. `current` is the default's name.
[[nodiscard]] Key enumerationKey(std::string name, std::vector<std::string> values,
                                 const std::string& current, std::function<void(std::size_t)> set);

/// An enumeration bound to `*out`: `names` pairs each accepted word with its value.
template <typename E>
[[nodiscard]] Key enumeration(std::string name, E* out,
                              std::vector<std::pair<std::string, E>> names) {
  std::vector<std::string> words;
  std::string current;
  for (const auto& [word, value] : names) {
    words.push_back(word);
    if (value == *out && current.empty()) current = word;
  }
  return enumerationKey(std::move(name), std::move(words), current,
                        [out, names](std::size_t i) { *out = names[i].second; });
}

// ---------------------------------------------------------------------------
// Checking
// ---------------------------------------------------------------------------

/// Walks `node` (a map, or null = empty) against the children of `schema` (a section; its own
/// name is not used), `prefix` the dotted key of `node` ("" at the top). Every problem goes to
/// `ctx`; keys read successfully are stored through their bindings and noted in ctx
/// (Context::has). False when anything was reported. Never throws.
bool check(const Key& schema, const YAML::Node& node, const std::string& prefix, Context* ctx);
/// check() with the map's own problems (not a map, a group incomplete) placed at `mark` (e.g.
/// the mark of the key whose value `node` is, inside a custom reader).
bool checkAt(const Key& schema, const YAML::Node& node, const std::string& prefix,
             const YAML::Mark& mark, Context* ctx);

/// The keys of a map in file order, each with its key node; a duplicate key or a key that is
/// not a plain scalar is reported ("duplicate key (first at line N)") and left out. For maps
/// whose keys are names chosen by the user (a sweep's worlds and axes).
[[nodiscard]] std::vector<std::pair<std::string, YAML::Node>> entries(const YAML::Node& map,
                                                                      const std::string& prefix,
                                                                      Context* ctx);

/// Reports every duplicate key ("duplicate key (first at line N)", at the second one) in the
/// maps of `node` and below it, through lists too: for a subtree that is merged into another
/// before check() walks it (a mission file's `behavior.overrides`), where yaml-cpp would keep
/// only one of the two. `prefix` is the dotted key of `node`. False when one was reported.
bool checkUniqueKeys(const YAML::Node& node, const std::string& prefix, Context* ctx);

// ---------------------------------------------------------------------------
// Scalars and messages (shared by the custom readers)
// ---------------------------------------------------------------------------

/// What a node is, for "expected X, got Y": "a map", "a list", "no value (null)", "'7x'",
/// "the string \"7\"".
[[nodiscard]] std::string describe(const YAML::Node& n);
/// Reads a plain YAML number (not quoted) into `*out`; else reports "expected a number, got
/// ..." (or "number ... is out of range") at `mark` and returns false.
bool readNumber(Context& ctx, const YAML::Node& v, const std::string& key, const YAML::Mark& mark,
                double* out);
/// As readNumber, for an int ("expected <what>, got ...").
bool readInt(Context& ctx, const YAML::Node& v, const std::string& key, const YAML::Mark& mark,
             int* out, const char* what = "an integer");
/// As readNumber, for a std::uint64_t ("expected a non-negative integer, got ...").
bool readUnsigned(Context& ctx, const YAML::Node& v, const std::string& key, const YAML::Mark& mark,
                  std::uint64_t* out);
/// Optimal string alignment distance (Levenshtein plus adjacent transposition).
[[nodiscard]] int editDistance(const std::string& a, const std::string& b);
/// "unknown <what> 'x'; did you mean 'y'?" or "...; expected one of: a, b, c".
[[nodiscard]] std::string unknownMessage(const char* what, const std::string& word,
                                         const std::vector<std::string>& allowed);
/// "a.b" (prefix empty: "b").
[[nodiscard]] std::string joinKey(const std::string& prefix, const std::string& name);

// ---------------------------------------------------------------------------
// Documentation
// ---------------------------------------------------------------------------

/// The Markdown table of the keys of `section` (nested sections flattened as `a.b`):
/// "| key | unit | default | range | meaning | <ref_header> |" and one row per key.
[[nodiscard]] std::string docTable(const Key& section, const std::string& ref_header);

/// Replaces the text between each "<!-- generated: NAME -->" and "<!-- end generated -->"
/// line of `document` with tables(NAME). `*error` names an unknown NAME or an unclosed block.
[[nodiscard]] bool fillGenerated(
    const std::string& document,
    const std::function<bool(const std::string& name, std::string* table)>& tables,
    std::string* out, std::string* error);

}  // namespace trench_finder::config::schema
