// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Predictive contour tracking (beyond the paper; `planner.tracking:
// predictive`). The paper's planner zig-zags between waypoint candidates,
// cell centre to cell centre, and runs ~65-70 m of path per 10 m of contour.
// This tracker instead estimates the contour's local line from the recent
// crossings and weaves across it, aiming each crossing at the next contour
// cell that the feature map does not hold yet.
//
// Line model (refitted at every detection, never per tick):
//   The last `history` consistent detections p_0 (oldest) .. p_m-1 (newest)
//   are fitted, in the frame of their principal axis (oriented so that the
//   newest point lies ahead of the oldest), by a weighted least-squares
//   y = a + b x + c x^2 (weights 0.7^age; c = 0 with fewer than 4 points).
//   The anchor P is the fit at the newest point's x, the tangent psi there,
//   the curvature kappa = 2c / (1 + slope^2)^1.5, clamped to 1 / kMinTrackRadiusM.
//   The predicted contour ahead is the arc of that curvature from P:
//   L(s) = P + s t for kappa = 0, else P + sin(kappa s)/kappa t + (1 - cos(kappa s))/kappa n,
//   with t the unit tangent and n its left normal.
//
// Aim (at every detection): walk L(s) for s from min_spacing_m to horizon_m in
// 1 m steps; the first cell not in the feature map whose centre lies within
// half a cell of L(s) (a cell of the one-cell strip the coverage metric judges)
// is the target, and the crossing point X is the L(s) nearest its centre. The
// aim point is X pushed `overshoot` to the far side of the line from the
// vehicle (the side is known from the detector's side of the threshold and
// which side of the line is deep, learnt from the crossings; before that,
// geometrically). The vehicle steers straight at the aim point; the crossing
// flips the detector's side before it gets there, and that detection sets
// the next aim. The overshoot adapts to what the detector needs: it is
// 1.5 x the running mean of the perpendicular distance past the line at
// which detections fire (gradient, dead band, filter lag and noise all show
// in it) + 2 m, within [overshoot_min_m, overshoot_max_m]; an aim reached
// without a detection raises it by half.
//
// Ends of tracking (active() turns false; the behavior falls back to the
// paper's candidate re-ranking, which re-acquires the line, or to search):
//  - lost: the vehicle ran lost_distance_m past the aim point with no crossing;
//  - mapped ahead: no unmapped contour cell within the horizon (a closed loop
//    is complete, or the stretch ahead was mapped before);
//  - zone edge: the crossing or the aim point would lie outside the zone;
//  - a detection farther than max_jump_m from the predicted line (another
//    contour, a junction) or from the newest point: the line restarts from it.
// A line needs two detections at least kMinTrackSpanM apart. A detection within half of
// min_spacing_m of the newest point is the same crossing again (the detector chattering
// where the track runs along the contour): it is counted, not fitted, and the aim stands.
//
// Hole filling. Two consecutive crossings of one line (at most kHoleChordCells cells
// apart) both lie on the contour, and so, near enough, does the chord between them: every
// cell whose centre lies within half a cell of that chord (the judged strip's rule) and that
// the feature map lacks is a hole, remembered with the chord point nearest its centre. When
// the behavior has nothing else to follow (startHole()), the vehicle heads for the nearest
// hole's point `overshoot` off the chord on its own side and, within kHoleArrivalM (6 m) of
// it, turns across to the point `overshoot` past the chord: it cuts across from where it comes
// instead of manoeuvring onto a perpendicular run-up. Only a detection near the hole ends that
// crossing (one elsewhere on the way is another stretch of contour, which the map keeps). A
// hole the crossing did not map (the contour clips a corner of the cell and the detection fell
// in the neighbour) is kept for kHoleRetries more crossings, taken only when the behavior has
// no candidate left (the time would otherwise go to searching for new features).
//
// init() is setup; everything else is real-time safe (fixed arrays, no allocation).
#pragma once

#include <array>
#include <cstdint>

#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/config.h"
#include "trench_finder/core/geometry.h"
#include "trench_finder/core/grid_geometry.h"
#include "trench_finder/core/grid_map.h"

