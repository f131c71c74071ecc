// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/output_folder.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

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

// The PID of a process that has ended (a child, waited for).
long deadPid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return static_cast<long>(child);
}

// A run SIGKILLed during its writes left a truncated staging folder: the next run removes it
// and the folder holds one whole run.
TEST(OutputFolder, GivenARunKilledDuringItsWritesWhenTheNextBeginsThenItsLeftoversGo) {
  const std::string root = scratch("killed_writing");
  const std::string out = root + "/run";
  fs::create_directories(out);
  put(out + "/metrics.json", "earlier run");
  const std::string staging = root + "/.run.writing-" + std::to_string(deadPid());
  fs::create_directories(staging);
  put(staging + "/track.csv", "t_s,x\n1,");  // truncated
  OutputFolder folder;
  std::string error;
  ASSERT_TRUE(folder.begin(out, &error)) << error;
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_EQ(get(out + "/metrics.json"), "earlier run");
  put(folder.staging() + "/metrics.json", "new run");
  ASSERT_TRUE(folder.commit(&error)) << error;
  EXPECT_EQ(get(out + "/metrics.json"), "new run");
  EXPECT_EQ(entries(root), 1);
}

// Killed inside the swap (the old folder moved aside, the complete staging folder not yet in
// place): the next begin() puts the complete run in place.
TEST(OutputFolder, GivenARunKilledInsideTheSwapWhenTheNextBeginsThenTheCompleteRunIsInPlace) {
  const std::string root = scratch("killed_swap");
  const std::string out = root + "/run";
  const std::string pid = std::to_string(deadPid());
  fs::create_directories(root + "/.run.old-" + pid);
  put(root + "/.run.old-" + pid + "/metrics.json", "earlier run");
  fs::create_directories(root + "/.run.writing-" + pid);
  put(root + "/.run.writing-" + pid + "/metrics.json", "killed run, complete");
  OutputFolder folder;
  std::string error;
  ASSERT_TRUE(folder.begin(out, &error)) << error;
  EXPECT_EQ(get(out + "/metrics.json"), "killed run, complete");
  EXPECT_FALSE(fs::exists(root + "/.run.old-" + pid));
  EXPECT_FALSE(fs::exists(root + "/.run.writing-" + pid));
  // Only the old folder left (killed after the first rename, staging lost): it comes back.
  fs::remove_all(out);
  fs::remove_all(folder.staging());
  fs::create_directories(root + "/.run.old-" + pid);
  put(root + "/.run.old-" + pid + "/metrics.json", "earlier run");
  OutputFolder again;
  ASSERT_TRUE(again.begin(out, &error)) << error;
  EXPECT_EQ(get(out + "/metrics.json"), "earlier run");
}

// A staging folder of a run still running (this process) is not touched.
TEST(OutputFolder, GivenAStagingFolderOfALiveRunWhenAnotherBeginsThenLeftAlone) {
  const std::string root = scratch("live");
  const std::string live = root + "/.run.writing-1";  // PID 1 always runs
  fs::create_directories(live);
  OutputFolder folder;
  std::string error;
  ASSERT_TRUE(folder.begin(root + "/run", &error)) << error;
  EXPECT_TRUE(fs::exists(live));
}

// adopt() (a resumed run): the killed run's staging folder becomes this run's, its files kept,
// while other killed runs' leftovers are settled as begin() settles them.
TEST(OutputFolder, GivenAKilledRunsStagingFolderWhenAdoptedThenItIsThisRunsWithItsFiles) {
  const std::string root = scratch("adopt");
  const std::string out = root + "/run";
  const std::string killed = root + "/.run.writing-" + std::to_string(deadPid());
  fs::create_directories(killed);
  put(killed + "/track.csv", "t_s,x\n1,2\n");
  OutputFolder folder;
  std::string error;
  ASSERT_TRUE(folder.adopt(out, killed, &error)) << error;
  EXPECT_EQ(folder.staging(), root + "/.run.writing-" + std::to_string(::getpid()));
  EXPECT_FALSE(fs::exists(killed));
  EXPECT_EQ(get(folder.staging() + "/track.csv"), "t_s,x\n1,2\n");
  put(folder.staging() + "/metrics.json", "resumed run");
  ASSERT_TRUE(folder.commit(&error)) << error;
  EXPECT_EQ(get(out + "/track.csv"), "t_s,x\n1,2\n");
  EXPECT_EQ(entries(root), 1);
}

TEST(OutputFolder, GivenAGoneLiveOrForeignStagingFolderWhenAdoptedThenRefusedNamingIt) {
  const std::string root = scratch("adopt_refused");
  const std::string out = root + "/run";
  OutputFolder folder;
  std::string error;
  const std::string gone = root + "/.run.writing-" + std::to_string(deadPid());
  EXPECT_FALSE(folder.adopt(out, gone, &error));
  EXPECT_EQ(error, "the killed run's staging folder " + gone +
                       " is gone: the files it streamed are needed to resume (run the mission "
                       "anew)");
  const std::string live = root + "/.run.writing-1";  // PID 1 always runs
  fs::create_directories(live);
  EXPECT_FALSE(folder.adopt(out, live, &error));
  EXPECT_EQ(error, "the run that writes " + live + " (PID 1) is still running");
  EXPECT_TRUE(fs::exists(live));
  EXPECT_FALSE(folder.adopt(out, root + "/.other.writing-12", &error));
  EXPECT_EQ(error, root + "/.other.writing-12 is not a staging folder of the output folder " + out);
}

}  // namespace
}  // namespace trench_finder::mission
