// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The trench_finder adaptive behavior (Bennett & Leonard 2000, Sec. V): a
// layered-control behavior with memory (visitation and feature maps), a
// planner (waypoint candidates ranked by LOOKUP or COST) and eight internal
// states under a supervisory planner.
//
// Each tick:
//  1. Maps: every valid sensed point of the blackboard marks its cell
//     visited; every detection marks its cell as a feature. A feature cell
//     that was not one before is a "previously unmapped feature element".
//     Only cells inside the search zone are mapped.
//  2. Supervisor: at most ONE state transition, by the first rule below that
//     applies (this is the precedence, tested edge by edge):
//
//   #  from                               condition                      to
//   1  initialize                         always                         delay
//   2  delay                              delay_s elapsed, nav valid     transit
//   3  survey|search|follow|waypoint      vehicle outside the zone       boundary
//   4  boundary                           vehicle back inside the zone   waypoint if C != {},
//                                                                        else survey if one was
//                                                                        under way, else search
//   5  transit(inside zone)|search|       new feature element            follow
//      waypoint|follow
//   6  follow                             moved follow_pass_distance_m   waypoint if C != {},
//                                         past the latest detection      else search
//   7  transit                            arrived at the search origin   survey if configured,
//                                         (or the zone centre)           else search
//   8  survey                             pattern complete               waypoint if C != {},
//                                                                        else search
//   9  search                             C != {}                        waypoint (defensive:
//                                                                        candidates only appear
//                                                                        with a new feature
//                                                                        element, and rule 5
//                                                                        takes that first)
//  10  waypoint                           C == {}                        search (seek new features)
//
//     The paper lists the state priorities as "boundary, waypoint, search,
//     follow" and also says that a detection switches waypoint (and search)
//     to follow. We read the list as the order of the standing conditions
//     (rules 3, 4, 9, 10) and the detection as an event that interrupts
//     waypoint and search but never boundary (rule 5 after rule 3). The
//     coarse survey is not interrupted by detections: its purpose is to
//     seed the candidate list (paper: "seed the waypoint state").
//  3. Output of the (new) state: initialize/delay: none (inactive); transit:
//     waypoint to the search origin; survey/search: the pattern's goal;
//     follow: hold the heading of the moment of detection; waypoint: steer to
//     the best-ranked candidate cell (re-ranked whenever the maps change or
//     the target is reached; a target not reached within waypoint_timeout_s
//     is abandoned, and so is a target whose way runs into shallow water:
//     the filtered altitude falls below safety.min_altitude_m while steering
//     to it, so the minimum-altitude reflex turns the vehicle away and the
//     straight course would take it back into the bank until the timeout;
//     the paper leaves unreachable waypoints open); boundary: steer to the
//     zone centre.
//
// Seek new features (paper Sec. V): when C empties, the search state goes to
// the centre of the largest unmapped region (unmapped_region.h), runs the
// search pattern there out to the region's radius, marks that disc covered
// and moves to the next largest region. A region narrower than half the
// pattern's lap spacing (pi * interval_m for the spiral, interval_m/2 for
// the others) counts as searched: the tracks around it passed within half
// a lap. When no region is left the zone is exhausted and the vehicle
// returns to the zone centre.
//
// Beyond the paper, `search.seek: ends_first` (default `regions`, the
// paper): when C empties, the search state first takes the untried open end
// of the feature map nearest the vehicle (feature_end.h), goes to the point
// `end_lead_m` past it, and runs a spiral of `end_lap_m` lap spacing out to
// `end_radius_m` there (any search mode: it is a local re-acquisition); a
// new feature element interrupts it as any search (rule 5). Each end is
// tried once; with none left the paper's region rule follows. The way to an
// end is given up like the way to a region (shallow water, or not reached
// in time).
//
// Stalls: when a search or survey pattern makes no progress for
// kPatternStallS (typically a safety behavior keeps turning the vehicle away
// from shallow water the path runs over), the pattern skips
// kPatternSkipLookaheads lookahead distances (at least kPatternSkipMinM) ahead.
//
// The constructor is setup (allocates the maps, given a config that passed
// validate()). tick() and every accessor are real-time safe; the ranked
// candidate list for displays is rank(), also allocation-free.
#pragma once

#include <cstdint>

#include "trench_finder/core/behavior.h"
#include "trench_finder/core/candidate_set.h"
#include "trench_finder/core/config.h"
#include "trench_finder/core/contour_tracker.h"
#include "trench_finder/core/feature_end.h"
#include "trench_finder/core/grid_map.h"
#include "trench_finder/core/pattern_set.h"
#include "trench_finder/core/shallow_map.h"
#include "trench_finder/core/trench_finder_state.h"
#include "trench_finder/core/unmapped_region.h"
#include "trench_finder/core/waypoint_follower.h"
#include "trench_finder/core/waypoint_ranker.h"