namespace trench_finder::core {

constexpr int kMaxTrackHistory = 16;  ///< most detections a line fit can use
constexpr int kMaxTrackHoles = 256;   ///< skipped contour cells remembered for hole filling
/// [m] near enough a hole's approach point to turn across it (see Hole filling above)
constexpr double kHoleArrivalM = 6.0;
/// Crossings again at a hole whose crossing did not map it, once nothing else is left.
constexpr int kHoleRetries = 1;
constexpr double kMinTrackRadiusM = 15.0;  ///< tightest predicted curve [m]
constexpr double kMinTrackSpanM = 4.0;     ///< a line needs detections this far apart [m]
constexpr double kTrackStepM = 1.0;        ///< step of the walk along the predicted line [m]
/// Longest horizon validate() accepts [m]: bounds the walk to 200 steps per detection.
constexpr double kMaxTrackHorizonM = 200.0;

/// Why tracking is not active (last reason), for status and events.
enum class TrackEnd { kNone, kLost, kMappedAhead, kZoneEdge, kJump, kShallow };

[[nodiscard]] constexpr const char* toString(TrackEnd e) noexcept {
  switch (e) {
    case TrackEnd::kNone:
      return "none";
    case TrackEnd::kLost:
      return "lost";
    case TrackEnd::kMappedAhead:
      return "mapped_ahead";
    case TrackEnd::kZoneEdge:
      return "zone_edge";
    case TrackEnd::kJump:
      return "jump";
    case TrackEnd::kShallow:
      return "shallow";
  }
  return "unknown";
}

/// The fitted local contour line.
struct TrackLine {
  Point2 anchor_m{0.0, 0.0};     ///< fitted point at the newest detection
  double heading_rad = 0.0;      ///< tangent direction there (the direction of travel along it)
  double curvature_per_m = 0.0;  ///< signed, + = turning left
  /// The predicted contour point `s_m` along the line from the anchor.
  [[nodiscard]] Point2 at(double s_m) const noexcept;
  /// Unit left normal of the predicted line at `s_m`.
  [[nodiscard]] Point2 normalAt(double s_m) const noexcept;
};

struct ContourTrackerCounters {
  std::uint64_t lines_started = 0;      ///< lines restarted (first point, jumps)
  std::uint64_t aims = 0;               ///< crossings aimed at
  std::uint64_t tracked_crossings = 0;  ///< detections on a predicted line
  std::uint64_t lost = 0;
  std::uint64_t mapped_ahead = 0;
  std::uint64_t zone_edge = 0;
  std::uint64_t jumps = 0;
  std::uint64_t aims_overrun = 0;  ///< aim points reached without a crossing
  /// Detections within half of min_spacing_m of the newest point: the same crossing again
  /// (the detector chattering), not fitted and not re-aimed from.
  std::uint64_t repeat_detections = 0;
  std::uint64_t holes_found = 0;    ///< contour cells two consecutive crossings skipped
  std::uint64_t holes_dropped = 0;  ///< ... not remembered: the hole list was full
  std::uint64_t holes_visited = 0;  ///< hole crossings made (hole filling; each try)
  std::uint64_t holes_filled = 0;   ///< ... where that crossing mapped the cell
};

/// A contour cell the weave skipped: the chord between two consecutive crossings of one
/// line runs within half a cell of its centre, and neither crossing mapped it.
struct TrackHole {
  Cell cell{};
  Point2 point_m{0.0, 0.0};  ///< the chord's point nearest the cell's centre
  double heading_rad = 0.0;  ///< the chord's direction
  int tries = 0;             ///< crossings made at it that did not map it
};

class ContourTracker {
 public:
  /// Setup.
  void init(const PredictiveTrackingConfig& config, const GridGeometry& geometry) noexcept;
  /// Forgets every point (not the counters).
  void reset() noexcept;

  /// A detection at `point_m`, the vehicle at `pose` and the detector now on `side`
  /// (+1 above the threshold, i.e. deeper for a depth contour; -1 below). Refits the line
  /// and, when it can, sets the next aim. Returns true when the detection lay on the
  /// predicted line of an active track (a tracked crossing).
  bool onDetection(const Point2& point_m, const Pose2& pose, int side,
                   const FeatureMaps& maps) noexcept;
  /// Once per tick: checks the aim (reached, overrun, lost). Returns active().
  bool update(const Pose2& pose) noexcept;
  /// Tracking ends now (e.g. shallow water on the way).
  void stop(TrackEnd why) noexcept;
  /// Hole filling: when not active, takes the remembered hole nearest `pose` whose cell the
  /// feature map still lacks (with `retry`, holes crossed before without mapping them too),
  /// and crosses the chord there (from the vehicle's side, `overshoot` past it): active()
  /// again until the crossing is done. False when no such hole is left.
  bool startHole(const Pose2& pose, const FeatureMaps& maps, bool retry = false) noexcept;
  [[nodiscard]] bool fillingHole() const noexcept { return active_ && hole_; }
  /// Hole filling began (startHole() took a hole) and has not run out of holes yet.
  [[nodiscard]] bool fillingHoles() const noexcept { return hole_phase_; }
  [[nodiscard]] int holeCount() const noexcept { return hole_count_; }

