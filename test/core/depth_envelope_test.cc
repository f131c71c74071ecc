// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The depth envelope alone (a scripted bottom under it), then the whole stack
// closed loop over a shallow basin with a vehicle whose depth follows its
// command at 0.3 m/s (the simulator's): the minimum-altitude reflex with the
// envelope off and on, groundings, and no allocation per tick with the
// envelope engaged (this binary counts operator new, as realtime_test does).
#include "trench_finder/core/depth_envelope.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <random>

#include "support/counting_allocator.h"
#include "support/kinematic_vehicle.h"
#include "trench_finder/core/behavior_stack.h"

namespace trench_finder::core {
namespace {

constexpr double kTickS = 0.1;

// Defaults: operating depth 2 m, minimum depth 0.5 m, minimum altitude 1 m.
DepthEnvelope envelope(bool enabled = true) {
  SafetyConfig s;
  s.depth_envelope = enabled;
  return DepthEnvelope(s, MissionConfig{});
}

Blackboard bottomAt(int tick, double bottom_depth_m, bool valid = true) {
  Blackboard b;
  b.now = Time::fromSeconds(kTickS * tick);
  b.altitude_valid = valid;
  b.bottom_depth_m = bottom_depth_m;
  return b;
}

// Sign changes of the non-zero steps of a sequence.
struct ReversalCounter {
  double last = 0.0;
  int direction = 0;
  int reversals = 0;
  bool started = false;
  void add(double v) {
    if (started && v != last) {
      const int d = v > last ? 1 : -1;
      if (direction != 0 && d != direction) ++reversals;
      direction = d;
    }
    last = v;
    started = true;
  }
};

TEST(DepthEnvelope, GivenDeepWaterThenTheLimitIsTheOperatingDepthAndCommandsPass) {
  DepthEnvelope e = envelope();
  for (int i = 0; i < 100; ++i) e.update(bottomAt(i, 6.0));
  EXPECT_EQ(e.depthLimit_m(), 2.0);
  EXPECT_FALSE(e.limiting());
  EXPECT_EQ(e.limitedTicks(), 0u);
  const Command c{0.7, 1.0, 2.0};
  EXPECT_EQ(e.apply(c).depth_m, 2.0);
  EXPECT_EQ(e.apply(c).heading_rad, 0.7);
}

TEST(DepthEnvelope, GivenAShoalingBottomThenTheLimitFollowsItAndStopsAtTheMinimumDepth) {
  DepthEnvelope e = envelope();
  // 5 m to 1 m at 0.05 m/s (80 s), then 1 m for 20 s.
  double previous = e.depthLimit_m();
  bool reached_min = false;
  std::uint64_t expected_limited = 0;
  for (int i = 0; i <= 1000; ++i) {
    const double bottom = std::max(1.0, 5.0 - 0.05 * kTickS * i);
    e.update(bottomAt(i, bottom));
    const double expected = std::clamp(bottom - 1.0 - kDepthEnvelopeMarginM, 0.5, 2.0);
    ASSERT_NEAR(e.depthLimit_m(), expected, 1e-9) << "t " << kTickS * i << " s";
    if (expected < 2.0) ++expected_limited;
    ASSERT_LE(e.depthLimit_m(), previous) << "rises only";
    previous = e.depthLimit_m();
    reached_min = reached_min || e.depthLimit_m() == 0.5;
  }
  EXPECT_TRUE(reached_min);
  EXPECT_EQ(e.depthLimit_m(), 0.5);
  EXPECT_TRUE(e.limiting());
  EXPECT_EQ(e.apply(Command{0.0, 1.0, 2.0}).depth_m, 0.5);
  // Limited once the bottom is shallower than 2 + 1.25 m: after 35 s, 65 s of the 100 s.
  EXPECT_EQ(e.limitedTicks(), expected_limited);
  EXPECT_NEAR(static_cast<double>(expected_limited), 650.0, 1.0);
}

TEST(DepthEnvelope, GivenABankThenTheLimitRisesNoFasterThanTheRiseRate) {
  DepthEnvelope e = envelope();
  e.update(bottomAt(0, 6.0));
  e.update(bottomAt(1, 1.0));  // a 5 m step up
  EXPECT_NEAR(e.depthLimit_m(), 2.0 - kDepthEnvelopeRiseRateMps * kTickS, 1e-12);
  for (int i = 2; i < 100; ++i) e.update(bottomAt(i, 1.0));
  EXPECT_EQ(e.depthLimit_m(), 0.5);
}

TEST(DepthEnvelope, GivenTheBottomDeepensAgainThenTheLimitGoesBackDownToTheOperatingDepth) {
  DepthEnvelope e = envelope();
  int i = 0;
  for (; i < 200; ++i) e.update(bottomAt(i, 2.0));  // limit 0.75 m
  EXPECT_NEAR(e.depthLimit_m(), 0.75, 1e-9);
  // Within the hysteresis band: held.
  for (int k = 0; k < 100; ++k, ++i) e.update(bottomAt(i, 2.0 + 0.9 * kDepthEnvelopeHysteresisM));
  EXPECT_NEAR(e.depthLimit_m(), 0.75, 1e-9);
  // Beyond it: down, at most kDepthEnvelopeDescentRateMps, to the operating depth.
  double previous = e.depthLimit_m();
  for (int k = 0; k < 300; ++k, ++i) {
    e.update(bottomAt(i, 8.0));
    ASSERT_LE(e.depthLimit_m() - previous, kDepthEnvelopeDescentRateMps * kTickS + 1e-12);
    ASSERT_GE(e.depthLimit_m(), previous);
    previous = e.depthLimit_m();
  }
  EXPECT_EQ(e.depthLimit_m(), 2.0);
  EXPECT_FALSE(e.limiting());
  // Over an intermediate bottom it settles the hysteresis band above the target.
  for (int k = 0; k < 300; ++k, ++i) e.update(bottomAt(i, 2.0));
  for (int k = 0; k < 300; ++k, ++i) e.update(bottomAt(i, 2.6));
  EXPECT_NEAR(e.depthLimit_m(), e.settledLimitOver_m(2.6), 1e-9);
  EXPECT_NEAR(e.depthLimit_m(), 2.6 - 1.0 - kDepthEnvelopeMarginM - kDepthEnvelopeHysteresisM,
              1e-9);
}

TEST(DepthEnvelope, GivenNoisyAltitudeThenTheCommandedDepthDoesNotChatter) {
  // Filtered-altitude noise of 0.02 m (a 3-ping window over 0.03 m pings gives 0.017 m, a
  // 5-ping one 0.013 m) over three bottoms: inside the envelope, about the depth where it
  // starts to act, and about the depth where it reaches the minimum depth.
  for (const double bottom : {2.6, 3.0 + kDepthEnvelopeMarginM, 1.5 + kDepthEnvelopeMarginM}) {
    DepthEnvelope e = envelope();
    std::mt19937_64 rng(5);
    std::normal_distribution<double> noise(0.0, 0.02);
    ReversalCounter reversals;
    for (int i = 0; i < 36000; ++i) {  // 1 h
      e.update(bottomAt(i, bottom + noise(rng)));
      reversals.add(e.apply(Command{0.0, 1.0, 2.0}).depth_m);
    }
    EXPECT_EQ(reversals.reversals, 0) << "bottom " << bottom << " m";
    EXPECT_GE(e.depthLimit_m(), e.settledLimitOver_m(bottom)) << "bottom " << bottom;
    EXPECT_LE(e.depthLimit_m(), e.target_m(bottom)) << "bottom " << bottom;
  }
}

TEST(DepthEnvelope, GivenANaiveTrackerOnTheSameNoiseThenItChatters) {
  // The same noise through the target alone (no hysteresis): the counter above can fail.
  const DepthEnvelope e = envelope();
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.02);
  ReversalCounter reversals;
  for (int i = 0; i < 36000; ++i) reversals.add(e.target_m(2.6 + noise(rng)));
  EXPECT_GT(reversals.reversals, 1000);
}

TEST(DepthEnvelope, GivenNoValidAltitudeThenTheLimitIsHeld) {
  DepthEnvelope e = envelope();
  for (int i = 0; i < 100; ++i) e.update(bottomAt(i, 2.0));
  const double held = e.depthLimit_m();
  for (int i = 100; i < 200; ++i) e.update(bottomAt(i, 9.0, /*valid=*/false));
  EXPECT_EQ(e.depthLimit_m(), held);
}

TEST(DepthEnvelope, GivenAShallowerCommandThenItIsKept) {
  DepthEnvelope e = envelope();
  for (int i = 0; i < 100; ++i) e.update(bottomAt(i, 2.0));
  EXPECT_EQ(e.apply(Command{0.0, 0.0, 0.0}).depth_m, 0.0) << "surfacing";
  EXPECT_EQ(e.apply(Command{0.0, 1.0, 0.6}).depth_m, 0.6);
}

TEST(DepthEnvelope, GivenDisabledThenNothingMovesAndCommandsAreUnchanged) {
  DepthEnvelope e = envelope(/*enabled=*/false);
  for (int i = 0; i < 100; ++i) e.update(bottomAt(i, 1.0));
  EXPECT_FALSE(e.enabled());
  EXPECT_EQ(e.depthLimit_m(), 2.0);
  EXPECT_EQ(e.limitedTicks(), 0u);
  const Command deeper{1.0, 1.0, 7.5};
  EXPECT_EQ(e.apply(deeper).depth_m, 7.5);
}

// ---------------------------------------------------------------------------
// Closed loop over a shallow basin
// ---------------------------------------------------------------------------

// A basin 2.5-4 m deep (3.25 m with a +/-0.75 m swell) with a North-South trench to 11 m
// whose 7 m contour lies ~71 m either side of x = 600 m, 380 m from the start (the search
// spiral crosses the basin for a few laps first), and a bank on the west side rising to
// 0.5 m at x <= 40 m, where no depth keeps the minimum altitude (the first lap of the
// spiral from x = 150 m reaches x ~ 50 m).
struct ShallowBasin {
  [[nodiscard]] double depth(const Point2& p) const {
    const double swell = 0.75 * std::sin(p.x() / 45.0) * std::sin(p.y() / 35.0);
    const double d = (p.x() - 600.0) / 60.0;
    const double trench = 8.0 * std::exp(-0.5 * d * d);
    const double bank = std::clamp((110.0 - p.x()) / 70.0, 0.0, 1.0);
    return (1.0 - bank) * (3.25 + swell + trench) + bank * 0.5;
  }
};

// The stack against the kinematic vehicle, whose depth follows the command at 0.3 m/s;
// the altimeter (10 Hz, 0.03 m noise) measures from the vehicle's true depth.
class DepthLoop {
 public:
  DepthLoop(const TrenchFinderConfig& config, const ShallowBasin& world, std::uint64_t seed)
      : stack(config), world_(world), rng_(seed), depth_m_(config.mission.vehicle_depth_m) {
    vehicle.pose = Pose2{Point2(150.0, 500.0), 0.0};
  }

