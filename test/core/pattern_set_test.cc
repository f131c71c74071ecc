// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/pattern_set.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace trench_finder::core {
namespace {

PatternParams params() {
  PatternParams p;
  p.centre_m = {200.0, 150.0};
  p.interval_m = 15.75;
  p.max_radius_m = 100.0;
  p.bounds = {0.0, 0.0, 400.0, 300.0};
  p.lookahead_m = 15.0;
  p.spokes = 8;
  return p;
}

Pose2 pose(double x, double y, double heading) {
  Pose2 p;
  p.position_m = {x, y};
  p.heading_rad = heading;
  return p;
}

TEST(PatternSet, GivenEveryModeWhenGetThenDistinctPatternsAndSurveySharesSpiralAndLawnmower) {
  PatternSet set;
  std::set<const SearchPattern*> seen;
  for (const SearchMode m : {SearchMode::kSpiral, SearchMode::kLawnmower, SearchMode::kBox,
                             SearchMode::kWagonWheel, SearchMode::kReactive}) {
    seen.insert(&set.get(m));
    EXPECT_EQ(&set.get(m), &set.get(m));  // the same object every time
  }
  EXPECT_EQ(seen.size(), 5U);
  EXPECT_EQ(&set.survey(SurveyPattern::kSpiral), &set.get(SearchMode::kSpiral));
  EXPECT_EQ(&set.survey(SurveyPattern::kLawnmower), &set.get(SearchMode::kLawnmower));
  EXPECT_EQ(&set.survey(SurveyPattern::kNone), &set.get(SearchMode::kSpiral));
  EXPECT_EQ(&set.get(static_cast<SearchMode>(99)), &set.get(SearchMode::kSpiral));
  EXPECT_EQ(&set.survey(static_cast<SurveyPattern>(99)), &set.get(SearchMode::kSpiral));
}

TEST(PatternSet, GivenEachModeWhenStartedThenBehavesAsThatPattern) {
  PatternSet set;
  const Pose2 at_centre = pose(200, 150, 0.1);
  // Spiral: first carrot dead ahead, lookahead away.
  SearchPattern& spiral = set.get(SearchMode::kSpiral);
  spiral.start(params(), at_centre);
  PatternGoal g = spiral.update(at_centre);
  ASSERT_EQ(g.kind, PatternGoal::Kind::kPoint);
  EXPECT_LT(headingChange(0.1, bearing(at_centre.position_m, g.point_m)), 0.2);
  // Lawnmower: starts at the corner of its 200 m square nearest the vehicle.
  SearchPattern& mower = set.get(SearchMode::kLawnmower);
  mower.start(params(), pose(80, 40, 0.0));
  g = mower.update(pose(80, 40, 0.0));  // 33 m from the start: the carrot waits there
  ASSERT_EQ(g.kind, PatternGoal::Kind::kPoint);
  EXPECT_NEAR((g.point_m - Point2(100.0 + 7.875, 50.0 + 7.875)).norm(), 0.0, 1e-9);
  // Box: first leg along the nearest axis (East), the carrot 15 m along it.
  SearchPattern& box = set.get(SearchMode::kBox);
  box.start(params(), at_centre);
  g = box.update(at_centre);
  EXPECT_NEAR((g.point_m - Point2(215.0, 150.0)).norm(), 0.0, 1e-9);
  // Wagon wheel: first spoke along the heading.
  SearchPattern& wheel = set.get(SearchMode::kWagonWheel);
  wheel.start(params(), at_centre);
  g = wheel.update(at_centre);
  EXPECT_NEAR(headingChange(0.1, bearing(at_centre.position_m, g.point_m)), 0.0, 1e-9);
  // Reactive: a heading goal.
  SearchPattern& reactive = set.get(SearchMode::kReactive);
  reactive.start(params(), at_centre);
  EXPECT_EQ(reactive.update(at_centre).kind, PatternGoal::Kind::kHeading);
}

TEST(PatternSet, GivenSeedWhenConstructedThenReactiveHeadingsFollowTheSeed) {
  auto first_heading = [](std::uint64_t seed) {
    PatternSet set(seed);
    SearchPattern& r = set.get(SearchMode::kReactive);
    r.start(params(), pose(200, 150, 0));
    return r.update(pose(200, 150, 0)).heading_rad;
  };
  EXPECT_EQ(first_heading(77), first_heading(77));
  EXPECT_NE(first_heading(77), first_heading(78));
  ReactivePattern direct(77);
  direct.start(params(), pose(200, 150, 0));
  EXPECT_EQ(direct.update(pose(200, 150, 0)).heading_rad, first_heading(77));
}

TEST(PatternSet, GivenSurveyIntervalScaledWhenStartedThenSurveyLapsAreWide) {
  PatternSet set;
  PatternParams p = params();
  p.max_radius_m = 0.0;
  p.interval_m = 15.75 * 20.0;  // the caller scales by SurveyConfig::interval_factor
  SearchPattern& survey = set.survey(SurveyPattern::kLawnmower);
  survey.start(p, pose(10, 10, 0));
  // 300 m tall zone, interval 315 m: a single lane on the centre line.
  const PatternGoal g = survey.update(pose(10, 10, 0));
  ASSERT_EQ(g.kind, PatternGoal::Kind::kPoint);
  EXPECT_NEAR(g.point_m.y(), 150.0, 1e-9);
}

}  // namespace
}  // namespace trench_finder::core
