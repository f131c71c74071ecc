// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The schema layer (yaml_schema.h): unknown and duplicate keys, types, ranges, required keys
// and all-or-nothing groups, every error at file:line:col or at its --set argument, and the
// generated documentation.
#include "trench_finder/config/yaml_schema.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "trench_finder/config/config_yaml.h"

namespace trench_finder::config::schema {
namespace {

std::string dump(const std::vector<std::string>& errors) {
  std::string out;
  for (const std::string& e : errors) out += e + "\n";
  return out;
}

struct Values {
  double speed = 1.5;
  int count = 3;
  std::uint64_t seed = 7;
  bool on = false;
  std::string name = "x";
  double north = 0.0;
  double east = 0.0;
};

Key demoSchema(Values* v) {
  return section("",
                 {
                     number("speed_mps", &v->speed).within(0.0, 10.0).unit("m/s").doc("speed"),
                     integer("count", &v->count).within(0, 8),
                     unsigned64("seed", &v->seed),
                     boolean("on", &v->on),
                     text("name", &v->name),
                     section("origin", {number("north_m", &v->north), number("east_m", &v->east)})
                         .allOrNothing({"north_m", "east_m"}),
                 });
}

std::vector<std::string> checkText(
    const std::string& yaml, Values* v,
    const std::vector<std::pair<std::string, std::string>>& sets = {}) {
  YAML::Node root = YAML::Load(yaml);
  Context ctx("f.yaml");
  for (const auto& [key, value] : sets) {
    std::string error;
    EXPECT_TRUE(applyYamlOverride(root, key, value, "--set", &error)) << error;
    ctx.addOrigin(key, "--set " + key + "=" + value, false);
  }
  (void)check(demoSchema(v), root, "", &ctx);
  return ctx.errors();
}

TEST(YamlSchema, GivenValidKeysThenValuesStoredAndNoErrors) {
  Values v;
  const auto errors = checkText(
      "speed_mps: 2.5\ncount: 4\nseed: 9\non: true\nname: abc\norigin: {north_m: 1, east_m: 2}\n",
      &v);
  EXPECT_TRUE(errors.empty()) << dump(errors);
  EXPECT_DOUBLE_EQ(v.speed, 2.5);
  EXPECT_EQ(v.count, 4);
  EXPECT_EQ(v.seed, 9u);
  EXPECT_TRUE(v.on);
  EXPECT_EQ(v.name, "abc");
  EXPECT_DOUBLE_EQ(v.north, 1.0);
  EXPECT_DOUBLE_EQ(v.east, 2.0);
}

TEST(YamlSchema, GivenUnknownKeyThenFileLineColumnAndSuggestion) {
  Values v;
  const auto errors = checkText("speed_mps: 1\nspeed_mp: 2\nbanana: 3\n", &v);
  ASSERT_EQ(errors.size(), 2u) << dump(errors);
  EXPECT_EQ(errors[0], "f.yaml:2:1: speed_mp: unknown key 'speed_mp'; did you mean 'speed_mps'?");
  EXPECT_EQ(errors[1],
            "f.yaml:3:1: banana: unknown key 'banana'; expected one of: speed_mps, count, seed, "
            "on, name, origin");
}

TEST(YamlSchema, GivenDuplicateKeyThenErrorAtTheSecondAndTheFirstKept) {
  Values v;
  const auto errors = checkText("count: 2\norigin:\n  north_m: 1\n  north_m: 5\ncount: 6\n", &v);
  ASSERT_EQ(errors.size(), 3u) << dump(errors);
  EXPECT_EQ(errors[0], "f.yaml:4:3: origin.north_m: duplicate key (first at line 3)");
  EXPECT_EQ(errors[1], "f.yaml:2:1: origin: missing east_m");
  EXPECT_EQ(errors[2], "f.yaml:5:1: count: duplicate key (first at line 1)");
  EXPECT_EQ(v.count, 2);
  EXPECT_DOUBLE_EQ(v.north, 1.0);
}

TEST(YamlSchema, GivenWrongTypesThenEachNamedWithWhatWasGiven) {
  Values v;
  const auto errors =
      checkText("speed_mps: \"2\"\ncount: 2.5\nseed: -1\non: yes\nname: [a]\norigin: 3\n", &v);
  ASSERT_EQ(errors.size(), 6u) << dump(errors);
  EXPECT_EQ(errors[0], "f.yaml:1:1: speed_mps: expected a number, got the string \"2\"");
  EXPECT_EQ(errors[1], "f.yaml:2:1: count: expected an integer, got '2.5'");
  EXPECT_EQ(errors[2], "f.yaml:3:1: seed: expected a non-negative integer, got '-1'");
  EXPECT_EQ(errors[3], "f.yaml:4:1: on: expected true or false, got 'yes'");
  EXPECT_EQ(errors[4], "f.yaml:5:1: name: expected a string, got a list");
  EXPECT_EQ(errors[5], "f.yaml:6:1: origin: expected a map, got '3'");
  EXPECT_DOUBLE_EQ(v.speed, 1.5) << "a bad value leaves the default";
}

TEST(YamlSchema, GivenOutOfRangeValuesThenTheRangeIsNamed) {
  Values v;
  const auto errors = checkText("speed_mps: 11\ncount: 9\n", &v);
  ASSERT_EQ(errors.size(), 2u) << dump(errors);
  EXPECT_EQ(errors[0], "f.yaml:1:1: speed_mps: value 11 is outside [0, 10]");
  EXPECT_EQ(errors[1], "f.yaml:2:1: count: value 9 is outside [0, 8]");
  Values n;
  const auto nan = checkText("speed_mps: .nan\n", &n);
  ASSERT_EQ(nan.size(), 1u) << dump(nan);
  EXPECT_EQ(nan[0], "f.yaml:1:1: speed_mps: value .nan is outside [0, 10]");
}

TEST(YamlSchema, GivenHalfAGroupThenTheMissingKeyIsNamedAndNoneOrBothAreFine) {
  Values v;
  const auto half = checkText("origin:\n  east_m: 4\n", &v);
  ASSERT_EQ(half.size(), 1u) << dump(half);
  EXPECT_EQ(half[0], "f.yaml:1:1: origin: missing north_m");
  Values w;
  EXPECT_TRUE(checkText("origin: {}\n", &w).empty());
  EXPECT_TRUE(checkText("origin:\n", &w).empty());
}

TEST(YamlSchema, GivenRequiredKeyAbsentThenErrorAtTheEnclosingMap) {
  double d = 0.0;
  const Key k = section("", {section("s", {number("d", &d).required("is required (metres)")})});
  Context ctx("r.yaml");
  (void)check(k, YAML::Load("a: 1\ns:\n  e: 2\n"), "", &ctx);
  ASSERT_EQ(ctx.errors().size(), 3u) << dump(ctx.errors());
  EXPECT_EQ(ctx.errors()[0], "r.yaml:1:1: a: unknown key 'a'; did you mean 's'?");
  EXPECT_EQ(ctx.errors()[1], "r.yaml:3:3: s.e: unknown key 'e'; did you mean 'd'?");
  EXPECT_EQ(ctx.errors()[2], "r.yaml:2:1: s.d: is required (metres)");
}

TEST(YamlSchema, GivenSetValuesThenErrorsNameTheArgumentNotALine) {
  Values v;
  const auto errors = checkText("speed_mps: 1\n", &v,
                                {{"speed_mps", "fast"}, {"count", "99"}, {"orign.north_m", "1"}});
  ASSERT_EQ(errors.size(), 3u) << dump(errors);
  EXPECT_EQ(errors[0], "--set speed_mps=fast: speed_mps: expected a number, got 'fast'");
  EXPECT_EQ(errors[1], "--set count=99: count: value 99 is outside [0, 8]");
  EXPECT_EQ(errors[2], "--set orign.north_m=1: orign: unknown key 'orign'; did you mean 'origin'?");
}

TEST(YamlSchema, GivenAnOriginWithMarksThenItsLabelAndTheNodesLine) {
  Values v;
  Context ctx("base.yaml");
  ctx.addOrigin("origin", "mission.yaml", true);
  (void)check(demoSchema(&v), YAML::Load("count: 1\norigin:\n  north_m: x\n  east_m: 1\n"), "",
              &ctx);
  ASSERT_EQ(ctx.errors().size(), 1u) << dump(ctx.errors());
  EXPECT_EQ(ctx.errors()[0], "mission.yaml:3:3: origin.north_m: expected a number, got 'x'");
}

TEST(YamlSchema, GivenEntriesOfAUserNamedMapThenDuplicatesReported) {
  Context ctx("e.yaml");
  const auto e = entries(YAML::Load("a: 1\nb: 2\na: 3\n"), "worlds", &ctx);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].first, "a");
  EXPECT_EQ(e[1].first, "b");
  ASSERT_EQ(ctx.errors().size(), 1u);
  EXPECT_EQ(ctx.errors()[0], "e.yaml:3:1: worlds.a: duplicate key (first at line 1)");
}