  ArbiterResult step() {
    ++tick_;
    const Time now = Time::fromNanoseconds(stack.period().nanoseconds() * tick_);
    NavigationSample nav;
    nav.stamp = now;
    nav.pose = vehicle.pose;
    nav.vehicle_depth_m = depth_m_;
    nav.speed_mps = vehicle.speed_mps;
    stack.addNavigation(nav);
    AltimeterSample alt;
    alt.stamp = now;
    alt.altitude_m = trueAltitude_m() + noise_(rng_);
    stack.addAltimeter(alt);
    const ArbiterResult r = stack.tick(now);
    if (r.has_command) {
      const double dt_s = stack.period().seconds();
      vehicle.step(r.command, dt_s);
      depth_m_ += std::clamp(r.command.depth_m - depth_m_, -kRateMps * dt_s, kRateMps * dt_s);
    }
    return r;
  }
  [[nodiscard]] double trueAltitude_m() const {
    return world_.depth(vehicle.pose.position_m) - depth_m_;
  }
  [[nodiscard]] double depth_m() const { return depth_m_; }

  BehaviorStack stack;
  test::KinematicVehicle vehicle;

 private:
  static constexpr double kRateMps = 0.3;
  const ShallowBasin& world_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 0.03};
  double depth_m_;
  std::int64_t tick_ = 0;
};

