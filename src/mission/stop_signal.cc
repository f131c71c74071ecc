// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/stop_signal.h"

#include <csignal>

namespace trench_finder::mission {
namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "a signal handler needs a lock-free flag");

extern "C" void onStopSignal(int /*signal*/) {
  g_stop.store(true, std::memory_order_relaxed);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

}  // namespace

const std::atomic<bool>* installStopSignals() {
  g_stop.store(false);
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
  return &g_stop;
}

void restoreDefaultSignals() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

void raiseStopFlag() { g_stop.store(true, std::memory_order_relaxed); }

}  // namespace trench_finder::mission
