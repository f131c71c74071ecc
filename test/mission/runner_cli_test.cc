// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The runner executables' command lines (CLI11, nodes/runner_cli.h): runs
// trench_finder_mission_runner and trench_finder_batch and checks exit status
// and messages.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/scratch_dir.h"
#include "trench_finder/mission/json.h"
#include "trench_finder/mission/output_folder.h"

namespace {

const std::string kScratchRoot = trench_finder::test::scratchRoot("tf_cli_");
[[maybe_unused]] ::testing::Environment* const kScratchCleanup =
    ::testing::AddGlobalTestEnvironment(new trench_finder::test::ScratchCleanup(kScratchRoot));

struct Result {
  int status = -1;     ///< exit status
  std::string output;  ///< stdout and stderr
};

Result run(const std::string& program, const std::string& args) {
  Result r;
  const std::string command = "'" + program + "' " + args + " 2>&1";
  std::FILE* p = popen(command.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) r.output.append(buf, n);
  const int w = pclose(p);
  r.status = WIFEXITED(w) ? WEXITSTATUS(w) : -1;
  return r;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

const std::string kSource = TRENCH_FINDER_SOURCE_DIR;

// `program args` exits 1 and says `part` (on stderr).
void expectBadArguments(const std::string& program, const std::string& args,
                        const std::string& part) {
  const Result r = run(program, args);
  EXPECT_EQ(r.status, 1) << args << "\n" << r.output;
  EXPECT_TRUE(has(r.output, part)) << args << ": no \"" << part << "\" in\n" << r.output;
}

// `program flag` exits 0 and its help names every one of `parts`.
void expectHelp(const std::string& program, const std::string& flag,
                const std::vector<std::string>& parts) {
  const Result r = run(program, flag);
  EXPECT_EQ(r.status, 0) << r.output;
  for (const std::string& part : parts)
    EXPECT_TRUE(has(r.output, part)) << part << "\n" << r.output;
}

TEST(MissionRunnerCli, GivenABadSeedWhenRunThenExit1NamingTheOptionAndTheValue) {
  expectBadArguments(TF_MISSION_RUNNER, "--mission x.yaml --seed abc",
                     "trench_finder_mission_runner: --seed: expects an integer in [0, 2^64), got "
                     "'abc'\nRun 'trench_finder_mission_runner --help' for the options.");
  expectBadArguments(TF_MISSION_RUNNER, "--mission x.yaml --seed -3", "--seed");
  expectBadArguments(TF_MISSION_RUNNER, "--mission x.yaml --seed 99999999999999999999",
                     "'99999999999999999999'");
}

TEST(MissionRunnerCli, GivenAnUnknownOptionOrAMissingValueWhenRunThenExit1NamingIt) {
  expectBadArguments(TF_MISSION_RUNNER, "--mission x.yaml --bogus",
                     "trench_finder_mission_runner: The following argument was not expected: "
                     "--bogus");
  expectBadArguments(TF_MISSION_RUNNER, "--quiet", "--mission is required");
  expectBadArguments(TF_MISSION_RUNNER, "--mission x.yaml --set duration_s",
                     "--set: expects key.path=value, got 'duration_s'");
  expectBadArguments(TF_MISSION_RUNNER, "--mission", "--mission");
}

TEST(MissionRunnerCli, GivenHelpWhenRunThenExit0AndEveryOption) {
  for (const char* flag : {"--help", "-h"}) {
    expectHelp(TF_MISSION_RUNNER, flag,
               {"--mission FILE", "--out DIR", "--seed N", "--set K=V", "--quiet", "SIGINT",
                "--checkpoint-every SECONDS", "--resume-from CHECKPOINT", "<out>.checkpoint",
                "Exit: 0 done"});
  }
}

TEST(MissionRunnerCli, GivenSeedAndSetsWhenRunThenAppliedInCommandLineOrder) {
  const std::string out = trench_finder::test::scratchDirIn(kScratchRoot) + "/m1";
  const Result r =
      run(TF_MISSION_RUNNER, "--mission " + kSource + "/config/missions/mission1.yaml --out " +
                                 out + " --set duration_s=60 --seed 5 --set seed=6 --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(out + "/metrics.json");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_TRUE(has(text.str(), "\"seed\": 6,")) << "the later --set seed=6 wins";
  EXPECT_TRUE(has(text.str(), "\"sim_time_s\": 60,")) << text.str();
}

// A setup that cannot run (setup_check.h) is a configuration error (exit 1) naming the keys,
// not a grounding at t = 0 (exit 3) or a coverage of 0/0 cells (exit 0); no folder is made.
TEST(MissionRunnerCli, GivenAStartOnLandOrAnAbsentContourWhenRunThenExit1NamingTheKeys) {
  const std::string out = trench_finder::test::scratchDirIn(kScratchRoot) + "/setup";
  const std::string args = "--mission " + kSource + "/config/missions/mission1.yaml --out " + out +
                           " --set duration_s=60 --quiet ";
  expectBadArguments(TF_MISSION_RUNNER, args + "--set start.north_m=100 --set start.east_m=100",
                     "start, behavior.mission.vehicle_depth_m: start [100 N, 100 E] is 0.96 m "
                     "deep, not deeper than the vehicle's starting depth 2.00 m");
  expectBadArguments(TF_MISSION_RUNNER, args + "--set output.target_level_m=50",
                     "output.target_level_m: no 50.00 m contour inside the zone");
  expectBadArguments(TF_MISSION_RUNNER, args + "--set altimeter.sample_rate_hz=20",
                     "altimeter.sample_rate_hz, behavior.arbiter.tick_rate_hz: the altimeter's "
                     "20 Hz is above the control rate 10 Hz");
  EXPECT_FALSE(std::filesystem::exists(out));
}

// Ctrl-C during the writes (feature_map.csv is in the staging folder): the outputs are finished and
// moved into place, exit 130. Once a truncated track.csv was all that was left.
TEST(MissionRunnerCli, GivenASignalDuringTheWritesWhenRunThenTheOutputsAreWholeAndExit130) {
  namespace fs = std::filesystem;
  const std::string parent = trench_finder::test::scratchDirIn(kScratchRoot);
  const std::string out = parent + "/signalled";
  // 10 h at one row per tick: the writes after feature_map.csv (the first file written after
  // the mission; track.csv and events.csv stream during it) take long enough to be caught.
  const std::string script =
      "'" + std::string(TF_MISSION_RUNNER) + "' --mission " + kSource +
      "/config/missions/mission1.yaml --out " + out +
      " --quiet --set duration_s=36000 --set output.record_interval_s=0.1 & p=$!; i=0; "
      "while [ ! -f " +
      parent +
      "/.signalled.writing-$p/feature_map.csv ] && [ $i -lt 6000 ]; "
      "do sleep 0.005; "
      "i=$((i+1)); done; kill -INT $p; wait $p; echo rc=$?";
  const std::string script_file = parent + "/signal.sh";
  std::ofstream(script_file) << script << "\n";
  const Result r = run("/bin/sh", "'" + script_file + "'");
  fs::remove(script_file);
  EXPECT_TRUE(has(r.output, "rc=130")) << r.output;
  EXPECT_TRUE(has(r.output, "stopped by a signal during the writes; the outputs were finished"))
      << r.output;
  for (const std::string& name : trench_finder::mission::missionOutputFiles()) {
    EXPECT_TRUE(fs::is_regular_file(out + "/" + name)) << name;
  }
  std::stringstream metrics;
  metrics << std::ifstream(out + "/metrics.json").rdbuf();
  EXPECT_TRUE(has(metrics.str(), "\"interrupted\": false")) << "the mission itself was whole";
  EXPECT_TRUE(has(metrics.str(), "\"sim_time_s\": 36000,"));
  int beside = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(parent)) ++beside;
  EXPECT_EQ(beside, 1) << "a staging folder was left beside " << out;
}