TrenchFinderConfig basinConfig(bool envelope_on) {
  TrenchFinderConfig c;  // defaults: 2 m operating depth, 1 m minimum altitude
  c.mission.zone = Box2{0.0, 0.0, 1000.0, 1000.0};
  c.mission.search_origin_m = Point2(150.0, 500.0);
  c.safety.mission_time_limit_s = 4.0 * 3600.0;
  c.safety.depth_envelope = envelope_on;
  return c;
}

constexpr double kShoalingLookaheadS = SafetyConfig{}.shoaling_lookahead_s;  // the default

struct LoopStats {
  double hours = 0.0;
  std::uint64_t triggers = 0;
  /// Triggers where the bottom was deeper than 1.6 m: 0.1 m more than the 0.5 m minimum depth
  /// + 1 m minimum altitude, so that rising would have kept the minimum altitude.
  int needless_triggers = 0;
  /// Triggers the shoaling anticipation brought forward, and the deepest bottom at one.
  int anticipated_triggers = 0;
  double deepest_anticipated_bottom_m = 0.0;
  double reflex_share = 0.0;  ///< of the ticks, those the minimum-altitude reflex won
  int grounded_ticks = 0;
  double min_altitude_m = 1e9;
  int depth_reversals = 0;
  std::uint64_t limited_ticks = 0;
  int feature_cells = 0;
  long allocations = 0;  ///< operator new calls while ticking
};

