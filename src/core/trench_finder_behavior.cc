// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/trench_finder_behavior.h"

#include <algorithm>
#include <cmath>

#include "checkpoint_fields.h"

namespace trench_finder::core {

namespace {
using S = TrenchFinderState;
}  // namespace

TrenchFinderBehavior::TrenchFinderBehavior(const TrenchFinderConfig& config)
    : config_(config),
      recorder_(config.mission.zone, config.mission.cell_size_m),
      shallow_map_(recorder_.geometry()),
      search_(config, recorder_.geometry(),
              config.safety.learned_shallow ? &shallow_map_ : nullptr) {
  candidates_.init(recorder_.geometry(), config_.planner.adjacency_radius_cells);
  ranker_.init(config_.planner, recorder_.geometry());
  follower_.speed_mps = config_.mission.cruise_speed_mps;
  follower_.depth_m = config_.mission.vehicle_depth_m;
  follower_.arrival_radius_m = config_.mission.arrival_radius_m;
  predictive_ = config_.planner.tracking == TrackingMode::kPredictive;
  tracker_.init(config_.planner.predictive, recorder_.geometry());
}

std::optional<Command> TrenchFinderBehavior::tick(const Blackboard& board) noexcept {
  transitioned_ = false;
  if (!started_) {
    started_ = true;
    state_entered_ = board.now;
  }
  updateMaps(board);
  if (predictive_) {
    // Shallow water on the way to the aim: the line leads into a bank; give it up.
    if (shallow_onset_) tracker_.stop(TrackEnd::kShallow);
    tracker_.update(board.pose);
    // Hole filling: once the line is done (mapped ahead) or nothing else is left to follow,
    // cross again where the weave skipped contour cells; once begun, every hole before the
    // paper's candidates left beside the mapped line.
    // So too when the candidate ranked best lies far off: a trip across the map for a
    // leftover candidate waits until the holes are crossed.
    const S st = status_.state;
    const bool far_candidate = st == S::kWaypoint && status_.has_target_cell &&
                               (status_.target_m - board.pose.position_m).norm() >
                                   kFarCandidateCells * config_.mission.cell_size_m;
    if (!tracker_.active() && (st == S::kWaypoint || st == S::kFollow) &&
        (tracker_.lastEnd() == TrackEnd::kMappedAhead || tracker_.fillingHoles() ||
         candidates_.empty() || far_candidate)) {
      (void)tracker_.startHole(board.pose, recorder_.maps(), candidates_.empty());
    }
  }
  decide(board);
  std::optional<Command> command = act(board);
  const SearchStatus& search = search_.status();
  status_.search_phase = search.phase;
  status_.regions_searched = search.regions_searched;
  status_.regions_abandoned = search.regions_abandoned;
  status_.feature_ends_tried = search.feature_ends_tried;
  status_.feature_ends_searched = search.feature_ends_searched;
  status_.pattern_skips = search.pattern_skips;
  status_.shallow_skips = search.shallow_skips;
  status_.zone_exhausted = search.zone_exhausted;
  status_.candidate_count = candidates_.size();
  status_.feature_cells = recorder_.maps().featureCount();
  status_.visited_cells = recorder_.maps().visitedCount();
  status_.tracking = tracking();
  return command;
}

void TrenchFinderBehavior::updateMaps(const Blackboard& board) noexcept {
  new_feature_ = false;
  // Shallow water (where the minimum-altitude reflex acts): remember it as
  // ground that cannot be searched, so that seeking new features does not
  // keep sending the vehicle against a bank.
  const bool shallow =
      board.altitude_valid && board.filtered_altitude_m < config_.safety.min_altitude_m;
  // With the shoaling anticipation the reflex can turn the vehicle away while the altitude is
  // still above the minimum: its onset is shallow water ahead as well.
  const bool anticipating = config_.safety.shoaling_lookahead_s > 0.0;
  const bool reflex_onset = anticipating && board.min_altitude_engaged && !reflex_engaged_;
  reflex_engaged_ = board.min_altitude_engaged;
  shallow_onset_ = (shallow && !shallow_) || reflex_onset;
  shallow_ = shallow;
  if (shallow || reflex_onset) {
    search_.markCovered(board.pose.position_m,
                        kShallowCoverRadiusCells * config_.mission.cell_size_m);
    if (config_.safety.learned_shallow && board.navigation_valid) {
      status_.shallow_cells += shallow_map_.mark(board.pose.position_m, kShallowMarkRadiusCells);
    }
  }
  (void)recorder_.update(board, this);
}

void TrenchFinderBehavior::rebuildMaps(const MapHistory& history,
                                       const Point2& drift_rate_mps) noexcept {
  recorder_.rebuild(history, drift_rate_mps);
  candidates_.rebuild(recorder_.maps());
  status_.candidate_count = candidates_.size();
  status_.feature_cells = recorder_.maps().featureCount();
  status_.visited_cells = recorder_.maps().visitedCount();
}

void TrenchFinderBehavior::onVisited(const Cell& cell) noexcept { candidates_.onVisited(cell); }

void TrenchFinderBehavior::onFeature(const Cell& cell, const Detection& d) noexcept {
  candidates_.onFeature(recorder_.maps(), cell);
  new_feature_ = true;
  new_feature_point_m_ = d.position_m;
  ++status_.new_feature_elements;
}

void TrenchFinderBehavior::onDetection(const Detection& d, const Blackboard& board) noexcept {
  if (predictive_) trackDetection(d, board);
}

void TrenchFinderBehavior::trackDetection(const Detection& d, const Blackboard& board) noexcept {
  // Only where the behavior is after features (not the coarse survey, not outside the zone).
  const S state = status_.state;
  if (state != S::kSearch && state != S::kFollow && state != S::kWaypoint && state != S::kTransit) {
    return;
  }
  if (tracker_.fillingHole()) {
    // A hole crossing: the chain is mapped on both sides; its candidates served.
    (void)tracker_.onDetection(d.position_m, board.pose, board.side, recorder_.maps());
    Cell hc;
    if (config_.planner.predictive.prune_candidates &&
        recorder_.geometry().cellAt(d.position_m, &hc)) {
      const int r = config_.planner.adjacency_radius_cells;
      for (int dr = -r; dr <= r; ++dr) {
        for (int dc = -r; dc <= r; ++dc) {
          const Cell c{hc.col + dc, hc.row + dr};
          if (candidates_.contains(c)) candidates_.remove(c);
        }
      }
    }
    return;
  }
  const bool on_line = tracker_.onDetection(d.position_m, board.pose, board.side, recorder_.maps());
  if (!on_line || !config_.planner.predictive.prune_candidates || tracker_.pointCount() < 2) return;
  // The line ran through the previous crossing and on to this one: the candidates around
  // the previous one (not those around this one, the fallback if the line is lost) served.
  Cell prev;
  Cell newest;
  if (!recorder_.geometry().cellAt(tracker_.previous(), &prev) ||
      !recorder_.geometry().cellAt(d.position_m, &newest)) {
    return;
  }
  const int r = config_.planner.adjacency_radius_cells;
  for (int dr = -r; dr <= r; ++dr) {
    for (int dc = -r; dc <= r; ++dc) {
      const Cell c{prev.col + dc, prev.row + dr};
      if (std::abs(c.col - newest.col) <= r && std::abs(c.row - newest.row) <= r) continue;
      if (candidates_.contains(c)) candidates_.remove(c);
    }
  }
}

Point2 TrenchFinderBehavior::searchOrigin() const noexcept {
  return config_.mission.has_search_origin ? config_.mission.search_origin_m
                                           : config_.mission.zone.centre();
}

void TrenchFinderBehavior::decide(const Blackboard& board) noexcept {
  const S state = status_.state;
  const Pose2& pose = board.pose;
  const bool inside = config_.mission.zone.contains(pose.position_m);
  const bool have_candidates = !candidates_.empty();
  // Predictive tracking steers the waypoint state while its line holds, candidates or not.
  const bool have_work = have_candidates || tracking();
  const double in_state_s = (board.now - state_entered_).seconds();

  // Rules 1 and 2.
  if (state == S::kInitialize) {
    enter(S::kDelay, board, "initialized");
    return;
  }
  if (state == S::kDelay) {
    if (in_state_s >= config_.mission.delay_s && board.navigation_valid) {
      enter(S::kTransit, board, "delay elapsed");
    }
    return;
  }
  // Rule 3: the zone edge outranks everything but transit (which brings the
  // vehicle into the zone from its launch point).
  if (!inside && (state == S::kSurvey || state == S::kSearch || state == S::kFollow ||
                  state == S::kWaypoint)) {
    enter(S::kBoundary, board, "left the search zone");
    return;
  }
  // Rule 4.
  if (state == S::kBoundary) {
    if (inside) {
      if (have_work) {
        enter(S::kWaypoint, board, "back inside the zone, candidates available");
      } else if (survey_under_way_) {
        enter(S::kSurvey, board, "back inside the zone, survey resumes");
      } else {
        enter(S::kSearch, board, "back inside the zone, no candidates");
      }
    }
    return;
  }
  // Rule 5: a previously unmapped feature element interrupts transit (inside
  // the zone), search and waypoint, and restarts follow.
  if (new_feature_ && (state == S::kSearch || state == S::kWaypoint || state == S::kFollow ||
                       (state == S::kTransit && inside))) {
    enter(S::kFollow, board, "new feature element detected");
    return;
  }
  switch (state) {
    case S::kFollow:  // Rule 6.
      if ((pose.position_m - follow_from_m_).norm() >= config_.mission.follow_pass_distance_m) {
        enter(have_work ? S::kWaypoint : S::kSearch, board,
              have_work ? "feature passed" : "feature passed, no candidates");
      }
      break;
    case S::kTransit: {  // Rule 7.
      const bool arrived = follower_.arrived(pose, searchOrigin());
      const bool timed_out = board.now > transit_deadline_;
      if (arrived || timed_out) {
        const bool survey = config_.survey.pattern != SurveyPattern::kNone && !survey_done_;
        enter(survey ? S::kSurvey : S::kSearch, board,
              arrived ? "arrived at the search origin" : "transit timed out");
      }
      break;
    }
    case S::kSurvey:  // Rule 8.
      if (survey_done_) {
        enter(have_candidates ? S::kWaypoint : S::kSearch, board, "survey complete");
      }
      break;
    case S::kSearch:  // Rule 9.
      if (have_work) enter(S::kWaypoint, board, "candidates available");
      break;
    case S::kWaypoint:  // Rule 10.
      if (!have_work) enter(S::kSearch, board, "no candidates: seek new features");
      break;
    default:
      break;
  }
}

void TrenchFinderBehavior::enter(TrenchFinderState to, const Blackboard& board,
                                 const char* reason) noexcept {
  const S from = status_.state;
  last_transition_ = StateTransition{board.now, from, to, reason};
  transitioned_ = true;
  ++status_.transitions;
  status_.state = to;
  state_entered_ = board.now;
  const Pose2& pose = board.pose;

  switch (to) {
    case S::kTransit: {
      const double d = (searchOrigin() - pose.position_m).norm();
      transit_deadline_ =
          board.now + Duration::fromSeconds(2.0 * d / config_.mission.cruise_speed_mps +
                                            config_.planner.waypoint_timeout_s);
      break;
    }
    case S::kFollow:
      follow_heading_rad_ = pose.heading_rad;
      follow_from_m_ = new_feature_point_m_;
      break;
    case S::kWaypoint:
      has_ranked_ = false;
      status_.has_target_cell = false;
      break;
    case S::kSurvey:
      if (!survey_under_way_) {
        survey_under_way_ = true;
        search_.startSurvey(board);
      }
      break;
    case S::kSearch:
      search_.enter(board, recorder_.maps(), from == S::kBoundary);
      break;
    default:
      break;
  }
  if (to != S::kWaypoint) status_.has_target_cell = false;
}

std::optional<Command> TrenchFinderBehavior::fromGoal(const PatternGoal& goal,
                                                      const Pose2& pose) noexcept {
  switch (goal.kind) {
    case PatternGoal::Kind::kPoint:
      status_.has_target = true;
      status_.target_m = goal.point_m;
      return follower_.steer(pose, goal.point_m);
    case PatternGoal::Kind::kHeading:
      status_.has_target = false;
      return follower_.hold(goal.heading_rad);
    case PatternGoal::Kind::kDone:
      break;
  }
  status_.has_target = false;
  return follower_.hold(pose.heading_rad);
}

std::optional<Command> TrenchFinderBehavior::act(const Blackboard& board) noexcept {
  const Pose2& pose = board.pose;
  switch (status_.state) {
    case S::kInitialize:
    case S::kDelay:
      status_.has_target = false;
      return std::nullopt;
    case S::kTransit:
      status_.has_target = true;
      status_.target_m = searchOrigin();
      return follower_.steer(pose, status_.target_m);
    case S::kSurvey: {
      const PatternGoal goal = search_.updateSurvey(board, &shallow_onset_);
      if (goal.kind == PatternGoal::Kind::kDone) {
        survey_under_way_ = false;
        survey_done_ = true;  // rule 8 fires on the next tick
      }
      return fromGoal(goal, pose);
    }
    case S::kSearch:
      return actSearch(board);
    case S::kFollow:
      if (tracking()) return steerTo(pose, tracker_.aim());
      status_.has_target = false;
      return follower_.hold(follow_heading_rad_);
    case S::kWaypoint:
      if (tracking()) {
        has_ranked_ = false;  // the fallback ranks afresh when the line ends
        status_.has_target_cell = false;
        return steerTo(pose, tracker_.aim());
      }
      return actWaypoint(board);
    case S::kBoundary:
      status_.has_target = true;
      status_.target_m = config_.mission.zone.centre();
      return follower_.steer(pose, status_.target_m);
  }
  return std::nullopt;
}

std::optional<Command> TrenchFinderBehavior::steerTo(const Pose2& pose,
                                                     const Point2& goal) noexcept {
  status_.has_target = true;
  status_.target_m = goal;
  return follower_.steer(pose, goal);
}

std::optional<Command> TrenchFinderBehavior::actSearch(const Blackboard& board) noexcept {
  const PatternGoal goal = search_.update(board, recorder_.maps(), &shallow_onset_);
  if (goal.kind != PatternGoal::Kind::kDone) return fromGoal(goal, board.pose);
  // Zone exhausted (or no progress possible this tick): return to the zone centre.
  return steerTo(board.pose, config_.mission.zone.centre());
}

std::optional<Command> TrenchFinderBehavior::actWaypoint(const Blackboard& board) noexcept {
  const Pose2& pose = board.pose;
  for (int attempt = 0; attempt < 2; ++attempt) {
    // Re-rank whenever the candidate list changed (paper: "each time the
    // adjacency map is updated ... reranked"), including when the target
    // cell was reached (visited cells leave the list).
    if (!has_ranked_ || candidates_.version() != ranked_candidate_version_) {
      RankedCandidate best;
      if (ranker_.best(candidates_, pose, &best)) {
        if (!status_.has_target_cell || best.cell != status_.target_cell) {
          target_since_ = board.now;
        }
        status_.has_target_cell = true;
        status_.target_cell = best.cell;
        status_.target_m = best.centre_m;
      } else {
        status_.has_target_cell = false;
      }
      ranked_candidate_version_ = candidates_.version();
      has_ranked_ = true;
    }
    if (!status_.has_target_cell) break;
    // The way to the target runs into shallow water (the minimum-altitude
    // reflex turns the vehicle away and the straight course would lead it
    // back, until the timeout): give the target up, as a region is.
    const bool blocked = shallow_onset_;
    shallow_onset_ = false;
    if (!blocked && (board.now - target_since_).seconds() <= config_.planner.waypoint_timeout_s) {
      break;
    }
    candidates_.remove(status_.target_cell);  // abandoned: blocked or not reached in time
    ++status_.abandoned_candidates;
    status_.has_target_cell = false;
  }
  if (!status_.has_target_cell) {
    // No candidate left: rule 10 moves to search on the next tick.
    status_.has_target = false;
    return follower_.hold(pose.heading_rad);
  }
  status_.has_target = true;
  return follower_.steer(pose, status_.target_m);
}

void TrenchFinderBehavior::checkpoint(CheckpointArchive& a) noexcept {
  recorder_.checkpoint(a);
  shallow_map_.checkpoint(a);
  candidates_.checkpoint(a);
  search_.checkpoint(a);
  tracker_.checkpoint(a);
  a.field(status_);
  a.field(last_transition_);
  a.field(transitioned_);
  a.field(state_entered_);
  a.field(started_);
  a.field(new_feature_);
  a.field(new_feature_point_m_);
  a.field(follow_heading_rad_);
  a.field(follow_from_m_);
  a.field(ranked_candidate_version_);
  a.field(has_ranked_);
  a.field(target_since_);
  a.field(transit_deadline_);
  a.field(survey_under_way_);
  a.field(survey_done_);
  a.field(shallow_);
  a.field(shallow_onset_);
  a.field(reflex_engaged_);
}

}  // namespace trench_finder::core
