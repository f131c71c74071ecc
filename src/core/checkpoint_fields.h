// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The checkpoint layout of the core's plain structs that are not bit-copyable (they hold a
// Point2, an enumeration to check or a static string): one checkpointFields() per struct,
// found by CheckpointArchive::field() (core/checkpoint.h). Private to src/core.
//
// Static strings (a transition's reason, a status's state name) are not saved: a loaded
// transition's texts read "restored from a checkpoint" (a transition is reported in the tick
// it happens, never one restored), and each behavior sets its state name from its state.
#pragma once

#include "trench_finder/core/adaptive_behavior.h"
#include "trench_finder/core/arbiter.h"
#include "trench_finder/core/blackboard.h"
#include "trench_finder/core/box_pattern.h"
#include "trench_finder/core/breadcrumbs.h"
#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/contour_tracker.h"
#include "trench_finder/core/feature_end.h"
#include "trench_finder/core/path_carrot.h"
#include "trench_finder/core/search_pattern.h"
#include "trench_finder/core/search_planner.h"
#include "trench_finder/core/spiral_pattern.h"
#include "trench_finder/core/trench_finder_behavior.h"
#include "trench_finder/core/unmapped_region.h"
#include "trench_finder/core/wagon_wheel_pattern.h"

namespace trench_finder::core {

constexpr const char* kRestoredText = "restored from a checkpoint";
constexpr int kSearchPhaseCount = 7;

void checkpointFields(CheckpointArchive& a, SensedPoint& p) noexcept;
void checkpointFields(CheckpointArchive& a, Detection& d) noexcept;
void checkpointFields(CheckpointArchive& a, Blackboard& b) noexcept;
void checkpointFields(CheckpointArchive& a, TrenchFinderStatus& s) noexcept;
void checkpointFields(CheckpointArchive& a, StateTransition& t) noexcept;
void checkpointFields(CheckpointArchive& a, AdaptiveStatus& s) noexcept;  ///< not `state`
void checkpointFields(CheckpointArchive& a, AdaptiveTransition& t) noexcept;
void checkpointFields(CheckpointArchive& a, SearchStatus& s) noexcept;
void checkpointFields(CheckpointArchive& a, ArbiterResult& r) noexcept;  ///< not winner_name
void checkpointFields(CheckpointArchive& a, TrackLine& l) noexcept;
void checkpointFields(CheckpointArchive& a, TrackHole& h) noexcept;
void checkpointFields(CheckpointArchive& a, PatternParams& p) noexcept;
void checkpointFields(CheckpointArchive& a, SpiralPath& p) noexcept;
void checkpointFields(CheckpointArchive& a, BoxPath& p) noexcept;
void checkpointFields(CheckpointArchive& a, WagonWheelPath& p) noexcept;
void checkpointFields(CheckpointArchive& a, CarrotState& c) noexcept;
void checkpointFields(CheckpointArchive& a, UnmappedRegion& r) noexcept;
void checkpointFields(CheckpointArchive& a, FeatureEnd& e) noexcept;
void checkpointFields(CheckpointArchive& a, Breadcrumb& b) noexcept;

}  // namespace trench_finder::core
