// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Shared by the libFuzzer targets of test/fuzz (docs/FUZZING.md): a scratch folder per
// process for the loaders that read files, the `#set key=value` override lines of an input,
// and the check that aborts (a crash libFuzzer reports) when a property is violated.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace trench_finder::fuzz {

/// Aborts with the message when `ok` is false: the fuzzer saves the input as a crash.
inline void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz property violated: %s\n", what);
  std::abort();
}

/// A folder of this process under $TMPDIR (or /tmp), made once: /tmp/tf_fuzz_<pid>.
inline const std::string& scratchDir() {
  static const std::string dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string d = std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/tf_fuzz_" +
                    std::to_string(static_cast<long long>(getpid()));
    const std::string cmd = "mkdir -p '" + d + "'";
    require(std::system(cmd.c_str()) == 0, "cannot make the scratch folder");
    return d;
  }();
  return dir;
}

/// Writes `text` to scratchDir()/name (truncating) and returns the path.
inline std::string writeScratch(const std::string& name, const std::string& text) {
  const std::string path = scratchDir() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  require(static_cast<bool>(out), "cannot write a scratch file");
  return path;
}

/// The lines "#set key=value" of `text` (YAML comments, so the file still parses as written):
/// the overrides a command line's --set would give.
inline std::vector<std::pair<std::string, std::string>> setLines(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.compare(0, 5, "#set ") != 0) continue;
    const std::string kv = line.substr(5);
    const std::size_t eq = kv.find('=');
    if (eq == std::string::npos) continue;
    out.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
  }
  return out;
}

/// Every error message must name where it came from: non-empty and starting with `source`
/// (or with "--set", for an override's value).
inline void requireErrorsNamed(const std::vector<std::string>& errors, const std::string& source) {
  for (const std::string& e : errors) {
    require(!e.empty(), "an empty error message");
    require(e.compare(0, source.size(), source) == 0 || e.compare(0, 5, "--set") == 0,
            "an error message that does not name the file or the --set argument");
  }
}

}  // namespace trench_finder::fuzz
