// Copyright 2026 trench_finder developers. Apache-2.0.
//
// What every behavior that can hold the adaptive slot of the stack (priority
// 100, behavior_stack.h) offers to a mission recorder or a display,
// whichever behavior it is: trench_finder (through TrenchFinderAdapter,
// trench_finder_adapter.h) or one of the baselines (the simple reactive
// system, state-configured layered control, a lawnmower survey).
//
// Every adaptive behavior keeps the visitation and feature maps the same way
// trench_finder does (map_recorder.h), whether or not it uses them to decide,
// so that visited cells and revisits are comparable between behaviors.
//
// All members are real-time safe (no allocation); the strings are static.
#pragma once

#include <cstdint>

#include "trench_finder/core/behavior.h"
#include "trench_finder/core/geometry.h"
#include "trench_finder/core/grid_map.h"
#include "trench_finder/core/map_history.h"
#include "trench_finder/core/time.h"

namespace trench_finder::core {

/// A summary every adaptive behavior can give. Fields a behavior has no use
/// for stay 0.
struct AdaptiveStatus {
  const char* state = "initialize";  ///< static name of the current state
  bool has_target = false;
  Point2 target_m{0.0, 0.0};  ///< where the behavior is steering, when has_target
  std::uint64_t transitions = 0;
  /// Baselines: times the feature was lost (a follow ended without finding
  /// the feature again: reactive -> wander, SCLC -> spiral).
  std::uint64_t features_lost = 0;
  std::uint64_t turns = 0;     ///< reactive / SCLC: course reversals made
  std::uint64_t searches = 0;  ///< search patterns started (SCLC spirals, surveys)
  std::uint64_t pattern_skips = 0;
};

/// A state change, for event logs. Static strings.
struct AdaptiveTransition {
  Time time;
  const char* from = "";
  const char* to = "";
  const char* reason = "";
};

class AdaptiveBehavior : public Behavior {
 public:
  /// The behavior's visitation and feature maps (the grid is maps().geometry()).
  [[nodiscard]] virtual const FeatureMaps& adaptiveMaps() const noexcept = 0;
  /// Drift estimation moved the map (issue 14): rebuild the maps from `history` under the
  /// new drift rate (MapRecorder::rebuild) and whatever the behavior derives from them.
  virtual void rebuildMaps(const MapHistory& history, const Point2& drift_rate_mps) noexcept = 0;
  [[nodiscard]] virtual AdaptiveStatus adaptiveStatus() const noexcept = 0;
  /// True when the last tick changed state; then adaptiveTransition() describes it.
  [[nodiscard]] virtual bool adaptiveTransitioned() const noexcept = 0;
  [[nodiscard]] virtual AdaptiveTransition adaptiveTransition() const noexcept = 0;
};

}  // namespace trench_finder::core
