// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Safety behavior: minimum altitude (shallow water, banks). When the judged
// altitude (below) falls below min_altitude_m it turns the vehicle away:
// it latches the reciprocal of the heading at the moment of triggering
// (the vehicle came from deeper water) and holds it until the altitude is
// back above min_altitude_release_m AND the heading has been held for
// turn_away_hold_s. The latched heading must lead to deeper water: from
// kTurnSettleS after latching on, the heading turns a further 90 degrees and
// is latched again (in a narrow bay the reciprocal can lead into shallower
// water) when
//  (a) the bottom is shallower than at the latch by kShallowerMarginM AND
//      still at its shallowest since the latch (within half that margin): it
//      is still shoaling. A bottom that shoaled while the vehicle turned (the
//      turn carries it a few metres further in) but is getting deeper again
//      is not (a): turning on from there would head back into the bank;
//  (b) the bottom is shallower by kShallowerMarginM than the deepest
//      reading since the turn settled: the heading first led deeper, now
//      shallower (a sill, or a bank met on the new heading); or
//  (c) there is no valid return (too shallow to measure).
// Inactive otherwise.
//
// The judged altitude: without the depth envelope (safety.depth_envelope
// false, the paper's constant depth) the filtered altitude. With it
// (depth_envelope.h) the vehicle rises over shoaling ground, so the reflex
// judges the altitude the vehicle would have at the envelope's shallowest
// depth, bottom_depth_m - safety.min_vehicle_depth_m: it triggers only where
// the vehicle cannot rise any further (the bottom shallower than
// min_vehicle_depth_m + min_altitude_m) and releases where the bottom is
// deeper than min_vehicle_depth_m + min_altitude_release_m; (a) and (b)
// compare bottom depths, which the vehicle's own depth changes do not move.
// Real-time safe.
//
// That is the escape of safety.escape: reciprocal (before the breadcrumbs; the
// paper's missions keep it). The default, safety.escape: retrace, steers back
// the way the vehicle came instead of a blind reciprocal:
//  - breadcrumbs (breadcrumbs.h): every tick with valid navigation and
//    altitude drops a crumb (position, measured bottom depth) once the vehicle
//    is safety.breadcrumb_spacing_m from the last one, in a ring of
//    safety.breadcrumb_count crumbs allocated at construction;
//  - trigger: the judged altitude below min_altitude_m (the judged altitude
//    here is bottom_depth_m minus the envelope's shallowest depth with the
//    envelope, else minus mission.vehicle_depth_m: the altitude at the
//    operating depth, which the last-resort rise below does not inflate), or
//    the vehicle's own filtered altitude below the critical altitude (below).
//    The target is the most recent crumb whose bottom was safely deep (judged
//    altitude >= min_altitude_release_m there; none: the deepest crumb);
//  - steering: pure pursuit back along the crumbs, newest to the target: the
//    heading is the bearing to the first crumb (walking back from the
//    newest) that is at least 2 x breadcrumb_spacing_m away and not passed
//    (the next older crumb is not nearer), so the vehicle
//    follows its own track, water it has already crossed, instead of cutting
//    a corner. Within that distance of the target, the next older safely
//    deep crumb becomes the target, else an older crumb deeper than it by
//    kShallowerMarginM; none: the heading is held with the reciprocal
//    escape's checks (a)-(b) above (a further 90 degrees while the bottom
//    keeps shoaling). No crumb at all: the reciprocal heading, so checked;
//  - speed: safety.escape_speed_fraction x cruise while the judged altitude is
//    below min_altitude_m or the heading is more than kEscapeTurningRad off
//    the commanded one (the simulated vehicle's turning radius is speed / max
//    yaw rate: half speed halves the turn's excursion), cruise otherwise;
//  - last resort: when the filtered altitude (the vehicle's own) falls below
//    safety.critical_altitude_fraction x min_altitude_m, or while there is no
//    valid altitude during an escape: speed 0 for kCriticalStopS (the heading
//    still turns to the crumbs), then on along them at the slow speed (a
//    vehicle that waited for the altitude to come back could wait for ever
//    over a flat shoal); from the first stop to the release the depth is
//    min(safety.min_vehicle_depth_m, mission.vehicle_depth_m). A new stop
//    needs the altitude kCriticalRearmM above the critical one first, or
//    kCriticalRearmM below the last stop's (noise about the threshold must
//    not re-stop the vehicle for ever);
//  - release: as above (judged >= min_altitude_release_m and held
//    turn_away_hold_s).
#pragma once

#include "trench_finder/core/behavior.h"
#include "trench_finder/core/breadcrumbs.h"
#include "trench_finder/core/checkpoint.h"
#include "trench_finder/core/config.h"

namespace trench_finder::core {

constexpr double kTurnSettleS = 20.0;      ///< [s] time for a turn before judging it
constexpr double kShallowerMarginM = 0.1;  ///< [m] shallower than at the latch by this: wrong way
/// [rad] retrace: the escape is slowed while the heading is further than this off its command
constexpr double kEscapeTurningRad = 0.25 * kPi;
/// [s] retrace: a last-resort stop lasts this long (rise 0.5 m at 0.3 m/s, turn to the crumbs)
constexpr double kCriticalStopS = 10.0;
/// Shoaling anticipation: the bottom depth is sampled every kShoalingSampleS and the rate
/// taken over the last kShoalingWindowS (kShoalingSamples samples).
constexpr double kShoalingSampleS = 1.0;
constexpr int kShoalingSamples = 11;
constexpr double kShoalingWindowS = kShoalingSampleS * (kShoalingSamples - 1);
/// [m] retrace: a new stop needs the altitude this far above the critical one first, or this
/// far below the last stop's (more than the filtered altitude's noise)
constexpr double kCriticalRearmM = 0.2;

class MinAltitudeBehavior final : public Behavior {
 public:
  /// Setup: allocates the breadcrumb ring (safety.breadcrumb_count crumbs).
  MinAltitudeBehavior(const SafetyConfig& safety, const MissionConfig& mission)
      : safety_(safety),
        speed_mps_(mission.cruise_speed_mps),
        depth_m_(mission.vehicle_depth_m),
        crumbs_(safety.escape == EscapeMode::kRetrace ? safety.breadcrumb_count : 1,
                safety.breadcrumb_spacing_m) {}

