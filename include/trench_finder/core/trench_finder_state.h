// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The eight internal states of the trench_finder adaptive behavior
// (paper Sec. V, Fig. 13) and the sub-phases of its search state.
#pragma once

namespace trench_finder::core {

enum class TrenchFinderState {
  kInitialize,
  kDelay,
  kTransit,
  kSurvey,
  kSearch,
  kFollow,
  kWaypoint,
  kBoundary,
};
constexpr int kTrenchFinderStateCount = 8;

/// Search is either the mission's first search (the configured pattern at
/// the search origin), or the seek-new-features rule: go to the centre of the
/// largest unmapped region, run the pattern there over the region's radius,
/// then the next largest region; kExhausted when no region is left. With
/// `search.seek: ends_first` the rule first goes past each open end of the
/// feature map and spirals there (kToFeatureEnd, kFeatureEndPattern).
enum class SearchPhase {
  kNone,
  kInitialPattern,
  kToRegion,
  kRegionPattern,
  kExhausted,
  kToFeatureEnd,
  kFeatureEndPattern,
};

constexpr const char* toString(TrenchFinderState s) noexcept {
  switch (s) {
    case TrenchFinderState::kInitialize:
      return "initialize";
    case TrenchFinderState::kDelay:
      return "delay";
    case TrenchFinderState::kTransit:
      return "transit";
    case TrenchFinderState::kSurvey:
      return "survey";
    case TrenchFinderState::kSearch:
      return "search";
    case TrenchFinderState::kFollow:
      return "follow";
    case TrenchFinderState::kWaypoint:
      return "waypoint";
    case TrenchFinderState::kBoundary:
      return "boundary";
  }
  return "unknown";
}

constexpr const char* toString(SearchPhase p) noexcept {
  switch (p) {
    case SearchPhase::kNone:
      return "none";
    case SearchPhase::kInitialPattern:
      return "initial_pattern";
    case SearchPhase::kToRegion:
      return "to_region";
    case SearchPhase::kRegionPattern:
      return "region_pattern";
    case SearchPhase::kExhausted:
      return "exhausted";
    case SearchPhase::kToFeatureEnd:
      return "to_feature_end";
    case SearchPhase::kFeatureEndPattern:
      return "feature_end_pattern";
  }
  return "unknown";
}

}  // namespace trench_finder::core
