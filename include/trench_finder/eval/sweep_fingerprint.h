// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The fingerprint of a batch's run records: what made them. The batch stores it beside its
// records (<out>/<sweep>[.shard-k-of-N].fingerprint.json, docs/SWEEPS.md) and --resume
// compares it with the current one, so records of a changed sweep are never mixed silently:
//
//   - the input files, each by absolute path and SHA-256 (mission/provenance.h): the sweep
//     file, every mission file its worlds use, every behavior config file those mission
//     files (and the axes' `behavior.config` overrides) name, and each world's file (a grid's
//     sidecar and the raster files it names, an .asc, a raster);
//   - the build version (mission::buildVersion(): version + git commit + dirty);
//   - the run list of the shard: its settings (duration, coverage step, starts, seeds,
//     worlds, axes, shard) and the SHA-256 of every run's run_index, run_id, mission file
//     and mission overrides.
//
// Not real-time code: everything here allocates, reads files and may fail.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "trench_finder/eval/sweep_config.h"
#include "trench_finder/mission/json.h"
#include "trench_finder/mission/provenance.h"

namespace trench_finder::eval {

struct SweepFingerprint {
  std::string sweep;  ///< the sweep's name
  std::string shard;  ///< "k/N"
  std::string build_version;
  std::vector<mission::InputFile> inputs;  ///< in the order above, each path once
  /// duration_s, coverage_step_h, starts, seeds, worlds (name -> mission file as written),
  /// axes (name -> value names): what the run list is made of, for naming a change.
  mission::Json settings = mission::Json::object();
  std::int64_t runs = 0;        ///< runs in the shard
  std::string run_list_sha256;  ///< of the shard's run list (see above)
};

/// An earlier fingerprint of a file's records, kept by --resume-changed: the records with
/// these run_index values were made under it.
struct EarlierFingerprint {
  SweepFingerprint fingerprint;
  std::vector<std::int64_t> run_indexes;
};

/// The fingerprint file: the fingerprint the records are made under and, when a batch was
/// resumed despite a change (--resume-changed), the earlier ones and which records each made.
struct FingerprintFile {
  SweepFingerprint current;
  std::vector<EarlierFingerprint> earlier;
};

/// The fingerprint of shard `shard_k`/`shard_n` of `sweep`, `runs` its run list. Loads each
/// mission file once (for its behavior config and world files) and hashes the files.
[[nodiscard]] SweepFingerprint sweepFingerprint(const SweepConfig& sweep,
                                                const std::vector<SweepRun>& runs, int shard_k,
                                                int shard_n);

/// What differs from `was` to `now`, one line each ("mission file /abs/m.yaml changed:
/// sha256 1a2b... -> 3c4d...", "build version 0.1.0+gaaa -> 0.1.0+gbbb", "duration_s 600 ->
/// 1200", "run list changed: 2 runs (sha256 ...) -> 4 runs (sha256 ...)"); empty when equal.
[[nodiscard]] std::vector<std::string> fingerprintChanges(const SweepFingerprint& was,
                                                          const SweepFingerprint& now);

/// <stem>.fingerprint.json (stem: outputStem()).
[[nodiscard]] std::string fingerprintPath(const std::string& stem);

/// The file's text (JSON, one member a line, a trailing newline).
[[nodiscard]] std::string fingerprintFileText(const FingerprintFile& file);
/// Reads what fingerprintFileText writes. False with `*error` (the file cannot be read, is
/// not JSON or lacks a key).
[[nodiscard]] bool readFingerprintFile(const std::string& path, FingerprintFile* out,
                                       std::string* error);

}  // namespace trench_finder::eval