// A full disk (here a file-size limit: writes fail with EFBIG, as with ENOSPC): exit 2 naming
// the files, the earlier run's folder untouched, what was written kept as NAME.incomplete.
TEST(MissionRunnerCli, GivenAFullDiskDuringTheWritesWhenRunThenTheEarlierRunStaysWhole) {
  namespace fs = std::filesystem;
  const std::string parent = trench_finder::test::scratchDirIn(kScratchRoot);
  const std::string out = parent + "/full";
  const std::string args = "--mission " + kSource + "/config/missions/mission1.yaml --out " + out +
                           " --quiet --set duration_s=";
  ASSERT_EQ(run(TF_MISSION_RUNNER, args + "60").status, 0);
  const std::string script_file = parent + "/full.sh";
  std::ofstream(script_file) << "trap '' XFSZ; ulimit -f 200; '" << TF_MISSION_RUNNER << "' "
                             << args << "3600 --set output.record_interval_s=0.1; echo rc=$?\n";
  const Result r = run("/bin/sh", "'" + script_file + "'");
  fs::remove(script_file);
  EXPECT_TRUE(has(r.output, "rc=2")) << r.output;
  EXPECT_TRUE(has(r.output, "/track.csv': File too large")) << r.output;
  EXPECT_TRUE(has(r.output, "outputs incomplete: the files that could be written are in " + out +
                                ".incomplete; " + out + " was left as it was"))
      << r.output;
  std::stringstream metrics;
  metrics << std::ifstream(out + "/metrics.json").rdbuf();
  EXPECT_TRUE(has(metrics.str(), "\"sim_time_s\": 60,")) << "the earlier run, whole";
  EXPECT_TRUE(fs::is_regular_file(out + "/track.csv"));
  EXPECT_TRUE(fs::is_directory(out + ".incomplete"));
}

