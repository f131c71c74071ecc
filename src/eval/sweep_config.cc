// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/eval/sweep_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>

#include "trench_finder/config/config_yaml.h"
#include "trench_finder/config/yaml_schema.h"
#include "trench_finder/mission/mission_config.h"

namespace trench_finder::eval {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxStarts = 100000;
constexpr std::size_t kMaxCoverageSamples = 100000;
constexpr std::size_t kMaxRuns = 10000000;

// "file:line:col: key: message" (line and column 1-based; the file alone without a mark).
std::string at(const std::string& file, const YAML::Node& node, const std::string& key,
               const std::string& message) {
  std::ostringstream m;
  m << file;
  if (node && !node.Mark().is_null()) {
    m << ":" << node.Mark().line + 1 << ":" << node.Mark().column + 1;
  }
  m << ": " << (key.empty() ? "(root)" : key) << ": " << message;
  return m.str();
}

// A name used in run ids, file names and CSV columns.
bool validName(const std::string& s) {
  if (s.empty()) return false;
  for (const char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return s != "." && s != "..";
}

using config::schema::Context;
using config::schema::Key;

// The keys of a map node in file order, each with its key node; reports duplicates and keys
// that are not scalars (the schema layer's entries()).
std::vector<std::pair<std::string, YAML::Node>> keysOf(const YAML::Node& map,
                                                       const std::string& file,
                                                       const std::string& where,
                                                       std::vector<std::string>* errors) {
  Context ctx(file);
  ctx.setTopLevelName("(root)");
  auto out = config::schema::entries(map, where, &ctx);
  errors->insert(errors->end(), ctx.errors().begin(), ctx.errors().end());
  return out;
}

// A non-negative integer (the schema layer's strict parse), reported at the value.
bool readUnsigned(const YAML::Node& v, const std::string& file, const std::string& key,
                  std::uint64_t* out, std::vector<std::string>* errors) {
  Context ctx(file);
  const bool ok = config::schema::readUnsigned(ctx, v, key, v.Mark(), out);
  errors->insert(errors->end(), ctx.errors().begin(), ctx.errors().end());
  return ok;
}

bool readString(const YAML::Node& v, const std::string& file, const std::string& key,
                std::string* out, std::vector<std::string>* errors) {
  if (!v.IsScalar()) {
    errors->push_back(at(file, v, key, "expected a string, got " + config::schema::describe(v)));
    return false;
  }
  *out = v.Scalar();
  return true;
}

// A YAML value as the text mission::loadMission parses again: a scalar's text as
// written, anything else in flow style.
std::string yamlText(const YAML::Node& v) {
  if (v.IsScalar()) return v.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << v;
  return e.c_str();
}

// Keys the sweep sets itself; an axis may not override them. The world is loaded once per
// world from its mission file (with the world's own overrides), so an axis cannot change it.
bool reservedKey(const std::string& key) {
  return key == "duration_s" || key == "seed" || key == "start" || key.rfind("start.", 0) == 0 ||
         key == "output" || key == "output.coverage_times_h" || key == "world" ||
         key.rfind("world.", 0) == 0;
}

constexpr std::uint64_t kMaxWorldSeeds = 100000;

// One `missions` entry: "name: file" or "name: {mission: file, world_seeds: {first, count}}".
void readWorld(const std::string& name, const YAML::Node& key_node, const YAML::Node& v,
               const std::string& path, SweepConfig* s, std::vector<std::string>* errors) {
  const std::string where = "missions." + name;
  if (!validName(name)) {
    errors->push_back(at(path, key_node, where, "world names use letters, digits, _ - . only"));
    return;
  }
  SweepWorld w;
  w.name = name;
  std::uint64_t first = 0;
  std::uint64_t count = 0;
  const bool generated = v.IsMap();
  // (A YAML::Node is a reference: assigning one to another would overwrite `v`.)
  const YAML::Node file_node = generated ? v["mission"] : v;
  if (generated) {
    // The keys of a generated-world entry, declared once.
    std::string mission_file;
    Context ctx(path);
    const Key entry = config::schema::section(
        "",
        {
            config::schema::text("mission", &mission_file)
                .required("is required (the base mission file)"),
            config::schema::section("world_seeds", {config::schema::unsigned64("first", &first),
                                                    config::schema::unsigned64("count", &count)})
                .requireAll({"first", "count"}, "needs both first and count")
                .rejectNull()
                .required("is required in a map entry ({first: N, count: M})"),
        });
    const bool ok = config::schema::checkAt(entry, v, where, key_node.Mark(), &ctx);
    errors->insert(errors->end(), ctx.errors().begin(), ctx.errors().end());
    if (!ok) return;
    const YAML::Node seeds = v["world_seeds"];
    if (count < 1 || count > kMaxWorldSeeds) {
      errors->push_back(at(path, seeds["count"], where + ".world_seeds.count",
                           "must be in [1, " + std::to_string(kMaxWorldSeeds) + "]"));
      return;
    }
    if (first > std::numeric_limits<std::uint64_t>::max() - (count - 1)) {
      errors->push_back(at(path, seeds["first"], where + ".world_seeds.first",
                           "first + count - 1 overflows a 64-bit seed"));
      return;
    }
  }
  if (!readString(file_node, path, generated ? where + ".mission" : where, &w.mission_file,
                  errors)) {
    return;
  }
  w.resolved_path = config::resolvePathBeside(w.mission_file, path);
  if (std::error_code ec; !fs::exists(w.resolved_path, ec)) {  // (never throws)
    errors->push_back(at(path, file_node, generated ? where + ".mission" : where,
                         "no such mission file: " + w.mission_file));
    return;
  }
  if (!generated) {
    s->worlds.push_back(std::move(w));
    return;
  }
  for (std::uint64_t k = 0; k < count; ++k) {
    SweepWorld g = w;
    g.name = name + ".w" + std::to_string(first + k);
    g.overrides.emplace_back("world.seed", std::to_string(first + k));
    s->worlds.push_back(std::move(g));
  }
}

// Where an axis value and its keys were written, for the override checks.
struct ValueMarks {
  YAML::Node value;
  std::vector<YAML::Node> keys;  // parallel to SweepAxisValue::overrides
};

void readAxes(const YAML::Node& axes, const std::string& file, SweepConfig* sweep,
              std::vector<std::vector<ValueMarks>>* marks, std::vector<std::string>* errors) {
  if (!axes.IsMap()) {
    errors->push_back(at(file, axes, "axes", "must be a map of axis name -> values"));
    return;
  }
  for (const auto& [axis_name, axis_key] : keysOf(axes, file, "axes", errors)) {
    const std::string where = "axes." + axis_name;
    if (!validName(axis_name)) {
      errors->push_back(at(file, axis_key, where, "axis names use letters, digits, _ - . only"));
      continue;
    }
    const YAML::Node values = axes[axis_name];
    if (!values.IsMap() || values.size() == 0) {
      errors->push_back(at(file, values ? values : axis_key, where,
                           "must be a non-empty map of value name -> overrides"));
      continue;
    }
    SweepAxis axis;
    axis.name = axis_name;
    std::vector<ValueMarks> axis_marks;
    for (const auto& [value_name, value_key] : keysOf(values, file, where, errors)) {
      const std::string vwhere = where + "." + value_name;
      if (!validName(value_name)) {
        errors->push_back(
            at(file, value_key, vwhere, "value names use letters, digits, _ - . only"));
        continue;
      }
      const YAML::Node over = values[value_name];
      SweepAxisValue value;
      value.name = value_name;
      ValueMarks vm;
      vm.value = over ? over : value_key;
      if (over && !over.IsNull()) {
        if (!over.IsMap()) {
          errors->push_back(
              at(file, over, vwhere, "must be a map of mission keys (as --set) -> values, or {}"));
          continue;
        }
        for (const auto& [key, key_node] : keysOf(over, file, vwhere, errors)) {
          const std::string kwhere = vwhere + "." + key;
          const YAML::Node v = over[key];
          if (key.empty() || key.front() == '.' || key.back() == '.' ||
              key.find("..") != std::string::npos || key.find('=') != std::string::npos) {
            errors->push_back(at(file, key_node, kwhere, "not a dotted mission key"));
            continue;
          }
          if (reservedKey(key)) {
            errors->push_back(
                at(file, key_node, kwhere,
                   "is set by the sweep (duration_s, seeds, starts, coverage_step_h; the "
                   "world comes from its mission file and world_seeds)"));
            continue;
          }
          if (!v || v.IsNull()) {
            errors->push_back(at(file, key_node, kwhere, "needs a value"));
            continue;
          }
          value.overrides.emplace_back(key, yamlText(v));
          vm.keys.push_back(key_node);
        }
      }
      axis.values.push_back(std::move(value));
      axis_marks.push_back(std::move(vm));
    }
    sweep->axes.push_back(std::move(axis));
    marks->push_back(std::move(axis_marks));
  }
}

// The id of a run without its start and seed: "<world>/<values...>".
std::string comboId(const SweepConfig& sweep, const SweepRun& run) {
  std::string id = sweep.worlds[static_cast<std::size_t>(run.world_index)].name;
  for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
    id += "/" + sweep.axes[a].values[static_cast<std::size_t>(run.axis_values[a])].name;
  }
  return id;
}

void checkOverrides(const SweepConfig& sweep, const std::vector<std::vector<ValueMarks>>& marks,
                    const YAML::Node& axes_node, std::vector<std::string>* errors) {
  const std::string& file = sweep.source_path;
  // The sweep's own keys alone, once per world (a bad mission file shows here).
  bool any = false;
  for (std::size_t i = 0; i < sweep.worlds.size(); ++i) {
    const SweepWorld& w = sweep.worlds[i];
    SweepRun probe;
    probe.world_index = static_cast<int>(i);
    probe.seed = sweep.seeds.empty() ? 1 : sweep.seeds.front();
    const mission::MissionLoadResult r =
        mission::loadMission(w.resolved_path, missionOverrides(sweep, probe));
    for (const std::string& e : r.errors) {
      errors->push_back(file + ": missions." + w.name + ": " + e);
      any = true;
    }
  }
  if (any) return;
  // One key at a time: the error names the axis value and the key (once per mission file).
  for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
    const SweepAxis& axis = sweep.axes[a];
    for (std::size_t v = 0; v < axis.values.size(); ++v) {
      const SweepAxisValue& value = axis.values[v];
      for (std::size_t k = 0; k < value.overrides.size(); ++k) {
        const auto& [key, text] = value.overrides[k];
        const std::string where = "axes." + axis.name + "." + value.name + "." + key;
        std::set<std::string> files;
        for (const SweepWorld& w : sweep.worlds) {
          if (!files.insert(w.resolved_path).second) continue;
          const mission::MissionLoadResult r = mission::loadMission(w.resolved_path, {{key, text}});
          for (const std::string& e : r.errors) {
            errors->push_back(at(file, marks[a][v].keys[k], where,
                                 "override '" + key + ": " + text + "' on world " + w.name + " (" +
                                     w.mission_file + "): " + e));
          }
        }
      }
    }
  }
  if (!errors->empty()) return;
  // Every world x combination together (contradictions between keys, e.g. alpha = beta = 0).
  std::set<std::string> done;
  for (const SweepRun& run : expandSweep(sweep)) {
    const std::string id = comboId(sweep, run);
    if (!done.insert(id).second) continue;
    const mission::MissionLoadResult r =
        mission::loadMission(sweep.worlds[static_cast<std::size_t>(run.world_index)].resolved_path,
                             missionOverrides(sweep, run));
    for (const std::string& e : r.errors) {
      errors->push_back(at(file, axes_node, "axes", "runs " + id + "/...: " + e));
    }
  }
}

}  // namespace

