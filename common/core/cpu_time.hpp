#pragma once
// CPU time of this process or thread (Linux clock_gettime): on a shared machine a benchmark's
// wall-clock figures overstate its own time, so benchmarks report both.
#include <time.h>

namespace tcf {

/// CPU seconds of this process so far (all threads).
inline double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

/// CPU seconds of the calling thread so far.
inline double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

}  // namespace tcf
