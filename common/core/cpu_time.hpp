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

/// The calling thread's CPU time in a section that runs once per step, measured in one call
/// of kEvery and counted kEvery times: reading a thread's CPU clock is a system call (1.5 us
/// on a virtual machine, more than a small section itself), which a figure of the section's
/// cost must not add to every step.
class SampledCpuTime {
 public:
  static constexpr int kEvery = 16;
  /// At the section's start.
  void begin() {
    sampled_ = (calls_++ % kEvery) == 0;
    if (sampled_) begin_s_ = thread_cpu_s();
  }
  /// At its end.
  void end() {
    if (sampled_) total_s_ += kEvery * (thread_cpu_s() - begin_s_);
  }
  /// The estimate of all the sections' CPU seconds so far.
  double total_s() const { return total_s_; }

 private:
  long calls_ = 0;
  bool sampled_ = false;
  double begin_s_ = 0.0;
  double total_s_ = 0.0;
};

}  // namespace tcf
