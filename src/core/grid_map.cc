// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/grid_map.h"

#include <algorithm>
#include <limits>

namespace trench_finder::core {
namespace {
constexpr std::uint16_t kMaxVisitCount = std::numeric_limits<std::uint16_t>::max();
}  // namespace

void FeatureMaps::init(const GridGeometry& geometry) {
  geometry_ = geometry;
  const auto n = static_cast<std::size_t>(geometry.cellCount());
  visits_.assign(n, 0);
  features_.assign(n, 0);
  visited_count_ = 0;
  feature_count_ = 0;
  ++version_;  // a new map: never equal to a version cached before init()
}

void FeatureMaps::clear() noexcept {
  if (visited_count_ == 0) return;  // F is within V: nothing to clear
  std::fill(visits_.begin(), visits_.end(), std::uint16_t{0});
  std::fill(features_.begin(), features_.end(), std::uint8_t{0});
  visited_count_ = 0;
  feature_count_ = 0;
  ++version_;
}

bool FeatureMaps::markVisited(const Cell& c) noexcept {
  if (!geometry_.contains(c)) return false;
  std::uint16_t& count = visits_[static_cast<std::size_t>(geometry_.index(c))];
  if (count == 0) {
    count = 1;
    ++visited_count_;
    ++version_;
    return true;
  }
  if (count < kMaxVisitCount) ++count;  // a repeat visit: the sets are unchanged
  return false;
}

bool FeatureMaps::markFeature(const Cell& c) noexcept {
  if (!geometry_.contains(c)) return false;
  const auto i = static_cast<std::size_t>(geometry_.index(c));
  if (features_[i] != 0) return false;
  if (visits_[i] == 0) {
    visits_[i] = 1;
    ++visited_count_;
  }
  features_[i] = 1;
  ++feature_count_;
  ++version_;
  return true;
}

bool FeatureMaps::visited(const Cell& c) const noexcept {
  return geometry_.contains(c) && visits_[static_cast<std::size_t>(geometry_.index(c))] != 0;
}

bool FeatureMaps::feature(const Cell& c) const noexcept {
  return geometry_.contains(c) && features_[static_cast<std::size_t>(geometry_.index(c))] != 0;
}

std::uint16_t FeatureMaps::visitCount(const Cell& c) const noexcept {
  return geometry_.contains(c) ? visits_[static_cast<std::size_t>(geometry_.index(c))]
                               : std::uint16_t{0};
}

void FeatureMaps::checkpoint(CheckpointArchive& a) noexcept {
  a.field(visits_);
  a.field(features_);
  a.bounded(visited_count_, 0, static_cast<int>(visits_.size()));
  a.bounded(feature_count_, 0, static_cast<int>(features_.size()));
  a.field(version_);
}

}  // namespace trench_finder::core
