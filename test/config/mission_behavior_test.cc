// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/config/mission_behavior.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace trench_finder::config {
namespace {

namespace fs = std::filesystem;

#ifndef TRENCH_FINDER_SOURCE_DIR
#error "TRENCH_FINDER_SOURCE_DIR must be defined (CMake does)"
#endif

std::string scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("trench_finder_mission_behavior_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

std::string joined(const std::vector<std::string>& errors) {
  std::string all;
  for (const std::string& e : errors) all += e + "\n";
  return all;
}

// Reads `text` as a mission file's top level with the declarations of this header.
bool readSection(const std::string& path, const std::string& text, double* duration_s,
                 MissionBehaviorSection* section, std::vector<std::string>* errors) {
  std::ofstream(path) << text;
  YAML::Node root;
  std::string error;
  if (!loadYamlMapFile(path, "mission file", &root, &error)) {
    errors->push_back(error);
    return false;
  }
  schema::Context ctx(path);
  const schema::Key keys =
      schema::section("", {missionDurationSchema(duration_s), missionBehaviorSchema(section)});
  (void)schema::check(keys, root, "", &ctx);
  *errors = ctx.errors();
  return errors->empty();
}

TEST(MissionBehavior, GivenAnOverrideOutOfRangeThenTheErrorAtItsLineInTheMissionFile) {
  const std::string dir = scratch("range");
  const std::string path = dir + "/m.yaml";
  double duration_s = 60.0;
  MissionBehaviorSection section;
  std::vector<std::string> errors;
  ASSERT_TRUE(readSection(path,
                          "duration_s: 120\nbehavior:\n  config: " TRENCH_FINDER_SOURCE_DIR
                          "/config/trench_finder.yaml\n  overrides:\n    detection:\n"
                          "      dead_band: -1\n",
                          &duration_s, &section, &errors))
      << joined(errors);
  EXPECT_EQ(duration_s, 120.0);
  std::string source;
  const LoadResult r = loadMissionBehaviorConfig(section, path, {}, &source);
  EXPECT_EQ(source, TRENCH_FINDER_SOURCE_DIR "/config/trench_finder.yaml");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(joined(r.errors).find(path + ":6:7: detection.dead_band"), std::string::npos)
      << joined(r.errors);
}

TEST(MissionBehavior, GivenACommandLineOverrideThenTheErrorNamesTheArgument) {
  const std::string dir = scratch("set");
  const std::string path = dir + "/m.yaml";
  double duration_s = 60.0;
  MissionBehaviorSection section;
  std::vector<std::string> errors;
  ASSERT_TRUE(readSection(path,
                          "behavior:\n  config: " TRENCH_FINDER_SOURCE_DIR
                          "/config/trench_finder.yaml\n  overrides: {detection: {dead_band: -1}}\n",
                          &duration_s, &section, &errors));
  const std::vector<ValueOrigin> origins = behaviorOverrideOrigins(
      {{"behavior.overrides.detection.dead_band", "-1"}, {"seed", "3"}}, "--set");
  ASSERT_EQ(origins.size(), 1U);
  EXPECT_EQ(origins[0].key, "detection.dead_band");
  std::string source;
  const LoadResult r = loadMissionBehaviorConfig(section, path, origins, &source);
  EXPECT_NE(joined(r.errors).find("--set behavior.overrides.detection.dead_band=-1"),
            std::string::npos)
      << joined(r.errors);
}

TEST(MissionBehavior, GivenBadSectionsThenEachErrorNamesTheKey) {
  const std::string dir = scratch("bad");
  double duration_s = 60.0;
  MissionBehaviorSection section;
  std::vector<std::string> errors;
  EXPECT_FALSE(readSection(dir + "/a.yaml", "duration_s: 0.5\n", &duration_s, &section, &errors));
  EXPECT_NE(joined(errors).find("duration_s: value 0.5 is outside"), std::string::npos)
      << joined(errors);
  EXPECT_FALSE(readSection(dir + "/b.yaml", "behavior:\n  overrides: [1, 2]\n", &duration_s,
                           &section, &errors));
  EXPECT_NE(joined(errors).find(":2:3: behavior.overrides: must be a map"), std::string::npos)
      << joined(errors);
  EXPECT_FALSE(readSection(dir + "/c.yaml", "behavior: {config: x.yaml, config: y.yaml}\n",
                           &duration_s, &section, &errors));
  EXPECT_NE(joined(errors).find("behavior.config"), std::string::npos) << joined(errors);
}

TEST(MissionBehavior, GivenABehaviorConfigThatCannotBeReadThenAnErrorNotAThrow) {
  const std::string dir = scratch("unreadable");
  MissionBehaviorSection section;
  std::string source;
  section.config = "missing.yaml";
  LoadResult r = loadMissionBehaviorConfig(section, dir + "/m.yaml", {}, &source);
  EXPECT_EQ(source, dir + "/missing.yaml");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(joined(r.errors).find("missing.yaml: cannot open file"), std::string::npos)
      << joined(r.errors);
  fs::create_directories(dir + "/folder.yaml");  // a folder where the file should be
  section.config = "folder.yaml";
  r = loadMissionBehaviorConfig(section, dir + "/m.yaml", {}, &source);
  EXPECT_FALSE(r.ok());
  std::ofstream(dir + "/broken.yaml") << "detection: {threshold: [\n";
  section.config = "broken.yaml";
  r = loadMissionBehaviorConfig(section, dir + "/m.yaml", {}, &source);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(joined(r.errors).find("YAML syntax error"), std::string::npos) << joined(r.errors);
}

TEST(MissionBehavior, GivenNestedOverridesThenMergedKeyByKey) {
  YAML::Node base = YAML::Load("a: {b: 1, c: 2}\nd: 3\n");
  mergeYaml(base, YAML::Load("a: {c: 5}\ne: 6\n"));
  EXPECT_EQ(base["a"]["b"].as<int>(), 1);
  EXPECT_EQ(base["a"]["c"].as<int>(), 5);
  EXPECT_EQ(base["d"].as<int>(), 3);
  EXPECT_EQ(base["e"].as<int>(), 6);
}

// Issue 13: a key given twice in `behavior.overrides` was merged once (the last won, silently).
TEST(MissionBehavior, GivenADuplicateKeyInTheOverridesThenAnErrorAtItsLineNamingTheKey) {
  const std::string dir = scratch("duplicate");
  const std::string path = dir + "/m.yaml";
  double duration_s = 60.0;
  MissionBehaviorSection section;
  std::vector<std::string> errors;
  ASSERT_TRUE(readSection(path,
                          "behavior:\n  config: " TRENCH_FINDER_SOURCE_DIR
                          "/config/trench_finder.yaml\n  overrides:\n    planner:\n"
                          "      tracking: paper\n      tracking: predictive\n"
                          "    search: {mode: box}\n    search: {mode: spiral}\n"
                          "    lists: [{a: 1, a: 2}]\n",
                          &duration_s, &section, &errors))
      << joined(errors);
  std::string source;
  const LoadResult r = loadMissionBehaviorConfig(section, path, {}, &source);
  ASSERT_FALSE(r.ok());
  const std::string all = joined(r.errors);
  EXPECT_NE(all.find(path + ":6:7: planner.tracking: duplicate key (first at line 5)"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find(path + ":8:5: search: duplicate key (first at line 7)"), std::string::npos)
      << all;
  EXPECT_NE(all.find("lists[0].a: duplicate key"), std::string::npos) << all;
}

TEST(MissionBehavior, GivenADuplicateKeyInACommandLineOverrideThenTheErrorNamesTheArgument) {
  const std::string dir = scratch("duplicate_set");
  const std::string path = dir + "/m.yaml";
  const std::string value = "{planner: {tracking: paper, tracking: predictive}}";
  YAML::Node root(YAML::NodeType::Map);
  std::string error;
  ASSERT_TRUE(applyYamlOverride(root, "behavior.overrides", value, "--set", &error)) << error;
  MissionBehaviorSection section;
  section.config = TRENCH_FINDER_SOURCE_DIR "/config/trench_finder.yaml";
  section.overrides = root["behavior"]["overrides"];
  const std::vector<ValueOrigin> origins =
      behaviorOverrideOrigins({{"behavior.overrides", value}}, "--set");
  std::string source;
  const LoadResult r = loadMissionBehaviorConfig(section, path, origins, &source);
  ASSERT_EQ(r.errors.size(), 1U) << joined(r.errors);
  EXPECT_EQ(r.errors[0], "--set behavior.overrides=" + value +
                             ": planner.tracking: duplicate key (first at line 1)");
}

}  // namespace
}  // namespace trench_finder::config
