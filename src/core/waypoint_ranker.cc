// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/waypoint_ranker.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace trench_finder::core {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// NaN (a non-finite pose) becomes +inf so that the ordering stays a strict weak order.
double finiteOrInf(double x) noexcept { return std::isnan(x) ? kInf : x; }

/// The (2h+1)^2 distance-ring table of Fig. 12b: offsets sorted by Euclidean distance, then by
/// the angle clockwise from ahead; rank = position in that order; the centre (the vehicle's own
/// cell) gets -1.
std::vector<int> ringTable(int h) {
  struct Offset {
    int ahead;
    int right;
    std::int64_t d2;
    double angle;
  };
  const int side = 2 * h + 1;
  std::vector<Offset> offsets;
  offsets.reserve(static_cast<std::size_t>(side) * static_cast<std::size_t>(side));
  for (int ahead = -h; ahead <= h; ++ahead) {
    for (int right = -h; right <= h; ++right) {
      if (ahead == 0 && right == 0) continue;
      double angle = std::atan2(static_cast<double>(right), static_cast<double>(ahead));
      if (angle < 0.0) angle += kTwoPi;
      offsets.push_back(
          {ahead, right,
           static_cast<std::int64_t>(ahead) * ahead + static_cast<std::int64_t>(right) * right,
           angle});
    }
  }
  std::sort(offsets.begin(), offsets.end(), [](const Offset& a, const Offset& b) {
    if (a.d2 != b.d2) return a.d2 < b.d2;
    return a.angle < b.angle;  // distinct for distinct offsets at equal distance
  });
  std::vector<int> table(static_cast<std::size_t>(side) * static_cast<std::size_t>(side), -1);
  for (std::size_t k = 0; k < offsets.size(); ++k) {
    const int row = h - offsets[k].ahead;
    const int col = h + offsets[k].right;
    table[static_cast<std::size_t>(row) * static_cast<std::size_t>(side) +
          static_cast<std::size_t>(col)] = static_cast<int>(k);
  }
  return table;
}

}  // namespace

void WaypointRanker::init(const PlannerConfig& config, const GridGeometry& geometry) {
  config_ = config;
  geometry_ = geometry;
  const int h = std::max(0, config.lookup.half_width_cells);
  // Bounded so that side * side cannot overflow (no real table is that large).
  constexpr int kMaxTableHalfWidth = 46340;
  const auto side = static_cast<std::size_t>(2 * static_cast<std::int64_t>(h) + 1);
  if (!config.lookup.ranks.empty() && h <= kMaxTableHalfWidth &&
      config.lookup.ranks.size() == side * side) {
    half_width_ = h;
    table_ = config.lookup.ranks;
  } else {
    // Generated (or a table of the wrong size): offsets beyond the grid never occur, so the
    // half width is capped at the grid's size.
    half_width_ = std::min(h, std::max(geometry.cols(), geometry.rows()));
    table_ = ringTable(half_width_);
  }
  max_rank_ = -1;
  for (int r : table_) max_rank_ = std::max(max_rank_, r);
  scratch_.assign(static_cast<std::size_t>(geometry.cellCount()), RankedCandidate{});
}

WaypointRanker::View WaypointRanker::viewFrom(const Pose2& pose) const noexcept {
  View v;
  v.position_m = pose.position_m;
  v.heading_rad = pose.heading_rad;
  v.cos_heading = std::cos(pose.heading_rad);
  v.sin_heading = std::sin(pose.heading_rad);
  v.finite = std::isfinite(pose.position_m.x()) && std::isfinite(pose.position_m.y()) &&
             std::isfinite(pose.heading_rad);
  Cell c;
  if (geometry_.cellAt(pose.position_m, &c)) {
    v.col = static_cast<double>(c.col);
    v.row = static_cast<double>(c.row);
  } else {
    // Off the grid: the virtual cell the vehicle is in (doubles: no int overflow).
    const double cell = geometry_.cellSize_m();
    v.col = std::floor((pose.position_m.x() - geometry_.zone().west_m) / cell);
    v.row = std::floor((pose.position_m.y() - geometry_.zone().south_m) / cell);
  }
  return v;
}