// The peak resident memory [kB] of the mission runner on `args` (wait4's rusage), -1 when it
// did not run and exit 0.
long peakRssKb(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  std::string program = TF_MISSION_RUNNER;
  argv.push_back(program.data());
  std::vector<std::string> copy = args;
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t child = ::fork();
  if (child == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, STDOUT_FILENO);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  struct rusage usage {};
  if (child < 0 || ::wait4(child, &status, 0, &usage) != child || !WIFEXITED(status) ||
      WEXITSTATUS(status) != 0) {
    return -1;
  }
  return usage.ru_maxrss;
}

// Memory flat in the mission's length (track.csv and events.csv stream to disk; the figures'
// path is bounded): a 100 h mission peaks within 10 % of a 10 h one. Once the whole track
// was kept (83 / 264 / 478 MB at 10 / 100 / 200 h, and std::bad_alloc for 30 days).
TEST(MissionRunnerCli, GivenA100HourMissionWhenRunThenPeakMemoryWithinTenPercentOf10Hours) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "the sanitizers' shadow memory and quarantine are not the runner's";
#endif
  const std::string parent = trench_finder::test::scratchDirIn(kScratchRoot);
  auto peak = [&](int hours) {
    return peakRssKb({"--mission", kSource + "/config/missions/mission1.yaml", "--out",
                      parent + "/h" + std::to_string(hours), "--quiet", "--set",
                      "duration_s=" + std::to_string(hours * 3600)});
  };
  const long rss_10h = peak(10);
  const long rss_100h = peak(100);
  ASSERT_GT(rss_10h, 0);
  ASSERT_GT(rss_100h, 0);
  EXPECT_LT(static_cast<double>(rss_100h), 1.1 * static_cast<double>(rss_10h))
      << "peak RSS 10 h " << rss_10h << " kB, 100 h " << rss_100h << " kB";
  std::filesystem::remove_all(parent);
}

