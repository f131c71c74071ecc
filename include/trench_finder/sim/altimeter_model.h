// Copyright 2026 trench_finder developers. Apache-2.0.
//
// A narrow conical-beam sonar altimeter (Tritech ST500 class, paper Sec. IV):
// Z(k) = range to the nearest bottom inside the beam footprint + noise. The
// footprint at altitude h is a disc of radius h * tan(half_angle) around the
// point below the vehicle, sampled on rings. Gaussian noise; dropouts (no
// return: AltimeterSample::valid = false); outliers (a uniformly random
// range); nothing beyond max_range_m (a dropout); over land (no data) no
// return. Samples at sample_rate_hz. Seeded.
//
// measure(), from the TRUE state over the TRUE bottom:
//   h0 = depth(point below) - vehicle depth; footprint radius
//   rf = max(h0, 0) * tan(beam_half_angle_rad) (0 when the point below is land);
//   samples: the centre plus rings k = 1..footprint_rings of 6k points at
//   radius k / footprint_rings * rf (ring points fixed in the world frame,
//   the first on the +x axis); range = min over samples with data of
//   (depth - vehicle depth), i.e. the nearest bottom in the beam.
//   No sample with data (land)         -> valid = false, counters.no_bottom.
//   range > max_range_m                -> valid = false, counters.out_of_range.
//   range < 0 (vehicle below the bottom, grounded) is reported as it is (the
//   sensor processor rejects negative altitudes), with the same errors below.
//   Then: with dropout_probability     -> valid = false, counters.dropouts;
//   else with outlier_probability      -> uniform(0, max_range_m), counters.outliers;
//   else                               -> range + N(0, noise_sigma_m).
//   A valid range is reported in single precision (asReported()), as altimeter
//   telegrams and sensor_msgs/Range carry it, so that the ROS simulator node and
//   the headless runner feed the behavior identical numbers.
// counters.samples counts every measure() call; the three "no return"
// counters are disjoint, so invalid samples = dropouts + out_of_range + no_bottom.
// footprint_rings is clamped to [0, kMaxFootprintRings].
// Random stream: Random(seed, kRandomStream).
// Real-time safe: due(), measure() and trueRange() are allocation-free and noexcept.
#pragma once

#include <cstdint>

#include "trench_finder/core/samples.h"
#include "trench_finder/sim/bathymetry.h"
#include "trench_finder/sim/sim_random.h"
#include "trench_finder/sim/vehicle_model.h"

namespace trench_finder::sim {

struct AltimeterParams {
  double sample_rate_hz = 5.0;
  double beam_half_angle_rad = 0.052;  ///< ~3 deg (ST500-class narrow beam)
  double noise_sigma_m = 0.03;
  double dropout_probability = 0.0;
  double outlier_probability = 0.0;
  double max_range_m = 50.0;
  int footprint_rings = 2;  ///< 0 = the point below only
};

struct AltimeterCounters {
  std::uint64_t samples = 0;
  std::uint64_t dropouts = 0;
  std::uint64_t outliers = 0;
  std::uint64_t out_of_range = 0;  ///< nearest bottom beyond max_range_m
  std::uint64_t no_bottom = 0;     ///< no data in the footprint (land, off the grid)
};

class AltimeterModel {
 public:
  /// The Random stream id of this model (with the mission seed).
  static constexpr std::uint64_t kRandomStream = 0x616C74;  // "alt"
  static constexpr int kMaxFootprintRings = 16;

  AltimeterModel(const AltimeterParams& params, std::uint64_t seed) noexcept;
  /// True when a sample is due at `now`: the first call is due (time t0), then
  /// the first call at or after each t0 + k / sample_rate_hz (exact in ns, no
  /// drift; when a call is late the sample times it skipped are dropped, never
  /// bunched). A sample_rate_hz <= 1e-9 or non-finite is never due.
  [[nodiscard]] bool due(core::Time now) noexcept;
  /// A range as the sensor reports it: rounded to the nearest float32.
  [[nodiscard]] static double asReported(double range_m) noexcept;
  /// Measures from the TRUE state over the TRUE bottom.
  core::AltimeterSample measure(const Bathymetry& bottom, const VehicleState& truth,
                                core::Time now) noexcept;
  /// The noise-free range the beam would see (for tests and metrics): the
  /// nearest bottom in the footprint, NaN when no sample has data; not cut at max_range_m.
  [[nodiscard]] double trueRange(const Bathymetry& bottom,
                                 const VehicleState& truth) const noexcept;
  [[nodiscard]] const AltimeterCounters& counters() const noexcept { return counters_; }
  /// The mutable state: the random stream, the sample clock, the counters (sim_checkpoint.h).
  void checkpoint(core::CheckpointArchive& a) noexcept;

 private:
  [[nodiscard]] core::Time sampleTime(std::int64_t k) const noexcept;

  AltimeterParams p_;
  int rings_ = 0;
  double tan_half_angle_ = 0.0;
  Random rng_;
  bool started_ = false;
  core::Time start_;
  std::int64_t next_k_ = 0;  ///< index of the next due sample time
  AltimeterCounters counters_;
};

}  // namespace trench_finder::sim
