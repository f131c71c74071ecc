// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/trench_finder_behavior.h"

#include <algorithm>
#include <cmath>

namespace trench_finder::core {

namespace {
using S = TrenchFinderState;

double zoneDiagonal(const Box2& z) noexcept { return std::hypot(z.width_m(), z.height_m()); }
}  // namespace

TrenchFinderBehavior::TrenchFinderBehavior(const TrenchFinderConfig& config)
    : config_(config),
      geometry_(config.mission.zone, config.mission.cell_size_m),
      shallow_map_(geometry_),
      patterns_(config.search.random_seed) {
  maps_.init(geometry_);
  candidates_.init(geometry_, config_.planner.adjacency_radius_cells);
  ranker_.init(config_.planner, geometry_);
  regions_.init(geometry_);
  ends_.init(geometry_);
  follower_.speed_mps = config_.mission.cruise_speed_mps;
  follower_.depth_m = config_.mission.vehicle_depth_m;
  follower_.arrival_radius_m = config_.mission.arrival_radius_m;
  predictive_ = config_.planner.tracking == TrackingMode::kPredictive;
  tracker_.init(config_.planner.predictive, geometry_);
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
      (void)tracker_.startHole(board.pose, maps_, candidates_.empty());
    }
  }
  decide(board);
  std::optional<Command> command = act(board);
  status_.candidate_count = candidates_.size();
  status_.feature_cells = maps_.featureCount();
  status_.visited_cells = maps_.visitedCount();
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
    regions_.markCovered(board.pose.position_m,
                         kShallowCoverRadiusCells * config_.mission.cell_size_m);
    if (config_.safety.learned_shallow && board.navigation_valid) {
      status_.shallow_cells += shallow_map_.mark(board.pose.position_m, kShallowMarkRadiusCells);
    }
  }
  const int sensed = std::min(board.sensed_count, kMaxSensedPerTick);
  for (int i = 0; i < sensed; ++i) {
    Cell c;
    if (geometry_.cellAt(board.sensed[static_cast<std::size_t>(i)].position_m, &c) &&
        maps_.markVisited(c)) {
      candidates_.onVisited(c);
    }
  }
  const int detections = std::min(board.detection_count, kMaxDetectionsPerTick);
  for (int i = 0; i < detections; ++i) {
    const Detection& d = board.detections[static_cast<std::size_t>(i)];
    Cell c;
    if (!geometry_.cellAt(d.position_m, &c)) continue;
    if (maps_.markVisited(c)) candidates_.onVisited(c);
    if (maps_.markFeature(c)) {
      candidates_.onFeature(maps_, c);
      new_feature_ = true;
      new_feature_point_m_ = d.position_m;
      ++status_.new_feature_elements;
    }
    if (predictive_) trackDetection(d, board);
  }
}

