// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/contour_tracker.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "checkpoint_fields.h"

namespace trench_finder::core {

namespace {
constexpr double kFitDecay = 0.7;       // weight of a point one detection older
constexpr double kFlipMeanAlpha = 0.3;  // running mean of the flip distance
constexpr double kOvershootGain = 1.5;
constexpr double kOvershootMarginM = 3.0;
constexpr double kOverrunRaise = 1.5;
constexpr double kOverrunLead = 0.5;       // overrun course: across the line, this much forward
constexpr double kHoleBudgetFactor = 2.0;  // path allowed for a hole: 2 x distance + 80 m
constexpr double kHoleBudgetM = 80.0;
constexpr double kHoleCaptureCells = 1.5;  // a hole crossing's detection lies this near it
// Consecutive crossings this near [cells]: holes on the chord between them.
constexpr double kHoleChordCells = 4.0;
// A detection nearer the newest point than this fraction of min_spacing_m repeats it.
constexpr double kRepeatFraction = 0.5;
constexpr double kStaleFactor = 3.0;  // newest point farther than this x horizon: restart

Point2 unit(double heading_rad) noexcept { return {std::cos(heading_rad), std::sin(heading_rad)}; }
Point2 leftOf(const Point2& v) noexcept { return {-v.y(), v.x()}; }
}  // namespace

Point2 TrackLine::at(double s_m) const noexcept {
  const Point2 t = unit(heading_rad);
  const Point2 n = leftOf(t);
  const double k = curvature_per_m;
  if (std::fabs(k * s_m) < 1e-9) return anchor_m + s_m * t;
  return anchor_m + (std::sin(k * s_m) / k) * t + ((1.0 - std::cos(k * s_m)) / k) * n;
}

Point2 TrackLine::normalAt(double s_m) const noexcept {
  return leftOf(unit(heading_rad + curvature_per_m * s_m));
}

void ContourTracker::init(const PredictiveTrackingConfig& config,
                          const GridGeometry& geometry) noexcept {
  config_ = config;
  config_.history = std::clamp(config_.history, 2, kMaxTrackHistory);
  geometry_ = geometry;
  counters_ = {};
  hole_count_ = 0;
  hole_phase_ = false;
  flip_mean_m_ = -1.0;
  overshoot_m_ = config_.overshoot_min_m;
  reset();
}

void ContourTracker::reset() noexcept {
  head_ = 0;
  count_ = 0;
  has_line_ = false;
  active_ = false;
  overrun_ = false;
  hole_ = false;
  deep_vote_ = 0.0;
}

void ContourTracker::push(const Point2& p) noexcept {
  points_[static_cast<std::size_t>(head_)] = p;
  head_ = (head_ + 1) % config_.history;
  count_ = std::min(count_ + 1, config_.history);
}

const Point2& ContourTracker::point(int age) const noexcept {
  const int i = ((head_ - 1 - age) % config_.history + config_.history) % config_.history;
  return points_[static_cast<std::size_t>(i)];
}

const Point2& ContourTracker::newest() const noexcept { return point(0); }
const Point2& ContourTracker::previous() const noexcept { return point(1); }

bool ContourTracker::fit() noexcept {
  has_line_ = false;
  if (count_ < 2) return false;
  const Point2& newest_p = point(0);
  const Point2& oldest_p = point(count_ - 1);
  if ((newest_p - oldest_p).norm() < kMinTrackSpanM) return false;
  // Principal axis of the weighted points, oriented oldest -> newest.
  double wsum = 0.0;
  Point2 mean{0.0, 0.0};
  double w = 1.0;
  for (int age = 0; age < count_; ++age, w *= kFitDecay) {
    mean += w * point(age);
    wsum += w;
  }
  mean /= wsum;
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  w = 1.0;
  for (int age = 0; age < count_; ++age, w *= kFitDecay) {
    const Point2 d = point(age) - mean;
    cov += w * d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  Point2 axis = eig.eigenvectors().col(1);  // largest eigenvalue
  if (axis.dot(newest_p - oldest_p) < 0.0) axis = -axis;
  const Point2 normal = leftOf(axis);
  // Weighted least squares y = a + b x (+ c x^2) in that frame.
  const bool quadratic = count_ >= 4;
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  w = 1.0;
  for (int age = 0; age < count_; ++age, w *= kFitDecay) {
    const Point2 d = point(age) - mean;
    const double x = d.dot(axis);
    const double y = d.dot(normal);
    const Eigen::Vector3d row(1.0, x, quadratic ? x * x : 0.0);
    ata += w * row * row.transpose();
    atb += w * row * y;
  }
  if (!quadratic) ata(2, 2) = 1.0;
  const Eigen::Vector3d coef = ata.ldlt().solve(atb);
  if (!coef.allFinite()) return false;
  const double xn = (newest_p - mean).dot(axis);
  const double yn = coef(0) + coef(1) * xn + coef(2) * xn * xn;
  const double slope = coef(1) + 2.0 * coef(2) * xn;
  double kappa = 2.0 * coef(2) / std::pow(1.0 + slope * slope, 1.5);
  kappa = std::clamp(kappa, -1.0 / kMinTrackRadiusM, 1.0 / kMinTrackRadiusM);
  line_.anchor_m = mean + xn * axis + yn * normal;
  line_.heading_rad = wrapAngle(std::atan2(axis.y(), axis.x()) + std::atan(slope));
  line_.curvature_per_m = kappa;
  has_line_ = line_.anchor_m.allFinite() && std::isfinite(line_.heading_rad);
  return has_line_;
}

double ContourTracker::distanceToLine(const Point2& p) const noexcept {
  double best = (p - line_.at(0.0)).norm();
  for (double s = -config_.horizon_m; s <= config_.horizon_m; s += kTrackStepM) {
    best = std::min(best, (p - line_.at(s)).norm());
  }
  return best;
}

bool ContourTracker::onDetection(const Point2& point_m, const Pose2& pose, int side,
                                 const FeatureMaps& maps) noexcept {
  if (hole_) {
    // A hole crossing: the detection maps (or not) the hole; the line is not refitted
    // from it, and the next hole (if any) is taken on the next update(). A detection on the
    // way to the approach point, or elsewhere than at the hole, is some other stretch of
    // the contour (the map keeps it): the hole is still to be crossed.
    if (hole_approach_ ||
        (point_m - hole_now_.point_m).norm() > kHoleCaptureCells * geometry_.cellSize_m()) {
      return false;
    }
    ++counters_.holes_visited;
    if (maps.feature(hole_now_.cell)) ++counters_.holes_filled;
    holeDone(&maps);
    hole_ = false;
    active_ = false;
    last_end_ = TrackEnd::kNone;
    return false;
  }
  if (count_ > 0 && (point_m - point(0)).norm() < kRepeatFraction * config_.min_spacing_m) {
    // The same crossing again: the detector chattering about the threshold where the track
    // runs along the contour (noise, a shallow slope). A point a metre or two from the
    // newest would tilt the fit's axis and curvature at random, and re-aiming from it would
    // turn the vehicle back over the line it has just crossed; the aim set at the crossing
    // stands.
    ++counters_.repeat_detections;
    return false;
  }
  bool on_line = false;
  if (has_line_) {
    const bool stale = (point_m - point(0)).norm() > kStaleFactor * config_.horizon_m;
    if (stale || distanceToLine(point_m) > config_.max_jump_m) {
      ++counters_.jumps;
      const bool was_active = active_;
      reset();
      if (was_active) last_end_ = TrackEnd::kJump;
    } else {
      on_line = active_;
      // How far past the line the detector fired: the vehicle is past the crossing.
      const double past_m = std::fabs((pose.position_m - point_m).dot(line_.normalAt(0.0)));
      flip_mean_m_ =
          flip_mean_m_ < 0.0 ? past_m : flip_mean_m_ + kFlipMeanAlpha * (past_m - flip_mean_m_);
    }
  } else if (count_ > 0 && (point_m - point(0)).norm() > config_.max_jump_m) {
    reset();  // the lone point was elsewhere: start over from this one
  }
  if (count_ == 0) ++counters_.lines_started;
  // Both crossings lie on the contour: so does, near enough, the chord between them.
  if (count_ > 0) recordChordHoles(point(0), point_m, maps);
  push(point_m);
  if (!fit()) {
    active_ = false;
    return false;
  }
  if (on_line) ++counters_.tracked_crossings;
  // Which side of the direction of travel is deep: the vehicle moves into the side the
  // detector now reports. Decays so that a reversed direction of travel wins quickly.
  if (side != 0) {
    const double lateral = unit(pose.heading_rad).dot(line_.normalAt(0.0));
    deep_vote_ = 0.5 * deep_vote_ + static_cast<double>(side) * lateral;
  }
  if (flip_mean_m_ >= 0.0) {
    overshoot_m_ = std::clamp(kOvershootGain * flip_mean_m_ + kOvershootMarginM,
                              config_.overshoot_min_m, config_.overshoot_max_m);
  }
  plan(pose, side, maps);
  return on_line;
}

void ContourTracker::plan(const Pose2& pose, int side, const FeatureMaps& maps) noexcept {
  const double half_cell = 0.5 * geometry_.cellSize_m();
  const Box2& zone = geometry_.zone();
  // The first unmapped strip cell ahead, and the line point nearest its centre.
  bool found = false;
  Cell target{};
  double best_d = 0.0;
  double best_s = 0.0;
  for (double s = config_.min_spacing_m; s <= config_.horizon_m + 1e-9; s += kTrackStepM) {
    const Point2 p = line_.at(s);
    if (found) {
      const double d = (geometry_.cellCentre(target) - p).norm();
      if (d >= best_d) break;  // moving away from the target's centre
      best_d = d;
      best_s = s;
      continue;
    }
    if (!zone.contains(p)) {
      end(TrackEnd::kZoneEdge);
      ++counters_.zone_edge;
      return;
    }
    Cell c;
    if (!geometry_.cellAt(p, &c)) continue;
    for (int dr = -1; dr <= 1 && !found; ++dr) {
      for (int dc = -1; dc <= 1 && !found; ++dc) {
        const Cell n{c.col + dc, c.row + dr};
        if (!geometry_.contains(n) || maps.feature(n)) continue;
        const double d = (geometry_.cellCentre(n) - p).norm();
        if (d <= half_cell) {
          found = true;
          target = n;
          best_d = d;
          best_s = s;
        }
      }
    }
  }
  if (!found) {
    end(TrackEnd::kMappedAhead);
    ++counters_.mapped_ahead;
    return;
  }
  const Point2 crossing = line_.at(best_s);
  const Point2 n = line_.normalAt(best_s);
  // The vehicle's side of the line: from the detector once the deep side is known.
  double vehicle_side = 0.0;
  if (side != 0 && deep_vote_ != 0.0) {
    vehicle_side = static_cast<double>(side) * (deep_vote_ > 0.0 ? 1.0 : -1.0);
  } else {
    vehicle_side = (pose.position_m - line_.anchor_m).dot(line_.normalAt(0.0)) >= 0.0 ? 1.0 : -1.0;
  }
  Point2 aim = crossing - vehicle_side * overshoot_m_ * n;
  if (!zone.contains(aim)) {
    // Keep the crossing; shorten the overshoot to stay inside the zone.
    double lo = 0.0;
    double hi = overshoot_m_;
    for (int i = 0; i < 12; ++i) {
      const double mid = 0.5 * (lo + hi);
      (zone.contains(crossing - vehicle_side * mid * n) ? lo : hi) = mid;
    }
    if (lo < 0.5 * config_.overshoot_min_m) {
      end(TrackEnd::kZoneEdge);
      ++counters_.zone_edge;
      return;
    }
    aim = crossing - vehicle_side * lo * n;
  }
  crossing_m_ = crossing;
  crossing_s_m_ = best_s;
  aim_m_ = aim;
  aim_from_m_ = pose.position_m;
  target_cell_ = target;
  overrun_ = false;
  active_ = true;
  ++counters_.aims;
}

bool ContourTracker::update(const Pose2& pose) noexcept {
  const double step_m = (pose.position_m - last_pose_m_).norm();
  last_pose_m_ = pose.position_m;
  if (!active_) return false;
  if (hole_) {
    hole_budget_m_ -= step_m;
    updateHole(pose);
    return active_;
  }
  if (!overrun_) {
    const Point2 leg = aim_m_ - aim_from_m_;
    const double len = leg.norm();
    if (len < 1e-6 || (pose.position_m - aim_from_m_).dot(leg) >= len * len) {
      // At the aim point and no crossing yet: the line lies further; hold the course.
      // Cross it the short way: towards the far side, a little forward along the line.
      overrun_ = true;
      const Point2 across = aim_m_ - crossing_m_;
      const Point2 along = unit(line_.heading_rad + line_.curvature_per_m * crossing_s_m_);
      const Point2 dir = across.norm() > 1e-6 ? Point2(across.normalized() + kOverrunLead * along)
                                              : Point2(leg / std::max(len, 1e-6));
      overrun_dir_ = dir.norm() > 1e-9 ? Point2(dir.normalized()) : unit(pose.heading_rad);
      overrun_from_m_ = pose.position_m;
      ++counters_.aims_overrun;
      overshoot_m_ = std::min(overshoot_m_ * kOverrunRaise, config_.overshoot_max_m);
    }
  }
  if (overrun_) {
    if ((pose.position_m - overrun_from_m_).dot(overrun_dir_) >= config_.lost_distance_m) {
      end(TrackEnd::kLost);
      ++counters_.lost;
      return false;
    }
    aim_m_ = pose.position_m + config_.lost_distance_m * overrun_dir_;
  }
  return active_;
}

void ContourTracker::stop(TrackEnd why) noexcept {
  if (hole_ && active_) ++counters_.holes_visited;  // given up: it counts as tried
  if (active_) end(why);
  hole_ = false;
}

void ContourTracker::addHole(const TrackHole& h) noexcept {
  for (int i = 0; i < hole_count_; ++i) {
    if (holes_[static_cast<std::size_t>(i)].cell == h.cell) return;
  }
  ++counters_.holes_found;
  if (hole_count_ >= kMaxTrackHoles) {
    ++counters_.holes_dropped;
    return;
  }
  holes_[static_cast<std::size_t>(hole_count_++)] = h;
}

void ContourTracker::recordChordHoles(const Point2& from_m, const Point2& to_m,
                                      const FeatureMaps& maps) noexcept {
  const Point2 chord = to_m - from_m;
  const double len = chord.norm();
  const double cell = geometry_.cellSize_m();
  if (len < 1e-6 || len > kHoleChordCells * cell) return;
  const Point2 t = chord / len;
  const double half_cell = 0.5 * cell;
  Cell a;
  Cell b;
  if (!geometry_.cellAt(from_m, &a) || !geometry_.cellAt(to_m, &b)) return;
  // Every cell within half a cell of the chord lies in the box of its end cells, one cell
  // wider; each is judged once.
  for (int row = std::min(a.row, b.row) - 1; row <= std::max(a.row, b.row) + 1; ++row) {
    for (int col = std::min(a.col, b.col) - 1; col <= std::max(a.col, b.col) + 1; ++col) {
      const Cell n{col, row};
      if (!geometry_.contains(n) || maps.feature(n)) continue;
      // The judged strip's rule on the chord: the centre within half a cell of it.
      const Point2 centre = geometry_.cellCentre(n);
      const double u = std::clamp((centre - from_m).dot(t), 0.0, len);
      const Point2 q = from_m + u * t;
      if ((centre - q).norm() > half_cell) continue;
      addHole(TrackHole{n, q, std::atan2(t.y(), t.x())});
    }
  }
}

bool ContourTracker::startHole(const Pose2& pose, const FeatureMaps& maps, bool retry) noexcept {
  if (active_) return false;
  // Drop the holes mapped since; take the nearest of the rest (each is tried once).
  int best = -1;
  double best_d = 0.0;
  for (int i = 0; i < hole_count_;) {
    const TrackHole& h = holes_[static_cast<std::size_t>(i)];
    if (maps.feature(h.cell)) {
      holes_[static_cast<std::size_t>(i)] = holes_[static_cast<std::size_t>(--hole_count_)];
      continue;
    }
    if (h.tries > 0 && !retry) {
      ++i;
      continue;
    }
    const double d = (h.point_m - pose.position_m).norm();
    if (best < 0 || d < best_d) {
      best = i;
      best_d = d;
    }
    ++i;
  }
  if (best < 0) {
    hole_phase_ = false;
    return false;
  }
  hole_phase_ = true;
  hole_now_ = holes_[static_cast<std::size_t>(best)];
  holes_[static_cast<std::size_t>(best)] = holes_[static_cast<std::size_t>(--hole_count_)];
  const Point2 n = leftOf(unit(hole_now_.heading_rad));
  const double side = (pose.position_m - hole_now_.point_m).dot(n) >= 0.0 ? 1.0 : -1.0;
  const double o = std::max(overshoot_m_, config_.overshoot_min_m);
  hole_from_m_ = hole_now_.point_m + side * o * n;
  hole_to_m_ = hole_now_.point_m - side * o * n;
  hole_budget_m_ = kHoleBudgetFactor * best_d + kHoleBudgetM;
  last_pose_m_ = pose.position_m;
  hole_ = true;
  hole_approach_ = true;
  active_ = true;
  overrun_ = false;
  aim_m_ = hole_from_m_;
  crossing_m_ = hole_now_.point_m;
  target_cell_ = hole_now_.cell;
  return true;
}

void ContourTracker::holeDone(const FeatureMaps* maps) noexcept {
  if (maps != nullptr && maps->feature(hole_now_.cell)) return;
  TrackHole again = hole_now_;
  ++again.tries;
  if (again.tries <= kHoleRetries && hole_count_ < kMaxTrackHoles) {
    holes_[static_cast<std::size_t>(hole_count_++)] = again;
  }
}

void ContourTracker::updateHole(const Pose2& pose) noexcept {
  if (hole_budget_m_ <= 0.0) {  // not reached in a sensible path: give it up
    ++counters_.holes_visited;
    holeDone(nullptr);
    hole_ = false;
    end(TrackEnd::kLost);
    return;
  }
  if (hole_approach_) {
    if ((pose.position_m - hole_from_m_).norm() <= kHoleArrivalM) {
      hole_approach_ = false;
      aim_from_m_ = pose.position_m;
    } else {
      aim_m_ = hole_from_m_;
      return;
    }
  }
  const Point2 leg = hole_to_m_ - aim_from_m_;
  const double len = leg.norm();
  if (len < 1e-6 || (pose.position_m - aim_from_m_).dot(leg) >= len * len) {
    ++counters_.holes_visited;  // crossed without a detection: no contour there
    holeDone(nullptr);
    hole_ = false;
    end(TrackEnd::kNone);
    return;
  }
  aim_m_ = hole_to_m_;
}

void ContourTracker::end(TrackEnd why) noexcept {
  active_ = false;
  overrun_ = false;
  last_end_ = why;
}

void ContourTracker::checkpoint(CheckpointArchive& a) noexcept {
  a.field(points_);
  a.bounded(head_, 0, kMaxTrackHistory - 1);
  a.bounded(count_, 0, kMaxTrackHistory);
  a.field(line_);
  a.field(has_line_);
  a.field(active_);
  a.field(aim_m_);
  a.field(aim_from_m_);
  a.field(crossing_m_);
  a.field(crossing_s_m_);
  a.field(target_cell_);
  a.field(overrun_);
  a.field(overrun_dir_);
  a.field(overrun_from_m_);
  a.field(overshoot_m_);
  a.field(flip_mean_m_);
  a.field(deep_vote_);
  a.enumeration(last_end_, 6);
  a.field(holes_);
  a.bounded(hole_count_, 0, kMaxTrackHoles);
  a.field(hole_);
  a.field(hole_phase_);
  a.field(hole_approach_);
  a.field(hole_now_);
  a.field(hole_from_m_);
  a.field(hole_to_m_);
  a.field(hole_budget_m_);
  a.field(last_pose_m_);
  a.field(counters_);
}

}  // namespace trench_finder::core