// metrics.json and report.md name the build and every input file with its SHA-256; the seed
// is written as the unsigned integer given (2^64 - 1 was once written as -1).
TEST(MissionRunnerCli, GivenARunWhenDoneThenTheBuildTheInputsAndTheSeedAreInTheOutputs) {
  const std::string out = trench_finder::test::scratchDirIn(kScratchRoot) + "/provenance";
  const std::string mission = kSource + "/config/missions/mission1.yaml";
  const Result r = run(TF_MISSION_RUNNER, "--mission " + mission + " --out " + out +
                                              " --set duration_s=30 --seed 18446744073709551615 "
                                              "--quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  std::stringstream metrics;
  metrics << std::ifstream(out + "/metrics.json").rdbuf();
  EXPECT_TRUE(has(metrics.str(), "\"seed\": 18446744073709551615,")) << metrics.str();
  EXPECT_TRUE(has(metrics.str(), "\"build_version\": \"0.")) << metrics.str();
  EXPECT_TRUE(has(metrics.str(), "\"path\": \"" + kSource + "/config/trench_finder.yaml\""))
      << metrics.str();
  std::stringstream report;
  report << std::ifstream(out + "/report.md").rdbuf();
  EXPECT_TRUE(has(report.str(), "- **Seed:** 18446744073709551615\n")) << report.str();
  EXPECT_TRUE(has(report.str(), "| mission | `" + mission + "` | `")) << report.str();
  EXPECT_TRUE(
      has(report.str(), "| behavior config | `" + kSource + "/config/trench_finder.yaml` | `"))
      << report.str();
}

// The outputs replace the folder as a whole (mission/output_folder.h): every output once,
// nothing left beside it, and a folder holding other files refused before the mission runs.
TEST(MissionRunnerCli, GivenAnOutputFolderWhenRunTwiceThenReplacedAndOtherFilesRefused) {
  namespace fs = std::filesystem;
  const std::string parent = trench_finder::test::scratchDirIn(kScratchRoot);
  const std::string out = parent + "/twice";
  const std::string args = "--mission " + kSource + "/config/missions/mission1.yaml --out " + out +
                           " --set duration_s=60 --quiet";
  ASSERT_EQ(run(TF_MISSION_RUNNER, args).status, 0);
  std::vector<std::string> written;
  for (const auto& e : fs::directory_iterator(out)) written.push_back(e.path().filename());
  std::vector<std::string> expected = trench_finder::mission::missionOutputFiles();
  std::sort(written.begin(), written.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(written, expected);
  ASSERT_EQ(run(TF_MISSION_RUNNER, args + " --seed 7").status, 0);
  std::ifstream in(out + "/metrics.json");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_TRUE(has(text.str(), "\"seed\": 7,")) << text.str();
  int beside = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(parent)) ++beside;
  EXPECT_EQ(beside, 1) << "a staging or .incomplete folder was left beside " << out;
  std::ofstream(out + "/notes.txt") << "mine\n";
  const Result r = run(TF_MISSION_RUNNER, args);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(has(r.output, "'notes.txt', which is not a mission output")) << r.output;
  EXPECT_TRUE(fs::exists(out + "/notes.txt"));
}

// --checkpoint-every and --resume-from (mission_checkpoint.h). A 10 h Mission 1 takes about a
// second: the first checkpoint (at 30 min of mission time) comes early enough for the kill to
// land mid-run; where it lands does not change the result, only which checkpoint is resumed.
namespace fs = std::filesystem;
using trench_finder::mission::Json;

const std::string kResumeArgs = " --set duration_s=36000 --seed 3 --quiet";

std::string missionArgs(const std::string& out) {
  return "--mission " + kSource + "/config/missions/mission1.yaml --out " + out + kResumeArgs;
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Starts the runner (output discarded), waits for `checkpoint` to appear, kills the runner with
// SIGKILL. True when the kill landed (the runner had not finished).
bool runAndKillAfterCheckpoint(const std::string& out, const std::string& checkpoint,
                               const std::string& mission = kSource +
                                                            "/config/missions/mission1.yaml") {
  std::vector<std::string> args = {TF_MISSION_RUNNER,
                                   "--mission",
                                   mission,
                                   "--out",
                                   out,
                                   "--set",
                                   "duration_s=36000",
                                   "--seed",
                                   "3",
                                   "--quiet",
                                   "--checkpoint-every",
                                   "1800"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, STDOUT_FILENO);
    dup2(null, STDERR_FILENO);
    execv(argv[0], argv.data());
    _exit(127);
  }
  if (pid < 0) return false;
  for (int i = 0; i < 120000 && !fs::exists(checkpoint); ++i) usleep(500);
  kill(pid, SIGKILL);
  int w = 0;
  waitpid(pid, &w, 0);
  return WIFSIGNALED(w) && WTERMSIG(w) == SIGKILL;
}

// metrics.json without what depends on the wall clock or names the resume.
Json comparableMetrics(const std::string& path) {
  Json j;
  std::string error;
  EXPECT_TRUE(trench_finder::mission::parseJson(readAll(path), &j, &error)) << path << error;
  for (const char* key : {"wall_time_s", "real_time_factor", "resumed_from"}) j.erase(key);
  return j;
}

TEST(MissionRunnerResume, GivenARunKilledAfterACheckpointWhenResumedThenTheOutputsAreTheWholeRuns) {
  const std::string dir = trench_finder::test::scratchDirIn(kScratchRoot);
  const std::string whole = dir + "/whole";
  const Result w = run(TF_MISSION_RUNNER, missionArgs(whole));
  ASSERT_EQ(w.status, 0) << w.output;

  const std::string killed = dir + "/killed";
  const std::string checkpoint = killed + ".checkpoint";
  ASSERT_TRUE(runAndKillAfterCheckpoint(killed, checkpoint))
      << "the runner finished before the kill";
  ASSERT_TRUE(fs::exists(checkpoint));
  EXPECT_FALSE(fs::exists(killed)) << "a killed run leaves no output folder";
  int staging = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    staging += e.path().filename().string().rfind(".killed.writing-", 0) == 0 ? 1 : 0;
  }
  ASSERT_EQ(staging, 1);

  // Other inputs, a missing or a corrupt checkpoint: refused, naming what is wrong, and the
  // killed run's files left as they were.
  const std::string resume = " --resume-from " + checkpoint;
  expectBadArguments(TF_MISSION_RUNNER, missionArgs(killed) + resume + " --seed 4",
                     "checkpoint " + checkpoint +
                         ": written by a run of other inputs: the seed changed (3 then, 4 now)");
  expectBadArguments(TF_MISSION_RUNNER,
                     missionArgs(killed) + resume + " --set output.record_interval_s=2",
                     "the overrides changed (--set duration_s=36000 --set seed=3 then, --set "
                     "duration_s=36000 --set seed=3 --set output.record_interval_s=2 now)");
  expectBadArguments(TF_MISSION_RUNNER, missionArgs(killed) + " --resume-from " + dir + "/none",
                     "checkpoint " + dir + "/none: ");
  std::string bytes = readAll(checkpoint);
  const std::string corrupt = dir + "/corrupt.checkpoint";
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x04);
  std::ofstream(corrupt, std::ios::binary) << bytes;
  expectBadArguments(TF_MISSION_RUNNER, missionArgs(killed) + " --resume-from " + corrupt,
                     "checkpoint " + corrupt + ": ");
  expectBadArguments(TF_MISSION_RUNNER, missionArgs(killed) + " --resume-from " + corrupt,
                     "corrupt (hash, size or value check failed)");

  const Result r = run(TF_MISSION_RUNNER, missionArgs(killed) + resume);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(fs::exists(checkpoint)) << "a completed run removes its checkpoint";
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_NE(e.path().filename().string().rfind(".killed.", 0), 0U) << e.path();
  }
  for (const char* name : {"track.csv", "events.csv", "feature_map.csv", "visitation_map.csv",
                           "coverage_map.csv", "estimated_contour.geojson", "track.png",
                           "feature_map.png", "overlay_map.png", "coverage_map.png"}) {
    const std::string a = readAll(whole + "/" + name);
    EXPECT_FALSE(a.empty()) << name;
    EXPECT_TRUE(a == readAll(killed + "/" + name)) << name << " differs";
  }
  EXPECT_EQ(comparableMetrics(whole + "/metrics.json"),
            comparableMetrics(killed + "/metrics.json"));
  Json m;
  std::string error;
  ASSERT_TRUE(trench_finder::mission::parseJson(readAll(killed + "/metrics.json"), &m, &error));
  ASSERT_TRUE(m.contains("resumed_from")) << m.dump();
  EXPECT_EQ(m["resumed_from"]["checkpoint"], checkpoint);
  const double t = m["resumed_from"]["time_s"].get<double>();
  EXPECT_GE(t, 1800.0);
  EXPECT_EQ(std::fmod(t, 1800.0), 0.0) << t;
}

