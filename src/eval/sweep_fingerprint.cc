// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/eval/sweep_fingerprint.h"

#include <cmath>
#include <exception>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

#include "trench_finder/mission/mission_config.h"
#include "trench_finder/mission/output_writers.h"

namespace trench_finder::eval {
namespace {

constexpr const char* kFormat = "trench_finder_batch fingerprint 1";

std::string shortHash(const std::string& sha256) {
  return sha256.empty() ? std::string("(unreadable)") : sha256.substr(0, 12);
}

// The run list's text, hashed: everything that makes each run, one line each.
std::string runListText(const SweepConfig& sweep, const std::vector<SweepRun>& runs) {
  std::string text;
  for (const SweepRun& run : runs) {
    const SweepWorld& w = sweep.worlds.at(static_cast<std::size_t>(run.world_index));
    text += std::to_string(run.run_index) + "\t" + run.run_id + "\t" + w.resolved_path;
    for (const auto& [key, value] : missionOverrides(sweep, run)) text += "\t" + key + "=" + value;
    text += "\n";
  }
  return text;
}

mission::Json settingsOf(const SweepConfig& sweep, int shard_k, int shard_n) {
  mission::Json s = mission::Json::object();
  s["duration_s"] = sweep.duration_s;
  s["coverage_step_h"] = sweep.coverage_step_h;
  mission::Json starts = mission::Json::object();
  const SweepStarts& st = sweep.starts;
  starts["mode"] = st.mode == SweepStarts::Mode::kRandom ? "random" : "mission";
  if (st.mode == SweepStarts::Mode::kRandom) {
    starts["count"] = st.count;
    starts["seed"] = st.seed;
    starts["min_depth_m"] = st.min_depth_m;
    starts["min_contour_distance_m"] = st.min_contour_distance_m;
    starts["max_contour_distance_m"] = std::isfinite(st.max_contour_distance_m)
                                           ? mission::Json(st.max_contour_distance_m)
                                           : mission::Json(nullptr);  // no limit
    starts["search_origin"] = st.search_origin_at_start ? "start" : "mission";
  }
  s["starts"] = std::move(starts);
  s["seeds"] = sweep.seeds;
  mission::Json worlds = mission::Json::object();
  for (const SweepWorld& w : sweep.worlds) {
    std::string what = w.mission_file;
    for (const auto& [key, value] : w.overrides) what += " " + key + "=" + value;
    mission::appendMember(&worlds, w.name, what);
  }
  s["worlds"] = std::move(worlds);
  mission::Json axes = mission::Json::object();
  for (const SweepAxis& a : sweep.axes) {
    mission::Json values = mission::Json::object();
    for (const SweepAxisValue& v : a.values) {
      std::string what;
      for (const auto& [key, value] : v.overrides) {
        what += (what.empty() ? "" : " ") + key + "=" + value;
      }
      mission::appendMember(&values, v.name, what);
    }
    mission::appendMember(&axes, a.name, std::move(values));
  }
  s["axes"] = std::move(axes);
  s["shard"] = std::to_string(shard_k) + "/" + std::to_string(shard_n);
  return s;
}

mission::JsonLayout oneLine() { return mission::JsonLayout{0, mission::JsonNumbers::kExact, {}}; }

// A settings value as a short text for a message.
std::string settingText(const mission::Json& v) {
  std::string text = mission::dumpJson(v, oneLine());
  if (text.size() > 200) text = text.substr(0, 197) + "...";
  return text;
}

mission::Json toJson(const SweepFingerprint& f) {
  mission::Json j = mission::Json::object();
  j["sweep"] = f.sweep;
  j["shard"] = f.shard;
  j["build_version"] = f.build_version;
  mission::Json inputs = mission::Json::array();
  for (const mission::InputFile& in : f.inputs) {
    mission::Json e = mission::Json::object();
    e["role"] = in.role;
    e["path"] = in.path;
    e["sha256"] = in.sha256;
    if (!in.error.empty()) e["error"] = in.error;
    inputs.push_back(std::move(e));
  }
  j["inputs"] = std::move(inputs);
  j["settings"] = f.settings;
  j["runs"] = f.runs;
  j["run_list_sha256"] = f.run_list_sha256;
  return j;
}

SweepFingerprint fromJson(const mission::Json& j) {
  const mission::JsonFields f(j, "a fingerprint must be a JSON object");
  SweepFingerprint out;
  f.text("sweep", true, &out.sweep);
  f.text("shard", true, &out.shard);
  f.text("build_version", true, &out.build_version);
  const mission::Json* inputs = f.get("inputs", true);
  if (!inputs->is_array()) mission::JsonFields::fail("inputs", "expected an array");
  for (const mission::Json& e : *inputs) {
    const mission::JsonFields ef(e, "key 'inputs': expected objects");
    mission::InputFile in;
    ef.text("role", true, &in.role);
    ef.text("path", true, &in.path);
    ef.text("sha256", true, &in.sha256);
    ef.text("error", false, &in.error);
    out.inputs.push_back(std::move(in));
  }
  const mission::Json* settings = f.get("settings", true);
  if (!settings->is_object()) mission::JsonFields::fail("settings", "expected an object");
  out.settings = *settings;
  f.integer("runs", true, &out.runs);
  f.text("run_list_sha256", true, &out.run_list_sha256);
  return out;
}

}  // namespace

SweepFingerprint sweepFingerprint(const SweepConfig& sweep, const std::vector<SweepRun>& runs,
                                  int shard_k, int shard_n) {
  SweepFingerprint f;
  f.sweep = sweep.name;
  f.shard = std::to_string(shard_k) + "/" + std::to_string(shard_n);
  f.build_version = mission::buildVersion();
  std::set<std::string> seen;
  auto add = [&f, &seen](const std::string& role, const std::string& path) {
    if (path.empty()) return;
    mission::InputFile in = mission::describeInput(role, path);
    if (seen.insert(in.path).second) f.inputs.push_back(std::move(in));
  };
  add("sweep", sweep.source_path);
  // The behavior config files: each mission file's, and those the axes name.
  std::vector<Overrides> config_overrides{{}};
  for (const SweepAxis& a : sweep.axes) {
    for (const SweepAxisValue& v : a.values) {
      for (const auto& [key, value] : v.overrides) {
        if (key == "behavior.config") config_overrides.push_back({{key, value}});
      }
    }
  }
  std::set<std::string> missions;
  for (const SweepWorld& w : sweep.worlds) {
    if (!missions.insert(w.resolved_path).second) continue;  // a generated world's file again
    add("mission", w.resolved_path);
    for (const Overrides& o : config_overrides) {
      const mission::MissionLoadResult m = mission::loadMission(w.resolved_path, o);
      if (!m.ok()) continue;  // loadSweep checked it; a file changed since fails its runs
      add("behavior config", m.config.behavior_source);
      if (o.empty()) {
        for (const std::string& file : mission::worldFiles(m.config.world)) add("world", file);
      }
    }
  }
  f.settings = settingsOf(sweep, shard_k, shard_n);
  f.runs = static_cast<std::int64_t>(runs.size());
  f.run_list_sha256 = mission::sha256Hex(runListText(sweep, runs));
  return f;
}

std::vector<std::string> fingerprintChanges(const SweepFingerprint& was,
                                            const SweepFingerprint& now) {
  std::vector<std::string> changes;
  if (was.sweep != now.sweep || was.shard != now.shard) {
    changes.push_back("sweep " + was.sweep + " shard " + was.shard + " -> sweep " + now.sweep +
                      " shard " + now.shard);
  }
  for (const mission::InputFile& in : now.inputs) {
    const mission::InputFile* old = nullptr;
    for (const mission::InputFile& o : was.inputs) {
      if (o.path == in.path) old = &o;
    }
    if (old == nullptr) {
      changes.push_back(in.role + " file " + in.path + " is new (sha256 " + shortHash(in.sha256) +
                        ")");
    } else if (old->sha256 != in.sha256) {
      changes.push_back(in.role + " file " + in.path + " changed: sha256 " +
                        shortHash(old->sha256) + " -> " + shortHash(in.sha256));
    }
  }
  for (const mission::InputFile& o : was.inputs) {
    bool still = false;
    for (const mission::InputFile& in : now.inputs) still = still || in.path == o.path;
    if (!still) changes.push_back(o.role + " file " + o.path + " is no longer used");
  }
  if (was.build_version != now.build_version) {
    changes.push_back("build version " + was.build_version + " -> " + now.build_version);
  }
  for (auto it = now.settings.begin(); it != now.settings.end(); ++it) {
    const auto old = was.settings.find(it.key());
    if (old == was.settings.end()) {
      changes.push_back(it.key() + " is new: " + settingText(it.value()));
    } else if (mission::dumpJson(*old, oneLine()) != mission::dumpJson(it.value(), oneLine())) {
      changes.push_back(it.key() + " " + settingText(*old) + " -> " + settingText(it.value()));
    }
  }
  if (was.runs != now.runs || was.run_list_sha256 != now.run_list_sha256) {
    changes.push_back("run list changed: " + std::to_string(was.runs) + " runs (sha256 " +
                      shortHash(was.run_list_sha256) + ") -> " + std::to_string(now.runs) +
                      " runs (sha256 " + shortHash(now.run_list_sha256) + ")");
  }
  return changes;
}

std::string fingerprintPath(const std::string& stem) { return stem + ".fingerprint.json"; }

std::string fingerprintFileText(const FingerprintFile& file) {
  mission::Json j = mission::Json::object();
  j["format"] = kFormat;
  j["current"] = toJson(file.current);
  mission::Json earlier = mission::Json::array();
  for (const EarlierFingerprint& e : file.earlier) {
    mission::Json entry = toJson(e.fingerprint);
    entry["run_indexes"] = e.run_indexes;
    earlier.push_back(std::move(entry));
  }
  j["earlier"] = std::move(earlier);
  return mission::dumpJson(j, mission::JsonLayout{2, mission::JsonNumbers::kExact, {}}) + "\n";
}

bool readFingerprintFile(const std::string& path, FingerprintFile* out, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = "cannot read " + path;
    return false;
  }
  std::stringstream text;
  text << in.rdbuf();
  mission::Json j;
  std::string why;
  if (!mission::parseJson(text.str(), &j, &why)) {
    *error = path + ": not JSON (" + why + ")";
    return false;
  }
  try {
    const mission::JsonFields f(j, "expected a JSON object");
    std::string format;
    f.text("format", true, &format);
    if (format != kFormat)
      mission::JsonFields::fail("format", "expected '" + std::string(kFormat) + "'");
    FingerprintFile file;
    file.current = fromJson(*f.get("current", true));
    const mission::Json* earlier = f.get("earlier", true);
    if (!earlier->is_array()) mission::JsonFields::fail("earlier", "expected an array");
    for (const mission::Json& e : *earlier) {
      EarlierFingerprint ef;
      ef.fingerprint = fromJson(e);
      const mission::Json* idx = mission::JsonFields(e, "").get("run_indexes", true);
      if (!idx->is_array()) mission::JsonFields::fail("run_indexes", "expected an array");
      for (const mission::Json& i : *idx) {
        if (!i.is_number_integer()) mission::JsonFields::fail("run_indexes", "expected integers");
        ef.run_indexes.push_back(i.get<std::int64_t>());
      }
      file.earlier.push_back(std::move(ef));
    }
    *out = std::move(file);
    return true;
  } catch (const std::exception& e) {
    *error = path + ": " + e.what();
    return false;
  }
}

}  // namespace trench_finder::eval
