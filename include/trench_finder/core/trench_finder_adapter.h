// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Presents a TrenchFinderBehavior as an AdaptiveBehavior (adaptive_behavior.h)
// without changing its class: tick() and name() forward to it, the summary
// is read from its status. Non-owning: the behavior must outlive the adapter.
// Real-time safe.
#pragma once

#include "trench_finder/core/adaptive_behavior.h"
#include "trench_finder/core/trench_finder_behavior.h"

namespace trench_finder::core {

class TrenchFinderAdapter final : public AdaptiveBehavior {
 public:
  explicit TrenchFinderAdapter(TrenchFinderBehavior& tf) noexcept : tf_(tf) {}

  [[nodiscard]] const char* name() const noexcept override { return tf_.name(); }
  std::optional<Command> tick(const Blackboard& board) noexcept override { return tf_.tick(board); }

  [[nodiscard]] const FeatureMaps& adaptiveMaps() const noexcept override { return tf_.maps(); }
  void rebuildMaps(const MapHistory& history, const Point2& drift_rate_mps) noexcept override {
    tf_.rebuildMaps(history, drift_rate_mps);
  }
  [[nodiscard]] AdaptiveStatus adaptiveStatus() const noexcept override {
    const TrenchFinderStatus& s = tf_.status();
    AdaptiveStatus a;
    a.state = toString(s.state);
    a.has_target = s.has_target;
    a.target_m = s.target_m;
    a.transitions = s.transitions;
    a.searches = s.regions_searched;
    a.pattern_skips = s.pattern_skips;
    return a;
  }
  [[nodiscard]] bool adaptiveTransitioned() const noexcept override { return tf_.transitioned(); }
  [[nodiscard]] AdaptiveTransition adaptiveTransition() const noexcept override {
    const StateTransition& t = tf_.lastTransition();
    return AdaptiveTransition{t.time, toString(t.from), toString(t.to), t.reason};
  }

 private:
  TrenchFinderBehavior& tf_;
};

}  // namespace trench_finder::core