TEST(MissionRunnerResume, GivenTheStagingFolderRemovedWhenResumedThenExit1NamingIt) {
  const std::string dir = trench_finder::test::scratchDirIn(kScratchRoot);
  const std::string killed = dir + "/killed";
  const std::string checkpoint = killed + ".checkpoint";
  ASSERT_TRUE(runAndKillAfterCheckpoint(killed, checkpoint))
      << "the runner finished before the kill";
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().rfind(".killed.writing-", 0) == 0) fs::remove_all(e.path());
  }
  expectBadArguments(TF_MISSION_RUNNER, missionArgs(killed) + " --resume-from " + checkpoint,
                     "cannot resume from " + checkpoint + ": the killed run's staging folder " +
                         dir + "/.killed.writing-");
  expectBadArguments(TF_MISSION_RUNNER, missionArgs(killed) + " --resume-from " + checkpoint,
                     "is gone: the files it streamed are needed to resume");
  EXPECT_TRUE(fs::exists(checkpoint)) << "a refused resume keeps the checkpoint";
}

TEST(MissionRunnerResume, GivenAnEditedMissionFileWhenResumedThenExit1NamingIt) {
  const std::string dir = trench_finder::test::scratchDirIn(kScratchRoot);
  const std::string mission = dir + "/m.yaml";
  fs::copy_file(kSource + "/config/missions/mission1.yaml", mission);
  const std::string killed = dir + "/killed";
  const std::string checkpoint = killed + ".checkpoint";
  ASSERT_TRUE(runAndKillAfterCheckpoint(killed, checkpoint, mission))
      << "the runner finished before the kill";
  std::ofstream(mission, std::ios::app) << "# edited after the checkpoint\n";
  expectBadArguments(
      TF_MISSION_RUNNER,
      "--mission " + mission + " --out " + killed + kResumeArgs + " --resume-from " + checkpoint,
      "written by a run of other inputs: the mission file " + mission + " changed (sha256 ");
}

