// Copyright 2026 trench_finder developers. Apache-2.0.
//
// sim/fault_injector.h: each fault at its rate, nothing drawn when off, freezes that stop
// time, seeded.
#include "trench_finder/sim/fault_injector.h"

#include <gtest/gtest.h>

#include <cmath>

namespace trench_finder::sim {
namespace {

core::NavigationSample navAt(int k) {
  core::NavigationSample n;
  n.stamp = core::Time::fromNanoseconds(100'000'000LL * k);
  n.pose.position_m = {static_cast<double>(k), 0.0};
  return n;
}

TEST(FaultInjector, GivenNoFaultsWhenAppliedThenEverySampleAndTickUnchanged) {
  FaultInjector f(FaultParams{}, 7);
  for (int k = 0; k < 1000; ++k) {
    core::NavigationSample n = navAt(k);
    f.onNavigation(&n);
    EXPECT_EQ(n.pose.position_m, navAt(k).pose.position_m);
    core::AltimeterSample a{n.stamp, 5.0, true};
    f.onAltimeter(&a);
    EXPECT_EQ(a.altitude_m, 5.0);
    EXPECT_FALSE(f.missTick());
    EXPECT_FALSE(f.lateTick());
  }
}

TEST(FaultInjector, GivenRatesWhenAppliedThenEachFaultNearItsRateAndCounted) {
  FaultParams p;
  p.altimeter_nan_probability = 0.1;
  p.nav_jump_probability = 0.05;
  p.nav_jump_m = 50.0;
  p.tick_miss_probability = 0.2;
  p.tick_late_probability = 0.3;
  FaultInjector f(p, 3);
  const int n = 20000;
  int jumps = 0;
  int nans = 0;
  for (int k = 0; k < n; ++k) {
    core::NavigationSample s = navAt(k);
    f.onNavigation(&s);
    const double off = (s.pose.position_m - navAt(k).pose.position_m).norm();
    if (off > 0.0) {
      EXPECT_NEAR(off, 50.0, 1e-9);
      ++jumps;
    }
    core::AltimeterSample a{s.stamp, 5.0, true};
    f.onAltimeter(&a);
    if (std::isnan(a.altitude_m)) {
      EXPECT_TRUE(a.valid) << "flagged valid: the behavior must reject it itself";
      ++nans;
    }
    (void)f.missTick();
    (void)f.lateTick();
  }
  EXPECT_NEAR(jumps / double{n}, 0.05, 0.01);
  EXPECT_NEAR(nans / double{n}, 0.1, 0.01);
  EXPECT_EQ(f.counters().nav_jumps, static_cast<std::uint64_t>(jumps));
  EXPECT_EQ(f.counters().altimeter_nan, static_cast<std::uint64_t>(nans));
  EXPECT_NEAR(static_cast<double>(f.counters().ticks_missed) / n, 0.2, 0.01);
  EXPECT_NEAR(static_cast<double>(f.counters().ticks_late) / n, 0.3, 0.01);
}

TEST(FaultInjector, GivenAFreezeWhenSamplesArriveThenTheFrozenSampleAndStampForItsLength) {
  FaultParams p;
  p.nav_stuck_probability = 1.0;  // a freeze begins at the first sample (and at every end)
  p.nav_stuck_s = 1.0;
  FaultInjector f(p, 1);
  core::NavigationSample first = navAt(0);
  f.onNavigation(&first);
  for (int k = 1; k < 10; ++k) {  // 0.1 .. 0.9 s: frozen at the sample of t = 0
    core::NavigationSample s = navAt(k);
    f.onNavigation(&s);
    EXPECT_EQ(s.stamp, navAt(0).stamp) << "time stops: k = " << k;
    EXPECT_EQ(s.pose.position_m, navAt(0).pose.position_m);
  }
  core::NavigationSample after = navAt(10);  // 1.0 s: released, and a new freeze begins
  f.onNavigation(&after);
  EXPECT_EQ(after.stamp, navAt(10).stamp);
  EXPECT_EQ(f.counters().nav_freezes, 2U);
  EXPECT_EQ(f.counters().nav_frozen_samples, 9U);
}

TEST(FaultInjector, GivenTheSameSeedThenTheSameFaults) {
  FaultParams p;
  p.tick_miss_probability = 0.5;
  FaultInjector a(p, 11);
  FaultInjector b(p, 11);
  for (int k = 0; k < 200; ++k) EXPECT_EQ(a.missTick(), b.missTick()) << k;
}

}  // namespace
}  // namespace trench_finder::sim
