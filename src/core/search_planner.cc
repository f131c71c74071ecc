// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/search_planner.h"

#include <algorithm>
#include <cmath>

#include "checkpoint_fields.h"

namespace trench_finder::core {

namespace {
double zoneDiagonal(const Box2& z) noexcept { return std::hypot(z.width_m(), z.height_m()); }
}  // namespace

SearchPlanner::SearchPlanner(const TrenchFinderConfig& config, const GridGeometry& geometry,
                             const ShallowMap* clip)
    : search_(config.search),
      survey_(config.survey),
      zone_(config.mission.zone),
      cell_size_m_(config.mission.cell_size_m),
      cruise_speed_mps_(config.mission.cruise_speed_mps),
      arrival_radius_m_(config.mission.arrival_radius_m),
      waypoint_timeout_s_(config.planner.waypoint_timeout_s),
      patterns_(config.search.random_seed) {
  regions_.init(geometry);
  ends_.init(geometry);
  driver_.init(config.search.lookahead_m, config.safety.min_altitude_m);
  driver_.clipTo(clip);
}

double SearchPlanner::searchInterval_m() const noexcept {
  if (!(search_.feature_size_m > 0.0)) return search_.interval_m;
  switch (search_.mode) {
    case SearchMode::kSpiral:
      return search_.feature_size_m / (2.0 * kPi);  // laps feature_size_m apart
    case SearchMode::kBox:
      return search_.feature_size_m;
    default:
      return search_.interval_m;
  }
}

double SearchPlanner::minRegionRadius() const noexcept {
  const double interval_m = searchInterval_m();
  const double half_lap = search_.mode == SearchMode::kSpiral ? kPi * interval_m : 0.5 * interval_m;
  return std::max(half_lap, cell_size_m_);
}

PatternParams SearchPlanner::patternParams(const Point2& centre, double radius_m) const noexcept {
  PatternParams p;
  p.centre_m = centre;
  p.interval_m = searchInterval_m();
  p.max_radius_m = radius_m;
  p.bounds = zone_;
  p.lookahead_m = search_.lookahead_m;
  p.spokes = search_.wagon_wheel_spokes;
  return p;
}

Time SearchPlanner::deadlineTo(const Point2& goal, const Blackboard& board) const noexcept {
  const double d = (goal - board.pose.position_m).norm();
  return board.now + Duration::fromSeconds(2.0 * d / cruise_speed_mps_ + waypoint_timeout_s_);
}

void SearchPlanner::startPattern(SearchPattern& pattern, const PatternParams& params,
                                 const Blackboard& board) noexcept {
  driver_.start(pattern, params, board);
}

PatternGoal SearchPlanner::updatePattern(const Blackboard& board, bool* shallow_onset) noexcept {
  PatternGoal goal = driver_.update(board, *shallow_onset);
  *shallow_onset = false;  // taken: the pattern moved on along its path
  status_.pattern_skips = driver_.skips();
  status_.shallow_skips = driver_.shallowSkips();
  return goal;
}

void SearchPlanner::startSurvey(const Blackboard& board) noexcept {
  PatternParams p = patternParams(board.pose.position_m, 0.0);
  p.interval_m = search_.interval_m * survey_.interval_factor;
  startPattern(patterns_.survey(survey_.pattern), p, board);
}

PatternGoal SearchPlanner::updateSurvey(const Blackboard& board, bool* shallow_onset) noexcept {
  return updatePattern(board, shallow_onset);
}

void SearchPlanner::enter(const Blackboard& board, const FeatureMaps& maps, bool resume) noexcept {
  const SearchPhase phase = status_.phase;
  const bool in_progress =
      phase == SearchPhase::kInitialPattern || phase == SearchPhase::kToRegion ||
      phase == SearchPhase::kRegionPattern || phase == SearchPhase::kToFeatureEnd ||
      phase == SearchPhase::kFeatureEndPattern;
  if (resume && in_progress) return;  // go on where the zone edge interrupted
  if (!initial_started_) {
    initial_started_ = true;
    pattern_centre_m_ = board.pose.position_m;
    pattern_radius_m_ = search_.max_radius_m > 0.0 ? search_.max_radius_m : zoneDiagonal(zone_);
    startPattern(patterns_.get(search_.mode),
                 patternParams(pattern_centre_m_, search_.max_radius_m), board);
    status_.phase = SearchPhase::kInitialPattern;
    return;
  }
  seekNext(board, maps);
}

bool SearchPlanner::seekFeatureEnd(const Blackboard& board, const FeatureMaps& maps) noexcept {
  if (search_.seek != SeekMode::kEndsFirst) return false;
  if (!ends_.find(maps, board.pose.position_m, search_.end_lead_m, &end_)) return false;
  ends_.markTried(end_.cell);
  ++status_.feature_ends_tried;
  status_.phase = SearchPhase::kToFeatureEnd;
  leg_deadline_ = deadlineTo(end_.restart_m, board);
  return true;
}

void SearchPlanner::seekNext(const Blackboard& board, const FeatureMaps& maps) noexcept {
  if (seekFeatureEnd(board, maps)) return;
  if (regions_.find(maps, minRegionRadius(), &region_)) {
    status_.phase = SearchPhase::kToRegion;
    leg_deadline_ = deadlineTo(region_.centre_m, board);
  } else {
    status_.phase = SearchPhase::kExhausted;
    status_.zone_exhausted = true;
  }
}

SearchPlanner::Leg SearchPlanner::legTo(const Point2& goal, const Blackboard& board,
                                        bool* shallow_onset) noexcept {
  if (*shallow_onset || board.now > leg_deadline_) {
    *shallow_onset = false;
    return Leg::kGivenUp;
  }
  return (goal - board.pose.position_m).norm() <= arrival_radius_m_ ? Leg::kArrived
                                                                    : Leg::kUnderWay;
}

PatternGoal SearchPlanner::update(const Blackboard& board, const FeatureMaps& maps,
                                  bool* shallow_onset) noexcept {
  const auto toward = [](const Point2& p) {
    PatternGoal g;
    g.kind = PatternGoal::Kind::kPoint;
    g.point_m = p;
    return g;
  };
  // At most three phase steps per tick (a finished pattern hands over to the next region,
  // whose way may end at once), so the loop is bounded.
  for (int step = 0; step < 3; ++step) {
    switch (status_.phase) {
      case SearchPhase::kNone:
        enter(board, maps, false);
        continue;
      case SearchPhase::kInitialPattern:
      case SearchPhase::kRegionPattern:
      case SearchPhase::kFeatureEndPattern: {
        PatternGoal goal = updatePattern(board, shallow_onset);
        if (goal.kind != PatternGoal::Kind::kDone) return goal;
        // The disc is searched: the region rule will not send the vehicle there again.
        regions_.markCovered(pattern_centre_m_, pattern_radius_m_);
        ++(status_.phase == SearchPhase::kFeatureEndPattern ? status_.feature_ends_searched
                                                            : status_.regions_searched);
        seekNext(board, maps);
        continue;
      }
      case SearchPhase::kToRegion:
        switch (legTo(region_.centre_m, board, shallow_onset)) {
          case Leg::kGivenUp:
            // Shallow water on the way, or unreachable (e.g. the safety behaviors keep
            // turning the vehicle away): give the region up.
            regions_.markCovered(region_.centre_m, region_.radius_m);
            ++status_.regions_abandoned;
            seekNext(board, maps);
            continue;
          case Leg::kArrived:
            pattern_centre_m_ = region_.centre_m;
            pattern_radius_m_ = region_.radius_m;
            startPattern(patterns_.get(search_.mode),
                         patternParams(region_.centre_m, region_.radius_m), board);
            status_.phase = SearchPhase::kRegionPattern;
            continue;
          case Leg::kUnderWay:
            break;
        }
        return toward(region_.centre_m);
      case SearchPhase::kToFeatureEnd:
        switch (legTo(end_.restart_m, board, shallow_onset)) {
          case Leg::kGivenUp:  // the end stays tried (seekFeatureEnd marked it)
            seekNext(board, maps);
            continue;
          case Leg::kArrived: {
            pattern_centre_m_ = end_.restart_m;
            pattern_radius_m_ = search_.end_radius_m;
            PatternParams p = patternParams(end_.restart_m, search_.end_radius_m);
            p.interval_m = search_.end_lap_m / (2.0 * kPi);  // the spiral's r = a * theta
            startPattern(patterns_.get(SearchMode::kSpiral), p, board);
            status_.phase = SearchPhase::kFeatureEndPattern;
            continue;
          }
          case Leg::kUnderWay:
            break;
        }
        return toward(end_.restart_m);
      case SearchPhase::kExhausted:
        break;
    }
    break;
  }
  return PatternGoal{};  // exhausted, or no progress possible this tick
}

void SearchPlanner::checkpoint(CheckpointArchive& a) noexcept {
  regions_.checkpoint(a);
  ends_.checkpoint(a);
  patterns_.checkpoint(a);
  const std::array<SearchPattern*, 5> all = patterns_.all();
  driver_.checkpoint(a, all.data(), static_cast<int>(all.size()));
  a.field(status_);
  a.field(initial_started_);
  a.field(pattern_centre_m_);
  a.field(pattern_radius_m_);
  a.field(region_);
  a.field(end_);
  a.field(leg_deadline_);
}

}  // namespace trench_finder::core
