// Copyright 2026 trench_finder developers. Apache-2.0.
//
// trench_finder_batch: runs a sweep of headless missions (or one shard of it)
// on several threads and writes one JSON line per run and an aggregate CSV.
// Usage: --help. Formats: docs/SWEEPS.md.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "runner_cli.h"
#include "trench_finder/eval/batch_runner.h"
#include "trench_finder/eval/sweep_config.h"
#include "trench_finder/mission/stop_signal.h"

namespace {

using namespace trench_finder;  // NOLINT(google-build-using-namespace): a main file

constexpr const char* kFooter =
    "Ctrl-C (SIGINT) or SIGTERM: no further run starts, the runs under way finish and are\n"
    "written (exit 130); a second one kills the batch at once.\n"
    "Exit: 0 ok, 1 bad arguments or a configuration error, 2 some runs failed (their lines\n"
    "carry \"error\"), 130 stopped by a signal (the lines written are the runs done).";

int fail(const std::string& message) {
  std::fprintf(stderr, "trench_finder_batch: %s\n", message.c_str());
  return 1;
}

struct Args {
  std::string sweep;
  eval::BatchOptions options;
  bool quiet = false;
  bool list = false;
};

/// -1: run; otherwise the exit status (--help, or a bad command line).
int parseArgs(int argc, char** argv, Args* args) {
  CLI::App app(
      "Runs a sweep of headless missions (or one shard of it) on several threads and writes\n"
      "one JSON line per run and an aggregate CSV (docs/SWEEPS.md).",
      "trench_finder_batch");
  app.footer(kFooter);
  cli::lastValueWins(&app);
  eval::BatchOptions& o = args->options;
  app.add_option("--sweep", args->sweep,
                 "sweep file (config/sweeps/*.yaml; format: docs/SWEEPS.md)")
      ->type_name("FILE")
      ->required();
  app.add_option("--out", o.out_dir, "output folder; writes <name>[.shard-k-of-N].jsonl and .csv")
      ->type_name("DIR")
      ->capture_default_str();
  std::string shard;
  app.add_option("--shard", shard, "run only the runs with run_index % N == k - 1 (1 <= k <= N)")
      ->type_name("k/N")
      ->check(CLI::Validator(
          [](std::string& v) {
            int k = 1;
            int n = 1;
            std::string error;  // "--shard expects ...": CLI11 names the option itself
            if (eval::parseShard(v, &k, &n, &error)) return std::string();
            return error.rfind("--shard ", 0) == 0 ? error.substr(8) : error;
          },
          ""));
  app.add_option("--jobs", o.jobs, "threads (default: the number of cores)")
      ->type_name("J")
      ->check(CLI::Range(1, 1024));
  app.add_flag("--resume", o.resume,
               "keep the runs the record file already holds (a batch stopped\n"
               "by Ctrl-C or killed) and run the rest; every record is checked\n"
               "(a bad one is dropped and run again) and the CSV rebuilt; refused\n"
               "when the sweep changed since (sweep, mission or behavior config\n"
               "file, build version, run list: <out>/<name>.fingerprint.json)");
  app.add_flag("--resume-changed", o.resume_changed,
               "--resume, and keep the records even though the sweep changed\n"
               "(the fingerprint file then lists which runs each setup made)");
  app.add_flag("--quiet", args->quiet, "no progress bar");
  app.add_flag("--list", args->list, "print the run ids (of the shard) and exit");
  const int status = cli::parseCommandLine(&app, argc, argv);
  if (status >= 0) return status;
  std::string error;
  if (!shard.empty() && !eval::parseShard(shard, &o.shard_k, &o.shard_n, &error)) {
    return fail(error);  // not reached: the check above accepted it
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

  // --list needs the run list only: the mission files' overrides are not checked.
  const eval::SweepLoadResult loaded = eval::loadSweep(args.sweep, !args.list);
  if (!loaded.ok()) {
    for (const auto& e : loaded.errors) std::fprintf(stderr, "%s\n", e.c_str());
    return fail(std::to_string(loaded.errors.size()) + " error(s) in the sweep configuration");
  }
  const eval::SweepConfig& sweep = loaded.config;
  eval::BatchOptions& options = args.options;

  if (args.list) {
    for (const eval::SweepRun& r :
         eval::shardOf(eval::expandSweep(sweep), options.shard_k, options.shard_n)) {
      std::printf("%s\n", r.run_id.c_str());
    }
    return 0;
  }

  const bool bar = !args.quiet && isatty(STDERR_FILENO) != 0;
  if (bar) {
    const auto start = std::chrono::steady_clock::now();
    options.progress = [&sweep, start](int done, int total, int failed, double fraction) {
      const int width = 40;
      const int filled = static_cast<int>(std::lround(fraction * width));
      const double elapsed_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const std::string eta = fraction > 0.01 && done < total
                                  ? ", ~" +
                                        std::to_string(static_cast<int>(std::lround(
                                            elapsed_s * (1.0 - fraction) / fraction / 60.0))) +
                                        " min left"
                                  : "";
      const std::string failures = failed > 0 ? ", " + std::to_string(failed) + " failed" : "";
      std::fprintf(stderr, "\r%s [%s%s] %3d%%  %d / %d runs%s%s   ", sweep.name.c_str(),
                   std::string(static_cast<std::size_t>(filled), '#').c_str(),
                   std::string(static_cast<std::size_t>(width - filled), ' ').c_str(),
                   static_cast<int>(std::lround(fraction * 100.0)), done, total, failures.c_str(),
                   eta.c_str());
      if (done == total) std::fputc('\n', stderr);
      std::fflush(stderr);
    };
  }
  options.notice = [](const std::string& message) {
    std::fprintf(stderr, "trench_finder_batch: %s\n", message.c_str());
  };
  options.stop = mission::installStopSignals();
  const eval::BatchResult result = eval::runBatch(sweep, options);
  mission::restoreDefaultSignals();
  if (!result.ok()) return fail(result.error);
  if (bar && result.interrupted) std::fputc('\n', stderr);
  std::printf("%s\n", eval::batchSummary(sweep, options, result).c_str());
  if (result.failed > 0) return 2;
  return result.interrupted ? 130 : 0;
}
