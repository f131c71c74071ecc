// Copyright 2026 trench_finder developers. Apache-2.0.
//
// What the checkpoint layouts of the core's plain structs share (checkpoint_fields.cc; the
// overloads are declared in core/checkpoint.h, before CheckpointArchive::field()). Private
// to src/core.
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

// The checkpointFields() overloads themselves are declared in core/checkpoint.h.

}  // namespace trench_finder::core
