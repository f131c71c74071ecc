// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/ros/param_yaml.h"

#include <ros/param.h>

#include <algorithm>
#include <cstdio>

#include "trench_finder/config/yaml_schema.h"

namespace trench_finder::ros1 {

YAML::Node toYaml(const XmlRpc::XmlRpcValue& value) {
  XmlRpc::XmlRpcValue v = value;  // the accessors are non-const
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return YAML::Node(static_cast<bool>(v) ? "true" : "false");
    case XmlRpc::XmlRpcValue::TypeInt:
      return YAML::Node(std::to_string(static_cast<int>(v)));
    case XmlRpc::XmlRpcValue::TypeDouble: {
      char text[40];
      std::snprintf(text, sizeof text, "%.17g", static_cast<double>(v));
      return YAML::Node(std::string(text));
    }
    case XmlRpc::XmlRpcValue::TypeString:
      return YAML::Node(static_cast<std::string>(v));
    case XmlRpc::XmlRpcValue::TypeArray: {
      YAML::Node seq(YAML::NodeType::Sequence);
      for (int i = 0; i < v.size(); ++i) seq.push_back(toYaml(v[i]));
      return seq;
    }
    case XmlRpc::XmlRpcValue::TypeStruct: {
      YAML::Node map(YAML::NodeType::Map);
      for (auto it = v.begin(); it != v.end(); ++it) map[it->first] = toYaml(it->second);
      return map;
    }
    default:
      return YAML::Node(YAML::NodeType::Null);
  }
}

std::vector<std::pair<std::string, std::string>> flattenYaml(const YAML::Node& node,
                                                             const std::string& prefix) {
  std::vector<std::pair<std::string, std::string>> out;
  if (!node.IsMap()) return out;
  for (const auto& kv : node) {
    const std::string key =
        prefix.empty() ? kv.first.as<std::string>() : prefix + "." + kv.first.as<std::string>();
    if (kv.second.IsMap()) {
      auto sub = flattenYaml(kv.second, key);
      out.insert(out.end(), sub.begin(), sub.end());
    } else {
      YAML::Emitter e;
      e.SetMapFormat(YAML::Flow);
      e.SetSeqFormat(YAML::Flow);
      e << kv.second;
      out.emplace_back(key, e.c_str());
    }
  }
  return out;
}

bool readOverrideList(const YAML::Node& node, std::vector<std::string>* out, std::string* error) {
  out->clear();
  YAML::Node list = node;
  try {
    if (node.IsScalar()) {
      const std::string& text = node.Scalar();
      const auto first = text.find_first_not_of(" \t");
      if (first != std::string::npos && text[first] == '[') {
        list = YAML::Load(text);
      } else {
        std::size_t start = 0;
        while (start <= text.size()) {
          const std::size_t end = std::min(text.find(';', start), text.size());
          std::string item = text.substr(start, end - start);
          const auto a = item.find_first_not_of(" \t");
          const auto b = item.find_last_not_of(" \t");
          if (a != std::string::npos) out->push_back(item.substr(a, b - a + 1));
          start = end + 1;
        }
        return true;
      }
    }
    if (!list.IsSequence()) {
      *error = "expected a list of key.path=value strings";
      return false;
    }
    for (const auto& item : list) {
      if (!item.IsScalar()) {
        *error = "expected a list of key.path=value strings";
        return false;
      }
      out->push_back(item.Scalar());
    }
  } catch (const YAML::Exception& e) {
    *error = std::string("not a list of key.path=value strings: ") + e.what();
    return false;
  }
  return true;
}

void readOverrides(const YAML::Node& params, const std::string& ns,
                   std::vector<std::pair<std::string, std::string>>* out,
                   std::vector<std::string>* errors) {
  if (!params["overrides"]) return;
  std::vector<std::string> items;
  std::string why;
  if (!readOverrideList(params["overrides"], &items, &why)) {
    errors->push_back(ns + "/overrides: " + why);
    return;
  }
  for (const std::string& o : items) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) {
      errors->push_back(ns + "/overrides: expected key.path=value, got '" + o + "'");
      continue;
    }
    out->emplace_back(o.substr(0, eq), o.substr(eq + 1));
  }
}

YAML::Node parametersUnder(const std::string& ns) {
  XmlRpc::XmlRpcValue all;
  if (ros::param::get(ns, all) && all.getType() == XmlRpc::XmlRpcValue::TypeStruct) {
    return toYaml(all);
  }
  return YAML::Node(YAML::NodeType::Map);
}

namespace {

// One parameter through the schema layer: `key` declared as `make(name)` and checked alone,
// its message as "<ns>/<key>: ..." (ROS names, no file to point into).
template <typename Make>
bool strictParam(const YAML::Node& params, const std::string& ns, const std::string& key, Make make,
                 std::vector<std::string>* errors) {
  const YAML::Node v = params[key];
  if (!v) return true;
  YAML::Node one(YAML::NodeType::Map);
  one["p"] = v;
  config::schema::Context ctx("x");
  if (config::schema::check(config::schema::section("", {make("p")}), one, "", &ctx)) return true;
  const std::string written = "x: p: ";  // the Context's "<source>: <key>: " (no mark)
  for (const std::string& e : ctx.errors()) {
    const bool ours = e.compare(0, written.size(), written) == 0;
    errors->push_back(ns + "/" + key + ": " + (ours ? e.substr(written.size()) : e));
  }
  return false;
}

}  // namespace

bool readParam(const YAML::Node& params, const std::string& ns, const std::string& key, double* out,
               std::vector<std::string>* errors) {
  return strictParam(
      params, ns, key, [out](const char* n) { return config::schema::number(n, out); }, errors);
}

bool readParam(const YAML::Node& params, const std::string& ns, const std::string& key, int* out,
               std::vector<std::string>* errors) {
  return strictParam(
      params, ns, key, [out](const char* n) { return config::schema::integer(n, out); }, errors);
}

bool readParam(const YAML::Node& params, const std::string& ns, const std::string& key, bool* out,
               std::vector<std::string>* errors) {
  return strictParam(
      params, ns, key, [out](const char* n) { return config::schema::boolean(n, out); }, errors);
}

bool readParam(const YAML::Node& params, const std::string& ns, const std::string& key,
               std::string* out, std::vector<std::string>* errors) {
  return strictParam(
      params, ns, key, [out](const char* n) { return config::schema::text(n, out); }, errors);
}

YAML::Node withoutKeys(const YAML::Node& node, const std::set<std::string>& drop) {
  YAML::Node out(YAML::NodeType::Map);
  if (!node.IsMap()) return out;
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (drop.count(key) == 0) out[key] = kv.second;
  }
  return out;
}

}  // namespace trench_finder::ros1
