// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The simulator's random numbers: a seeded 64-bit generator (splitmix64
// seeding xoshiro256**) with its own uniform and Gaussian draws, so a seed
// gives the same stream on every compiler and standard library. Each model
// owns its own stream, derived from the mission seed and a stream id, so
// that adding a draw in one model does not shift the others.
//
// Seeding: the four state words are consecutive splitmix64 outputs from
// x = seed ^ (stream * 0x9E3779B97F4A7C15). uniform() takes the top 53 bits
// of next() (k / 2^53, so [0, 1) exactly). gaussian() is Box-Muller on
// (1 - u1, u2) and caches the second value of each pair (a pair costs two
// uniforms). bernoulli(p) always consumes exactly one uniform: p <= 0 (or NaN)
// is never true, p >= 1 always. All draws are allocation-free and noexcept.
#pragma once

#include <array>
#include <cstdint>

#include "trench_finder/core/checkpoint.h"

namespace trench_finder::sim {

class Random {
 public:
  explicit Random(std::uint64_t seed = 1, std::uint64_t stream = 0) noexcept;
  std::uint64_t next() noexcept;
  double uniform() noexcept;                      ///< [0, 1)
  double uniform(double lo, double hi) noexcept;  ///< [lo, hi)
  double gaussian(double sigma = 1.0) noexcept;   ///< N(0, sigma^2), Box-Muller
  bool bernoulli(double p) noexcept;              ///< true with probability p
  /// The generator's state and the cached Gaussian (sim_checkpoint.h).
  void checkpoint(core::CheckpointArchive& a) noexcept;

 private:
  std::array<std::uint64_t, 4> s_{};
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace trench_finder::sim
