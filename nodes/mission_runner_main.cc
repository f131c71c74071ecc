// Copyright 2026 trench_finder developers. Apache-2.0.
//
// trench_finder_mission_runner: runs one simulated mission headless and
// writes its outputs. Usage: --help.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "trench_finder/mission/mission_config.h"
#include "trench_finder/mission/mission_outputs.h"
#include "trench_finder/mission/mission_runner.h"
#include "trench_finder/mission/stop_signal.h"

namespace {

namespace fs = std::filesystem;
using namespace trench_finder;  // NOLINT(google-build-using-namespace): a main file

constexpr const char* kUsage =
    "usage: trench_finder_mission_runner --mission FILE [--out DIR] [--seed N]\n"
    "                                    [--set key.path=value]... [--quiet]\n"
    "  --mission FILE   mission file (config/missions/*.yaml; keys: docs/MISSIONS.md)\n"
    "  --out DIR        output folder (default: out/<mission name>)\n"
    "  --seed N         random seed (overrides the file's seed)\n"
    "  --set K=V        override one key of the mission file, e.g.\n"
    "                   --set duration_s=3600 --set behavior.overrides.search.mode=lawnmower\n"
    "  --quiet          no progress bar\n"
    "Ctrl-C (SIGINT) or SIGTERM ends the mission after the current step and writes every\n"
    "output for the part run (exit 130); a second one kills the runner at once.\n"
    "Exit: 0 done, 1 configuration/world error, 2 an output failed, 3 grounded, 130 stopped.\n";

int fail(const std::string& message) {
  std::fprintf(stderr, "trench_finder_mission_runner: %s\n", message.c_str());
  return 1;
}

struct Args {
  std::string mission;
  std::string out;
  std::vector<std::pair<std::string, std::string>> overrides;
  bool quiet = false;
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
    } else if (a == "--mission") {
      if (!value(&args->mission)) return false;
    } else if (a == "--out") {
      if (!value(&args->out)) return false;
    } else if (a == "--seed") {
      if (!value(&v)) return false;
      args->overrides.emplace_back("seed", v);
    } else if (a == "--set") {
      if (!value(&v)) return false;
      const auto eq = v.find('=');
      if (eq == std::string::npos || eq == 0) {
        *error = "--set expects key.path=value, got '" + v + "'";
        return false;
      }
      args->overrides.emplace_back(v.substr(0, eq), v.substr(eq + 1));
    } else if (a == "--quiet") {
      args->quiet = true;
    } else {
      *error = "unknown argument '" + a + "'\n" + kUsage;
      return false;
    }
  }
  if (args->mission.empty()) {
    *error = std::string("--mission is required\n") + kUsage;
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  std::string error;
  if (!parseArgs(argc, argv, &args, &error)) return fail(error);

  const mission::MissionLoadResult loaded = mission::loadMission(args.mission, args.overrides);
  if (!loaded.ok()) {
    for (const auto& e : loaded.errors) std::fprintf(stderr, "%s\n", e.c_str());
    return fail(std::to_string(loaded.errors.size()) + " error(s) in the mission configuration");
  }
  const mission::MissionConfig& cfg = loaded.config;
  sim::Bathymetry world;
  if (!mission::loadWorld(cfg.world, &world, &error)) return fail(error);

  const std::string out = args.out.empty() ? "out/" + cfg.name : args.out;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) return fail("cannot create output folder " + out + ": " + ec.message());

  // Progress bar on a terminal only.
  const bool bar = !args.quiet && isatty(STDERR_FILENO) != 0;
  auto progress = [&](double f) {
    const int width = 40;
    const int filled = static_cast<int>(f * width + 0.5);
    std::fprintf(stderr, "\r%s [%s%s] %3d%%  %.1f / %.1f h", cfg.name.c_str(),
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), ' ').c_str(),
                 static_cast<int>(f * 100.0 + 0.5), f * cfg.duration_s / 3600.0,
                 cfg.duration_s / 3600.0);
    if (f >= 1.0) std::fputc('\n', stderr);
  };

  mission::MissionRunner runner(cfg, world);
  const std::atomic<bool>* stop = mission::installStopSignals();
  mission::MissionResult result =
      runner.run(bar ? std::function<void(double)>(progress) : std::function<void(double)>(), stop);
  mission::restoreDefaultSignals();
  if (bar && result.interrupted) std::fputc('\n', stderr);
  if (!result.ok) return fail(result.error);
  const mission::Metrics& m = result.metrics;
  std::vector<std::string> errors;
  const int failures = mission::writeMissionOutputs(out, cfg, world, result,
                                                    mission::productsOf(runner.stack()), &errors);
  for (const std::string& e : errors) {
    std::fprintf(stderr, "trench_finder_mission_runner: %s\n", e.c_str());
  }
  std::printf("%s%s\n", mission::summaryLine(cfg, m, failures > 0).c_str(),
              result.interrupted ? " (INTERRUPTED: outputs hold the part run)" : "");
  if (failures > 0) return 2;
  if (result.interrupted) return 130;
  return m.grounded ? 3 : 0;
}
