// Copyright 2026 trench_finder developers. Apache-2.0.
//
// trench_finder_mission_runner: runs one simulated mission headless and
// writes its outputs. Usage: --help.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "runner_cli.h"
#include "trench_finder/mission/mission_checkpoint.h"
#include "trench_finder/mission/mission_config.h"
#include "trench_finder/mission/mission_outputs.h"
#include "trench_finder/mission/mission_runner.h"
#include "trench_finder/mission/output_folder.h"
#include "trench_finder/mission/setup_check.h"
#include "trench_finder/mission/stop_signal.h"

namespace {

namespace fs = std::filesystem;
using namespace trench_finder;  // NOLINT(google-build-using-namespace): a main file

constexpr const char* kFooter =
    "Ctrl-C (SIGINT) or SIGTERM ends the mission after the current step and writes every\n"
    "output for the part run (exit 130); a second one kills the runner at once. During\n"
    "the writes, the first one lets them finish (exit 130). The output folder always holds\n"
    "one whole run: the outputs are moved into place only when all are written.\n"
    "Checkpoints: --checkpoint-every S writes the whole state of the mission every S s of\n"
    "mission time to <out>.checkpoint beside the output folder (atomically; a completed run\n"
    "removes it). A run killed after one (SIGKILL, power loss) goes on with the same command\n"
    "line plus --resume-from <out>.checkpoint, to the same outputs as a run never killed;\n"
    "another build, mission file, world file, seed or --set is refused (exit 1).\n"
    "Exit: 0 done, 1 bad arguments or a configuration/world error, 2 an output failed,\n"
    "3 grounded, 130 stopped.";

// `path` absolute and normal, without a trailing separator (as OutputFolder::dir()).
std::string normalizedPath(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::absolute(fs::path(path), ec).lexically_normal();
  if (ec) p = fs::path(path).lexically_normal();
  while (p.has_parent_path() && p.filename().empty() && p != p.root_path()) p = p.parent_path();
  return p.string();
}

int fail(const std::string& message) {
  std::fprintf(stderr, "trench_finder_mission_runner: %s\n", message.c_str());
  return 1;
}

struct Args {
  std::string mission;
  std::string out;
  /// --seed N and --set K=V in command-line order (a later one wins).
  std::vector<std::pair<std::string, std::string>> overrides;
  bool quiet = false;
  double checkpoint_every_s = 0.0;  ///< 0: none
  std::string resume_from;
};

/// -1: run; otherwise the exit status (--help, or a bad command line).
int parseArgs(int argc, char** argv, Args* args) {
  CLI::App app("Runs one simulated mission headless and writes its outputs (docs/MISSIONS.md).",
               "trench_finder_mission_runner");
  app.footer(kFooter);
  cli::lastValueWins(&app);
  app.add_option("--mission", args->mission,
                 "mission file (config/missions/*.yaml; keys: docs/MISSIONS.md)")
      ->type_name("FILE")
      ->required();
  app.add_option("--out", args->out, "output folder (default: out/<mission name>)")
      ->type_name("DIR");
  std::vector<std::string> seeds;
  CLI::Option* seed = app.add_option("--seed", seeds, "random seed (overrides the file's seed)")
                          ->type_name("N")
                          ->check(cli::unsignedInteger())
                          ->allow_extra_args(false)
                          ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  std::vector<std::string> sets;
  CLI::Option* set = app.add_option("--set", sets,
                                    "override one key of the mission file (repeatable), e.g.\n"
                                    "--set duration_s=3600 "
                                    "--set behavior.overrides.search.mode=lawnmower")
                         ->type_name("K=V")
                         ->check(cli::keyValue())
                         ->allow_extra_args(false)
                         ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--checkpoint-every", args->checkpoint_every_s,
                 "write a checkpoint every SECONDS of mission time to <out>.checkpoint\n"
                 "(beside the output folder; removed when the run completes)")
      ->type_name("SECONDS")
      ->check(CLI::PositiveNumber);
  app.add_option("--resume-from", args->resume_from,
                 "go on with a killed run from its checkpoint (give the killed run's\n"
                 "--mission, --seed and --set; --out defaults to the checkpoint's)")
      ->type_name("CHECKPOINT");
  app.add_flag("--quiet", args->quiet, "no progress bar");
  const int status = cli::parseCommandLine(&app, argc, argv);
  if (status >= 0) return status;
  // --seed and --set are applied in the order given.
  std::size_t next_seed = 0;
  std::size_t next_set = 0;
  for (const CLI::Option* o : app.parse_order()) {
    if (o == seed && next_seed < seeds.size()) {
      args->overrides.emplace_back("seed", seeds[next_seed++]);
    } else if (o == set && next_set < sets.size()) {
      const std::string& v = sets[next_set++];
      const auto eq = v.find('=');
      args->overrides.emplace_back(v.substr(0, eq), v.substr(eq + 1));
    }
  }
  return -1;
}

}  // namespace