  [[nodiscard]] const char* name() const noexcept override { return "min_altitude"; }
  std::optional<Command> tick(const Blackboard& board) noexcept override;

  [[nodiscard]] bool engaged() const noexcept { return engaged_; }
  [[nodiscard]] std::uint64_t triggerCount() const noexcept { return triggers_; }
  /// Latched headings given up because the bottom kept getting shallower.
  [[nodiscard]] std::uint64_t escalationCount() const noexcept { return escalations_; }
  /// Last-resort stops (the filtered altitude below the critical altitude; retrace only).
  [[nodiscard]] std::uint64_t criticalCount() const noexcept { return critical_stops_; }
  /// Retrace: in the last-resort stop now.
  [[nodiscard]] bool critical() const noexcept { return critical_; }
  /// Retrace: steering back along the breadcrumbs now (false: holding a heading).
  [[nodiscard]] bool retracing() const noexcept { return engaged_ && has_target_; }
  /// Retrace: the crumb steered at (meaningful while retracing()).
  [[nodiscard]] std::uint64_t cursorSeq() const noexcept { return cursor_; }
  /// Retrace: the safely deep crumb steered back to (meaningful while retracing()).
  [[nodiscard]] std::uint64_t targetSeq() const noexcept { return target_; }
  [[nodiscard]] const Breadcrumbs& breadcrumbs() const noexcept { return crumbs_; }
  /// [m/s] How fast the bottom has been getting shallower over the last kShoalingWindowS
  /// (0 while it deepens, or before the window has filled).
  [[nodiscard]] double shoalingRate_mps() const noexcept { return shoaling_rate_mps_; }
  /// Triggers that the anticipation brought forward (the judged altitude itself was still at
  /// or above the minimum).
  [[nodiscard]] std::uint64_t anticipatedCount() const noexcept { return anticipated_; }
  /// [m] The altitude the reflex judges on `board` (see above); meaningful when altitude_valid.
  [[nodiscard]] double judgedAltitude_m(const Blackboard& board) const noexcept {
    if (safety_.escape == EscapeMode::kRetrace) {
      return board.bottom_depth_m -
             (safety_.depth_envelope ? safety_.min_vehicle_depth_m : depth_m_);
    }
    return safety_.depth_envelope ? board.bottom_depth_m - safety_.min_vehicle_depth_m
                                  : board.filtered_altitude_m;
  }

  /// The mutable state, for checkpoints (core/checkpoint.h).
  void checkpoint(CheckpointArchive& a) noexcept;

 private:
  SafetyConfig safety_;
  double speed_mps_;
  double depth_m_;
  bool engaged_ = false;
  double heading_rad_ = 0.0;
  Time engaged_at_;
  std::uint64_t triggers_ = 0;
  std::uint64_t escalations_ = 0;
  Time latched_at_;
  double altitude_at_latch_m_ = 0.0;
  double min_since_latch_m_ = 0.0;    ///< shallowest filtered altitude since the latch
  double peak_since_settle_m_ = 0.0;  ///< deepest since the turn settled (valid if has_peak_)
  bool has_peak_ = false;
  // Retrace.
  Breadcrumbs crumbs_;
  bool has_target_ = false;
  std::uint64_t cursor_ = 0;      ///< crumb steered at
  std::uint64_t target_ = 0;      ///< safely deep crumb to get back to
  bool critical_ = false;         ///< last-resort stop
  bool rising_ = false;           ///< at the shallowest depth until released
  bool critical_armed_ = true;    ///< a new stop may start on the critical altitude
  double stop_altitude_m_ = 0.0;  ///< filtered altitude at the last stop
  Time critical_at_;
  std::uint64_t critical_stops_ = 0;
  // Shoaling anticipation (safety.shoaling_lookahead_s): the bottom depth once per
  // kShoalingSampleS over the last kShoalingWindowS, a fixed ring.
  std::array<double, kShoalingSamples> bottom_ring_m_{};
  int ring_size_ = 0;
  int ring_next_ = 0;
  Time last_ring_sample_;
  double shoaling_rate_mps_ = 0.0;
  std::uint64_t anticipated_ = 0;

  void updateShoaling(const Blackboard& board) noexcept;
  /// True when the reflex should act on `judged_m` now: below the minimum, or below it within
  /// the shoaling lookahead at the present shoaling rate.
  bool low(const Blackboard& board, double judged_m) noexcept;

  void latch(const Blackboard& board) noexcept;
  std::optional<Command> tickReciprocal(const Blackboard& board) noexcept;
  std::optional<Command> tickRetrace(const Blackboard& board) noexcept;
  void engageRetrace(const Blackboard& board) noexcept;
  void steerRetrace(const Blackboard& board) noexcept;
  void escalateIfShoaling(const Blackboard& board, double judged_m) noexcept;
  [[nodiscard]] double safeBottomDepth_m() const noexcept {
    return (safety_.depth_envelope ? safety_.min_vehicle_depth_m : depth_m_) +
           safety_.min_altitude_release_m;
  }
};

}  // namespace trench_finder::core
