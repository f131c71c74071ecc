// Copyright 2026 trench_finder developers. Apache-2.0.
//
// docs/RESULTS.md: the batch sweeps' run records (run_table.h) turned into
// tables and figures, each number next to the statement of Bennett & Leonard
// (2000) it tests, with the commands that produced it.
//
// Sweeps, by the records' "sweep" name:
//  - main       behaviors (trench_finder, reactive, sclc) x worlds x random starts
//  - lawnmower  the lawnmower survey baseline, same starts
//  - navigation trench_finder (and whichever behaviors it has) x navigation-error levels
//  - parameters (also any name starting with "param") one table and plot per axis
//  - others     a generic table per axis
// The behavior comparison uses the main and lawnmower runs whose other axes are at their
// NOMINAL value (the first value of the axis in run order, e.g. navigation "perfect"; a run
// without the axis counts as nominal). Other values show up in their own sections.
//
// Success (run_table.h): tracking = coverage >= 0.8 within 8 h after the first detection;
// search = any detection. Verdicts use fixed rules printed in the report.
//
// Not real-time code; never throws (errors by return value and text).
#pragma once

#include <string>
#include <vector>

#include "trench_finder/mission/run_table.h"

namespace trench_finder::mission {

/// The sweeps the report expects (config/sweeps/<name>.yaml).
[[nodiscard]] const std::vector<std::string>& expectedSweeps();

/// The *.jsonl files of `dir` to read, sorted by name. A sweep's merged file
/// "<sweep>.jsonl" hides its shard files "<sweep>.shard-k-of-N.jsonl"; without the merged
/// file every shard is read. False with `*error` when `dir` is not a readable folder.
[[nodiscard]] bool listRunFiles(const std::string& dir, std::vector<std::string>* files,
                                std::string* error);

/// Reads every listRunFiles() file. Duplicate (sweep, run_index) records after the first are
/// dropped with a warning. False when the folder cannot be listed or a line is malformed
/// (`*errors` holds "file:line[:col]: message" lines; the good records are still read).
[[nodiscard]] bool loadRuns(const std::string& dir, std::vector<std::string>* files,
                            std::vector<RunRecord>* runs, std::vector<std::string>* errors,
                            std::vector<std::string>* warnings);

struct ResultsInput {
  std::string runs_dir = "out/sweeps";  ///< as the command line gave it (report text)
  std::string report_path = "docs/RESULTS.md";
  /// Where the PNG figures go ("" -> no figures). Linked relative to the report's folder.
  std::string figures_dir = "docs/results";
  /// The command line that produced the report (quoted in it); "" -> built from the fields.
  std::string command;
  std::vector<std::string> files;  ///< the JSONL files read (listed in the report)
  std::vector<RunRecord> runs;
  std::vector<std::string> warnings;  ///< listed under "Inputs"
};

struct ResultsOutput {
  std::string markdown;
  std::vector<std::string> figures;  ///< PNG files written
};

/// Builds the report text and draws its figures. False with `*error` when a figure cannot be
/// written (the text is still complete in `out->markdown`).
[[nodiscard]] bool buildResults(const ResultsInput& input, ResultsOutput* out, std::string* error);

/// buildResults() and writes `input.report_path` (its folder and the figures folder are
/// created when missing).
[[nodiscard]] bool writeResults(const ResultsInput& input, ResultsOutput* out, std::string* error);

}  // namespace trench_finder::mission