std::string yamlNumber(double value) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", value);
  return buf;
}

std::vector<double> coverageTimes_h(double duration_s, double step_h) {
  std::vector<double> out;
  if (!(step_h > 0.0) || !(duration_s > 0.0) || !std::isfinite(duration_s)) return out;
  const double end_h = duration_s / 3600.0;
  for (std::size_t k = 1; k <= kMaxCoverageSamples; ++k) {
    const double t = static_cast<double>(k) * step_h;
    if (t > end_h + 1e-9) break;
    out.push_back(t);
  }
  return out;
}

Overrides missionOverrides(const SweepConfig& sweep, const SweepRun& run) {
  Overrides out;
  if (run.world_index >= 0 && static_cast<std::size_t>(run.world_index) < sweep.worlds.size()) {
    out = sweep.worlds[static_cast<std::size_t>(run.world_index)].overrides;
  }
  out.insert(out.end(), run.overrides.begin(), run.overrides.end());
  out.emplace_back("duration_s", yamlNumber(sweep.duration_s));
  std::string times = "[";
  for (const double t : coverageTimes_h(sweep.duration_s, sweep.coverage_step_h)) {
    times += (times.size() > 1 ? ", " : "") + yamlNumber(t);
  }
  times += "]";
  out.emplace_back("output.coverage_times_h", times);
  out.emplace_back("seed", std::to_string(run.seed));
  return out;
}