namespace trench_finder::core {

/// A state change, for event logs. `reason` is a static string.
struct StateTransition {
  Time time;
  TrenchFinderState from = TrenchFinderState::kInitialize;
  TrenchFinderState to = TrenchFinderState::kInitialize;
  const char* reason = "";
};

struct TrenchFinderStatus {
  TrenchFinderState state = TrenchFinderState::kInitialize;
  SearchPhase search_phase = SearchPhase::kNone;
  bool has_target = false;
  Point2 target_m{0.0, 0.0};  ///< where the behavior is steering (waypoint, carrot, centre)
  bool has_target_cell = false;
  Cell target_cell{};  ///< waypoint state: the candidate being visited
  int candidate_count = 0;
  int feature_cells = 0;
  int visited_cells = 0;
  std::uint64_t transitions = 0;
  std::uint64_t new_feature_elements = 0;
  std::uint64_t abandoned_candidates = 0;
  std::uint64_t regions_searched = 0;
  std::uint64_t pattern_skips = 0;  ///< stalled or shallow pattern stretches skipped
  /// Learned shallow layer (safety.learned_shallow): cells marked shallow, and pattern
  /// stretches skipped because the leg to them crossed such cells.
  int shallow_cells = 0;
  std::uint64_t shallow_skips = 0;
  std::uint64_t regions_abandoned = 0;   ///< regions given up (shallow water on the way, timeout)
  std::uint64_t feature_ends_tried = 0;  ///< seek ends_first: open feature ends gone to
  std::uint64_t feature_ends_searched = 0;  ///< ... whose re-acquisition spiral ran to its end
  bool zone_exhausted = false;
  /// planner.tracking predictive: the tracker steers (follow and waypoint states).
  bool tracking = false;
};

constexpr double kPatternStallS = 90.0;         ///< [s] no pattern progress for this long: skip
constexpr double kPatternSkipLookaheads = 4.0;  ///< skip length in lookahead distances
constexpr double kPatternSkipMinM = 50.0;       ///< [m] shortest skip
/// Shallow water (filtered altitude below safety.min_altitude_m) marks a disc
/// of this many cells around the vehicle as covered for the seek-new-features
/// rule; meeting it on the way to a region gives that region up, and meeting
/// it on a pattern's path skips that stretch.
constexpr double kShallowCoverRadiusCells = 3.0;
/// Learned shallow layer: cells marked around the vehicle while the reflex's condition holds
/// (a (2r+1)^2 block), the skip per blocked test, and the most skips in one tick (the rest
/// on the next ticks), which bounds the tick at kMaxShallowSkipsPerTick leg tests.
constexpr int kShallowMarkRadiusCells = 1;
constexpr double kShallowSkipM = 10.0;
constexpr int kMaxShallowSkipsPerTick = 16;
constexpr double kMaxShallowSkipPathM = 300.0;  ///< [m] most path skipped per blocked stretch
/// Predictive tracking, hole filling: a candidate ranked best farther than this many cells
/// from the vehicle (a leftover beside a mapped stretch, across the map) waits until the
/// remembered holes are crossed; nearer candidates (those where the line was lost) come first.
constexpr double kFarCandidateCells = 5.0;

class TrenchFinderBehavior final : public Behavior {
 public:
  /// Setup: `config` must have passed validate().
  explicit TrenchFinderBehavior(const TrenchFinderConfig& config);

  [[nodiscard]] const char* name() const noexcept override { return "trench_finder"; }
  std::optional<Command> tick(const Blackboard& board) noexcept override;

  [[nodiscard]] TrenchFinderState state() const noexcept { return status_.state; }
  [[nodiscard]] const TrenchFinderStatus& status() const noexcept { return status_; }
  [[nodiscard]] const FeatureMaps& maps() const noexcept { return maps_; }
  [[nodiscard]] const CandidateSet& candidates() const noexcept { return candidates_; }
  [[nodiscard]] const GridGeometry& geometry() const noexcept { return geometry_; }
  [[nodiscard]] const ShallowMap& shallowMap() const noexcept { return shallow_map_; }
  [[nodiscard]] const TrenchFinderConfig& config() const noexcept { return config_; }
  /// The predictive tracker (planner.tracking predictive; idle otherwise).
  [[nodiscard]] const ContourTracker& tracker() const noexcept { return tracker_; }
  /// True when the last tick changed state; then lastTransition() describes it.
  [[nodiscard]] bool transitioned() const noexcept { return transitioned_; }
  [[nodiscard]] const StateTransition& lastTransition() const noexcept { return last_transition_; }
  /// Ranks the candidates from `pose` into `out` (best first); returns the count.
  int rank(const Pose2& pose, RankedCandidate* out, int capacity) noexcept {
    return ranker_.rank(candidates_, pose, out, capacity);
  }

