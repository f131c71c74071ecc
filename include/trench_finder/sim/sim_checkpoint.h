// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Checkpoints of the simulator's models (core/checkpoint.h): each model with mutable state
// (Random, NavigationModel, AltimeterModel, FaultInjector; the vehicle's state, which the
// mission plant holds) names its mutable members in a `checkpoint(core::CheckpointArchive&)`
// member; its parameters are not saved (a checkpoint restores into a model built from the
// same parameters and seed). The vehicle model and the current field are pure functions of
// their parameters and hold nothing. Here: the fields of the plain structs they share.
// Allocation-free and noexcept.
#pragma once

#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/samples.h"
#include "trench_finder/sim/vehicle_model.h"

namespace trench_finder::sim {

/// The members of a VehicleState (found by the archive's field(), by argument lookup).
void checkpointFields(core::CheckpointArchive& a, VehicleState& s) noexcept;

/// The members of the core's sample structs, one by one (their bools as bytes 0 / 1).
void checkpointSample(core::CheckpointArchive& a, core::NavigationSample& s) noexcept;
void checkpointSample(core::CheckpointArchive& a, core::AltimeterSample& s) noexcept;

}  // namespace trench_finder::sim
