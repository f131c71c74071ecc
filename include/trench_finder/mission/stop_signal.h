// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Ctrl-C for long headless runs: installStopSignals() makes SIGINT and SIGTERM raise a flag
// (the returned one) instead of killing the process, so a mission or a batch can end after
// the current step or run and still write its outputs. The first signal also restores the
// default action, so a second one kills the process at once.
#pragma once

#include <atomic>

namespace trench_finder::mission {

/// Installs the handlers (again: the flag is cleared) and returns the flag they raise.
[[nodiscard]] const std::atomic<bool>* installStopSignals();

/// The default actions again (the flag keeps its value).
void restoreDefaultSignals();

/// Raises the flag as a signal would (tests).
void raiseStopFlag();

}  // namespace trench_finder::mission
