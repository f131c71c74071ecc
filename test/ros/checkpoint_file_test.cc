// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The behavior node's checkpoint file (ros/checkpoint_file.h): the atomic write, reading it
// back, a missing file, a folder, a truncated file, a checkpoint of another configuration
// or of a later run (set aside as PATH.rejected), the interval, and the config tag. The
// checkpoints here are made with core/checkpoint.h's header over a made-up payload; the
// stack's own save and restore are the core's tests, the node's use of them the rostest
// restart_resume.test.
#include "trench_finder/ros/checkpoint_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/config.h"

namespace trench_finder::ros1 {
namespace {

namespace fs = std::filesystem;
constexpr std::uint64_t kTag = 0x1234567890abcdefULL;
constexpr std::size_t kPayload = 1000;
constexpr std::size_t kBytes = core::kCheckpointHeaderBytes + kPayload;

std::string scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() /
                     ("trench_finder_checkpoint_file_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

// A checkpoint of a BehaviorStack (as far as its header goes) of time `t_s`.
std::vector<std::uint8_t> checkpoint(double t_s, std::uint64_t tag = kTag, std::uint8_t fill = 7,
                                     std::size_t payload = kPayload) {
  std::vector<std::uint8_t> b(core::kCheckpointHeaderBytes + payload, fill);
  core::checkpointWriteHeader(b.data(), core::kCheckpointWhatBehaviorStack, tag, payload,
                              core::Time::fromSeconds(t_s));
  return b;
}

std::vector<std::uint8_t> readAll(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

void writeRaw(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

std::vector<std::string> folderEntries(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(CheckpointFileWrite, GivenAnOldFileWhenWrittenThenReplacedWholeAndNoTemporaryLeft) {
  const std::string dir = scratch("write");
  const std::string path = dir + "/behavior.ckpt";
  const std::vector<std::uint8_t> first = checkpoint(10.0, kTag, 1);
  const std::vector<std::uint8_t> second = checkpoint(20.0, kTag, 2);
  std::string error;
  ASSERT_TRUE(writeCheckpointFile(path, path + ".tmp-1", first.data(), first.size(), &error))
      << error;
  EXPECT_EQ(readAll(path), first);
  const std::string other_name = dir + "/other";
  fs::create_hard_link(path, other_name);  // keeps the old inode alive: it must not change
  ASSERT_TRUE(writeCheckpointFile(path, path + ".tmp-1", second.data(), second.size(), &error))
      << error;
  EXPECT_EQ(readAll(path), second);
  EXPECT_EQ(readAll(other_name), first) << "the old file was written in place, not replaced";
  EXPECT_EQ(folderEntries(dir), (std::vector<std::string>{"behavior.ckpt", "other"}));
}

TEST(CheckpointFileWrite, GivenNoFolderWhenWrittenThenFalseNamingThePath) {
  const std::string dir = scratch("nofolder");
  const std::string path = dir + "/missing/behavior.ckpt";
  const std::vector<std::uint8_t> b = checkpoint(1.0);
  std::string error;
  EXPECT_FALSE(writeCheckpointFile(path, path + ".tmp-1", b.data(), b.size(), &error));
  EXPECT_NE(error.find(path + ".tmp-1: cannot create"), std::string::npos) << error;
}

TEST(CheckpointFileWrite, GivenAFolderAtThePathWhenWrittenThenFalseAndTheFolderKept) {
  const std::string dir = scratch("folderpath");
  const std::string path = dir + "/behavior.ckpt";
  fs::create_directories(path + "/inside");
  const std::vector<std::uint8_t> b = checkpoint(1.0);
  std::string error;
  EXPECT_FALSE(writeCheckpointFile(path, path + ".tmp-1", b.data(), b.size(), &error));
  EXPECT_NE(error.find("cannot rename"), std::string::npos) << error;
  EXPECT_TRUE(fs::is_directory(path + "/inside"));
  EXPECT_FALSE(fs::exists(path + ".tmp-1")) << "the temporary file was left behind";
}

TEST(CheckpointFileRead, GivenAFileWhenReadThenItsBytes) {
  const std::string dir = scratch("read");
  const std::string path = dir + "/behavior.ckpt";
  const std::vector<std::uint8_t> b = checkpoint(5.0);
  writeRaw(path, b);
  std::vector<std::uint8_t> into(kBytes);
  std::size_t size = 0;
  std::string error;
  ASSERT_EQ(readCheckpointFile(path, into.data(), into.size(), &size, &error), FileRead::kRead)
      << error;
  EXPECT_EQ(size, b.size());
  EXPECT_EQ(into, b);
}

TEST(CheckpointFileRead, GivenNothingAFolderOrAnOversizedFileWhenReadThenMissingOrFailed) {
  const std::string dir = scratch("readbad");
  std::vector<std::uint8_t> into(kBytes);
  std::size_t size = 99;
  std::string error;
  EXPECT_EQ(readCheckpointFile(dir + "/none", into.data(), into.size(), &size, &error),
            FileRead::kMissing);
  EXPECT_EQ(size, 0U);
  EXPECT_EQ(readCheckpointFile(dir, into.data(), into.size(), &size, &error), FileRead::kFailed);
  EXPECT_EQ(error, dir + ": is a folder, not a file");
  const std::string fifo = dir + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(readCheckpointFile(fifo, into.data(), into.size(), &size, &error), FileRead::kFailed);
  EXPECT_EQ(error, fifo + ": not a regular file");
  const std::string big = dir + "/big";
  writeRaw(big, std::vector<std::uint8_t>(kBytes + 1, 0));
  EXPECT_EQ(readCheckpointFile(big, into.data(), into.size(), &size, &error), FileRead::kFailed);
  EXPECT_NE(error.find(big + ": 1049 bytes, more than the 1048"), std::string::npos) << error;
}

TEST(CheckpointFileOpen, GivenNoFileWhenOpenedThenAFreshStart) {
  const std::string dir = scratch("opennone");
  CheckpointFile f(dir + "/behavior.ckpt", 60.0, kTag, kBytes);
  EXPECT_EQ(f.open(), CheckpointFile::Found::kNothing);
  std::size_t size = 1;
  EXPECT_EQ(f.takePending(core::Time::fromSeconds(1.0), &size), nullptr);
  EXPECT_EQ(size, 0U);
}

TEST(CheckpointFileOpen, GivenNoFolderWhenOpenedThenTheFolderIsCreatedAndWritesWork) {
  const std::string dir = scratch("openmkdir");
  const std::string path = dir + "/a/b/behavior.ckpt";
  CheckpointFile f(path, 60.0, kTag, kBytes);
  EXPECT_EQ(f.open(), CheckpointFile::Found::kNothing) << f.message();
  EXPECT_TRUE(fs::is_directory(dir + "/a/b"));
  const std::vector<std::uint8_t> b = checkpoint(1.0);
  std::copy(b.begin(), b.end(), f.buffer());
  std::string error;
  EXPECT_TRUE(f.write(b.size(), core::Time::fromSeconds(1.0), &error)) << error;
  EXPECT_EQ(readAll(path), b);
}

TEST(CheckpointFileOpen, GivenTemporariesOfDeadWritersWhenOpenedThenOnlyThoseAreRemoved) {
  const std::string dir = scratch("openstale");
  const std::string path = dir + "/behavior.ckpt";
  const std::string live = path + ".tmp-" + std::to_string(::getpid());
  const std::vector<std::string> kept = {live, path + ".tmp-x1", dir + "/other.ckpt.tmp-999999"};
  for (const std::string& p : kept) writeRaw(p, {1});
  writeRaw(path + ".tmp-999999999", {1});  // beyond pid_max (4194304): not running
  CheckpointFile f(path, 60.0, kTag, kBytes);
  EXPECT_EQ(f.open(), CheckpointFile::Found::kNothing) << f.message();
  EXPECT_EQ(f.staleTemporaries(), 1);
  EXPECT_FALSE(fs::exists(path + ".tmp-999999999"));
  for (const std::string& p : kept) EXPECT_TRUE(fs::exists(p)) << p;
}

TEST(CheckpointFileOpen, GivenACheckpointWhenTheFirstTickIsLaterThenItIsRestoredOnce) {
  const std::string dir = scratch("openok");
  const std::string path = dir + "/behavior.ckpt";
  const std::vector<std::uint8_t> b = checkpoint(30.0);
  writeRaw(path, b);
  CheckpointFile f(path, 60.0, kTag, kBytes);
  ASSERT_EQ(f.open(), CheckpointFile::Found::kPending) << f.message();
  EXPECT_EQ(f.info().time, core::Time::fromSeconds(30.0));
  std::size_t size = 0;
  const std::uint8_t* data = f.takePending(core::Time::fromSeconds(30.0), &size);
  ASSERT_NE(data, nullptr) << "a first tick at the checkpoint's time resumes it";
  EXPECT_EQ(std::vector<std::uint8_t>(data, data + size), b);
  EXPECT_EQ(f.takePending(core::Time::fromSeconds(31.0), &size), nullptr) << "only once";
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".rejected"));
}

TEST(CheckpointFileOpen, GivenACheckpointOfALaterRunWhenTheFirstTickIsEarlierThenSetAside) {
  const std::string dir = scratch("openlater");
  const std::string path = dir + "/behavior.ckpt";
  const std::vector<std::uint8_t> b = checkpoint(300.0);
  writeRaw(path, b);
  CheckpointFile f(path, 60.0, kTag, kBytes);
  ASSERT_EQ(f.open(), CheckpointFile::Found::kPending) << f.message();
  std::size_t size = 0;
  EXPECT_EQ(f.takePending(core::Time::fromSeconds(12.5), &size), nullptr);
  EXPECT_NE(f.message().find("later than this run's first tick (t = 12.500 s)"), std::string::npos)
      << f.message();
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(readAll(path + ".rejected"), b);
}

TEST(CheckpointFileOpen, GivenACheckpointOfAnotherConfigurationWhenOpenedThenSetAside) {
  const std::string dir = scratch("openother");
  const std::string path = dir + "/behavior.ckpt";
  const std::vector<std::uint8_t> b = checkpoint(30.0, kTag + 1);
  writeRaw(path, b);
  CheckpointFile f(path, 60.0, kTag, kBytes);
  EXPECT_EQ(f.open(), CheckpointFile::Found::kRejected);
  EXPECT_EQ(f.message(),
            path +
                ": not resumed: written under another configuration (its config tag "
                "1234567890abcdf0, this node's 1234567890abcdef); the file is kept as " +
                path + ".rejected and the mission starts fresh");
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(readAll(path + ".rejected"), b);
  std::size_t size = 0;
  EXPECT_EQ(f.takePending(core::Time::fromSeconds(40.0), &size), nullptr);
}

TEST(CheckpointFileOpen, GivenATruncatedOrForeignFileWhenOpenedThenSetAsideWithTheReason) {
  const std::string dir = scratch("opentrunc");
  const std::string path = dir + "/behavior.ckpt";
  struct Case {
    std::vector<std::uint8_t> bytes;
    const char* reason;
  };
  std::vector<std::uint8_t> truncated = checkpoint(30.0);
  truncated.resize(truncated.size() - 10);
  std::vector<std::uint8_t> header_only = checkpoint(30.0);
  header_only.resize(20);
  std::vector<std::uint8_t> flipped = checkpoint(30.0);
  flipped.back() ^= 0x40;
  const std::vector<Case> cases = {
      {truncated, core::toString(core::CheckpointStatus::kTooSmall)},
      {header_only, core::toString(core::CheckpointStatus::kTooSmall)},
      {flipped, core::toString(core::CheckpointStatus::kCorrupt)},
      {std::vector<std::uint8_t>(100, 'x'),
       core::toString(core::CheckpointStatus::kNotACheckpoint)},
      {checkpoint(30.0, kTag, 7, kPayload - 8),
       core::toString(core::CheckpointStatus::kOtherLayout)},
      {std::vector<std::uint8_t>(), core::toString(core::CheckpointStatus::kNotACheckpoint)},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    fs::remove(path + ".rejected");
    writeRaw(path, cases[i].bytes);
    CheckpointFile f(path, 60.0, kTag, kBytes);
    EXPECT_EQ(f.open(), CheckpointFile::Found::kRejected) << "case " << i;
    EXPECT_NE(f.message().find(std::string("not resumed: ") + cases[i].reason), std::string::npos)
        << "case " << i << ": " << f.message();
    EXPECT_FALSE(fs::exists(path)) << "case " << i;
    EXPECT_EQ(readAll(path + ".rejected"), cases[i].bytes) << "case " << i;
  }
}

TEST(CheckpointFileOpen, GivenAFolderAtThePathWhenOpenedThenFailedAndLeftAlone) {
  const std::string dir = scratch("openfolder");
  const std::string path = dir + "/behavior.ckpt";
  fs::create_directories(path);
  CheckpointFile f(path, 60.0, kTag, kBytes);
  EXPECT_EQ(f.open(), CheckpointFile::Found::kFailed);
  EXPECT_NE(f.message().find(path + ": is a folder, not a file"), std::string::npos) << f.message();
  EXPECT_TRUE(fs::is_directory(path));
  EXPECT_FALSE(fs::exists(path + ".rejected"));
  std::string error;
  EXPECT_FALSE(f.write(kBytes, core::Time::fromSeconds(1.0), &error));
  EXPECT_EQ(f.failures(), 1U);
  EXPECT_EQ(f.written(), 0U);
}

TEST(CheckpointFileInterval, GivenTicksWhenAnIntervalHasPassedThenDueAndWrittenAtomically) {
  const std::string dir = scratch("interval");
  const std::string path = dir + "/behavior.ckpt";
  CheckpointFile f(path, 10.0, kTag, kBytes);
  ASSERT_EQ(f.capacity(), kBytes);
  EXPECT_FALSE(f.due(core::Time::fromSeconds(100.0))) << "no interval started";
  f.startInterval(core::Time::fromSeconds(0.1));
  EXPECT_FALSE(f.due(core::Time::fromSeconds(10.0)));
  EXPECT_TRUE(f.due(core::Time::fromSeconds(10.1)));
  const std::vector<std::uint8_t> b = checkpoint(10.1);
  std::copy(b.begin(), b.end(), f.buffer());
  std::string error;
  ASSERT_TRUE(f.write(b.size(), core::Time::fromSeconds(10.1), &error)) << error;
  EXPECT_EQ(f.written(), 1U);
  EXPECT_FALSE(f.due(core::Time::fromSeconds(20.0)));
  EXPECT_TRUE(f.due(core::Time::fromSeconds(20.1)));
  EXPECT_EQ(readAll(path), b);
  EXPECT_EQ(folderEntries(dir), std::vector<std::string>{"behavior.ckpt"});
  // Read back by the next run.
  CheckpointFile next(path, 10.0, kTag, kBytes);
  EXPECT_EQ(next.open(), CheckpointFile::Found::kPending) << next.message();
  EXPECT_EQ(next.info().time, core::Time::fromSeconds(10.1));
}

TEST(BehaviorConfigTag, GivenTheSameConfigurationThenTheSameTagAndAnyChangeAnother) {
  const core::TrenchFinderConfig base;
  const std::string text = behaviorConfigText(base);
  EXPECT_EQ(text.find("<unhandled custom key>"), std::string::npos)
      << "a custom key of the schema that behaviorConfigText() does not write:\n"
      << text;
  EXPECT_NE(text.find("mission.cell_size_m: "), std::string::npos) << text;
  EXPECT_NE(text.find("mission.search_origin: {x: 700, y: 800}"), std::string::npos) << text;
  EXPECT_EQ(behaviorConfigTag(base), behaviorConfigTag(core::TrenchFinderConfig{}));
  EXPECT_NE(behaviorConfigTag(base), 0U);

  core::TrenchFinderConfig c = base;
  c.detection.threshold += 1e-9;  // a number, to the last digits
  EXPECT_NE(behaviorConfigTag(c), behaviorConfigTag(base));
  c = base;
  c.search.mode = core::SearchMode::kLawnmower;  // an enumeration
  EXPECT_NE(behaviorConfigTag(c), behaviorConfigTag(base));
  c = base;
  c.mission.has_search_origin = false;  // the custom keys
  EXPECT_NE(behaviorConfigTag(c), behaviorConfigTag(base));
  c = base;
  c.planner.lookup.ranks = {0};
  EXPECT_NE(behaviorConfigTag(c), behaviorConfigTag(base));
}

}  // namespace
}  // namespace trench_finder::ros1