TEST(MissionRunnerResume, GivenACheckpointWithAnotherOutputFolderThenRefused) {
  const std::string dir = trench_finder::test::scratchDirIn(kScratchRoot);
  const std::string killed = dir + "/killed";
  const std::string checkpoint = killed + ".checkpoint";
  ASSERT_TRUE(runAndKillAfterCheckpoint(killed, checkpoint))
      << "the runner finished before the kill";
  expectBadArguments(
      TF_MISSION_RUNNER, missionArgs(dir + "/elsewhere") + " --resume-from " + checkpoint,
      "checkpoint " + checkpoint + " is of a run into " + killed + ", not " + dir + "/elsewhere");
}

TEST(BatchCli, GivenBadValuesWhenRunThenExit1NamingTheOption) {
  expectBadArguments(TF_BATCH, "--sweep s.yaml --shard 3/2",
                     "trench_finder_batch: --shard: expects k/N with 1 <= k <= N, got '3/2'");
  expectBadArguments(TF_BATCH, "--sweep s.yaml --jobs 0", "--jobs");
  expectBadArguments(TF_BATCH, "--sweep s.yaml --jobs many", "--jobs");
  expectBadArguments(TF_BATCH, "--sweep s.yaml extra", "extra");
  expectBadArguments(TF_BATCH, "--list", "--sweep is required");
}

TEST(BatchCli, GivenHelpOrListWhenRunThenExit0) {
  expectHelp(TF_BATCH, "--help",
             {"--sweep FILE", "--out DIR", "out/sweeps", "--shard k/N", "--jobs J", "--resume",
              "--quiet", "--list", "130 stopped"});
  const Result r =
      run(TF_BATCH, "--sweep " + kSource + "/config/sweeps/lawnmower.yaml --shard 2/3 --list");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 2) << r.output;
}

}  // namespace