LoopStats runBasin(bool envelope_on, double hours, std::uint64_t seed) {
  const ShallowBasin world;
  DepthLoop loop(basinConfig(envelope_on), world, seed);
  LoopStats s;
  ReversalCounter reversals;
  const int ticks = static_cast<int>(hours * 3600.0 / kTickS);
  g_allocations = 0;
  g_counting = true;  // every tick, as in realtime_test (the constructor was the setup)
  for (int i = 0; i < ticks; ++i) {
    const std::uint64_t triggers_before = loop.stack.minAltitude().triggerCount();
    const std::uint64_t anticipated_before = loop.stack.minAltitude().anticipatedCount();
    const ArbiterResult r = loop.step();
    if (loop.stack.minAltitude().triggerCount() > triggers_before) {
      // Needless: even the bottom the shoaling anticipation foresees (the present one less
      // the shoaling rate x the lookahead) is deeper than 1.6 m.
      const double bottom_m = loop.trueAltitude_m() + loop.depth_m();
      const double foreseen_m =
          bottom_m - loop.stack.minAltitude().shoalingRate_mps() * kShoalingLookaheadS;
      if (foreseen_m > 1.6) ++s.needless_triggers;
      if (loop.stack.minAltitude().anticipatedCount() > anticipated_before) {
        ++s.anticipated_triggers;
        s.deepest_anticipated_bottom_m = std::max(s.deepest_anticipated_bottom_m, bottom_m);
      }
    }
    if (i == ticks - 1) {
      g_counting = false;
      s.allocations = g_allocations;
    }
    if (r.has_command) reversals.add(r.command.depth_m);
    const double altitude = loop.trueAltitude_m();
    s.min_altitude_m = std::min(s.min_altitude_m, altitude);
    if (altitude <= 0.0) ++s.grounded_ticks;
  }
  s.hours = hours;
  s.triggers = loop.stack.minAltitude().triggerCount();
  const Arbiter& a = loop.stack.arbiter();
  for (int k = 0; k < a.size(); ++k) {
    if (&a.behavior(k) == &loop.stack.minAltitude()) {
      s.reflex_share = static_cast<double>(a.wins(k)) / ticks;
    }
  }
  s.depth_reversals = reversals.reversals;
  s.limited_ticks = loop.stack.depthEnvelope().limitedTicks();
  s.feature_cells = loop.stack.trenchFinder().maps().featureCount();
  return s;
}

