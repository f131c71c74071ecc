// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/json.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace trench_finder::mission {
namespace {

// ---------------------------------------------------------------------------
// JSON (json.h): parseJson.
// ---------------------------------------------------------------------------

TEST(ParseJson, GivenNestedValuesAndEscapesWhenParsedThenValuesKeptInFileOrder) {
  Json v;
  std::string e;
  ASSERT_TRUE(parseJson(
      R"( {"z": 0, "a": [1, -2.5e1, true, null], "s": "x\"\\\n\u00e9\ud83d\ude00", "o": {}} )", &v,
      &e))
      << e;
  ASSERT_TRUE(v.is_object());
  EXPECT_EQ(v.begin().key(), "z") << "ordered_json keeps the file's order";
  const Json& a = v["a"];
  ASSERT_EQ(a.size(), 4u);
  EXPECT_DOUBLE_EQ(a[1].get<double>(), -25.0);
  EXPECT_TRUE(a[0].is_number_integer());
  EXPECT_FALSE(a[1].is_number_integer());
  EXPECT_TRUE(a[2].get<bool>());
  EXPECT_TRUE(a[3].is_null());
  EXPECT_EQ(v["s"].get<std::string>(), "x\"\\\n\xc3\xa9\xf0\x9f\x98\x80");
  EXPECT_FALSE(v.contains("missing"));
}

TEST(ParseJson, GivenMalformedTextWhenParsedThenErrorNamesTheColumn) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{\"a\": 1,}", "col 9: "},
      {"{\"a\": NaN}", "col 7: "},
      {"[1, 2", "end of input"},
      {"{\"a\" 1}", "col 6: "},
      {"\"abc", "col 5: "},
      {"01", "col 2: "},
      {"{\"a\": 1} x", "col 10: "},
      {"\"\\ud800\"", "surrogate"},
      {"", "end of input"},
      {"tru", "col 4: "},
      {"1.", "col 3: "},
  };
  for (const auto& [text, expected] : cases) {
    Json v;
    std::string e;
    EXPECT_FALSE(parseJson(text, &v, &e)) << text;
    EXPECT_NE(e.find(expected), std::string::npos) << text << " -> " << e;
    EXPECT_EQ(e.find("[json.exception"), std::string::npos) << "the library's prefix is cut: " << e;
  }
}

}  // namespace
}  // namespace trench_finder::mission
