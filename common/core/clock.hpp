#pragma once
// Wall-clock durations as the processes, tools and benchmarks measure them: on the steady
// clock (it never jumps), in seconds as a double.
#include <chrono>

namespace tcf {

using SteadyClock = std::chrono::steady_clock;

/// Seconds from `start` to now on the steady clock.
inline double seconds_since(SteadyClock::time_point start) {
  return std::chrono::duration<double>(SteadyClock::now() - start).count();
}

}  // namespace tcf