// An exception nobody handles (e.g. std::bad_alloc) ends the runner through std::terminate: a
// message and a non-zero exit status, as wanted.
// NOLINTNEXTLINE(bugprone-exception-escape)
int main(int argc, char** argv) {
  Args args;
  if (const int status = parseArgs(argc, argv, &args); status >= 0) return status;
  std::string error;

  const mission::MissionLoadResult loaded = mission::loadMission(args.mission, args.overrides);
  if (!loaded.ok()) {
    for (const auto& e : loaded.errors) std::fprintf(stderr, "%s\n", e.c_str());
    return fail(std::to_string(loaded.errors.size()) + " error(s) in the mission configuration");
  }
  const mission::MissionSpec& cfg = loaded.config;
  sim::Bathymetry world;
  if (!mission::loadWorld(cfg.world, &world, &error)) return fail(error);
  // The whole-setup checks (setup_check.h): a mission that cannot run or be judged is a
  // configuration error, not a grounding at t = 0 or a coverage of 0/0 cells.
  const std::vector<std::string> problems = mission::checkSetup(cfg, world);
  for (const std::string& p : problems)
    std::fprintf(stderr, "%s: %s\n", cfg.source_path.c_str(), p.c_str());
  if (!problems.empty()) {
    return fail(std::to_string(problems.size()) + " error(s) in the mission's setup");
  }

  const std::string fingerprint = mission::runFingerprint(cfg, args.overrides);
  mission::MissionRunner runner(cfg, world);
  std::string out = args.out.empty() ? "out/" + cfg.name : args.out;
  mission::MissionCheckpointFile checkpoint;
  if (!args.resume_from.empty()) {
    // Everything is checked and restored in memory before the killed run's staging folder
    // is touched: a refused resume leaves it and the checkpoint as they were.
    if (!mission::readCheckpointFile(args.resume_from, &checkpoint, &error)) return fail(error);
    if (!args.out.empty() && normalizedPath(args.out) != checkpoint.run.out_dir) {
      return fail("checkpoint " + args.resume_from + " is of a run into " + checkpoint.run.out_dir +
                  ", not " + normalizedPath(args.out));
    }
    out = checkpoint.run.out_dir;
    if (!runner.restore(checkpoint, fingerprint, &error)) return fail(error);
  }
  // Begun before the mission runs: its outputs replace the folder as a whole, and track.csv
  // and events.csv stream into the staging folder as it runs (output_folder.h). A resumed run
  // adopts the killed run's staging folder, with the rows streamed up to its checkpoint.
  mission::OutputFolder folder;
  if (std::string out_error; args.resume_from.empty()
                                 ? !folder.begin(out, &out_error)
                                 : !folder.adopt(out, checkpoint.run.staging, &out_error)) {
    return fail(args.resume_from.empty()
                    ? out_error
                    : "cannot resume from " + args.resume_from + ": " + out_error);
  }
  if (!args.resume_from.empty() && !args.quiet) {
    std::fprintf(stderr, "trench_finder_mission_runner: resuming from %s at t = %.1f s\n",
                 args.resume_from.c_str(), checkpoint.run.time_s);
  }
  mission::CheckpointWriter checkpoints;
  checkpoints.interval_s = args.checkpoint_every_s;
  checkpoints.path = mission::checkpointPathFor(folder.dir());
  checkpoints.fingerprint = fingerprint;
  checkpoints.out_dir = folder.dir();

  // Progress bar on a terminal only.
  const bool bar = !args.quiet && isatty(STDERR_FILENO) != 0;
  auto progress = [&](double f) {
    const int width = 40;
    const int filled = static_cast<int>(std::lround(f * width));
    std::fprintf(stderr, "\r%s [%s%s] %3d%%  %.1f / %.1f h", cfg.name.c_str(),
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), ' ').c_str(),
                 static_cast<int>(std::lround(f * 100.0)), f * cfg.duration_s / 3600.0,
                 cfg.duration_s / 3600.0);
    if (f >= 1.0) std::fputc('\n', stderr);
  };

  const std::atomic<bool>* stop = mission::installStopSignals();
  mission::MissionResult result =
      runner.run(bar ? std::function<void(double)>(progress) : std::function<void(double)>(), stop,
                 folder.staging(), &checkpoints);
  if (bar && result.interrupted) std::fputc('\n', stderr);
  if (!checkpoints.error.empty()) {
    std::fprintf(stderr, "trench_finder_mission_runner: warning: %s\n", checkpoints.error.c_str());
  }
  if (checkpoints.written > 0 && !args.quiet) {
    std::fprintf(stderr,
                 "trench_finder_mission_runner: %d checkpoint(s) written to %s (the last %zu "
                 "bytes; %.1f ms each on average, %.1f ms at most)\n",
                 checkpoints.written, checkpoints.path.c_str(), checkpoints.bytes,
                 checkpoints.write_s_total * 1e3 / checkpoints.written,
                 checkpoints.write_s_max * 1e3);
  }
  // Once the run is over (done, stopped or failed) its staging folder is gone, and with it what
  // a checkpoint could resume; a kill during the writes leaves the checkpoint, which resumes.
  const bool had_checkpoint = checkpoints.interval_s > 0.0 || !args.resume_from.empty();
  if (!result.ok) {
    folder.discard();
    if (had_checkpoint) (void)std::remove(checkpoints.path.c_str());
    return fail(result.error);
  }
  // The handlers stay through the writes: a first signal now lets the outputs finish (a
  // second one kills the runner; the next run settles what it left, output_folder.h).
  const bool stopped_before_writes = stop->load();
  const mission::Metrics& m = result.metrics;
  std::vector<std::string> errors;
  const int failures = mission::writeMissionOutputs(&folder, cfg, world, result,
                                                    mission::productsOf(runner.stack()), &errors);
  mission::restoreDefaultSignals();
  if (had_checkpoint) (void)std::remove(checkpoints.path.c_str());
  for (const std::string& e : errors) {
    std::fprintf(stderr, "trench_finder_mission_runner: %s\n", e.c_str());
  }
  const bool stopped_during_writes = !stopped_before_writes && stop->load();
  if (stopped_during_writes) {
    std::fprintf(stderr,
                 "trench_finder_mission_runner: stopped by a signal during the writes; the "
                 "outputs were finished first\n");
  }
  std::printf("%s%s\n", mission::summaryLine(cfg, m, failures > 0).c_str(),
              result.interrupted ? " (INTERRUPTED: outputs hold the part run)" : "");
  if (failures > 0) return 2;
  if (result.interrupted || stopped_during_writes) return 130;
  return m.grounded ? 3 : 0;
}
