// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/sim/sim_random.h"

#include <cmath>

namespace trench_finder::sim {
namespace {

constexpr std::uint64_t kGoldenRatio = 0x9E3779B97F4A7C15ULL;

// splitmix64 (Steele, Lea, Flood 2014), the seeder recommended for xoshiro.
std::uint64_t splitmix64(std::uint64_t* x) noexcept {
  std::uint64_t z = (*x += kGoldenRatio);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

constexpr std::uint64_t rotl(std::uint64_t x, int k) noexcept { return (x << k) | (x >> (64 - k)); }

}  // namespace

Random::Random(std::uint64_t seed, std::uint64_t stream) noexcept {
  std::uint64_t x = seed ^ (stream * kGoldenRatio);
  for (auto& word : s_) word = splitmix64(&x);
  // splitmix64 is a bijection of a counter, so four consecutive outputs are
  // never all zero; the all-zero state (the one xoshiro cannot leave) cannot occur.
}

// xoshiro256** 1.0 (Blackman & Vigna 2018).
void Random::checkpoint(core::CheckpointArchive& a) noexcept {
  a.field(s_);
  a.field(has_spare_);
  a.field(spare_);
}

std::uint64_t Random::next() noexcept {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Random::uniform() noexcept {
  // The top 53 bits, scaled by 2^-53: every double of the form k / 2^53 in [0, 1).
  return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

double Random::uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform(); }

double Random::gaussian(double sigma) noexcept {
  if (has_spare_) {
    has_spare_ = false;
    return sigma * spare_;
  }
  // Box-Muller on u1 in (0, 1] (so log(u1) is finite) and u2 in [0, 1).
  const double u1 = 1.0 - uniform();
  const double u2 = uniform();
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * 3.14159265358979323846 * u2;
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return sigma * radius * std::cos(angle);
}

bool Random::bernoulli(double p) noexcept {
  // One draw whatever p is, so the stream stays aligned when a probability
  // changes, and a larger p is true on a superset of the draws of a smaller one.
  const double u = uniform();
  if (!(p > 0.0)) return false;  // also NaN
  if (p >= 1.0) return true;
  return u < p;
}

}  // namespace trench_finder::sim