 private:
  void updateMaps(const Blackboard& board) noexcept;
  void decide(const Blackboard& board) noexcept;
  void enter(TrenchFinderState to, const Blackboard& board, const char* reason) noexcept;
  std::optional<Command> act(const Blackboard& board) noexcept;
  std::optional<Command> actSearch(const Blackboard& board) noexcept;
  /// The way to a region's centre or a feature end's restart point (region_deadline_):
  /// given up on shallow water or after the deadline, else arrived or under way.
  enum class Leg { kUnderWay, kGivenUp, kArrived };
  Leg legTo(const Point2& goal, const Blackboard& board) noexcept;
  std::optional<Command> steerTo(const Pose2& pose, const Point2& goal) noexcept;
  std::optional<Command> actWaypoint(const Blackboard& board) noexcept;
  /// Predictive tracking: a detection for the tracker; prunes the candidates behind it.
  void trackDetection(const Detection& d, const Blackboard& board) noexcept;
  [[nodiscard]] bool tracking() const noexcept { return predictive_ && tracker_.active(); }
  void startSearch(const Blackboard& board, TrenchFinderState from) noexcept;
  void seekNextRegion(const Blackboard& board) noexcept;
  /// seek ends_first: sets up the way to the nearest untried feature end; false if none.
  bool seekFeatureEnd(const Blackboard& board) noexcept;
  [[nodiscard]] PatternParams patternParams(const Point2& centre, double radius_m) const noexcept;
  [[nodiscard]] double minRegionRadius() const noexcept;
  /// The search patterns' interval: search.interval_m, or from search.feature_size_m for the
  /// spiral and the box.
  [[nodiscard]] double searchInterval_m() const noexcept;
  [[nodiscard]] Point2 searchOrigin() const noexcept;
  std::optional<Command> fromGoal(const PatternGoal& goal, const Pose2& pose) noexcept;
  void startPattern(SearchPattern& pattern, const PatternParams& params,
                    const Blackboard& board) noexcept;
  PatternGoal updatePattern(const Blackboard& board) noexcept;
  /// ShallowMap::blocked() for the pattern's leg, remembered while neither end moved half a
  /// cell and the layer did not grow.
  bool legBlocked(const Point2& from, const Point2& to) noexcept;

  TrenchFinderConfig config_;
  GridGeometry geometry_;
  ShallowMap shallow_map_;
  FeatureMaps maps_;
  CandidateSet candidates_;
  WaypointRanker ranker_;
  UnmappedRegionFinder regions_;
  FeatureEndFinder ends_;
  PatternSet patterns_;
  WaypointFollower follower_;
  ContourTracker tracker_;
  bool predictive_ = false;

  TrenchFinderStatus status_;
  StateTransition last_transition_;
  bool transitioned_ = false;
  Time state_entered_;
  bool started_ = false;

  // Events of this tick.
  bool new_feature_ = false;
  Point2 new_feature_point_m_{0.0, 0.0};

  // Follow.
  double follow_heading_rad_ = 0.0;
  Point2 follow_from_m_{0.0, 0.0};

  // Waypoint.
  std::uint64_t ranked_map_version_ = 0;
  std::uint64_t ranked_candidate_version_ = 0;
  bool has_ranked_ = false;
  Time target_since_;

  // Search and survey.
  SearchPattern* pattern_ = nullptr;
  Point2 pattern_centre_m_{0.0, 0.0};
  double pattern_radius_m_ = 0.0;
  bool initial_search_started_ = false;
  Time transit_deadline_;
  Time region_deadline_;
  bool survey_under_way_ = false;
  bool survey_done_ = false;
  UnmappedRegion region_{};
  FeatureEnd end_{};
  double pattern_progress_ = 0.0;
  bool shallow_ = false;
  bool shallow_onset_ = false;
  bool reflex_engaged_ = false;  ///< board.min_altitude_engaged on the previous tick
  Time pattern_progress_time_;
  // The last pattern leg tested against the learned shallow layer (tested again when the
  // vehicle or the goal moved half a cell, or the layer grew).
  Point2 leg_from_m_{0.0, 0.0};
  Point2 leg_to_m_{0.0, 0.0};
  int leg_shallow_count_ = -1;
  bool leg_blocked_ = false;
  double shallow_skipped_m_ = 0.0;  ///< [m] path skipped in the current blocked stretch
};

}  // namespace trench_finder::core