void TrenchFinderBehavior::trackDetection(const Detection& d, const Blackboard& board) noexcept {
  // Only where the behavior is after features (not the coarse survey, not outside the zone).
  const S state = status_.state;
  if (state != S::kSearch && state != S::kFollow && state != S::kWaypoint && state != S::kTransit) {
    return;
  }
  if (tracker_.fillingHole()) {
    // A hole crossing: the chain is mapped on both sides; its candidates served.
    (void)tracker_.onDetection(d.position_m, board.pose, board.side, maps_);
    Cell hc;
    if (config_.planner.predictive.prune_candidates && geometry_.cellAt(d.position_m, &hc)) {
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
  const bool on_line = tracker_.onDetection(d.position_m, board.pose, board.side, maps_);
  if (!on_line || !config_.planner.predictive.prune_candidates || tracker_.pointCount() < 2) return;
  // The line ran through the previous crossing and on to this one: the candidates around
  // the previous one (not those around this one, the fallback if the line is lost) served.
  Cell prev;
  Cell newest;
  if (!geometry_.cellAt(tracker_.previous(), &prev) || !geometry_.cellAt(d.position_m, &newest)) {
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

double TrenchFinderBehavior::searchInterval_m() const noexcept {
  const SearchConfig& s = config_.search;
  if (!(s.feature_size_m > 0.0)) return s.interval_m;
  switch (s.mode) {
    case SearchMode::kSpiral:
      return s.feature_size_m / (2.0 * kPi);  // laps feature_size_m apart
    case SearchMode::kBox:
      return s.feature_size_m;
    default:
      return s.interval_m;
  }
}

double TrenchFinderBehavior::minRegionRadius() const noexcept {
  const double interval_m = searchInterval_m();
  const double half_lap =
      config_.search.mode == SearchMode::kSpiral ? kPi * interval_m : 0.5 * interval_m;
  return std::max(half_lap, config_.mission.cell_size_m);
}

PatternParams TrenchFinderBehavior::patternParams(const Point2& centre,
                                                  double radius_m) const noexcept {
  PatternParams p;
  p.centre_m = centre;
  p.interval_m = searchInterval_m();
  p.max_radius_m = radius_m;
  p.bounds = config_.mission.zone;
  p.lookahead_m = config_.search.lookahead_m;
  p.spokes = config_.search.wagon_wheel_spokes;
  return p;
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
        PatternParams p = patternParams(pose.position_m, 0.0);
        p.interval_m = config_.search.interval_m * config_.survey.interval_factor;
        startPattern(patterns_.survey(config_.survey.pattern), p, board);
      }
      break;
    case S::kSearch:
      startSearch(board, from);
      break;
    default:
      break;
  }
  if (to != S::kWaypoint) status_.has_target_cell = false;
}

void TrenchFinderBehavior::startSearch(const Blackboard& board, TrenchFinderState from) noexcept {
  const SearchPhase phase = status_.search_phase;
  const bool in_progress =
      phase == SearchPhase::kInitialPattern || phase == SearchPhase::kToRegion ||
      phase == SearchPhase::kRegionPattern || phase == SearchPhase::kToFeatureEnd ||
      phase == SearchPhase::kFeatureEndPattern;
  if (from == S::kBoundary && in_progress) return;  // resume where the zone edge interrupted
  if (!initial_search_started_) {
    initial_search_started_ = true;
    pattern_centre_m_ = board.pose.position_m;
    pattern_radius_m_ = config_.search.max_radius_m > 0.0 ? config_.search.max_radius_m
                                                          : zoneDiagonal(config_.mission.zone);
    startPattern(patterns_.get(config_.search.mode),
                 patternParams(pattern_centre_m_, config_.search.max_radius_m), board);
    status_.search_phase = SearchPhase::kInitialPattern;
    return;
  }
  seekNextRegion(board);
}

bool TrenchFinderBehavior::seekFeatureEnd(const Blackboard& board) noexcept {
  if (config_.search.seek != SeekMode::kEndsFirst) return false;
  if (!ends_.find(maps_, board.pose.position_m, config_.search.end_lead_m, &end_)) return false;
  ends_.markTried(end_.cell);
  ++status_.feature_ends_tried;
  status_.search_phase = SearchPhase::kToFeatureEnd;
  const double d = (end_.restart_m - board.pose.position_m).norm();
  region_deadline_ = board.now + Duration::fromSeconds(2.0 * d / config_.mission.cruise_speed_mps +
                                                       config_.planner.waypoint_timeout_s);
  return true;
}

void TrenchFinderBehavior::seekNextRegion(const Blackboard& board) noexcept {
  if (seekFeatureEnd(board)) return;
  if (regions_.find(maps_, minRegionRadius(), &region_)) {
    status_.search_phase = SearchPhase::kToRegion;
    const double d = (region_.centre_m - board.pose.position_m).norm();
    region_deadline_ =
        board.now + Duration::fromSeconds(2.0 * d / config_.mission.cruise_speed_mps +
                                          config_.planner.waypoint_timeout_s);
  } else {
    status_.search_phase = SearchPhase::kExhausted;
    status_.zone_exhausted = true;
  }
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

void TrenchFinderBehavior::startPattern(SearchPattern& pattern, const PatternParams& params,
                                        const Blackboard& board) noexcept {
  pattern_ = &pattern;
  pattern_->start(params, board.pose);
  shallow_skipped_m_ = 0.0;
  pattern_progress_ = pattern_->progress();
  pattern_progress_time_ = board.now;
}

PatternGoal TrenchFinderBehavior::updatePattern(const Blackboard& board) noexcept {
  if (shallow_onset_) {
    // The pattern's path runs over shallow water here: move on along it.
    pattern_->skipAhead(
        std::max(kPatternSkipLookaheads * config_.search.lookahead_m, kPatternSkipMinM));
    ++status_.pattern_skips;
    shallow_onset_ = false;
  }
  PatternGoal goal = pattern_->update(board.pose);
  const double progress = pattern_->progress();
  const bool moving_target = goal.kind == PatternGoal::Kind::kHeading;  // reactive: no progress
  if (progress > pattern_progress_ + 1e-12) {
    pattern_progress_ = progress;
    pattern_progress_time_ = board.now;
  } else if (!moving_target && (board.now - pattern_progress_time_).seconds() > kPatternStallS) {
    pattern_->skipAhead(
        std::max(kPatternSkipLookaheads * config_.search.lookahead_m, kPatternSkipMinM));
    ++status_.pattern_skips;
    pattern_progress_ = pattern_->progress();
    pattern_progress_time_ = board.now;
    goal = pattern_->update(board.pose);
  }
  if (config_.safety.learned_shallow) {
    // Laps clipped to the water learned reachable: a goal in shallow water, or one whose
    // straight leg from the vehicle crosses it, is skipped along the path.
    // At most kMaxShallowSkipPathM of path per blocked stretch: from a cove in the learned
    // layer every leg may look blocked, and skipping the whole pattern would count its disc as
    // searched; past the budget the path is followed (the reflex turns the vehicle away) until
    // a leg is clear again.
    for (int i = 0; i < kMaxShallowSkipsPerTick && goal.kind == PatternGoal::Kind::kPoint; ++i) {
      if (!legBlocked(board.pose.position_m, goal.point_m)) {
        shallow_skipped_m_ = 0.0;
        break;
      }
      if (shallow_skipped_m_ >= kMaxShallowSkipPathM) break;
      pattern_->skipAhead(kShallowSkipM);
      shallow_skipped_m_ += kShallowSkipM;
      ++status_.shallow_skips;
      goal = pattern_->update(board.pose);
      pattern_progress_ = pattern_->progress();
      pattern_progress_time_ = board.now;
    }
  }
  return goal;
}

bool TrenchFinderBehavior::legBlocked(const Point2& from, const Point2& to) noexcept {
  const double half_cell_m = 0.5 * config_.mission.cell_size_m;
  if (leg_shallow_count_ != shallow_map_.count() || (from - leg_from_m_).norm() > half_cell_m ||
      (to - leg_to_m_).norm() > half_cell_m) {
    leg_from_m_ = from;
    leg_to_m_ = to;
    leg_shallow_count_ = shallow_map_.count();
    leg_blocked_ = shallow_map_.blocked(from, to);
  }
  return leg_blocked_;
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
      const PatternGoal goal = updatePattern(board);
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

TrenchFinderBehavior::Leg TrenchFinderBehavior::legTo(const Point2& goal,
                                                      const Blackboard& board) noexcept {
  if (shallow_onset_ || board.now > region_deadline_) {
    shallow_onset_ = false;
    return Leg::kGivenUp;
  }
  return follower_.arrived(board.pose, goal) ? Leg::kArrived : Leg::kUnderWay;
}

std::optional<Command> TrenchFinderBehavior::steerTo(const Pose2& pose,
                                                     const Point2& goal) noexcept {
  status_.has_target = true;
  status_.target_m = goal;
  return follower_.steer(pose, goal);
}

std::optional<Command> TrenchFinderBehavior::actSearch(const Blackboard& board) noexcept {
  const Pose2& pose = board.pose;
  // At most two phase steps per tick (a finished pattern hands over to the
  // next region), so the loop is bounded.
  for (int step = 0; step < 3; ++step) {
    switch (status_.search_phase) {
      case SearchPhase::kNone:
        startSearch(board, status_.state);
        continue;
      case SearchPhase::kInitialPattern:
      case SearchPhase::kRegionPattern:
      case SearchPhase::kFeatureEndPattern: {
        const PatternGoal goal = updatePattern(board);
        if (goal.kind != PatternGoal::Kind::kDone) return fromGoal(goal, pose);
        // The disc is searched: the region rule will not send the vehicle there again.
        regions_.markCovered(pattern_centre_m_, pattern_radius_m_);
        ++(status_.search_phase == SearchPhase::kFeatureEndPattern ? status_.feature_ends_searched
                                                                   : status_.regions_searched);
        seekNextRegion(board);
        continue;
      }
      case SearchPhase::kToRegion:
        switch (legTo(region_.centre_m, board)) {
          case Leg::kGivenUp:
            // Shallow water on the way, or unreachable (e.g. the safety behaviors keep
            // turning the vehicle away): give the region up.
            regions_.markCovered(region_.centre_m, region_.radius_m);
            ++status_.regions_abandoned;
            seekNextRegion(board);
            continue;
          case Leg::kArrived:
            pattern_centre_m_ = region_.centre_m;
            pattern_radius_m_ = region_.radius_m;
            startPattern(patterns_.get(config_.search.mode),
                         patternParams(region_.centre_m, region_.radius_m), board);
            status_.search_phase = SearchPhase::kRegionPattern;
            continue;
          case Leg::kUnderWay:
            break;
        }
        return steerTo(pose, region_.centre_m);
      case SearchPhase::kToFeatureEnd:
        switch (legTo(end_.restart_m, board)) {
          case Leg::kGivenUp:  // the end stays tried (seekFeatureEnd marked it)
            seekNextRegion(board);
            continue;
          case Leg::kArrived: {
            pattern_centre_m_ = end_.restart_m;
            pattern_radius_m_ = config_.search.end_radius_m;
            PatternParams p = patternParams(end_.restart_m, config_.search.end_radius_m);
            p.interval_m = config_.search.end_lap_m / (2.0 * kPi);  // the spiral's r = a * theta
            startPattern(patterns_.get(SearchMode::kSpiral), p, board);
            status_.search_phase = SearchPhase::kFeatureEndPattern;
            continue;
          }
          case Leg::kUnderWay:
            break;
        }
        return steerTo(pose, end_.restart_m);
      case SearchPhase::kExhausted:
        break;
    }
    break;
  }
  // Zone exhausted (or no progress possible this tick): return to the zone centre.
  status_.has_target = true;
  status_.target_m = config_.mission.zone.centre();
  return follower_.steer(pose, status_.target_m);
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

}  // namespace trench_finder::core