TEST(YamlSchema, GivenNonMapOrGarbageThenNoThrow) {
  Values v;
  Context ctx("g.yaml");
  EXPECT_FALSE(check(demoSchema(&v), YAML::Load("[1, 2]"), "", &ctx));
  ASSERT_EQ(ctx.errors().size(), 1u);
  EXPECT_EQ(ctx.errors()[0], "g.yaml:1:1: (top level): expected a map, got a list");
  Context none("n.yaml");
  EXPECT_TRUE(check(demoSchema(&v), YAML::Node(), "", &none));
}

TEST(YamlSchema, GivenDeclarationsThenDocTableRowsWithDefaults) {
  Values v;
  const std::string t = docTable(demoSchema(&v), "ref");
  EXPECT_NE(t.find("| key | unit | default | range | meaning | ref |\n|---|---|---|---|---|---|\n"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("| `speed_mps` | m/s | 1.5 |  | speed | — |"), std::string::npos) << t;
  EXPECT_NE(t.find("| `origin.north_m` | — | 0.0 |"), std::string::npos) << t;
  EXPECT_NE(t.find("| `on` | — | `false` |"), std::string::npos) << t;
}

TEST(YamlSchema, GivenMarkersThenOnlyTheirContentIsReplaced) {
  const auto tables = [](const std::string& name, std::string* table) {
    if (name != "a") return false;
    *table = "NEW\n";
    return true;
  };
  std::string out;
  std::string error;
  ASSERT_TRUE(fillGenerated("x\n<!-- generated: a -->\nOLD\nOLD\n<!-- end generated -->\ny\n",
                            tables, &out, &error))
      << error;
  EXPECT_EQ(out, "x\n<!-- generated: a -->\nNEW\n<!-- end generated -->\ny\n");
  EXPECT_FALSE(
      fillGenerated("<!-- generated: b -->\n<!-- end generated -->\n", tables, &out, &error));
  EXPECT_EQ(error, "line 1: no generated table named 'b'");
  EXPECT_FALSE(fillGenerated("<!-- generated: a -->\n", tables, &out, &error));
  EXPECT_EQ(error, "line 1: 'a' has no <!-- end generated -->");
}

TEST(YamlSchema, GivenTheBehaviorConfigThenEveryDocumentedSectionHasATable) {
  for (const char* name : {"arbiter", "sensor", "detection", "planner", "search", "survey",
                           "mission", "safety", "adaptive"}) {
    std::string table;
    EXPECT_TRUE(behaviorConfigDocTable(name, &table)) << name;
    EXPECT_NE(table.find("| key | unit | default |"), std::string::npos) << name;
  }
  std::string table;
  EXPECT_FALSE(behaviorConfigDocTable("nope", &table));
}

// The behavior config through loadConfigNode: a --set value and an embedding file's override
// are reported at their origin, a duplicate key and a half-given search_origin are errors.
TEST(YamlSchema, GivenBehaviorConfigOriginsThenErrorsPointThere) {
  YAML::Node root = YAML::Load("detection:\n  threshold: 7\n  threshold: 8\n");
  std::string error;
  ASSERT_TRUE(applyYamlOverride(root, "search.interval_m", "wide", "--set", &error)) << error;
  const LoadResult r = loadConfigNode(root, "b.yaml", {{"search", "--set search.interval_m=wide"}});
  ASSERT_EQ(r.errors.size(), 2u) << dump(r.errors);
  EXPECT_EQ(r.errors[0], "b.yaml:3:3: detection.threshold: duplicate key (first at line 2)");
  EXPECT_EQ(r.errors[1],
            "--set search.interval_m=wide: search.interval_m: expected a number, got 'wide'");
  const LoadResult half = loadConfigString("mission:\n  search_origin: {north_m: 800}\n", "h.yaml");
  ASSERT_EQ(half.errors.size(), 1u) << dump(half.errors);
  EXPECT_EQ(half.errors[0],
            "h.yaml:2:3: mission.search_origin: missing east_m (or write `auto` for the zone "
            "centre)");
}

TEST(YamlSchema, GivenDuplicateKeysBelowANodeThenCheckUniqueKeysReportsEachAtItsLine) {
  const YAML::Node node = YAML::Load(
      "a: {b: 1, b: 2}\n"
      "c:\n"
      "  - {d: 1}\n"
      "  - {d: 1, d: 2}\n"
      "e: 1\n"
      "e: 2\n");
  Context ctx("f.yaml");
  EXPECT_FALSE(checkUniqueKeys(node, "over", &ctx));
  ASSERT_EQ(ctx.errors().size(), 3U);
  EXPECT_EQ(ctx.errors()[0], "f.yaml:1:11: over.a.b: duplicate key (first at line 1)");
  EXPECT_EQ(ctx.errors()[1], "f.yaml:4:12: over.c[1].d: duplicate key (first at line 4)");
  EXPECT_EQ(ctx.errors()[2], "f.yaml:6:1: over.e: duplicate key (first at line 5)");
  Context clean("g.yaml");
  EXPECT_TRUE(checkUniqueKeys(YAML::Load("a: {b: 1}\nc: [1, {d: 2}]\n"), "", &clean));
  EXPECT_TRUE(clean.errors().empty());
}

}  // namespace
}  // namespace trench_finder::config::schema
