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
// Search (seek new features, paper Sec. V, and beyond it `search.seek:
// ends_first`) and the coarse survey are a sub-machine of their own,
// SearchPlanner (search_planner.h): the initial pattern, then the untried open
// ends of the feature map (ends_first) and the centres of the largest
// unmapped regions, each searched with a pattern, until the zone is exhausted
// and the vehicle returns to the zone centre. A new feature element
// interrupts any search (rule 5); the zone edge suspends it (rule 4 resumes).
//
// Stalls and shallow water on a pattern's path: the pattern under way is run
// by a PatternDriver (pattern_driver.h, shared with the baselines), which
// skips ahead along the path when it stalls or the vehicle meets shallow
// water, and clips its legs to the learned shallow layer.
//
// The constructor is setup (allocates the maps, given a config that passed
// validate()). tick() and every accessor are real-time safe; the ranked
// candidate list for displays is rank(), also allocation-free.
#pragma once

#include <cstdint>

#include "trench_finder/core/behavior.h"
#include "trench_finder/core/candidate_set.h"
#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/config.h"
#include "trench_finder/core/contour_tracker.h"
#include "trench_finder/core/grid_map.h"
#include "trench_finder/core/map_recorder.h"
#include "trench_finder/core/search_planner.h"
#include "trench_finder/core/shallow_map.h"
#include "trench_finder/core/trench_finder_state.h"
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

/// Shallow water (filtered altitude below safety.min_altitude_m) marks a disc
/// of this many cells around the vehicle as covered for the seek-new-features
/// rule; meeting it on the way to a region gives that region up, and meeting
/// it on a pattern's path skips that stretch (pattern_driver.h).
constexpr double kShallowCoverRadiusCells = 3.0;
/// Learned shallow layer: cells marked around the vehicle while the reflex's condition holds
/// (a (2r+1)^2 block); the patterns' legs are clipped to it (PatternDriver::clipTo()).
constexpr int kShallowMarkRadiusCells = 1;
/// Predictive tracking, hole filling: a candidate ranked best farther than this many cells
/// from the vehicle (a leftover beside a mapped stretch, across the map) waits until the
/// remembered holes are crossed; nearer candidates (those where the line was lost) come first.
constexpr double kFarCandidateCells = 5.0;

class TrenchFinderBehavior final : public Behavior, private MapListener {
 public:
  /// Setup: `config` must have passed validate().
  explicit TrenchFinderBehavior(const TrenchFinderConfig& config);

  [[nodiscard]] const char* name() const noexcept override { return "trench_finder"; }
  std::optional<Command> tick(const Blackboard& board) noexcept override;

  [[nodiscard]] TrenchFinderState state() const noexcept { return status_.state; }
  [[nodiscard]] const TrenchFinderStatus& status() const noexcept { return status_; }
  [[nodiscard]] const FeatureMaps& maps() const noexcept { return recorder_.maps(); }
  [[nodiscard]] const CandidateSet& candidates() const noexcept { return candidates_; }
  [[nodiscard]] const GridGeometry& geometry() const noexcept { return recorder_.geometry(); }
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

  /// Drift estimation moved the map (issue 14): the maps rebuilt from `history`
  /// (MapRecorder::rebuild) and the candidates from them (CandidateSet::rebuild; abandoned
  /// cells stay out); the planner ranks again at its next decision. The shallow-water map,
  /// the searched areas and the tracker's recent crossings keep the frame they were made in.
  void rebuildMaps(const MapHistory& history, const Point2& drift_rate_mps) noexcept;

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  /// Step 1: the maps (recorder_, which tells this behavior of each change: the MapListener
  /// functions below) and the shallow-water layers.
  void updateMaps(const Blackboard& board) noexcept;
  void onVisited(const Cell& cell) noexcept override;
  void onFeature(const Cell& cell, const Detection& d) noexcept override;
  void onDetection(const Detection& d, const Blackboard& board) noexcept override;
  void decide(const Blackboard& board) noexcept;
  void enter(TrenchFinderState to, const Blackboard& board, const char* reason) noexcept;
  std::optional<Command> act(const Blackboard& board) noexcept;
  std::optional<Command> actSearch(const Blackboard& board) noexcept;
  std::optional<Command> steerTo(const Pose2& pose, const Point2& goal) noexcept;
  std::optional<Command> actWaypoint(const Blackboard& board) noexcept;
  /// Predictive tracking: a detection for the tracker; prunes the candidates behind it.
  void trackDetection(const Detection& d, const Blackboard& board) noexcept;
  [[nodiscard]] bool tracking() const noexcept { return predictive_ && tracker_.active(); }
  [[nodiscard]] Point2 searchOrigin() const noexcept;
  std::optional<Command> fromGoal(const PatternGoal& goal, const Pose2& pose) noexcept;

  TrenchFinderConfig config_;
  MapRecorder recorder_;  ///< the visitation and feature maps and their grid
  ShallowMap shallow_map_;
  CandidateSet candidates_;
  WaypointRanker ranker_;
  SearchPlanner search_;  ///< the search and survey sub-machine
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
  std::uint64_t ranked_candidate_version_ = 0;
  bool has_ranked_ = false;
  Time target_since_;

  // Transit, survey and search (the rest in search_).
  Time transit_deadline_;
  bool survey_under_way_ = false;
  bool survey_done_ = false;
  bool shallow_ = false;
  bool shallow_onset_ = false;
  bool reflex_engaged_ = false;  ///< board.min_altitude_engaged on the previous tick
};

}  // namespace trench_finder::core
