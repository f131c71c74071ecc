// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Test support only: a fresh scratch folder per test, under one folder per
// test process (pid-qualified, so parallel ctest runs do not collide),
// removed at the end when every test of the process passed (kept for
// inspection otherwise). Include in ONE test file per binary.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace trench_finder::test {

inline std::string scratchRoot(const std::string& prefix) {
  return ::testing::TempDir() + prefix + std::to_string(::getpid());
}

class ScratchCleanup : public ::testing::Environment {
 public:
  explicit ScratchCleanup(std::string root) : root_(std::move(root)) {}
  void TearDown() override {
    if (!::testing::UnitTest::GetInstance()->Passed()) return;
    std::error_code ec;
    std::filesystem::remove_all(root_, ec);
    EXPECT_FALSE(ec) << root_ << ": " << ec.message();
  }

 private:
  std::string root_;
};

/// The current test's folder below `root`, created.
inline std::string scratchDirIn(const std::string& root) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string dir = root + "/" + info->test_suite_name() + "_" + info->name();
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  EXPECT_FALSE(ec) << dir << ": " << ec.message();
  return dir;
}

inline std::string readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace trench_finder::test