std::vector<SweepRun> expandSweep(const SweepConfig& sweep) {
  std::vector<SweepRun> runs;
  const int starts = sweep.starts.mode == SweepStarts::Mode::kMission ? 1 : sweep.starts.count;
  std::size_t combos = 1;
  for (const SweepAxis& axis : sweep.axes) combos *= axis.values.size();
  if (combos == 0 || starts <= 0) return runs;
  for (std::size_t w = 0; w < sweep.worlds.size(); ++w) {
    for (int s = 0; s < starts; ++s) {
      for (const std::uint64_t seed : sweep.seeds) {
        for (std::size_t c = 0; c < combos; ++c) {
          SweepRun run;
          run.run_index = static_cast<int>(runs.size());
          run.world_index = static_cast<int>(w);
          run.start_index = s;
          run.seed = seed;
          run.axis_values.assign(sweep.axes.size(), 0);
          // The first axis varies slowest.
          std::size_t rest = c;
          for (std::size_t a = sweep.axes.size(); a-- > 0;) {
            const std::size_t n = sweep.axes[a].values.size();
            run.axis_values[a] = static_cast<int>(rest % n);
            rest /= n;
          }
          for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
            const SweepAxisValue& v =
                sweep.axes[a].values[static_cast<std::size_t>(run.axis_values[a])];
            run.overrides.insert(run.overrides.end(), v.overrides.begin(), v.overrides.end());
          }
          run.run_id =
              comboId(sweep, run) + "/start" + std::to_string(s) + "/seed" + std::to_string(seed);
          runs.push_back(std::move(run));
        }
      }
    }
  }
  return runs;
}

