#pragma once
// Fast uniform choice for the inner loops of the metaheuristics: Lemire's multiply-shift
// maps one 64-bit draw to [0, n) without a division. Deterministic for a given Rng state
// (mt19937_64 is fully specified), so same seed, same result on every platform.
#include <cstdint>

#include "common/core/rng.hpp"

namespace tcf::alloc {

__extension__ using Uint128 = unsigned __int128;

/// Uniform integer in [0, n), n >= 1 (bias below 2^-32 for the sizes used here).
inline int pick(Rng& rng, int n) {
  return static_cast<int>((static_cast<Uint128>(rng()) * static_cast<std::uint64_t>(n)) >> 64);
}

/// Two uniform integers in [0, n1) and [0, n2) from one draw, each from 32 of its bits;
/// 1 <= n1, n2 < 2^16 (bias below 2^-16).
inline void pick_two(Rng& rng, int n1, int n2, int& k1, int& k2) {
  const std::uint64_t r = rng();
  k1 = static_cast<int>(((r >> 32) * static_cast<std::uint64_t>(n1)) >> 32);
  k2 = static_cast<int>(((r & 0xffffffffu) * static_cast<std::uint64_t>(n2)) >> 32);
}

/// Uniform integer in [lo, hi], lo <= hi.
inline int pick_between(Rng& rng, int lo, int hi) { return lo + pick(rng, hi - lo + 1); }

}  // namespace tcf::alloc
