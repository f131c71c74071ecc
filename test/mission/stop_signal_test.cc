// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/stop_signal.h"

#include <gtest/gtest.h>

#include <csignal>

namespace trench_finder::mission {
namespace {

TEST(StopSignal, GivenInstalledWhenSigintArrivesThenTheFlagIsRaisedAndTheNextSignalIsDefault) {
  const std::atomic<bool>* stop = installStopSignals();
  ASSERT_NE(stop, nullptr);
  EXPECT_FALSE(stop->load());
  ASSERT_EQ(std::raise(SIGINT), 0);
  EXPECT_TRUE(stop->load()) << "the process lives on, the flag says stop";
  // The handler gave SIGINT back to its default action: a second Ctrl-C kills.
  const auto previous = std::signal(SIGINT, SIG_DFL);
  EXPECT_EQ(previous, SIG_DFL);
  // Installing again clears the flag; SIGTERM is handled the same way.
  stop = installStopSignals();
  EXPECT_FALSE(stop->load());
  ASSERT_EQ(std::raise(SIGTERM), 0);
  EXPECT_TRUE(stop->load());
  restoreDefaultSignals();
}

TEST(StopSignal, GivenRestoredWhenRaisedByHandThenTheFlagStillReadsTrue) {
  const std::atomic<bool>* stop = installStopSignals();
  restoreDefaultSignals();
  EXPECT_FALSE(stop->load());
  raiseStopFlag();
  EXPECT_TRUE(stop->load());
  EXPECT_EQ(std::signal(SIGTERM, SIG_DFL), SIG_DFL);
}

}  // namespace
}  // namespace trench_finder::mission