std::vector<SweepRun> shardOf(const std::vector<SweepRun>& runs, int k, int n) {
  std::vector<SweepRun> out;
  if (n < 1 || k < 1 || k > n) return out;
  for (const SweepRun& r : runs) {
    if (r.run_index % n == k - 1) out.push_back(r);
  }
  return out;
}

bool parseShard(const std::string& text, int* k, int* n, std::string* error) {
  const auto slash = text.find('/');
  auto parse = [](const std::string& s, int* out) {
    if (s.empty() || s.size() > 9) return false;
    for (const char c : s) {
      if (c < '0' || c > '9') return false;
    }
    *out = std::stoi(s);
    return true;
  };
  int kk = 0;
  int nn = 0;
  if (slash == std::string::npos || !parse(text.substr(0, slash), &kk) ||
      !parse(text.substr(slash + 1), &nn) || nn < 1 || kk < 1 || kk > nn) {
    *error = "--shard expects k/N with 1 <= k <= N, got '" + text + "'";
    return false;
  }
  *k = kk;
  *n = nn;
  return true;
}

SweepLoadResult loadSweep(const std::string& path, bool check_overrides) {
  SweepLoadResult result;
  SweepConfig& s = result.config;
  std::vector<std::string>& errors = result.errors;
  s.source_path = path;

  YAML::Node root;
  {
    std::string error;
    if (!config::loadYamlMapFile(path, "sweep file", &root, &error)) {
      errors.push_back(error);
      return result;
    }
  }
  // Every key of a sweep file, declared once; the user-named maps (missions, axes) and the
  // seeds list are read below.
  Context ctx(path);
  ctx.setTopLevelName("(root)");
  s.name = fs::path(path).stem().string();
  std::string start_mode = "mission";
  std::uint64_t start_count = 0;
  std::string start_origin;
  const auto any = [](Context&, const YAML::Node&, const std::string&, const YAML::Mark&) {
    return true;
  };
  using config::schema::number;
  using config::schema::section;
  using config::schema::text;
  using config::schema::unsigned64;
  const Key keys = section(
      "",
      {
          text("name", &s.name).doc("the sweep's name (default: the file's stem)"),
          text("description", &s.description),
          config::schema::custom("missions", any)
              .required("is required (world name -> mission file)")
              .doc("world name -> mission file, or {mission: file, world_seeds: {first, count}}"),
          number("duration_s", &s.duration_s)
              .within(1.0, 30.0 * 86400.0)
              .unit("s")
              .required("is required (seconds, every mission)"),
          number("coverage_step_h", &s.coverage_step_h).within(1e-6, 1e6).unit("h"),
          section("starts",
                  {
                      text("mode", &start_mode).range("`mission`, `random`"),
                      unsigned64("count", &start_count),
                      unsigned64("seed", &s.starts.seed),
                      number("min_depth_m", &s.starts.min_depth_m).within(-1e4, 1e4).unit("m"),
                      text("search_origin", &start_origin).range("`start`, `mission`"),
                      number("min_contour_distance_m", &s.starts.min_contour_distance_m)
                          .within(0.0, 1e7)
                          .unit("m"),
                      number("max_contour_distance_m", &s.starts.max_contour_distance_m)
                          .within(0.0, 1e7)
                          .unit("m"),
                  }),
          config::schema::custom("seeds", any).doc("the run seeds, a non-empty list"),
          config::schema::custom("axes", any).doc("axis name -> value name -> overrides"),
      });
  (void)config::schema::check(keys, root, "", &ctx);
  errors = ctx.errors();
  auto fail = [&](const std::string& key, const std::string& message) {
    errors.push_back(ctx.where(ctx.markFor(key), key) + ": " + key + ": " + message);
  };

  if (ctx.has("name") && !ctx.failed("name") && !validName(s.name)) {
    fail("name", "use letters, digits, _ - . only");
  }

  // Worlds.
  const YAML::Node missions = root["missions"];
  if (missions && (!missions.IsMap() || missions.size() == 0)) {
    errors.push_back(
        at(path, missions, "missions", "must be a non-empty map world -> mission file"));
  } else if (missions) {
    for (const auto& [name, key_node] : keysOf(missions, path, "missions", &errors)) {
      readWorld(name, key_node, missions[name], path, &s, &errors);
    }
    std::set<std::string> names;
    for (const SweepWorld& w : s.worlds) {
      if (!names.insert(w.name).second) {
        errors.push_back(at(path, missions, "missions",
                            "two worlds are named '" + w.name +
                                "' (a generated world's name is "
                                "<key>.w<seed>)"));
      }
    }
  }

  if (ctx.has("coverage_step_h") && !ctx.failed("coverage_step_h") &&
      s.coverage_step_h * static_cast<double>(kMaxCoverageSamples) < s.duration_s / 3600.0) {
    fail("coverage_step_h", "gives more than 100000 coverage samples");
  }

  // Starts.
  const YAML::Node starts = root["starts"];
  if (starts.IsMap()) {
    if (start_mode == "mission") {
      s.starts.mode = SweepStarts::Mode::kMission;
      for (const char* k : {"count", "seed", "min_depth_m", "search_origin",
                            "min_contour_distance_m", "max_contour_distance_m"}) {
        if (ctx.has(std::string("starts.") + k)) {
          fail(std::string("starts.") + k,
               "only with mode: random (mode mission has one start per world)");
        }
      }
    } else if (start_mode == "random") {
      s.starts.mode = SweepStarts::Mode::kRandom;
      if (!ctx.has("starts.count")) {
        fail("starts.count", "is required with mode: random");
      } else if (!ctx.failed("starts.count")) {
        if (start_count < 1 || start_count > static_cast<std::uint64_t>(kMaxStarts)) {
          fail("starts.count", "must be in [1, " + std::to_string(kMaxStarts) + "]");
        } else {
          s.starts.count = static_cast<int>(start_count);
        }
      }
      if (ctx.has("starts.max_contour_distance_m") &&
          !ctx.failed("starts.max_contour_distance_m") &&
          !ctx.failed("starts.min_contour_distance_m") &&
          s.starts.max_contour_distance_m < s.starts.min_contour_distance_m) {
        fail("starts.max_contour_distance_m", "is below starts.min_contour_distance_m");
      }
      if (ctx.has("starts.search_origin") && !ctx.failed("starts.search_origin")) {
        if (start_origin == "start" || start_origin == "mission") {
          s.starts.search_origin_at_start = start_origin == "start";
        } else {
          fail("starts.search_origin", "'" + start_origin + "' is not one of start, mission");
        }
      }
    } else if (!ctx.failed("starts.mode")) {
      fail("starts.mode", "'" + start_mode + "' is not one of mission, random");
    }
  }

  // Seeds.
  const YAML::Node seeds = root["seeds"];
  if (seeds) {
    if (!seeds.IsSequence() || seeds.size() == 0) {
      errors.push_back(at(path, seeds, "seeds", "must be a non-empty list of integers"));
    } else {
      s.seeds.clear();
      std::set<std::uint64_t> seen;
      for (const auto& v : seeds) {
        std::uint64_t seed = 0;
        if (!readUnsigned(v, path, "seeds", &seed, &errors)) continue;
        if (!seen.insert(seed).second) {
          errors.push_back(at(path, v, "seeds", "duplicate seed " + std::to_string(seed)));
          continue;
        }
        s.seeds.push_back(seed);
      }
    }
  }

  // Axes.
  std::vector<std::vector<ValueMarks>> marks;
  const YAML::Node axes = root["axes"];
  if (axes && !axes.IsNull()) readAxes(axes, path, &s, &marks, &errors);

  if (errors.empty()) {
    std::size_t runs =
        s.worlds.size() * s.seeds.size() *
        static_cast<std::size_t>(s.starts.mode == SweepStarts::Mode::kRandom ? s.starts.count : 1);
    for (const SweepAxis& a : s.axes) runs *= a.values.size();
    if (runs > kMaxRuns) {
      errors.push_back(path + ": (root): the sweep has " + std::to_string(runs) +
                       " runs (at most " + std::to_string(kMaxRuns) + ")");
    }
  }
  if (errors.empty() && check_overrides) checkOverrides(s, marks, axes, &errors);
  return result;
}

}  // namespace trench_finder::eval
