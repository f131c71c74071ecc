// Copyright 2026 trench_finder developers. Apache-2.0.
//
// trench_finder_results: turns the batch sweeps' run records (*.jsonl written
// by trench_finder_batch) into docs/RESULTS.md and its figures. Usage: --help.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "trench_finder/mission/results_report.h"

namespace {

using namespace trench_finder;  // NOLINT(google-build-using-namespace): a main file

constexpr const char* kUsage =
    "usage: trench_finder_results [--runs DIR] [--out FILE] [--figures DIR | --no-figures]\n"
    "  --runs DIR      folder of the sweeps' JSONL run records (default out/sweeps);\n"
    "                  <sweep>.jsonl, or its shards <sweep>.shard-k-of-N.jsonl\n"
    "  --out FILE      the report (default docs/RESULTS.md)\n"
    "  --figures DIR   PNG figures (default docs/results)\n"
    "  --no-figures    text only\n"
    "exit status: 0 written; 1 bad arguments, unreadable folder or malformed records (the\n"
    "errors name file:line); 2 a figure or the report could not be written\n";

int fail(const std::string& message) {
  std::fprintf(stderr, "trench_finder_results: %s\n", message.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  mission::ResultsInput in;
  std::string command = argc > 0 ? argv[0] : "trench_finder_results";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string* out) {
      if (i + 1 >= argc) return false;
      *out = argv[++i];
      return true;
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "--runs") {
      if (!value(&in.runs_dir)) return fail("--runs needs a value");
    } else if (a == "--out") {
      if (!value(&in.report_path)) return fail("--out needs a value");
    } else if (a == "--figures") {
      if (!value(&in.figures_dir)) return fail("--figures needs a value");
    } else if (a == "--no-figures") {
      in.figures_dir.clear();
    } else {
      return fail("unknown argument '" + a + "'\n" + kUsage);
    }
  }
  command += " --runs " + in.runs_dir + " --out " + in.report_path;
  command += in.figures_dir.empty() ? std::string(" --no-figures") : " --figures " + in.figures_dir;
  in.command = command;

  std::vector<std::string> errors;
  const bool loaded = mission::loadRuns(in.runs_dir, &in.files, &in.runs, &errors, &in.warnings);
  for (const std::string& e : errors) std::fprintf(stderr, "%s\n", e.c_str());
  if (!loaded) return fail(std::to_string(errors.size()) + " error(s) reading " + in.runs_dir);
  for (const std::string& w : in.warnings) {
    std::fprintf(stderr, "trench_finder_results: warning: %s\n", w.c_str());
  }

  mission::ResultsOutput out;
  std::string error;
  const bool ok = mission::writeResults(in, &out, &error);
  if (!ok) {
    std::fprintf(stderr, "trench_finder_results: %s\n", error.c_str());
    if (out.markdown.empty()) return 2;
  }
  std::printf("%s: %zu runs from %zu files, %zu figures in %s\n", in.report_path.c_str(),
              in.runs.size(), in.files.size(), out.figures.size(),
              in.figures_dir.empty() ? "(none)" : in.figures_dir.c_str());
  return ok ? 0 : 2;
}
