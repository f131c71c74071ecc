// Copyright 2026 trench_finder developers. Apache-2.0.
#include "checkpoint_fields.h"

namespace trench_finder::core {

void checkpointFields(CheckpointArchive& a, SensedPoint& p) noexcept {
  a.field(p.stamp);
  a.field(p.position_m);
  a.field(p.dr_position_m);
  a.field(p.bottom_depth_m);
  a.field(p.signal);
}

void checkpointFields(CheckpointArchive& a, Detection& d) noexcept {
  a.field(d.stamp);
  a.field(d.position_m);
  a.field(d.signal);
}

void checkpointFields(CheckpointArchive& a, Blackboard& b) noexcept {
  a.field(b.now);
  a.field(b.navigation_valid);
  a.field(b.pose);
  a.field(b.vehicle_depth_m);
  a.field(b.speed_mps);
  a.field(b.filter_ready);
  a.field(b.altitude_valid);
  a.field(b.filtered_altitude_m);
  a.field(b.bottom_depth_m);
  a.field(b.signal);
  a.field(b.in_feature);
  a.field(b.side);
  a.field(b.sensed);
  a.bounded(b.sensed_count, 0, kMaxSensedPerTick);
  a.field(b.detections);
  a.bounded(b.detection_count, 0, kMaxDetectionsPerTick);
  a.field(b.rejected);
  a.field(b.accepted_samples);
  a.field(b.navigation_fixes);
  a.field(b.position_correction_m);
  a.field(b.min_altitude_engaged);
}

void checkpointFields(CheckpointArchive& a, TrenchFinderStatus& s) noexcept {
  a.enumeration(s.state, kTrenchFinderStateCount);
  a.enumeration(s.search_phase, kSearchPhaseCount);
  a.field(s.has_target);
  a.field(s.target_m);
  a.field(s.has_target_cell);
  a.field(s.target_cell);
  a.field(s.candidate_count);
  a.field(s.feature_cells);
  a.field(s.visited_cells);
  a.field(s.transitions);
  a.field(s.new_feature_elements);
  a.field(s.abandoned_candidates);
  a.field(s.regions_searched);
  a.field(s.pattern_skips);
  a.field(s.shallow_cells);
  a.field(s.shallow_skips);
  a.field(s.regions_abandoned);
  a.field(s.feature_ends_tried);
  a.field(s.feature_ends_searched);
  a.field(s.zone_exhausted);
  a.field(s.tracking);
}

void checkpointFields(CheckpointArchive& a, StateTransition& t) noexcept {
  a.field(t.time);
  a.enumeration(t.from, kTrenchFinderStateCount);
  a.enumeration(t.to, kTrenchFinderStateCount);
  if (a.loading()) t.reason = kRestoredText;
}

void checkpointFields(CheckpointArchive& a, AdaptiveStatus& s) noexcept {
  a.field(s.has_target);
  a.field(s.target_m);
  a.field(s.transitions);
  a.field(s.features_lost);
  a.field(s.turns);
  a.field(s.searches);
  a.field(s.pattern_skips);
}

void checkpointFields(CheckpointArchive& a, AdaptiveTransition& t) noexcept {
  a.field(t.time);
  if (a.loading()) {
    t.from = kRestoredText;
    t.to = kRestoredText;
    t.reason = kRestoredText;
  }
}

void checkpointFields(CheckpointArchive& a, SearchStatus& s) noexcept {
  a.enumeration(s.phase, kSearchPhaseCount);
  a.field(s.regions_searched);
  a.field(s.regions_abandoned);
  a.field(s.feature_ends_tried);
  a.field(s.feature_ends_searched);
  a.field(s.pattern_skips);
  a.field(s.shallow_skips);
  a.field(s.zone_exhausted);
}

void checkpointFields(CheckpointArchive& a, ArbiterResult& r) noexcept {
  a.field(r.has_command);
  a.field(r.command);
  a.field(r.winner);
  a.field(r.winner_priority);
  a.field(r.active_mask);
  a.field(r.tick);
  a.field(r.time);
  a.field(r.rejected);
}

void checkpointFields(CheckpointArchive& a, TrackLine& l) noexcept {
  a.field(l.anchor_m);
  a.field(l.heading_rad);
  a.field(l.curvature_per_m);
}

void checkpointFields(CheckpointArchive& a, TrackHole& h) noexcept {
  a.field(h.cell);
  a.field(h.point_m);
  a.field(h.heading_rad);
  a.field(h.tries);
}

void checkpointFields(CheckpointArchive& a, PatternParams& p) noexcept {
  a.field(p.centre_m);
  a.field(p.interval_m);
  a.field(p.max_radius_m);
  a.field(p.bounds);
  a.field(p.lookahead_m);
  a.field(p.spokes);
}

void checkpointFields(CheckpointArchive& a, SpiralPath& p) noexcept {
  a.field(p.centre_m);
  a.field(p.a_m);
  a.field(p.phase_rad);
  a.field(p.theta_begin);
  a.field(p.theta_end);
}

void checkpointFields(CheckpointArchive& a, BoxPath& p) noexcept {
  a.field(p.centre_m);
  a.field(p.interval_m);
  a.field(p.first_axis);
  a.field(p.legs);
}

void checkpointFields(CheckpointArchive& a, WagonWheelPath& p) noexcept {
  a.field(p.centre_m);
  a.field(p.radius_m);
  a.field(p.phase_rad);
  a.field(p.spokes);
}

void checkpointFields(CheckpointArchive& a, CarrotState& c) noexcept {
  a.field(c.u);
  a.field(c.gate_segment);
  a.field(c.hold);
  a.field(c.done);
  a.field(c.last_goal_m);
}

void checkpointFields(CheckpointArchive& a, UnmappedRegion& r) noexcept {
  a.field(r.centre_m);
  a.field(r.radius_m);
  a.field(r.centre_cell);
}

void checkpointFields(CheckpointArchive& a, FeatureEnd& e) noexcept {
  a.field(e.cell);
  a.field(e.outward);
  a.field(e.restart_m);
}

void checkpointFields(CheckpointArchive& a, Breadcrumb& b) noexcept {
  a.field(b.position_m);
  a.field(b.bottom_depth_m);
}

}  // namespace trench_finder::core