double WaypointRanker::scoreAt(const Cell& cell, const Point2& centre_m, double distance_m,
                               const View& v) const noexcept {
  if (config_.method == RankingMethod::kCost) {
    const double turn = headingChange(v.heading_rad, bearing(v.position_m, centre_m));
    return finiteOrInf(config_.cost_alpha_per_m * distance_m + config_.cost_beta_per_rad * turn);
  }
  // LOOKUP. Off the table: after every table entry, by distance.
  const double off_table =
      finiteOrInf(static_cast<double>(max_rank_) + 1.0 + distance_m / geometry_.cellSize_m());
  if (table_.empty() || !v.finite) return off_table;
  const double dc = static_cast<double>(cell.col) - v.col;  // [cells] East
  const double dr = static_cast<double>(cell.row) - v.row;  // [cells] North
  double ahead = dr;
  double right = dc;
  if (config_.lookup.frame == LookupFrame::kVehicle) {
    ahead = std::round(dc * v.cos_heading + dr * v.sin_heading);
    right = std::round(dc * v.sin_heading - dr * v.cos_heading);
  }
  const auto h = static_cast<double>(half_width_);
  if (!(std::fabs(ahead) <= h) || !(std::fabs(right) <= h)) return off_table;
  const int row = half_width_ - static_cast<int>(ahead);
  const int col = half_width_ + static_cast<int>(right);
  const std::size_t i =
      static_cast<std::size_t>(row) * static_cast<std::size_t>(2 * half_width_ + 1) +
      static_cast<std::size_t>(col);
  if (i >= table_.size()) return off_table;
  const int rank = table_[i];
  return rank < 0 ? off_table : static_cast<double>(rank);
}

RankedCandidate WaypointRanker::evaluate(const Cell& cell, const View& v) const noexcept {
  RankedCandidate r;
  r.cell = cell;
  r.centre_m = geometry_.cellCentre(cell);
  r.distance_m = finiteOrInf((r.centre_m - v.position_m).norm());
  r.score = scoreAt(cell, r.centre_m, r.distance_m, v);
  return r;
}

bool WaypointRanker::before(const RankedCandidate& a, const RankedCandidate& b) const noexcept {
  if (a.score != b.score) return a.score < b.score;
  if (a.distance_m != b.distance_m) return a.distance_m < b.distance_m;
  return geometry_.index(a.cell) < geometry_.index(b.cell);
}

double WaypointRanker::score(const Cell& cell, const Pose2& pose) const noexcept {
  return evaluate(cell, viewFrom(pose)).score;
}

int WaypointRanker::rank(const CandidateSet& candidates, const Pose2& pose, RankedCandidate* out,
                         int capacity) noexcept {
  if (out == nullptr || capacity <= 0) return 0;
  const int n = std::min(candidates.size(), static_cast<int>(scratch_.size()));
  if (n <= 0) return 0;
  const View v = viewFrom(pose);
  for (int i = 0; i < n; ++i) {
    scratch_[static_cast<std::size_t>(i)] = evaluate(geometry_.cellOf(candidates.indexAt(i)), v);
  }
  const int k = std::min(capacity, n);
  const auto first = scratch_.begin();
  std::partial_sort(
      first, first + k, first + n,
      [this](const RankedCandidate& a, const RankedCandidate& b) { return before(a, b); });
  std::copy(first, first + k, out);
  return k;
}

bool WaypointRanker::best(const CandidateSet& candidates, const Pose2& pose,
                          RankedCandidate* out) noexcept {
  if (out == nullptr || candidates.empty()) return false;
  const View v = viewFrom(pose);
  RankedCandidate top = evaluate(geometry_.cellOf(candidates.indexAt(0)), v);
  for (int i = 1; i < candidates.size(); ++i) {
    const RankedCandidate c = evaluate(geometry_.cellOf(candidates.indexAt(i)), v);
    if (before(c, top)) top = c;
  }
  *out = top;
  return true;
}

}  // namespace trench_finder::core
