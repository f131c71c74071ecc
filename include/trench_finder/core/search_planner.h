// Copyright 2026 trench_finder developers. Apache-2.0.
//
// trench_finder's search and survey sub-machine: the patterns the behavior
// runs while it has no candidate to visit (trench_finder_behavior.h, states
// survey and search). The search state's phases (SearchPhase):
//
//   none -> initial_pattern      the first search: search.mode from where the
//                                vehicle is, out to search.max_radius_m
//   *_pattern done -> seek       its disc counts as searched; seek the next:
//   seek: to_feature_end         (search.seek ends_first) the untried open end
//                                of the feature map nearest the vehicle
//                                (feature_end.h), to the point search.end_lead_m
//                                past it, then a spiral of search.end_lap_m laps
//                                out to search.end_radius_m there
//                                (feature_end_pattern); each end tried once
//         to_region              else the centre of the largest unmapped region
//                                (unmapped_region.h), then search.mode out to
//                                the region's radius (region_pattern)
//         exhausted              no region left: the behavior returns to the
//                                zone centre
//
// The way to an end or a region is given up on shallow water (its onset: the
// region's disc counts as searched, the end stays tried) or when not reached
// within twice the straight-line time plus planner.waypoint_timeout_s. A
// region narrower than half the pattern's lap spacing (pi * interval for the
// spiral, interval/2 for the others) counts as searched: the tracks around it
// passed within half a lap. The patterns are run by a PatternDriver
// (pattern_driver.h: stalls, shallow water, the learned shallow layer).
//
// The coarse survey (survey.pattern) runs on the same driver at
// search.interval_m * survey.interval_factor, from where the vehicle is.
//
// The constructor is setup (allocates the region and end finders); every
// other member is real-time safe.
#pragma once

#include <cstdint>

#include "trench_finder/core/blackboard.h"
#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/config.h"
#include "trench_finder/core/feature_end.h"
#include "trench_finder/core/grid_map.h"
#include "trench_finder/core/pattern_driver.h"
#include "trench_finder/core/pattern_set.h"
#include "trench_finder/core/shallow_map.h"
#include "trench_finder/core/trench_finder_state.h"
#include "trench_finder/core/unmapped_region.h"

namespace trench_finder::core {

struct SearchStatus {
  SearchPhase phase = SearchPhase::kNone;
  std::uint64_t regions_searched = 0;
  std::uint64_t regions_abandoned = 0;      ///< given up (shallow water on the way, timeout)
  std::uint64_t feature_ends_tried = 0;     ///< seek ends_first: open feature ends gone to
  std::uint64_t feature_ends_searched = 0;  ///< ... whose re-acquisition spiral ran to its end
  std::uint64_t pattern_skips = 0;          ///< stalled or shallow pattern stretches skipped
  std::uint64_t shallow_skips = 0;          ///< pattern legs skipped over the learned layer
  bool zone_exhausted = false;
};

class SearchPlanner {
 public:
  /// Setup: `config` passed validate(); `geometry` is the maps' grid; `clip` the learned
  /// shallow layer the patterns' legs are clipped to (nullptr: none).
  SearchPlanner(const TrenchFinderConfig& config, const GridGeometry& geometry,
                const ShallowMap* clip);

  /// Shallow water around `centre_m`: a disc the region rule counts as searched.
  void markCovered(const Point2& centre_m, double radius_m) noexcept {
    regions_.markCovered(centre_m, radius_m);
  }

  /// The search state is entered. `resume` (back from the zone edge): a search under way
  /// goes on where it was interrupted.
  void enter(const Blackboard& board, const FeatureMaps& maps, bool resume) noexcept;
  /// The search state's goal this tick: a point or a heading; kDone when the zone is
  /// exhausted (or the phases took their most steps this tick). `*shallow_onset` (the onset
  /// of shallow water this tick) is taken, set false, by the pattern or the way under way.
  PatternGoal update(const Blackboard& board, const FeatureMaps& maps,
                     bool* shallow_onset) noexcept;

  /// The coarse survey: starts it from the board's pose.
  void startSurvey(const Blackboard& board) noexcept;
  /// The survey's goal this tick; kDone when complete. `*shallow_onset` as in update().
  PatternGoal updateSurvey(const Blackboard& board, bool* shallow_onset) noexcept;

  [[nodiscard]] const SearchStatus& status() const noexcept { return status_; }
  /// The search patterns' interval: search.interval_m, or from search.feature_size_m for the
  /// spiral and the box.
  [[nodiscard]] double searchInterval_m() const noexcept;

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  /// The way to a region's centre or a feature end's restart point.
  enum class Leg { kUnderWay, kGivenUp, kArrived };
  Leg legTo(const Point2& goal, const Blackboard& board, bool* shallow_onset) noexcept;
  void seekNext(const Blackboard& board, const FeatureMaps& maps) noexcept;
  /// seek ends_first: sets up the way to the nearest untried feature end; false if none.
  bool seekFeatureEnd(const Blackboard& board, const FeatureMaps& maps) noexcept;
  void startPattern(SearchPattern& pattern, const PatternParams& params,
                    const Blackboard& board) noexcept;
  PatternGoal updatePattern(const Blackboard& board, bool* shallow_onset) noexcept;
  [[nodiscard]] PatternParams patternParams(const Point2& centre, double radius_m) const noexcept;
  [[nodiscard]] double minRegionRadius() const noexcept;
  [[nodiscard]] Time deadlineTo(const Point2& goal, const Blackboard& board) const noexcept;

  SearchConfig search_;
  SurveyConfig survey_;
  Box2 zone_;
  double cell_size_m_;
  double cruise_speed_mps_;
  double arrival_radius_m_;
  double waypoint_timeout_s_;

  UnmappedRegionFinder regions_;
  FeatureEndFinder ends_;
  PatternSet patterns_;
  PatternDriver driver_;
  SearchStatus status_;

  bool initial_started_ = false;
  Point2 pattern_centre_m_{0.0, 0.0};
  double pattern_radius_m_ = 0.0;
  UnmappedRegion region_{};
  FeatureEnd end_{};
  Time leg_deadline_;
};

}  // namespace trench_finder::core
