// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Checkpoints of the whole BehaviorStack: a stack restored from a checkpoint taken mid-mission
// continues exactly as the original does (every command, state and map bit for bit, and the
// next checkpoint byte for byte), under every adaptive kind and the planner options; and a
// checkpoint that does not belong to the stack (other config, other map, another object, a
// flipped byte, a truncated file) is refused with the stack unchanged.
#include "trench_finder/core/checkpoint.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <new>
#include <random>
#include <vector>

#include "support/kinematic_vehicle.h"
#include "trench_finder/core/arbiter.h"
#include "trench_finder/core/behavior_stack.h"

namespace trench_finder::core {
namespace {

using test::KinematicVehicle;
using test::StraightTrench;

/// What lies outside the stack: the vehicle, the noise and the clock. Copyable, so that a
/// restored stack can be given the same world as the original.
struct World {
  KinematicVehicle vehicle;
  std::mt19937_64 rng{7};
  std::normal_distribution<double> noise{0.0, 0.03};
  std::int64_t tick = 0;
  Point2 current_mps{0.0, 0.0};  ///< the navigation drifts from the truth at minus this
};

ArbiterResult step(BehaviorStack& stack, World& w, const TrenchFinderConfig& c) {
  const StraightTrench trench;
  w.tick += 1;
  const Time now = Time::fromNanoseconds(stack.period().nanoseconds() * w.tick);
  NavigationSample nav;
  nav.stamp = now;
  nav.pose = w.vehicle.pose;
  nav.pose.position_m -= w.current_mps * now.seconds();
  nav.vehicle_depth_m = c.mission.vehicle_depth_m;
  nav.speed_mps = w.vehicle.speed_mps;
  (void)stack.addNavigation(nav);
  AltimeterSample alt;
  alt.stamp = now;
  alt.altitude_m =
      trench.depth(w.vehicle.pose.position_m) - c.mission.vehicle_depth_m + w.noise(w.rng);
  (void)stack.addAltimeter(alt);
  const ArbiterResult r = stack.tick(now);
  if (r.has_command) w.vehicle.step(r.command, stack.period().seconds());
  return r;
}

TrenchFinderConfig baseConfig() {
  TrenchFinderConfig c;
  c.mission.zone = Box2{0.0, 0.0, 600.0, 1000.0};
  c.mission.search_origin_m = Point2(150.0, 500.0);
  c.mission.vehicle_depth_m = 1.0;
  c.safety.mission_time_limit_s = 5000.0;
  c.planner.waypoint_timeout_s = 120.0;
  c.planner.tracking = TrackingMode::kPaper;
  return c;
}

std::vector<std::uint8_t> save(const BehaviorStack& s, std::uint64_t tag = 42) {
  std::vector<std::uint8_t> out(s.checkpointBytes());
  EXPECT_EQ(s.saveCheckpoint(tag, out.data(), out.size()), out.size());
  return out;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// The counters and states the stack shows (a member left out of the checkpoint shows here
/// even when it does not change a command).
void expectSameObservables(const BehaviorStack& a, const BehaviorStack& b) {
  for (int i = 0; i < a.arbiter().size(); ++i) EXPECT_EQ(a.arbiter().wins(i), b.arbiter().wins(i));
  EXPECT_EQ(a.arbiter().rejectedTicks(), b.arbiter().rejectedTicks());
  const MinAltitudeBehavior& ma = a.minAltitude();
  const MinAltitudeBehavior& mb = b.minAltitude();
  EXPECT_EQ(ma.triggerCount(), mb.triggerCount());
  EXPECT_EQ(ma.escalationCount(), mb.escalationCount());
  EXPECT_EQ(ma.criticalCount(), mb.criticalCount());
  EXPECT_EQ(ma.cursorSeq(), mb.cursorSeq());
  EXPECT_EQ(ma.targetSeq(), mb.targetSeq());
  EXPECT_EQ(ma.anticipatedCount(), mb.anticipatedCount());
  EXPECT_TRUE(sameBits(ma.shoalingRate_mps(), mb.shoalingRate_mps()));
  EXPECT_EQ(a.depthEnvelope().limitedTicks(), b.depthEnvelope().limitedTicks());
  EXPECT_TRUE(sameBits(a.depthEnvelope().depthLimit_m(), b.depthEnvelope().depthLimit_m()));
  EXPECT_EQ(a.missionTimer().elapsed().nanoseconds(), b.missionTimer().elapsed().nanoseconds());
  EXPECT_EQ(a.missionTimer().expired(), b.missionTimer().expired());
  const RejectCounters& ra = a.sensors().rejected();
  const RejectCounters& rb = b.sensors().rejected();
  EXPECT_EQ(std::memcmp(&ra, &rb, sizeof ra), 0);
  const TrenchFinderStatus& sa = a.trenchFinder().status();
  const TrenchFinderStatus& sb = b.trenchFinder().status();
  EXPECT_EQ(sa.state, sb.state);
  EXPECT_EQ(sa.search_phase, sb.search_phase);
  EXPECT_EQ(sa.candidate_count, sb.candidate_count);
  EXPECT_EQ(sa.transitions, sb.transitions);
  EXPECT_EQ(sa.abandoned_candidates, sb.abandoned_candidates);
  EXPECT_EQ(sa.regions_searched, sb.regions_searched);
  EXPECT_EQ(sa.pattern_skips, sb.pattern_skips);
  EXPECT_EQ(sa.shallow_cells, sb.shallow_cells);
  EXPECT_EQ(sa.feature_ends_tried, sb.feature_ends_tried);
  const ContourTrackerCounters& ta = a.trenchFinder().tracker().counters();
  const ContourTrackerCounters& tb = b.trenchFinder().tracker().counters();
  EXPECT_EQ(std::memcmp(&ta, &tb, sizeof ta), 0);
  const AdaptiveStatus aa = a.adaptive().adaptiveStatus();
  const AdaptiveStatus ab = b.adaptive().adaptiveStatus();
  EXPECT_EQ(aa.transitions, ab.transitions);
  EXPECT_EQ(aa.turns, ab.turns);
  EXPECT_EQ(aa.searches, ab.searches);
  EXPECT_EQ(aa.pattern_skips, ab.pattern_skips);
  EXPECT_EQ(aa.features_lost, ab.features_lost);
}

/// Runs `before` ticks, checkpoints, restores into a new stack and runs both `after` more
/// ticks on the same world; every tick must agree bit for bit.
/// The first tick (1-based) after which `when` holds for the stack, -1 if not within `max`.
template <class Predicate>
int firstTick(const TrenchFinderConfig& c, int max, Predicate when,
              const Point2& current_mps = Point2(0.0, 0.0)) {
  BehaviorStack a(c);
  World w;
  w.current_mps = current_mps;
  w.vehicle.pose = Pose2{Point2(150.0, 500.0), 0.3};
  for (int i = 1; i <= max; ++i) {
    (void)step(a, w, c);
    if (when(a)) return i;
  }
  return -1;
}

/// Returns the reflex triggers of the original after the checkpoint (the shallow case needs them).
std::uint64_t expectResumedEqual(const TrenchFinderConfig& c, int before, int after,
                                 const char* what, const Point2& current_mps = Point2(0.0, 0.0)) {
  SCOPED_TRACE(what);
  BehaviorStack a(c);
  World wa;
  wa.current_mps = current_mps;
  wa.vehicle.pose = Pose2{Point2(150.0, 500.0), 0.3};
  for (int i = 0; i < before; ++i) (void)step(a, wa, c);
  const std::vector<std::uint8_t> ckpt = save(a);

  BehaviorStack b(c);
  CheckpointInfo info;
  EXPECT_EQ(b.restoreCheckpoint(42, ckpt.data(), ckpt.size(), &info), CheckpointStatus::kOk);
  EXPECT_EQ(info.time.nanoseconds(), a.period().nanoseconds() * before);
  EXPECT_EQ(save(b), ckpt) << "a restored stack saves the checkpoint it was restored from";
  World wb = wa;

  std::uint64_t changes = 0;
  const std::uint64_t triggers_before = a.minAltitude().triggerCount();
  for (int i = 0; i < after; ++i) {
    const ArbiterResult ra = step(a, wa, c);
    const ArbiterResult rb = step(b, wb, c);
    const bool same =
        ra.has_command == rb.has_command && ra.winner == rb.winner &&
        std::strcmp(ra.winner_name, rb.winner_name) == 0 &&
        sameBits(ra.command.heading_rad, rb.command.heading_rad) &&
        sameBits(ra.command.speed_mps, rb.command.speed_mps) &&
        sameBits(ra.command.depth_m, rb.command.depth_m) && ra.tick == rb.tick &&
        std::strcmp(a.adaptive().adaptiveStatus().state, b.adaptive().adaptiveStatus().state) == 0;
    if (!same) {
      ADD_FAILURE() << "tick " << i << " after the checkpoint differs";
      return 0;
    }
    changes += ra.command.heading_rad != 0.0 ? 1 : 0;
  }
  EXPECT_GT(changes, 0u);
  const FeatureMaps& ma = a.adaptive().adaptiveMaps();
  const FeatureMaps& mb = b.adaptive().adaptiveMaps();
  EXPECT_EQ(ma.visitLayer(), mb.visitLayer());
  EXPECT_EQ(ma.featureLayer(), mb.featureLayer());
  EXPECT_GT(ma.visitedCount(), 0);
  EXPECT_EQ(save(a), save(b)) << "the whole state agrees after the resumed run";
  expectSameObservables(a, b);
  return a.minAltitude().triggerCount() - triggers_before;
}

TEST(BehaviorStackCheckpoint, GivenThePaperPlannerWhenResumedMidMissionThenEveryTickIsIdentical) {
  const TrenchFinderConfig c = baseConfig();
  expectResumedEqual(c, 1, 2000, "right after the start");
  expectResumedEqual(c, 6000, 12000, "in follow / waypoint");
  expectResumedEqual(c, 20000, 10000, "late, maps full of features");
}

TEST(BehaviorStackCheckpoint, GivenThePlannerOptionsWhenResumedThenEveryTickIsIdentical) {
  TrenchFinderConfig c = baseConfig();
  c.planner.tracking = TrackingMode::kPredictive;
  c.safety.learned_shallow = true;
  c.safety.shoaling_lookahead_s = 10.0;
  expectResumedEqual(c, 9000, 12000, "predictive, learned shallow, shoaling");
  c = baseConfig();
  c.planner.method = RankingMethod::kCost;
  c.planner.lookup.frame = LookupFrame::kVehicle;
  expectResumedEqual(c, 7000, 8000, "cost ranking");
  c = baseConfig();
  c.mission.vehicle_depth_m = 2.5;  // 0.5 m over the shallows: the reflex acts
  c.safety.depth_envelope = false;
  c.safety.learned_shallow = true;
  c.safety.shoaling_lookahead_s = 10.0;
  const int engaged =
      firstTick(c, 20000, [](const BehaviorStack& s) { return s.minAltitude().engaged(); });
  ASSERT_GT(engaged, 0) << "the reflex must act for this case to mean anything";
  expectResumedEqual(c, engaged + 5, 20000, "shallow water, the reflex engaged");
  c = baseConfig();
  c.search.seek = SeekMode::kEndsFirst;
  c.search.feature_size_m = 0.0;
  expectResumedEqual(c, 15000, 15000, "ends first");
  // The later phases of the search: a region, its pattern, a feature end, the boundary.
  c = baseConfig();
  c.planner.tracking = TrackingMode::kPredictive;
  c.safety.mission_time_limit_s = 20000.0;
  for (SearchPhase phase : {SearchPhase::kToRegion, SearchPhase::kRegionPattern}) {
    const int t = firstTick(c, 150000, [phase](const BehaviorStack& s) {
      return s.trenchFinder().status().search_phase == phase;
    });
    ASSERT_GT(t, 0) << toString(phase);
    expectResumedEqual(c, t + 50, 10000, toString(phase));
  }
  const int boundary = firstTick(c, 150000, [](const BehaviorStack& s) {
    return s.trenchFinder().status().state == TrenchFinderState::kBoundary;
  });
  if (boundary > 0) expectResumedEqual(c, boundary + 5, 5000, "boundary");
  c.search.seek = SeekMode::kEndsFirst;
  c.search.feature_size_m = 0.0;
  const int end = firstTick(c, 150000, [](const BehaviorStack& s) {
    return s.trenchFinder().status().search_phase == SearchPhase::kFeatureEndPattern;
  });
  ASSERT_GT(end, 0) << "a feature end's spiral";
  expectResumedEqual(c, end + 50, 40000, "a feature end's spiral");
  for (SearchMode m :
       {SearchMode::kLawnmower, SearchMode::kBox, SearchMode::kWagonWheel, SearchMode::kReactive}) {
    c = baseConfig();
    c.search.mode = m;
    expectResumedEqual(c, 400, 8000, "search modes, in the initial pattern");
    expectResumedEqual(c, 14000, 8000, "search modes, later");
    c.survey.pattern = SurveyPattern::kLawnmower;
    c.survey.interval_factor = 10.0;
    expectResumedEqual(c, 2500, 8000, "search modes with a lawnmower survey");
  }
  c = baseConfig();
  c.detection.type = DetectionType::kGradient;
  c.detection.mode = FeatureMode::kRange;
  c.detection.range_min = 0.02;
  c.detection.range_max = 0.2;
  expectResumedEqual(c, 5000, 8000, "gradient range detection");
}

TEST(BehaviorStackCheckpoint, GivenDriftEstimationCorrectingWhenResumedThenEveryTickIsIdentical) {
  TrenchFinderConfig c = baseConfig();
  c.drift.enabled = true;
  c.safety.mission_time_limit_s = 20000.0;
  const Point2 current(0.02, 0.01);
  const int t = firstTick(
      c, 150000,
      [](const BehaviorStack& s) { return s.drift().estimate().observable_directions > 0; },
      current);
  ASSERT_GT(t, 0) << "the estimate must correct for this case to mean anything";
  expectResumedEqual(c, t + 50, 10000, "drift estimation, correcting", current);
}

// A global search spans ticks: one resumed in its middle goes on where it was.
TEST(BehaviorStackCheckpoint, GivenADriftSearchUnderWayWhenResumedThenEveryTickIsIdentical) {
  TrenchFinderConfig c = baseConfig();
  c.drift.enabled = true;
  c.safety.mission_time_limit_s = 20000.0;
  const Point2 current(0.02, 0.01);
  auto mid_search = [](const BehaviorStack& s) {
    return s.drift().searching() && s.drift().estimate().searches >= 4;
  };
  const int t = firstTick(c, 150000, mid_search, current);
  ASSERT_GT(t, 0) << "a fourth search (on a store whose coarse grid judges pairs) must start";
  expectResumedEqual(c, t + 5, 10000, "drift estimation, mid-search",
                     current);  // fails without costs_ saved
  // The checkpoint was taken with the search under way (it is still so 5 ticks in).
  BehaviorStack a(c);
  World w;
  w.current_mps = current;
  w.vehicle.pose = Pose2{Point2(150.0, 500.0), 0.3};
  for (int i = 0; i < t + 5; ++i) (void)step(a, w, c);
  EXPECT_TRUE(a.drift().searching());
}

TEST(BehaviorStackCheckpoint, GivenEachBaselineWhenResumedThenEveryTickIsIdentical) {
  for (BehaviorKind k : {BehaviorKind::kReactive, BehaviorKind::kSclc, BehaviorKind::kLawnmower}) {
    TrenchFinderConfig c = baseConfig();
    c.adaptive.kind = k;
    expectResumedEqual(c, 4000, 10000, "baseline");
  }
}

TEST(BehaviorStackCheckpoint, GivenACheckpointThatIsNotThisStacksThenRefusedAndStackUnchanged) {
  const TrenchFinderConfig c = baseConfig();
  BehaviorStack a(c);
  World w;
  w.vehicle.pose = Pose2{Point2(150.0, 500.0), 0.0};
  for (int i = 0; i < 3000; ++i) (void)step(a, w, c);
  const std::vector<std::uint8_t> good = save(a);

  BehaviorStack b(c);
  World wb;
  wb.vehicle.pose = Pose2{Point2(100.0, 100.0), 1.0};
  for (int i = 0; i < 500; ++i) (void)step(b, wb, c);
  const std::vector<std::uint8_t> before = save(b);
  auto expectRefused = [&](const std::vector<std::uint8_t>& bytes, std::uint64_t tag,
                           CheckpointStatus want, const char* what) {
    EXPECT_EQ(b.restoreCheckpoint(tag, bytes.data(), bytes.size()), want) << what;
    EXPECT_EQ(save(b), before) << what << ": the stack must be unchanged";
  };
  expectRefused(good, 43, CheckpointStatus::kOtherConfig, "another config tag");
  std::vector<std::uint8_t> flipped = good;
  flipped[flipped.size() / 2] ^= 0x10;
  expectRefused(flipped, 42, CheckpointStatus::kCorrupt, "a flipped payload byte");
  expectRefused(std::vector<std::uint8_t>(good.begin(), good.end() - 1), 42,
                CheckpointStatus::kTooSmall, "truncated by a byte");
  expectRefused(std::vector<std::uint8_t>(good.begin(), good.begin() + 20), 42,
                CheckpointStatus::kTooSmall, "truncated in the header");
  std::vector<std::uint8_t> longer = good;
  longer.push_back(0);
  expectRefused(longer, 42, CheckpointStatus::kCorrupt, "a byte too many");
  expectRefused(std::vector<std::uint8_t>(200, 0x41), 42, CheckpointStatus::kNotACheckpoint,
                "not a checkpoint");
  expectRefused({}, 42, CheckpointStatus::kNotACheckpoint, "empty");
  std::vector<std::uint8_t> version = good;
  ASSERT_GT(version.size(), kCheckpointHeaderBytes);
  std::uint8_t* const version_word = version.data() + 8;  // the header's format version
  ASSERT_NE(version_word, nullptr);
  *version_word ^= 0x01;
  expectRefused(version, 42, CheckpointStatus::kOtherVersion, "another format version");

  TrenchFinderConfig bigger = c;
  bigger.mission.zone.east_m = 800.0;
  BehaviorStack other_map(bigger);
  expectRefused(save(other_map), 42, CheckpointStatus::kOtherLayout, "another map size");
  TrenchFinderConfig sclc = c;
  sclc.adaptive.kind = BehaviorKind::kSclc;
  BehaviorStack other_kind(sclc);
  expectRefused(save(other_kind), 42, CheckpointStatus::kOtherLayout, "another adaptive kind");

  // Tag 0 accepts any configuration's tag.
  EXPECT_EQ(b.restoreCheckpoint(0, good.data(), good.size()), CheckpointStatus::kOk);
  EXPECT_EQ(save(b), good);
}

TEST(BehaviorStackCheckpoint, GivenTooSmallABufferThenNothingIsWritten) {
  const BehaviorStack s(baseConfig());
  std::vector<std::uint8_t> buf(s.checkpointBytes() - 1, 0xAB);
  EXPECT_EQ(s.saveCheckpoint(1, buf.data(), buf.size()), 0u);
  EXPECT_EQ(s.saveCheckpoint(1, nullptr, 0), 0u);
  EXPECT_GT(s.checkpointBytes(), 180u * 140u * 3u) << "at least the maps of the paper's zone";
}

// A struct holding a static string pointer and padding (ArbiterResult) is written field by field:
// two equal values whose padding bytes and name pointers differ give the same checkpoint bytes.
// (Saved as its bytes, a pointer would be wrong after a restart in another process, and the
// padding made two equal stacks' checkpoints differ under AddressSanitizer.)
TEST(CheckpointArchive, GivenAStructWithAPointerAndPaddingThenOnlyItsValuesAreSaved) {
  auto saved = [](std::uint8_t fill, const char* name) {
    alignas(ArbiterResult) std::uint8_t storage[sizeof(ArbiterResult)];
    std::memset(storage, fill, sizeof storage);
    auto* r = new (storage) ArbiterResult;
    r->has_command = true;
    r->winner = 2;
    r->winner_name = name;
    r->tick = 77;
    r->rejected = true;
    std::vector<std::uint8_t> out(sizeof(ArbiterResult) + 64, 0);
    CheckpointArchive a = CheckpointArchive::saver(out.data(), out.size());
    a.field(*r);
    EXPECT_TRUE(a.ok());
    out.resize(a.bytes());
    return out;
  };
  static const char kOne[] = "one";
  static const char kTwo[] = "two";
  const std::vector<std::uint8_t> a = saved(0x00, kOne);
  EXPECT_EQ(a, saved(0xFF, kTwo));
  const auto* p = reinterpret_cast<const std::uint8_t*>(&kOne);
  std::uint8_t pointer_bytes[sizeof p];
  std::memcpy(pointer_bytes, static_cast<const void*>(&p), sizeof p);
  EXPECT_EQ(std::search(a.begin(), a.end(), pointer_bytes, pointer_bytes + sizeof p), a.end())
      << "the name pointer is not saved";
}

}  // namespace
}  // namespace trench_finder::core
