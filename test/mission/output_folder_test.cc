// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/output_folder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace trench_finder::mission {
namespace {

namespace fs = std::filesystem;

std::string scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("trench_finder_output_folder_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

void put(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string get(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int entries(const std::string& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(OutputFolder, GivenANewFolderWhenCommittedThenTheFilesAndNoStagingLeft) {
  const std::string root = scratch("new");
  const std::string out = root + "/run";
  OutputFolder f;
  std::string error;
  ASSERT_TRUE(f.begin(out, &error)) << error;
  EXPECT_FALSE(fs::exists(out));  // nothing at the output folder until the commit
  put(f.staging() + "/track.csv", "t\n");
  put(f.staging() + "/metrics.json", "{}\n");
  ASSERT_TRUE(f.commit(&error)) << error;
  EXPECT_EQ(get(out + "/track.csv"), "t\n");
  EXPECT_EQ(entries(root), 1);  // only "run": the staging folder was renamed
}

TEST(OutputFolder, GivenAnEarlierRunWhenCommittedThenReplacedAsAWholeNoStaleFile) {
  const std::string root = scratch("replace");
  const std::string out = root + "/run";
  fs::create_directories(out);
  put(out + "/track.csv", "old\n");
  put(out + "/report.md", "old report\n");  // not written by the new run: must not survive
  OutputFolder f;
  std::string error;
  ASSERT_TRUE(f.begin(out + "/", &error)) << error;  // a trailing separator is the same folder
  put(f.staging() + "/track.csv", "new\n");
  EXPECT_EQ(get(out + "/track.csv"), "old\n");  // the earlier run stays whole until the commit
  ASSERT_TRUE(f.commit(&error)) << error;
  EXPECT_EQ(get(out + "/track.csv"), "new\n");
  EXPECT_FALSE(fs::exists(out + "/report.md"));
  EXPECT_EQ(entries(root), 1);
}

TEST(OutputFolder, GivenAFolderWithOtherFilesThenRefusedAndLeftAlone) {
  const std::string root = scratch("foreign");
  put(root + "/thesis.tex", "mine\n");
  put(root + "/track.csv", "t\n");
  std::string error;
  EXPECT_FALSE(checkReplaceable(root, &error));
  EXPECT_NE(error.find("'thesis.tex', which is not a mission output"), std::string::npos) << error;
  OutputFolder f;
  EXPECT_FALSE(f.begin(root, &error));
  EXPECT_EQ(get(root + "/thesis.tex"), "mine\n");
  EXPECT_EQ(entries(root), 2);
  fs::create_directories(root + "/sub/track.csv");  // a folder named as an output: not ours
  EXPECT_FALSE(checkReplaceable(root + "/sub", &error));
  fs::create_directories(root + "/sub2");
  fs::create_symlink(root + "/thesis.tex", root + "/sub2/track.csv");
  EXPECT_FALSE(checkReplaceable(root + "/sub2", &error)) << "a link is not an output";
  put(root + "/file", "x");
  EXPECT_FALSE(checkReplaceable(root + "/file", &error));
  EXPECT_NE(error.find("is not a folder"), std::string::npos) << error;
  EXPECT_TRUE(checkReplaceable(root + "/absent", &error));
}

TEST(OutputFolder, GivenSubFoldersThenCarriedIntoTheNewRun) {
  const std::string root = scratch("sub");
  const std::string out = root + "/run";
  fs::create_directories(out + "/behavior");
  put(out + "/behavior/feature_map.csv", "the behavior node's\n");
  put(out + "/track.csv", "old\n");
  OutputFolder f;
  std::string error;
  ASSERT_TRUE(f.begin(out, &error)) << error;
  put(f.staging() + "/track.csv", "new\n");
  ASSERT_TRUE(f.commit(&error)) << error;
  EXPECT_EQ(get(out + "/track.csv"), "new\n");
  EXPECT_EQ(get(out + "/behavior/feature_map.csv"), "the behavior node's\n");
  EXPECT_EQ(entries(root), 1);
}

TEST(OutputFolder, GivenAFailedOutputWhenAbandonedThenKeptAsIncompleteAndTheEarlierRunWhole) {
  const std::string root = scratch("abandon");
  const std::string out = root + "/run";
  fs::create_directories(out);
  put(out + "/metrics.json", "earlier\n");
  OutputFolder f;
  std::string error;
  ASSERT_TRUE(f.begin(out, &error)) << error;
  put(f.staging() + "/track.csv", "part\n");
  const std::string kept = f.abandon();
  EXPECT_EQ(kept, out + ".incomplete");
  EXPECT_EQ(get(kept + "/track.csv"), "part\n");
  EXPECT_EQ(get(out + "/metrics.json"), "earlier\n");
  EXPECT_EQ(entries(root), 2);  // run and run.incomplete, no staging folder
}

TEST(OutputFolder, GivenAForeignFileAppearingDuringTheWritesThenNotReplacedAndOutputsKept) {
  const std::string root = scratch("late");
  const std::string out = root + "/run";
  OutputFolder f;
  std::string error;
  ASSERT_TRUE(f.begin(out, &error)) << error;
  put(f.staging() + "/track.csv", "new\n");
  fs::create_directories(out);
  put(out + "/notes.txt", "mine\n");
  EXPECT_FALSE(f.commit(&error));
  EXPECT_NE(error.find("notes.txt"), std::string::npos) << error;
  EXPECT_EQ(get(out + "/notes.txt"), "mine\n");
  EXPECT_EQ(get(out + ".incomplete/track.csv"), "new\n");
}

}  // namespace
}  // namespace trench_finder::mission
