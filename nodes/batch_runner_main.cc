// Copyright 2026 trench_finder developers. Apache-2.0.
//
// trench_finder_batch: runs a sweep of headless missions (or one shard of it)
// on several threads and writes one JSON line per run and an aggregate CSV.
// Usage: --help. Formats: docs/SWEEPS.md.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "trench_finder/mission/batch_runner.h"
#include "trench_finder/mission/stop_signal.h"
#include "trench_finder/mission/sweep_config.h"

namespace {

using namespace trench_finder;  // NOLINT(google-build-using-namespace): a main file

constexpr const char* kUsage =
    "usage: trench_finder_batch --sweep FILE [--out DIR] [--shard k/N] [--jobs J]\n"
    "                           [--resume] [--quiet] [--list]\n"
    "  --sweep FILE   sweep file (config/sweeps/*.yaml; format: docs/SWEEPS.md)\n"
    "  --out DIR      output folder (default: out/sweeps); writes <name>[.shard-k-of-N].jsonl\n"
    "                 and .csv\n"
    "  --shard k/N    run only the runs with run_index % N == k - 1 (1 <= k <= N)\n"
    "  --jobs J       threads (default: the number of cores)\n"
    "  --resume       keep the runs the output files already hold (a batch stopped by Ctrl-C or\n"
    "                 killed) and run the rest; the files must be of this sweep and shard\n"
    "  --quiet        no progress bar\n"
    "  --list         print the run ids (of the shard) and exit\n"
    "Ctrl-C (SIGINT) or SIGTERM: no further run starts, the runs under way finish and are\n"
    "written (exit 130); a second one kills the batch at once.\n"
    "exit status: 0 ok, 1 configuration error, 2 some runs failed (their lines carry \"error\"),\n"
    "130 stopped by a signal (the lines written are the runs done)\n";

int fail(const std::string& message) {
  std::fprintf(stderr, "trench_finder_batch: %s\n", message.c_str());
  return 1;
}

struct Args {
  std::string sweep;
  mission::BatchOptions options;
  bool quiet = false;
  bool list = false;
};

bool parseArgs(int argc, char** argv, Args* args, std::string* error) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string* out) {
      if (i + 1 >= argc) {
        *error = a + " needs a value";
        return false;
      }
      *out = argv[++i];
      return true;
    };
    std::string v;
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else if (a == "--sweep") {
      if (!value(&args->sweep)) return false;
    } else if (a == "--out") {
      if (!value(&args->options.out_dir)) return false;
    } else if (a == "--shard") {
      if (!value(&v)) return false;
      if (!mission::parseShard(v, &args->options.shard_k, &args->options.shard_n, error)) {
        return false;
      }
    } else if (a == "--jobs") {
      if (!value(&v)) return false;
      char* end = nullptr;
      const long j = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || j < 1 || j > 1024) {
        *error = "--jobs expects an integer in [1, 1024], got '" + v + "'";
        return false;
      }
      args->options.jobs = static_cast<int>(j);
    } else if (a == "--quiet") {
      args->quiet = true;
    } else if (a == "--resume") {
      args->options.resume = true;
    } else if (a == "--list") {
      args->list = true;
    } else {
      *error = "unknown argument '" + a + "'\n" + kUsage;
      return false;
    }
  }
  if (args->sweep.empty()) {
    *error = std::string("--sweep is required\n") + kUsage;
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  std::string error;
  if (!parseArgs(argc, argv, &args, &error)) return fail(error);

  // --list needs the run list only: the mission files' overrides are not checked.
  const mission::SweepLoadResult loaded = mission::loadSweep(args.sweep, !args.list);
  if (!loaded.ok()) {
    for (const auto& e : loaded.errors) std::fprintf(stderr, "%s\n", e.c_str());
    return fail(std::to_string(loaded.errors.size()) + " error(s) in the sweep configuration");
  }
  const mission::SweepConfig& sweep = loaded.config;
  mission::BatchOptions& options = args.options;

  if (args.list) {
    for (const mission::SweepRun& r :
         mission::shardOf(mission::expandSweep(sweep), options.shard_k, options.shard_n)) {
      std::printf("%s\n", r.run_id.c_str());
    }
    return 0;
  }

  const bool bar = !args.quiet && isatty(STDERR_FILENO) != 0;
  if (bar) {
    const auto start = std::chrono::steady_clock::now();
    options.progress = [&sweep, start](int done, int total, int failed, double fraction) {
      const int width = 40;
      const int filled = static_cast<int>(fraction * width + 0.5);
      const double elapsed_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const std::string eta = fraction > 0.01 && done < total
                                  ? ", ~" +
                                        std::to_string(static_cast<int>(
                                            elapsed_s * (1.0 - fraction) / fraction / 60.0 + 0.5)) +
                                        " min left"
                                  : "";
      const std::string failures = failed > 0 ? ", " + std::to_string(failed) + " failed" : "";
      std::fprintf(stderr, "\r%s [%s%s] %3d%%  %d / %d runs%s%s   ", sweep.name.c_str(),
                   std::string(static_cast<std::size_t>(filled), '#').c_str(),
                   std::string(static_cast<std::size_t>(width - filled), ' ').c_str(),
                   static_cast<int>(fraction * 100.0 + 0.5), done, total, failures.c_str(),
                   eta.c_str());
      if (done == total) std::fputc('\n', stderr);
      std::fflush(stderr);
    };
  }
  options.stop = mission::installStopSignals();
  const mission::BatchResult result = mission::runBatch(sweep, options);
  mission::restoreDefaultSignals();
  if (!result.ok()) return fail(result.error);
  if (bar && result.interrupted) std::fputc('\n', stderr);
  std::printf("%s\n", mission::batchSummary(sweep, options, result).c_str());
  if (result.failed > 0) return 2;
  return result.interrupted ? 130 : 0;
}
