// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/behavior_stack.h"

#include <algorithm>

#include "checkpoint_fields.h"

namespace trench_finder::core {

BehaviorStack::BehaviorStack(const TrenchFinderConfig& config)
    : sensors_(config.sensor, config.detection),
      kind_(config.adaptive.kind),
      trench_finder_(config),
      trench_finder_adapter_(trench_finder_),
      min_altitude_(config.safety, config.mission),
      region_(config.safety, config.mission),
      timer_(config.safety),
      arbiter_(config.arbiter),
      envelope_(config.safety, config.mission) {
  drift_enabled_ = config.drift.enabled;
  if (drift_enabled_) {
    drift_.init(config.drift, Time());
    // A visit record every half cell of track; a rebuild once a new estimate would move some
    // record by a quarter of a cell.
    history_.init(config.drift.map_history_records, 0.5 * config.mission.cell_size_m);
    rebuild_shift_m_ = 0.25 * config.mission.cell_size_m;
  }
  end_when_exhausted_ = config.safety.on_zone_exhausted == ZoneExhaustedAction::kEnd;
  switch (kind_) {
    case BehaviorKind::kReactive:
      adaptive_ = &reactive_.emplace(config);
      break;
    case BehaviorKind::kSclc:
      adaptive_ = &sclc_.emplace(config);
      break;
    case BehaviorKind::kLawnmower:
      adaptive_ = &lawnmower_.emplace(config);
      break;
    case BehaviorKind::kTrenchFinder:
      break;
  }
  if (adaptive_ == nullptr) {  // kTrenchFinder, or a value validate() would reject
    kind_ = BehaviorKind::kTrenchFinder;
    adaptive_ = &trench_finder_adapter_;
  }
  // Four distinct priorities into an empty arbiter: cannot fail.
  (void)arbiter_.add(*adaptive_, kPriorityTrenchFinder);
  (void)arbiter_.add(region_, kPriorityOperatingRegion);
  (void)arbiter_.add(min_altitude_, kPriorityMinAltitude);
  (void)arbiter_.add(timer_, kPriorityMissionTimer);
}

bool BehaviorStack::addNavigation(const NavigationSample& s) noexcept {
  if (!drift_enabled_) return sensors_.addNavigation(s);
  if (nav_started_) {
    // Towards the estimate's correction at this sample's time, by at most the slew.
    const Point2 target = drift_.offset_m(s.stamp);
    const double dt_s = std::max(0.0, (s.stamp - last_nav_stamp_).seconds());
    const Point2 step = target - correction_m_;
    const double most_m = kCorrectionSlewMps * dt_s;
    correction_m_ += step.norm() <= most_m ? step : step * (most_m / step.norm());
  }
  sensors_.setPositionCorrection(correction_m_);
  const bool accepted = sensors_.addNavigation(s);
  if (!accepted) return false;
  if (!nav_started_) {
    nav_started_ = true;
    drift_.reset(s.stamp);  // the epoch starts at the first position
  }
  last_nav_stamp_ = s.stamp;
  if (sensors_.navigationFixes() != fixes_seen_) {
    // A fix: the navigation is right again, its drift starts from zero.
    fixes_seen_ = sensors_.navigationFixes();
    drift_.resetEpoch(s.stamp);
    correction_m_ = Point2(0.0, 0.0);
  }
  return true;
}

ArbiterResult BehaviorStack::tick(Time now) noexcept {
  if (ticked_ && now <= last_tick_) {
    // Time did not advance: let the arbiter reject and count the tick, but
    // keep the samples queued in the sensor processor for the next good tick.
    Blackboard stale = board_;
    stale.now = now;
    ArbiterResult repeated = arbiter_.tick(stale);
    if (repeated.has_command) repeated.command = envelope_.apply(repeated.command);
    return repeated;
  }
  ticked_ = true;
  last_tick_ = now;
  sensors_.publish(now, &board_);
  if (drift_enabled_) {
    for (int i = 0; i < board_.sensed_count; ++i) {
      const SensedPoint& p = board_.sensed[static_cast<std::size_t>(i)];
      drift_.addSample(p.stamp, p.dr_position_m, p.bottom_depth_m);
    }
    (void)drift_.update(now);
    updateMapHistory();
  }
  board_.min_altitude_engaged = min_altitude_.engaged();
  ArbiterResult result = arbiter_.tick(board_);
  envelope_.update(board_);
  if (result.has_command) result.command = envelope_.apply(result.command);
  if (end_when_exhausted_ && kind_ == BehaviorKind::kTrenchFinder &&
      trench_finder_.status().zone_exhausted && !timer_.expired()) {
    timer_.endNow();
  }
  return result;
}

void BehaviorStack::updateMapHistory() noexcept {
  // The maps move with the estimate once the correction has slewed to it (until then the
  // position the behaviors see is between the two), before this tick's points are mapped
  // (the history holds the earlier ticks' points only: none is mapped twice).
  if (history_.complete() && nav_started_) {
    const Point2 rate = drift_.offsetAt_m(1.0);
    const Point2 target = drift_.offset_m(last_nav_stamp_);
    const bool settled = (target - correction_m_).norm() <= kSettledCorrectionM;
    if (settled && (rate - maps_rate_mps_).norm() * history_.maxTau_s() > rebuild_shift_m_) {
      adaptive_->rebuildMaps(history_, rate);
      maps_rate_mps_ = rate;
      ++map_rebuilds_;
    }
  }
  // This tick's points, as the navigation gave them (a detection's point less the
  // correction in force: the correction moves at most kCorrectionSlewMps x a navigation
  // period within a tick).
  for (int i = 0; i < board_.sensed_count; ++i) {
    const SensedPoint& p = board_.sensed[static_cast<std::size_t>(i)];
    history_.addVisit(drift_.tau_s(p.stamp), p.dr_position_m);
  }
  for (int i = 0; i < board_.detection_count; ++i) {
    const Detection& d = board_.detections[static_cast<std::size_t>(i)];
    history_.addDetection(drift_.tau_s(d.stamp), d.position_m - board_.position_correction_m);
  }
}

void BehaviorStack::checkpoint(CheckpointArchive& a) noexcept {
  // The kind and the wiring (adaptive_, the arbiter's entries) are the configuration's.
  auto kind = static_cast<std::int32_t>(kind_);
  a.bounded(kind, static_cast<std::int32_t>(kind_), static_cast<std::int32_t>(kind_));
  sensors_.checkpoint(a);
  trench_finder_.checkpoint(a);
  if (reactive_) reactive_->checkpoint(a);
  if (sclc_) sclc_->checkpoint(a);
  if (lawnmower_) lawnmower_->checkpoint(a);
  min_altitude_.checkpoint(a);
  region_.checkpoint(a);
  timer_.checkpoint(a);
  arbiter_.checkpoint(a);
  envelope_.checkpoint(a);
  drift_.checkpoint(a);
  a.field(nav_started_);
  a.field(last_nav_stamp_);
  a.field(fixes_seen_);
  a.field(correction_m_);
  history_.checkpoint(a);
  a.field(maps_rate_mps_);
  a.field(map_rebuilds_);
  a.field(board_);
  a.field(ticked_);
  a.field(last_tick_);
}

std::size_t BehaviorStack::checkpointBytes() const noexcept {
  // The sizer only counts: nothing is written.
  return core::checkpointBytes(const_cast<BehaviorStack&>(*this));  // NOLINT
}

std::size_t BehaviorStack::saveCheckpoint(std::uint64_t config_tag, std::uint8_t* data,
                                          std::size_t capacity) const noexcept {
  // The saver reads the members only.
  return checkpointSave(const_cast<BehaviorStack&>(*this),  // NOLINT
                        kCheckpointWhatBehaviorStack, config_tag, last_tick_, data, capacity);
}

CheckpointStatus BehaviorStack::restoreCheckpoint(std::uint64_t config_tag,
                                                  const std::uint8_t* data, std::size_t size,
                                                  CheckpointInfo* info) noexcept {
  return checkpointRestore(*this, kCheckpointWhatBehaviorStack, config_tag, data, size, info);
}

}  // namespace trench_finder::core
