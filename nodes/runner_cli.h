// Copyright 2026 trench_finder developers. Apache-2.0.
//
// What the runner executables (trench_finder_mission_runner, trench_finder_batch)
// share about their command lines, which CLI11 parses: how an error or --help
// ends the program, and the `--set key.path=value` check.
#pragma once

#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <string>
#include <system_error>

namespace trench_finder::cli {

/// Exit status of a bad command line (the same as a configuration error).
constexpr int kBadArguments = 1;

/// Every option given twice keeps the last value (as the hand-written parsers did); options
/// that collect every occurrence (std::vector) set MultiOptionPolicy::TakeAll themselves.
inline void lastValueWins(CLI::App* app) {
  app->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

/// Parses the command line into `app`. -1: go on. Otherwise the exit status: 0 after --help
/// (printed on stdout), kBadArguments after an error (on stderr: "<program>: <what is wrong,
/// naming the argument>" and a pointer to --help). Never throws.
inline int parseCommandLine(CLI::App* app, int argc, char** argv) {
  try {
    app->parse(argc, argv);
    return -1;
  } catch (const CLI::CallForHelp&) {
    std::fputs(app->help().c_str(), stdout);
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::fputs(app->help("", CLI::AppFormatMode::All).c_str(), stdout);
    return 0;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s\nRun '%s --help' for the options.\n", app->get_name().c_str(),
                 e.what(), app->get_name().c_str());
    return kBadArguments;
  }
}

/// Accepts "key.path=value" (a non-empty key); the error quotes what was given.
inline CLI::Validator keyValue() {
  return CLI::Validator(
      [](std::string& v) -> std::string {
        const auto eq = v.find('=');
        if (eq == std::string::npos || eq == 0) {
          return "expects key.path=value, got '" + v + "'";
        }
        return std::string();
      },
      "");
}

/// Accepts a decimal integer in [0, 2^64): digits only.
inline CLI::Validator unsignedInteger() {
  return CLI::Validator(
      [](std::string& v) -> std::string {
        const bool digits = !v.empty() && v.find_first_not_of("0123456789") == std::string::npos;
        std::uint64_t value = 0;
        const char* end = v.data() + v.size();
        const std::from_chars_result r = std::from_chars(v.data(), end, value);
        if (!digits || r.ec != std::errc() || r.ptr != end) {
          return "expects an integer in [0, 2^64), got '" + v + "'";
        }
        return std::string();
      },
      "");
}

}  // namespace trench_finder::cli