void print(const char* name, const LoopStats& s) {
  std::printf(
      "shallow basin, envelope %s, %.0f h: %llu min-altitude triggers (%.1f per hour; "
      "%d where it could have risen instead, %d anticipated, deepest bottom %.2f m), reflex at the "
      "helm %.1f %% of the time, grounded "
      "ticks %d, min true altitude %.2f m, "
      "command depth reversals %d, envelope-limited ticks %llu, feature cells %d\n",
      name, s.hours, static_cast<unsigned long long>(s.triggers),
      static_cast<double>(s.triggers) / s.hours, s.needless_triggers, s.anticipated_triggers,
      s.deepest_anticipated_bottom_m, 100.0 * s.reflex_share, s.grounded_ticks, s.min_altitude_m,
      s.depth_reversals, static_cast<unsigned long long>(s.limited_ticks), s.feature_cells);
}

TEST(DepthEnvelopeClosedLoop, GivenAShallowBasinThenTheEnvelopeReplacesTurnsAwayByRising) {
  constexpr double kHours = 4.0;
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    const LoopStats off = runBasin(false, kHours, seed);
    const LoopStats on = runBasin(true, kHours, seed);
    print("off", off);
    print("on ", on);
    // Off, the 2 m operating depth leaves 0.5-2 m of altitude over the basin: the reflex
    // turns the vehicle away over open basin floor. On, only at the bank, where no depth
    // keeps 1 m; the vehicle rises instead, and still never grounds. (Off, the reflex can also
    // hold the vehicle for hours: released only above 1.5 m of altitude, it stays engaged over
    // a floor shallower than 3.5 m; seed 3 measured 2 triggers and 49 % of the time at the
    // helm, so the contrast is asserted on the share below, every off trigger being needless.)
    EXPECT_GE(off.needless_triggers, 2) << "seed " << seed;
    EXPECT_EQ(off.needless_triggers, static_cast<int>(off.triggers)) << "seed " << seed;
    EXPECT_EQ(on.needless_triggers, 0) << "seed " << seed;
    // Turns the anticipation brings forward happen on the bank's slope, within its lookahead
    // of the 1.5 m limit (measured: deepest 1.96-2.01 m).
    EXPECT_LT(on.deepest_anticipated_bottom_m, 2.5) << "seed " << seed;
    EXPECT_GT(on.triggers, 0u) << "seed " << seed << ": the bank is never reached?";
    EXPECT_GT(off.reflex_share, 3.0 * on.reflex_share) << "seed " << seed;
    EXPECT_EQ(on.grounded_ticks, 0) << "seed " << seed;
    EXPECT_GT(on.min_altitude_m, 0.5) << "seed " << seed;
    EXPECT_GT(on.limited_ticks, 0u) << "seed " << seed;
    EXPECT_GT(on.feature_cells, 50) << "seed " << seed << ": the contour is still mapped";
    EXPECT_EQ(on.allocations, 0) << "seed " << seed;
    // The commanded depth turns with the swell (measured ~10 per hour), not with the noise
    // (the naive tracker above reverses thousands of times an hour).
    EXPECT_LT(on.depth_reversals, 60.0 * kHours) << "seed " << seed;
  }
}

}  // namespace
}  // namespace trench_finder::core
