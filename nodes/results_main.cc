// Copyright 2026 trench_finder developers. Apache-2.0.
//
// trench_finder_results: turns the batch sweeps' run records (*.jsonl written
// by trench_finder_batch) into docs/RESULTS.md and its figures. Usage: --help.
#include <cstdio>
#include <string>
#include <vector>

#include "runner_cli.h"
#include "trench_finder/mission/results_report.h"

namespace {

using namespace trench_finder;  // NOLINT(google-build-using-namespace): a main file

constexpr const char* kFooter =
    "Exit: 0 written; 1 bad arguments, unreadable folder or malformed records (the errors\n"
    "name file:line); 2 a figure or the report could not be written.";

int fail(const std::string& message) {
  std::fprintf(stderr, "trench_finder_results: %s\n", message.c_str());
  return 1;
}

/// -1: go on; otherwise the exit status (--help, or a bad command line).
int parseArgs(int argc, char** argv, mission::ResultsInput* in) {
  CLI::App app(
      "Turns the batch sweeps' run records (*.jsonl of trench_finder_batch) into\n"
      "docs/RESULTS.md and its figures.",
      "trench_finder_results");
  app.footer(kFooter);
  cli::lastValueWins(&app);
  app.add_option("--runs", in->runs_dir,
                 "folder of the sweeps' JSONL run records: <sweep>.jsonl, or its shards\n"
                 "<sweep>.shard-k-of-N.jsonl")
      ->type_name("DIR")
      ->capture_default_str();
  app.add_option("--out", in->report_path, "the report")->type_name("FILE")->capture_default_str();
  CLI::Option* figures = app.add_option("--figures", in->figures_dir, "PNG figures")
                             ->type_name("DIR")
                             ->capture_default_str();
  CLI::Option* no_figures = app.add_flag("--no-figures", "text only");
  const int status = cli::parseCommandLine(&app, argc, argv);
  if (status >= 0) return status;
  // The later of --figures DIR and --no-figures wins.
  for (const CLI::Option* o : app.parse_order()) {
    if (o == figures) in->figures_dir = figures->as<std::string>();
    if (o == no_figures) in->figures_dir.clear();
  }
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  mission::ResultsInput in;
  std::string command = argc > 0 ? argv[0] : "trench_finder_results";
  if (const int status = parseArgs(argc, argv, &in); status >= 0) return status;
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
