// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/eval/sweep_fingerprint.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace trench_finder::eval {
namespace {

namespace fs = std::filesystem;

const std::string kRoot = TRENCH_FINDER_SOURCE_DIR;

SweepConfig loadOrDie(const std::string& path) {
  const SweepLoadResult r = loadSweep(path);
  std::string all;
  for (const auto& e : r.errors) all += e + "\n";
  EXPECT_TRUE(r.ok()) << all;
  return r.config;
}

SweepFingerprint fingerprintOf(const std::string& sweep_path) {
  const SweepConfig sweep = loadOrDie(sweep_path);
  return sweepFingerprint(sweep, expandSweep(sweep), 1, 1);
}

std::vector<std::string> rolesAndNames(const SweepFingerprint& f) {
  std::vector<std::string> out;
  for (const mission::InputFile& in : f.inputs) {
    out.push_back(in.role + " " + fs::path(in.path).filename().string());
    EXPECT_EQ(in.sha256.size(), 64u) << in.path << ": " << in.error;
    EXPECT_TRUE(fs::path(in.path).is_absolute()) << in.path;
  }
  return out;
}

TEST(SweepFingerprint, GivenASweepThenEveryFileItsRunsReadOnceAndTheRunList) {
  const SweepFingerprint procedural = fingerprintOf(kRoot + "/config/sweeps/procedural.yaml");
  EXPECT_EQ(rolesAndNames(procedural),
            (std::vector<std::string>{"sweep procedural.yaml", "mission procedural.yaml",
                                      "behavior config trench_finder.yaml"}))
      << "100 generated worlds, one mission file";
  EXPECT_EQ(procedural.runs, 300);
  EXPECT_EQ(procedural.run_list_sha256.size(), 64u);
  EXPECT_EQ(procedural.build_version, mission::buildVersion());
  const std::string grid = ::testing::TempDir() + "fingerprint_grid.yaml";
  std::ofstream(grid) << "name: grid\nmissions: {m: " << kRoot
                      << "/config/missions/merimbula.yaml}\nduration_s: 600\n";
  const SweepFingerprint merimbula = fingerprintOf(grid);
  EXPECT_EQ(rolesAndNames(merimbula),
            (std::vector<std::string>{"sweep fingerprint_grid.yaml", "mission merimbula.yaml",
                                      "behavior config trench_finder.yaml",
                                      "world merimbula_anuga_10m_crop2000x1600.yaml",
                                      "world merimbula_anuga_10m_crop2000x1600_depth_f32.tif",
                                      "world merimbula_anuga_10m_crop2000x1600_depth_u16.png"}))
      << "a grid world: its sidecar and the rasters it names";
  EXPECT_TRUE(fingerprintChanges(merimbula, fingerprintOf(grid)).empty());
}

TEST(SweepFingerprint, GivenAnEditedBehaviorConfigThenTheChangeNamesItsPathAndHashes) {
  const std::string dir = ::testing::TempDir() + "fingerprint_config";
  fs::remove_all(dir);
  fs::create_directories(dir + "/config");
  fs::copy_file(kRoot + "/config/missions/mission1.yaml", dir + "/mission.yaml");
  fs::copy_file(kRoot + "/config/trench_finder.yaml", dir + "/config/trench_finder.yaml");
  std::ofstream(dir + "/sweep.yaml") << "name: fp\nmissions: {basin: mission.yaml}\n"
                                        "duration_s: 600\n";
  const SweepFingerprint before = fingerprintOf(dir + "/sweep.yaml");
  ASSERT_EQ(rolesAndNames(before).at(2), "behavior config trench_finder.yaml");
  EXPECT_EQ(before.inputs[2].path, dir + "/config/trench_finder.yaml") << "beside the mission";
  std::ofstream(dir + "/config/trench_finder.yaml", std::ios::app) << "# edited\n";
  const SweepFingerprint after = fingerprintOf(dir + "/sweep.yaml");
  EXPECT_EQ(
      fingerprintChanges(before, after),
      (std::vector<std::string>{
          "behavior config file " + dir + "/config/trench_finder.yaml changed: sha256 " +
          before.inputs[2].sha256.substr(0, 12) + " -> " + after.inputs[2].sha256.substr(0, 12)}));
  // Another duration: the sweep file, the setting and the run list.
  std::ofstream(dir + "/sweep.yaml") << "name: fp\nmissions: {basin: mission.yaml}\n"
                                        "duration_s: 1200\n";
  const std::vector<std::string> changes =
      fingerprintChanges(after, fingerprintOf(dir + "/sweep.yaml"));
  ASSERT_EQ(changes.size(), 3u);
  EXPECT_EQ(changes[0].rfind("sweep file " + dir + "/sweep.yaml changed: sha256 ", 0), 0u);
  EXPECT_EQ(changes[1], "duration_s 600 -> 1200");
  EXPECT_EQ(changes[2].rfind("run list changed: 1 runs (sha256 ", 0), 0u) << changes[2];
  SweepFingerprint rebuilt = after;
  rebuilt.build_version = "0.0.1+gfeedbeef";
  EXPECT_EQ(fingerprintChanges(rebuilt, after),
            (std::vector<std::string>{"build version 0.0.1+gfeedbeef -> " +
                                      std::string(mission::buildVersion())}));
}

TEST(SweepFingerprint, GivenTheFileWrittenThenItReadsBackTheSameFingerprints) {
  FingerprintFile file;
  file.current = fingerprintOf(kRoot + "/config/sweeps/beyond_paper.yaml");
  file.earlier.push_back({file.current, {0, 2, 5}});
  file.earlier[0].fingerprint.build_version = "older";
  const std::string path = ::testing::TempDir() + "fingerprint_roundtrip.json";
  std::ofstream(path) << fingerprintFileText(file);
  FingerprintFile back;
  std::string error;
  ASSERT_TRUE(readFingerprintFile(path, &back, &error)) << error;
  EXPECT_TRUE(fingerprintChanges(file.current, back.current).empty());
  ASSERT_EQ(back.earlier.size(), 1u);
  EXPECT_EQ(back.earlier[0].run_indexes, (std::vector<std::int64_t>{0, 2, 5}));
  EXPECT_EQ(back.earlier[0].fingerprint.build_version, "older");
  EXPECT_EQ(fingerprintFileText(back), fingerprintFileText(file));
  std::ofstream(path) << "{\"format\": \"something else\"}";
  EXPECT_FALSE(readFingerprintFile(path, &back, &error));
  EXPECT_NE(error.find("key 'format'"), std::string::npos) << error;
  EXPECT_FALSE(readFingerprintFile(path + ".absent", &back, &error));
  EXPECT_EQ(error, "cannot read " + path + ".absent");
}

}  // namespace
}  // namespace trench_finder::eval
