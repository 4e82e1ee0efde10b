#pragma once
// The one seeded random generator type. Every random choice takes an Rng& passed in;
// there is no global generator, so the same seed gives the same result.
#include <cstdint>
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

}  // namespace tcf