  [[nodiscard]] bool active() const noexcept { return active_; }
  /// The point to steer at while active().
  [[nodiscard]] const Point2& aim() const noexcept { return aim_m_; }
  /// The crossing point the aim was built from, and the target cell.
  [[nodiscard]] const Point2& crossing() const noexcept { return crossing_m_; }
  [[nodiscard]] const Cell& targetCell() const noexcept { return target_cell_; }
  [[nodiscard]] const TrackLine& line() const noexcept { return line_; }
  [[nodiscard]] bool hasLine() const noexcept { return has_line_; }
  [[nodiscard]] int pointCount() const noexcept { return count_; }
  [[nodiscard]] double overshoot_m() const noexcept { return overshoot_m_; }
  [[nodiscard]] TrackEnd lastEnd() const noexcept { return last_end_; }
  [[nodiscard]] const ContourTrackerCounters& counters() const noexcept { return counters_; }
  /// The newest point of the line (valid when pointCount() > 0).
  [[nodiscard]] const Point2& newest() const noexcept;
  /// The point before the newest (valid when pointCount() > 1).
  [[nodiscard]] const Point2& previous() const noexcept;

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  void push(const Point2& p) noexcept;
  [[nodiscard]] const Point2& point(int age) const noexcept;  ///< age 0 = newest
  bool fit() noexcept;
  /// Distance from `p` to the predicted line (over s in [-horizon, horizon]).
  [[nodiscard]] double distanceToLine(const Point2& p) const noexcept;
  void plan(const Pose2& pose, int side, const FeatureMaps& maps) noexcept;
  void end(TrackEnd why) noexcept;
  /// The unmapped cells whose centres lie within half a cell of the chord between two
  /// consecutive crossings of one line.
  void recordChordHoles(const Point2& from_m, const Point2& to_m, const FeatureMaps& maps) noexcept;
  void addHole(const TrackHole& h) noexcept;
  void updateHole(const Pose2& pose) noexcept;
  /// The hole crossing is over: a hole it did not map is kept for one more try.
  void holeDone(const FeatureMaps* maps) noexcept;

  PredictiveTrackingConfig config_;
  GridGeometry geometry_;
  std::array<Point2, kMaxTrackHistory> points_{};
  int head_ = 0;   ///< index of the next write
  int count_ = 0;  ///< points held
  TrackLine line_;
  bool has_line_ = false;
  bool active_ = false;
  Point2 aim_m_{0.0, 0.0};
  Point2 aim_from_m_{0.0, 0.0};  ///< vehicle position when the aim was set
  Point2 crossing_m_{0.0, 0.0};
  double crossing_s_m_ = 0.0;  ///< arc position of the crossing on the line
  Cell target_cell_{};
  bool overrun_ = false;  ///< aim reached without a crossing: heading on
  Point2 overrun_dir_{1.0, 0.0};
  Point2 overrun_from_m_{0.0, 0.0};
  double overshoot_m_ = 0.0;
  double flip_mean_m_ = -1.0;  ///< running mean of the distance past the line at detection
  double deep_vote_ = 0.0;     ///< > 0: deep side on the left of the direction of travel
  TrackEnd last_end_ = TrackEnd::kNone;
  // Hole filling.
  std::array<TrackHole, kMaxTrackHoles> holes_{};
  int hole_count_ = 0;
  bool hole_ = false;           ///< the active aim is a hole crossing
  bool hole_phase_ = false;     ///< startHole() took a hole; the last call found one
  bool hole_approach_ = false;  ///< on the way to the approach point (else crossing)
  TrackHole hole_now_{};
  Point2 hole_from_m_{0.0, 0.0};  ///< approach point (start of the crossing)
  Point2 hole_to_m_{0.0, 0.0};    ///< end of the crossing, past the line
  double hole_budget_m_ = 0.0;    ///< path left for this hole
  Point2 last_pose_m_{0.0, 0.0};
  ContourTrackerCounters counters_;
};

}  // namespace trench_finder::core
