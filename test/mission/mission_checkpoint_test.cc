// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Checkpoints of the simulator and the recorder (mission_checkpoint.h): a plant and a
// recorder saved mid-mission and restored into fresh ones step on exactly as the saved ones
// (bit for bit, every random stream included); the checkpoint file's parts, its atomic write
// and its errors; the fingerprint's messages.
#include "trench_finder/mission/mission_checkpoint.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "support/scratch_dir.h"
#include "trench_finder/core/behavior_stack.h"
#include "trench_finder/mission/json.h"
#include "trench_finder/mission/mission_outputs.h"
#include "trench_finder/mission/mission_plant.h"
#include "trench_finder/mission/mission_recorder.h"
#include "trench_finder/mission/mission_runner.h"
#include "trench_finder/mission/output_folder.h"

namespace trench_finder::mission {
namespace {

const std::string kScratchRoot = test::scratchRoot("tf_ckpt_");
[[maybe_unused]] ::testing::Environment* const kScratchCleanup =
    ::testing::AddGlobalTestEnvironment(new test::ScratchCleanup(kScratchRoot));

const std::string kMission =
    std::string(TRENCH_FINDER_SOURCE_DIR) + "/config/missions/mission1.yaml";

// Mission 1 with every noise and fault stream drawing.
MissionSpec noisyMission() {
  const MissionLoadResult loaded =
      loadMission(kMission, {{"duration_s", "1800"},
                             {"navigation.heading_noise_deg", "0.5"},
                             {"navigation.speed_noise_mps", "0.01"},
                             {"navigation.depth_noise_m", "0.02"},
                             {"navigation.fixes.enabled", "true"},
                             {"navigation.fixes.miss_probability", "0.2"},
                             {"navigation.fixes.outlier_probability", "0.1"},
                             {"altimeter.dropout_probability", "0.05"},
                             {"altimeter.outlier_probability", "0.02"},
                             {"faults.altimeter_nan_probability", "0.01"},
                             {"faults.nav_jump_probability", "0.002"},
                             {"faults.nav_stuck_probability", "0.002"},
                             {"faults.tick_miss_probability", "0.01"},
                             {"faults.tick_late_probability", "0.01"},
                             {"output.record_interval_s", "0.5"}});
  EXPECT_TRUE(loaded.ok()) << (loaded.errors.empty() ? "" : loaded.errors.front());
  return loaded.config;
}

// Bit-for-bit equality of doubles (NaN equals NaN).
bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same(const core::Point2& a, const core::Point2& b) {
  return same(a.x(), b.x()) && same(a.y(), b.y());
}

void expectSameStep(const PlantStep& a, const PlantStep& b) {
  ASSERT_EQ(a.index, b.index);
  EXPECT_EQ(a.now.nanoseconds(), b.now.nanoseconds());
  EXPECT_TRUE(same(a.truth.pose.position_m, b.truth.pose.position_m)) << a.index;
  EXPECT_TRUE(same(a.truth.pose.heading_rad, b.truth.pose.heading_rad)) << a.index;
  EXPECT_TRUE(same(a.truth.speed_mps, b.truth.speed_mps));
  EXPECT_TRUE(same(a.truth.yaw_rate_radps, b.truth.yaw_rate_radps));
  EXPECT_TRUE(same(a.truth.depth_m, b.truth.depth_m));
  EXPECT_TRUE(same(a.truth.velocity_over_ground_mps, b.truth.velocity_over_ground_mps));
  EXPECT_EQ(a.nav.stamp.nanoseconds(), b.nav.stamp.nanoseconds());
  EXPECT_TRUE(same(a.nav.pose.position_m, b.nav.pose.position_m)) << a.index;
  EXPECT_TRUE(same(a.nav.pose.heading_rad, b.nav.pose.heading_rad));
  EXPECT_TRUE(same(a.nav.vehicle_depth_m, b.nav.vehicle_depth_m));
  EXPECT_TRUE(same(a.nav.speed_mps, b.nav.speed_mps));
  EXPECT_EQ(a.has_altimeter, b.has_altimeter);
  EXPECT_EQ(a.altimeter.valid, b.altimeter.valid);
  EXPECT_TRUE(same(a.altimeter.altitude_m, b.altimeter.altitude_m)) << a.index;
  EXPECT_TRUE(same(a.bottom_depth_m, b.bottom_depth_m));
  EXPECT_EQ(a.grounded, b.grounded);
}

// One step of the closed loop as the runner does it: what a replay needs to do it again.
struct Recorded {
  core::Command command;
  bool late = false;
  bool missed = false;
  BehaviorTick tick;
  std::vector<core::Detection> detections;
  std::vector<core::SensedPoint> sensed;
};

// Runs `steps` steps of `plant` and `recorder` around `stack`, the runner's way, and records
// each step's command and report.
std::vector<Recorded> drive(core::BehaviorStack* stack, MissionPlant* plant,
                            MissionRecorder* recorder, core::Command* command, int steps,
                            std::vector<PlantStep>* steps_out = nullptr) {
  std::vector<Recorded> out;
  BehaviorTick report;
  for (int i = 0; i < steps; ++i) {
    Recorded r;
    r.command = *command;
    const PlantStep& step = plant->step(*command);
    r.late = plant->faults().lateTick();
    if (!r.late) {
      (void)stack->addNavigation(behaviorView(step.nav));
      if (step.has_altimeter) (void)stack->addAltimeter(step.altimeter);
    }
    r.missed = plant->faults().missTick();
    if (r.missed) {
      report.transitions.clear();
      report.detection_count = 0;
      report.sensed_count = 0;
    } else {
      const core::ArbiterResult a = stack->tick(step.now);
      if (a.has_command) *command = a.command;
      fillBehaviorTick(*stack, a, &report);
    }
    r.tick = report;
    r.detections.assign(report.detections, report.detections + report.detection_count);
    r.sensed.assign(report.sensed, report.sensed + report.sensed_count);
    (void)recorder->record(step, report, false);
    if (steps_out != nullptr) steps_out->push_back(step);
    out.push_back(std::move(r));
  }
  return out;
}

// Replays recorded steps into a plant and recorder: the same commands and reports.
void replay(const std::vector<Recorded>& steps, MissionPlant* plant, MissionRecorder* recorder,
            std::vector<PlantStep>* out) {
  for (const Recorded& r : steps) {
    const PlantStep& step = plant->step(r.command);
    EXPECT_EQ(plant->faults().lateTick(), r.late);
    EXPECT_EQ(plant->faults().missTick(), r.missed);
    BehaviorTick tick = r.tick;
    tick.detections = r.detections.data();
    tick.sensed = r.sensed.data();
    (void)recorder->record(step, tick, false);
    out->push_back(step);
  }
}

std::vector<std::uint8_t> saveSimulator(MissionPlant& plant, std::uint64_t tag) {
  std::vector<std::uint8_t> bytes(core::checkpointBytes(plant));
  EXPECT_EQ(core::checkpointSave(plant, core::kCheckpointWhatSimulator, tag, plant.last().now,
                                 bytes.data(), bytes.size()),
            bytes.size());
  return bytes;
}

TEST(MissionCheckpoint, GivenAPlantAndRecorderRestoredMidMissionThenTheyStepOnBitForBit) {
  const MissionSpec spec = noisyMission();
  sim::Bathymetry world;
  std::string error;
  ASSERT_TRUE(loadWorld(spec.world, &world, &error)) << error;
  MissionSpec cfg = spec;
  cfg.behavior.safety.mission_time_limit_s = cfg.duration_s;
  core::BehaviorStack stack(cfg.behavior);
  const core::GridGeometry& geometry = stack.adaptive().adaptiveMaps().geometry();
  MissionPlant plant(cfg, world);
  MissionRecorder recorder(cfg, world, geometry);
  core::Command command = plant.initialCommand();
  (void)drive(&stack, &plant, &recorder, &command, 6000);  // 10 min: detections, events

  const std::uint64_t tag = 0x1234;
  const std::vector<std::uint8_t> sim_bytes = saveSimulator(plant, tag);
  std::vector<std::uint8_t> rec_bytes;
  saveVariableCheckpoint(recorder, kCheckpointWhatMissionRecorder, tag, plant.last().now,
                         &rec_bytes);
  // The saved state is all there is: saving again gives the same bytes.
  EXPECT_EQ(saveSimulator(plant, tag), sim_bytes);

  // Go on with the original, then replay the same commands into a restored copy.
  std::vector<PlantStep> original;
  const std::vector<Recorded> rest = drive(&stack, &plant, &recorder, &command, 6000, &original);
  MissionPlant replayed_plant(cfg, world);
  MissionRecorder replayed_recorder(cfg, world, geometry);
  ASSERT_EQ(core::checkpointRestore(replayed_plant, core::kCheckpointWhatSimulator, tag,
                                    sim_bytes.data(), sim_bytes.size()),
            core::CheckpointStatus::kOk);
  ASSERT_EQ(
      loadVariableCheckpoint(replayed_recorder, kCheckpointWhatMissionRecorder, tag, rec_bytes),
      core::CheckpointStatus::kOk);
  EXPECT_EQ(replayed_plant.last().index, 6000);
  std::vector<PlantStep> steps;
  replay(rest, &replayed_plant, &replayed_recorder, &steps);
  ASSERT_EQ(steps.size(), original.size());
  for (std::size_t i = 0; i < steps.size(); ++i) {
    expectSameStep(steps[i], original[i]);
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_EQ(replayed_plant.faults().counters().ticks_late, plant.faults().counters().ticks_late);
  EXPECT_EQ(replayed_plant.navigation().counters().fixes_accepted,
            plant.navigation().counters().fixes_accepted);
  EXPECT_EQ(replayed_plant.altimeter().counters().outliers, plant.altimeter().counters().outliers);

  // The recorders end alike.
  const core::FeatureMaps& maps = stack.adaptive().adaptiveMaps();
  const MissionResult a = recorder.finish(maps, 1.0);
  const MissionResult b = replayed_recorder.finish(maps, 1.0);
  ASSERT_EQ(a.record.track.size(), b.record.track.size());
  ASSERT_GT(a.record.track.size(), 2000U);
  for (std::size_t i = 0; i < a.record.track.size(); ++i) {
    EXPECT_TRUE(same(a.record.track[i].truth.position_m, b.record.track[i].truth.position_m));
    EXPECT_EQ(a.record.track[i].state, b.record.track[i].state);
    EXPECT_TRUE(same(a.record.track[i].measured_altitude_m, b.record.track[i].measured_altitude_m));
  }
  ASSERT_EQ(a.record.path.size(), b.record.path.size());
  ASSERT_EQ(a.record.events.size(), b.record.events.size());
  ASSERT_GT(a.record.events.size(), 3U);
  for (std::size_t i = 0; i < a.record.events.size(); ++i) {
    EXPECT_EQ(a.record.events[i].detail, b.record.events[i].detail);
  }
  ASSERT_EQ(a.record.detections.size(), b.record.detections.size());
  ASSERT_GT(a.record.detections.size(), 0U);
  EXPECT_EQ(a.record.depths.means().size(), b.record.depths.means().size());
  EXPECT_EQ(a.record.depths.samples(), b.record.depths.samples());
  EXPECT_EQ(a.true_feature_cells, b.true_feature_cells);
  EXPECT_EQ(a.true_crossed_cells, b.true_crossed_cells);
  EXPECT_TRUE(same(a.metrics.contour_coverage, b.metrics.contour_coverage));
  EXPECT_TRUE(same(a.metrics.path_length_m, b.metrics.path_length_m));
  EXPECT_TRUE(same(a.metrics.time_on_target, b.metrics.time_on_target));
  EXPECT_TRUE(same(a.metrics.revisit_ratio, b.metrics.revisit_ratio));
  EXPECT_TRUE(same(a.metrics.nav_error_max_m, b.metrics.nav_error_max_m));
  EXPECT_TRUE(same(a.metrics.time_to_first_detection_s, b.metrics.time_to_first_detection_s));
  EXPECT_TRUE(same(a.zone_coverage, b.zone_coverage));
}

TEST(MissionCheckpoint, GivenAnotherTagOrAFlippedByteThenThePlantIsRefusedAndUnchanged) {
  const MissionSpec cfg = noisyMission();
  sim::Bathymetry world;
  std::string error;
  ASSERT_TRUE(loadWorld(cfg.world, &world, &error)) << error;
  MissionPlant plant(cfg, world);
  for (int i = 0; i < 100; ++i) (void)plant.step(plant.initialCommand());
  std::vector<std::uint8_t> bytes = saveSimulator(plant, 7);
  MissionPlant fresh(cfg, world);
  EXPECT_EQ(
      core::checkpointRestore(fresh, core::kCheckpointWhatSimulator, 8, bytes.data(), bytes.size()),
      core::CheckpointStatus::kOtherConfig);
  EXPECT_EQ(core::checkpointRestore(fresh, core::kCheckpointWhatBehaviorStack, 7, bytes.data(),
                                    bytes.size()),
            core::CheckpointStatus::kOtherObject);
  bytes[core::kCheckpointHeaderBytes + 10] ^= 0x01;
  EXPECT_EQ(
      core::checkpointRestore(fresh, core::kCheckpointWhatSimulator, 7, bytes.data(), bytes.size()),
      core::CheckpointStatus::kCorrupt);
  EXPECT_EQ(fresh.last().index, 0);
}

TEST(MissionCheckpoint, GivenVariableParts_ThenTheyRoundTripAndAVerifyPassFails) {
  RunCheckpoint run;
  run.fingerprint = "build x\nseed 3\n";
  run.out_dir = "/tmp/out";
  run.staging = "/tmp/.out.writing-12";
  run.pid = 12;
  run.track_bytes = 123456;
  run.events_bytes = 789;
  run.time_s = 1800.0;
  run.loop = {1, 2, 3};
  std::vector<std::uint8_t> bytes;
  saveVariableCheckpoint(run, kCheckpointWhatMissionRun, 5, core::Time::fromSeconds(1800.0),
                         &bytes);
  RunCheckpoint back;
  ASSERT_EQ(loadVariableCheckpoint(back, kCheckpointWhatMissionRun, 5, bytes),
            core::CheckpointStatus::kOk);
  EXPECT_EQ(back.fingerprint, run.fingerprint);
  EXPECT_EQ(back.staging, run.staging);
  EXPECT_EQ(back.pid, 12);
  EXPECT_EQ(back.track_bytes, 123456U);
  EXPECT_EQ(back.events_bytes, 789U);
  EXPECT_EQ(back.loop, run.loop);
  EXPECT_EQ(loadVariableCheckpoint(back, kCheckpointWhatMissionRecorder, 5, bytes),
            core::CheckpointStatus::kOtherObject);
  EXPECT_EQ(loadVariableCheckpoint(back, kCheckpointWhatMissionRun, 6, bytes),
            core::CheckpointStatus::kOtherConfig);
  bytes.back() ^= 0x80;
  EXPECT_EQ(loadVariableCheckpoint(back, kCheckpointWhatMissionRun, 5, bytes),
            core::CheckpointStatus::kCorrupt);
  core::CheckpointArchive verify =
      core::CheckpointArchive::reader(core::CheckpointArchive::Mode::kVerify, bytes.data(), 8);
  run.checkpoint(verify);
  EXPECT_FALSE(verify.ok());
}

std::vector<std::uint8_t> part(std::uint32_t what, std::uint8_t fill, std::size_t n) {
  std::vector<std::uint8_t> p(core::kCheckpointHeaderBytes + n, fill);
  core::checkpointWriteHeader(p.data(), what, 9, n, core::Time::fromSeconds(1.0));
  return p;
}

TEST(MissionCheckpoint, GivenAFileThenItIsWrittenAtomicallyAndSplitIntoItsParts) {
  const std::string dir = test::scratchDirIn(kScratchRoot);
  const std::string path = dir + "/m.checkpoint";
  RunCheckpoint run;
  run.fingerprint = "build x\n";
  run.staging = dir + "/.m.writing-1";
  std::vector<std::uint8_t> run_bytes;
  saveVariableCheckpoint(run, kCheckpointWhatMissionRun, 9, core::Time::fromSeconds(1.0),
                         &run_bytes);
  const std::vector<std::uint8_t> stack = part(core::kCheckpointWhatBehaviorStack, 1, 100);
  const std::vector<std::uint8_t> sim = part(core::kCheckpointWhatSimulator, 2, 50);
  const std::vector<std::uint8_t> rec = part(kCheckpointWhatMissionRecorder, 3, 10);
  std::string error;
  ASSERT_TRUE(writeCheckpointFile(path, {&run_bytes, &stack, &sim, &rec}, &error)) << error;
  EXPECT_EQ(std::filesystem::directory_iterator(dir)->path().filename(), "m.checkpoint")
      << "no temporary file left";
  MissionCheckpointFile f;
  ASSERT_TRUE(readCheckpointFile(path, &f, &error)) << error;
  EXPECT_EQ(f.run.staging, run.staging);
  EXPECT_EQ(f.stack, stack);
  EXPECT_EQ(f.simulator, sim);
  EXPECT_EQ(f.recorder, rec);

  // Missing, truncated, trailing bytes, not a checkpoint, a flipped byte in the run's part.
  EXPECT_FALSE(readCheckpointFile(dir + "/none.checkpoint", &f, &error));
  EXPECT_NE(error.find("checkpoint " + dir + "/none.checkpoint: "), std::string::npos) << error;
  std::stringstream text;
  text << std::ifstream(path, std::ios::binary).rdbuf();
  const std::string bytes = text.str();
  const auto writeBytes = [&](const std::string& b) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << b;
  };
  writeBytes(bytes.substr(0, bytes.size() - 1));
  EXPECT_FALSE(readCheckpointFile(path, &f, &error));
  EXPECT_NE(error.find("the recorder: truncated"), std::string::npos) << error;
  writeBytes(bytes + "x");
  EXPECT_FALSE(readCheckpointFile(path, &f, &error));
  EXPECT_NE(error.find("1 bytes after its four parts"), std::string::npos) << error;
  writeBytes("hello, world: not a checkpoint at all, not one bit of it");
  EXPECT_FALSE(readCheckpointFile(path, &f, &error));
  EXPECT_NE(error.find("the run's record: not a trench_finder checkpoint"), std::string::npos)
      << error;
  std::string flipped = bytes;
  flipped[core::kCheckpointHeaderBytes + 3] ^= 0x10;
  writeBytes(flipped);
  EXPECT_FALSE(readCheckpointFile(path, &f, &error));
  EXPECT_NE(error.find("the run's record: corrupt"), std::string::npos) << error;
}

TEST(MissionCheckpoint, GivenChangedInputsThenTheChangeIsNamed) {
  const std::string a =
      "build 0.1.0+gabc\nseed 3\ninput mission\t/m.yaml\t1111111111111111aa\n"
      "input behavior config\t/b.yaml\t22222222222222\nset duration_s=900\n";
  EXPECT_EQ(fingerprintChange(a, a), "");
  std::string b = a;
  b.replace(b.find("1111111111111111aa"), 18, "3333333333333333bb");
  EXPECT_EQ(fingerprintChange(a, b),
            "the mission file /m.yaml changed (sha256 111111111111... then, 333333333333... now)");
  EXPECT_EQ(fingerprintChange(a, "build 0.1.0+gdef\n" + a.substr(a.find("seed"))),
            "the build changed (0.1.0+gabc then, 0.1.0+gdef now)");
  std::string c = a;
  c.replace(c.find("seed 3"), 6, "seed 4");
  c.replace(c.find("duration_s=900"), 14, "duration_s=60");
  EXPECT_EQ(fingerprintChange(a, c),
            "the seed changed (3 then, 4 now); the overrides changed (--set duration_s=900 then, "
            "--set duration_s=60 now)");
  EXPECT_NE(fingerprintTag(a), fingerprintTag(c));
  EXPECT_EQ(checkpointPathFor("out/m/"), "out/m.checkpoint");
}

// The runner's way (nodes/mission_runner_main.cc), in process: a whole run writing checkpoints,
// then a run restored from its last checkpoint, streaming into a copy of the whole run's
// track.csv and events.csv (cut back to the checkpoint's sizes): the same outputs.
std::string fileText(const std::string& path) {
  std::stringstream text;
  text << std::ifstream(path, std::ios::binary).rdbuf();
  return text.str();
}

class ResumeInProcess
    : public ::testing::TestWithParam<
          std::pair<const char*, std::vector<std::pair<std::string, std::string>>>> {};

TEST_P(ResumeInProcess, GivenARunRestoredFromItsLastCheckpointThenItsOutputsAreTheWholeRuns) {
  const auto& [name, extra] = GetParam();
  std::vector<std::pair<std::string, std::string>> overrides = {{"duration_s", "3600"}};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  const MissionLoadResult loaded = loadMission(
      std::string(TRENCH_FINDER_SOURCE_DIR) + "/config/missions/" + name + ".yaml", overrides);
  ASSERT_TRUE(loaded.ok()) << loaded.errors.front();
  const MissionSpec& cfg = loaded.config;
  sim::Bathymetry world;
  std::string error;
  ASSERT_TRUE(loadWorld(cfg.world, &world, &error)) << error;
  const std::string dir = test::scratchDirIn(kScratchRoot);
  const std::string fingerprint = runFingerprint(cfg, overrides);

  OutputFolder whole_folder;
  ASSERT_TRUE(whole_folder.begin(dir + "/whole", &error)) << error;
  CheckpointWriter writer;
  writer.interval_s = 1000.0;
  writer.path = checkpointPathFor(whole_folder.dir());
  writer.fingerprint = fingerprint;
  writer.out_dir = whole_folder.dir();
  MissionRunner whole(cfg, world);
  const MissionResult a = whole.run({}, nullptr, whole_folder.staging(), &writer);
  ASSERT_TRUE(a.ok) << a.error;
  EXPECT_EQ(writer.written, 3) << writer.error;
  std::vector<std::string> errors;
  ASSERT_EQ(writeMissionOutputs(&whole_folder, cfg, world, a, productsOf(whole.stack()), &errors),
            0);

  // The resumed run's staging folder: the whole run's streamed files, cut back by the resume.
  const std::string resumed_dir = dir + "/resumed";
  const std::string staging = dir + "/.resumed.writing-" + std::to_string(::getpid());
  std::filesystem::create_directories(staging);
  for (const char* f : {"/track.csv", "/events.csv"}) {
    std::filesystem::copy_file(dir + "/whole" + f, staging + f);
  }
  MissionCheckpointFile checkpoint;
  ASSERT_TRUE(readCheckpointFile(writer.path, &checkpoint, &error)) << error;
  EXPECT_EQ(checkpoint.run.time_s, 3000.0);
  MissionRunner resumed(cfg, world);
  ASSERT_TRUE(resumed.restore(checkpoint, fingerprint, &error)) << error;
  OutputFolder resumed_folder;
  ASSERT_TRUE(resumed_folder.adopt(resumed_dir, staging, &error)) << error;
  const MissionResult b = resumed.run({}, nullptr, resumed_folder.staging());
  ASSERT_TRUE(b.ok) << b.error;
  EXPECT_EQ(b.resumed_from_s, 3000.0);
  ASSERT_EQ(
      writeMissionOutputs(&resumed_folder, cfg, world, b, productsOf(resumed.stack()), &errors), 0);

  for (const std::string& f : missionOutputFiles()) {
    if (f == "metrics.json" || f == "report.md") continue;
    EXPECT_TRUE(fileText(dir + "/whole/" + f) == fileText(resumed_dir + "/" + f)) << f;
  }
  Json ma;
  Json mb;
  ASSERT_TRUE(parseJson(fileText(dir + "/whole/metrics.json"), &ma, &error)) << error;
  ASSERT_TRUE(parseJson(fileText(resumed_dir + "/metrics.json"), &mb, &error)) << error;
  EXPECT_EQ(mb["resumed_from"]["time_s"], 3000.0);
  for (Json* m : {&ma, &mb}) {
    for (const char* key : {"wall_time_s", "real_time_factor", "resumed_from"}) m->erase(key);
  }
  EXPECT_EQ(ma, mb);
}

INSTANTIATE_TEST_SUITE_P(
    Missions, ResumeInProcess,
    ::testing::Values(
        std::make_pair("mission1", std::vector<std::pair<std::string, std::string>>{}),
        std::make_pair("mission1",
                       std::vector<std::pair<std::string, std::string>>{
                           {"behavior.overrides.planner.tracking", "predictive"},
                           {"behavior.overrides.safety.depth_envelope", "true"},
                           {"behavior.overrides.safety.learned_shallow", "true"}}),
        std::make_pair("mission1",
                       std::vector<std::pair<std::string, std::string>>{
                           {"faults.tick_miss_probability", "0.02"},
                           {"faults.tick_late_probability", "0.02"},
                           {"faults.nav_stuck_probability", "0.001"},
                           {"altimeter.dropout_probability", "0.05"}}),
        std::make_pair("mission3", std::vector<std::pair<std::string, std::string>>{}),
        std::make_pair("baseline_reactive", std::vector<std::pair<std::string, std::string>>{}),
        std::make_pair("baseline_sclc", std::vector<std::pair<std::string, std::string>>{}),
        std::make_pair("baseline_lawnmower", std::vector<std::pair<std::string, std::string>>{})));

}  // namespace
}  // namespace trench_finder::mission
