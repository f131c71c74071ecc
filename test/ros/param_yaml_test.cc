// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/ros/param_yaml.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "trench_finder/config/config_yaml.h"

namespace trench_finder::ros1 {
namespace {

TEST(ParamYaml, GivenNestedXmlRpcParametersWhenConvertedThenTheConfigLoaderReadsThem) {
  XmlRpc::XmlRpcValue root;
  root["detection"]["threshold"] = 7.25;
  root["detection"]["mode"] = std::string("contour");
  root["arbiter"]["tick_rate_hz"] = 5;  // an int where a double is expected
  const YAML::Node yaml = toYaml(root);
  const config::LoadResult r = config::loadConfigNode(yaml, "test");
  ASSERT_TRUE(r.ok()) << (r.errors.empty() ? "" : r.errors.front());
  EXPECT_DOUBLE_EQ(r.config.detection.threshold, 7.25);
  EXPECT_DOUBLE_EQ(r.config.arbiter.tick_rate_hz, 5.0);
}

TEST(ParamYaml, GivenADoubleWhenConvertedThenItReadsBackExactly) {
  XmlRpc::XmlRpcValue v = 0.1 + 0.2;
  EXPECT_EQ(toYaml(v).as<double>(), 0.1 + 0.2);
}

// The node's own parameters: the schema layer's strict types, each error naming ns/key.
TEST(ParamYaml, GivenNodeParametersWhenReadThenStrictTypesAndErrorsNamingTheParameter) {
  XmlRpc::XmlRpcValue root;
  root["speedup"] = 5;  // an int where a double is expected: fine
  root["lockstep"] = true;
  root["candidate_markers"] = 2.5;
  root["step_timeout_s"] = std::string("soon");
  root["odom_frame"] = std::string("odom2");
  const YAML::Node params = toYaml(root);
  std::vector<std::string> errors;
  double speedup = 0.0;
  bool lockstep = false;
  int markers = 1;
  double timeout = 1.0;
  std::string frame;
  double absent = 3.0;
  EXPECT_TRUE(readParam(params, "/n", "speedup", &speedup, &errors));
  EXPECT_TRUE(readParam(params, "/n", "lockstep", &lockstep, &errors));
  EXPECT_FALSE(readParam(params, "/n", "candidate_markers", &markers, &errors));
  EXPECT_FALSE(readParam(params, "/n", "step_timeout_s", &timeout, &errors));
  EXPECT_TRUE(readParam(params, "/n", "odom_frame", &frame, &errors));
  EXPECT_TRUE(readParam(params, "/n", "absent", &absent, &errors));
  EXPECT_DOUBLE_EQ(speedup, 5.0);
  EXPECT_TRUE(lockstep);
  EXPECT_EQ(markers, 1);
  EXPECT_DOUBLE_EQ(timeout, 1.0);
  EXPECT_EQ(frame, "odom2");
  EXPECT_DOUBLE_EQ(absent, 3.0);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0], "/n/candidate_markers: expected an integer, got '2.5'");
  EXPECT_EQ(errors[1], "/n/step_timeout_s: expected a number, got 'soon'");
}

TEST(ParamYaml, GivenAMisspelledParameterWhenLoadedThenTheErrorNamesTheKey) {
  XmlRpc::XmlRpcValue root;
  root["detection"]["treshold"] = 7.0;
  const config::LoadResult r = config::loadConfigNode(toYaml(root), "ROS parameters /x");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.errors.front().find("treshold"), std::string::npos) << r.errors.front();
}

TEST(ParamYaml, GivenAFileAndParametersWhenMergedThenParametersWinAndOtherKeysStay) {
  YAML::Node base = YAML::Load("detection: {threshold: 7.0, dead_band: 0.02}\narbiter: {}");
  mergeYaml(base, YAML::Load("detection: {threshold: 8.0}"));
  EXPECT_EQ(base["detection"]["threshold"].as<double>(), 8.0);
  EXPECT_EQ(base["detection"]["dead_band"].as<double>(), 0.02);
  EXPECT_TRUE(base["arbiter"].IsMap());
}

TEST(ParamYaml, GivenNestedKeysWhenFlattenedThenDottedPathsWithYamlValues) {
  const auto flat =
      flattenYaml(YAML::Load("a: {b: 1, c: {d: x}}\ne: [1, 2]"), "behavior.overrides");
  ASSERT_EQ(flat.size(), 3u);
  EXPECT_EQ(flat[0].first, "behavior.overrides.a.b");
  EXPECT_EQ(flat[0].second, "1");
  EXPECT_EQ(flat[1].first, "behavior.overrides.a.c.d");
  EXPECT_EQ(flat[2].first, "behavior.overrides.e");
  EXPECT_EQ(flat[2].second, "[1, 2]");
}

TEST(ParamYaml, GivenNodeKeysWhenDroppedThenOnlyConfigKeysRemain) {
  const YAML::Node n =
      withoutKeys(YAML::Load("lockstep: true\ndetection: {threshold: 7}"), {"lockstep"});
  EXPECT_FALSE(n["lockstep"]);
  EXPECT_TRUE(n["detection"]);
}

TEST(ParamYaml, GivenOverrideListsInEveryAcceptedFormWhenReadThenTheSameItems) {
  std::vector<std::string> out;
  std::string error;
  ASSERT_TRUE(readOverrideList(YAML::Load("[duration_s=900, seed=2]"), &out, &error));
  EXPECT_EQ(out, (std::vector<std::string>{"duration_s=900", "seed=2"}));
  ASSERT_TRUE(readOverrideList(YAML::Node("[duration_s=900, seed=2]"), &out, &error));
  EXPECT_EQ(out, (std::vector<std::string>{"duration_s=900", "seed=2"}));
  ASSERT_TRUE(readOverrideList(YAML::Node("duration_s=900; seed=2"), &out, &error));
  EXPECT_EQ(out, (std::vector<std::string>{"duration_s=900", "seed=2"}));
  EXPECT_FALSE(readOverrideList(YAML::Load("{a: 1}"), &out, &error));
  EXPECT_FALSE(error.empty());
}

}  // namespace
}  // namespace trench_finder::ros1
