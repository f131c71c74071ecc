// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Opening input files (config/input_file.h): only regular files are read; a folder, a FIFO, a
// device, a name too long or a missing file is a message naming the path, never a block or
// an exception (issue 13, "Crashes").
#include "trench_finder/config/input_file.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <future>
#include <string>

namespace trench_finder::config {
namespace {

std::string scratch(const std::string& name) {
  return ::testing::TempDir() + "/tf_input_file_test_" + std::to_string(::getpid()) + "_" + name;
}

// readInputFile(path) on another thread; fails the test (and unblocks it) after 5 s.
bool readWithin5s(const std::string& path, std::string* text, std::string* error) {
  auto result = std::async(std::launch::async,
                           [&path, text, error] { return readInputFile(path, text, error); });
  if (result.wait_for(std::chrono::seconds(5)) != std::future_status::ready) {
    ADD_FAILURE() << path << ": the read blocked";
    const int writer = ::open(path.c_str(), O_WRONLY | O_NONBLOCK);  // releases a FIFO reader
    if (writer >= 0) ::close(writer);
  }
  return result.get();
}

TEST(InputFile, GivenARegularFileWhenReadThenItsBytes) {
  const std::string path = scratch("regular.yaml");
  std::ofstream(path, std::ios::binary) << std::string("a: 1\n\0b: 2\n", 11);
  std::string text;
  std::string error;
  ASSERT_TRUE(readInputFile(path, &text, &error)) << error;
  EXPECT_EQ(text, std::string("a: 1\n\0b: 2\n", 11));
  EXPECT_EQ(inputFileProblem(path), "");
  std::remove(path.c_str());
}

TEST(InputFile, GivenAMissingFileWhenReadThenCannotOpenAndMissing) {
  const std::string path = scratch("absent.yaml");
  std::string text;
  std::string error;
  EXPECT_FALSE(readInputFile(path, &text, &error));
  EXPECT_EQ(error, path + ": cannot open file");
  bool missing = false;
  EXPECT_EQ(inputFileProblem(path, &missing), path + ": cannot open file");
  EXPECT_TRUE(missing);
  EXPECT_EQ(inputFileProblem("", &missing), "(empty path): cannot open file");
}

TEST(InputFile, GivenAFolderWhenReadThenRefusedNamingThePath) {
  std::string text;
  std::string error;
  EXPECT_FALSE(readInputFile("/tmp", &text, &error));
  EXPECT_EQ(error, "/tmp: cannot open file: a folder, not a regular file");
  bool missing = true;
  EXPECT_EQ(inputFileProblem("/tmp", &missing), error);
  EXPECT_FALSE(missing);
}

TEST(InputFile, GivenAFifoWithoutWriterWhenReadThenRefusedAtOnceNamingThePath) {
  const std::string path = scratch("fifo");
  std::remove(path.c_str());
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  std::string text;
  std::string error;
  EXPECT_FALSE(readWithin5s(path, &text, &error));
  EXPECT_EQ(error, path + ": cannot open file: a FIFO (named pipe), not a regular file");
  std::remove(path.c_str());
}

TEST(InputFile, GivenADeviceWhenReadThenRefusedWithoutReadingIt) {
  std::string text;
  std::string error;
  EXPECT_FALSE(readWithin5s("/dev/zero", &text, &error));
  EXPECT_EQ(error, "/dev/zero: cannot open file: a device, not a regular file");
}

TEST(InputFile, GivenAPathComponentOver255CharactersWhenReadThenCannotOpenWithTheReason) {
  const std::string path = "/tmp/" + std::string(300, 'a') + "/x.yaml";
  std::string text;
  std::string error;
  EXPECT_FALSE(readInputFile(path, &text, &error));
  EXPECT_EQ(error, path + ": cannot open file (File name too long)");
  bool missing = true;
  EXPECT_FALSE(inputFileProblem(path, &missing).empty());
  EXPECT_FALSE(missing);
}

TEST(InputFile, GivenAFileLargerThanTheLimitWhenReadThenTooLarge) {
  const std::string path = scratch("large.yaml");
  std::ofstream(path) << std::string(100, 'x');
  std::string text = "kept";
  std::string error;
  EXPECT_FALSE(readInputFile(path, &text, &error, 99));
  EXPECT_EQ(error, path + ": too large (100 bytes, at most 99)");
  EXPECT_EQ(text, "kept");
  EXPECT_TRUE(readInputFile(path, &text, &error, 100)) << error;
  std::remove(path.c_str());
}

}  // namespace
}  // namespace trench_finder::config
