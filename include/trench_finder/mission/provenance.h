// Copyright 2026 trench_finder developers. Apache-2.0.
//
// What a run was made from: the build of the binary and the input files, each
// named by its absolute path and the SHA-256 of its content (the digest
// `sha256sum FILE` prints), so a report or a batch record says exactly which
// files and which code gave it. report.md, metrics.json and the batch records
// carry these (docs/MISSIONS.md, docs/SWEEPS.md).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace trench_finder::mission {

/// The build: the project version, then `+g<commit>` when built from a git checkout, then
/// `-dirty` when that checkout had uncommitted changes ("0.1.0+g1a2b3c4d5e6f-dirty"). Taken
/// at build time (cmake/build_version.cmake), so it follows every rebuild.
[[nodiscard]] const char* buildVersion() noexcept;

/// SHA-256 of `bytes`, 64 lowercase hexadecimal digits (FIPS 180-4).
[[nodiscard]] std::string sha256Hex(std::string_view bytes);

/// One input file of a run.
struct InputFile {
  std::string role;    ///< what it is: "mission", "behavior config", "world grid", ...
  std::string path;    ///< absolute and normal
  std::string sha256;  ///< of its content at the time it was hashed; "" when unreadable
  std::string error;   ///< why it could not be read ("" when hashed)
};

/// `path` made absolute and hashed (never throws: an unreadable file gets `error`).
[[nodiscard]] InputFile describeInput(const std::string& role, const std::string& path);

}  // namespace trench_finder::mission
