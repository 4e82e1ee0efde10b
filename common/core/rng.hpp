#pragma once
// The one seeded random generator type. Every random choice takes an Rng& passed in;
// there is no global generator, so the same seed gives the same result.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace tcf {

using Rng = std::mt19937_64;

/// Uniform integer in [lo, hi] (inclusive). Avoids std::uniform_int_distribution so that
/// results are identical across standard libraries.
inline int uniform_int(Rng& rng, int lo, int hi) {
  const auto span = static_cast<std::uint64_t>(hi - lo) + 1;
  return lo + static_cast<int>(rng() % span);
}

/// Uniform real in [0, 1), 53 random bits.
inline double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// Standard normal draw by Box-Muller from two uniform01 draws (portable, unlike
/// std::normal_distribution, whose algorithm differs between standard libraries).
inline double standard_normal(Rng& rng) {
  const double u = 1.0 - uniform01(rng);  // in (0, 1]: log(u) is finite
  const double v = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * v);
}

}  // namespace tcf
