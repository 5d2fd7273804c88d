#pragma once
// Counter-based random numbers: every draw is a pure function of (seed, stream key, counter), so
// results do not depend on thread count, worker count or the order in which draws are made.
// Stream keys combine e.g. (ensemble member, particle ID, purpose). Mixing: SplitMix64 finaliser
// (Steele, Lea & Flood 2014), applied to a Weyl sequence of the key.
#include <cmath>
#include <cstdint>
#include <numbers>

namespace tonerdem {

enum class RngPurpose : std::uint64_t {
  placement = 1,
  radius = 2,
  orientation = 3,
  velocity = 4,
  roller_placement = 5,
  bootstrap = 0x626f6f74,  // "boot": the resampling of ensemble members
};

class CounterRng {
 public:
  CounterRng(std::uint64_t seed, std::uint64_t stream, RngPurpose purpose)
      : key_(mix(mix(seed ^ 0x9E3779B97F4A7C15ull) ^ stream) ^
             static_cast<std::uint64_t>(purpose)) {}

  std::uint64_t next_u64() { return mix(key_ + 0x9E3779B97F4A7C15ull * ++counter_); }
  /// Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal (Box-Muller; one of the pair is discarded to keep draws stateless).
  double normal() {
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::uint64_t key_;
  std::uint64_t counter_ = 0;
};

}  // namespace tonerdem
