#pragma once
// Progress of a search for `tcf allocate --progress` and convergence plots (thesis Fig.
// 3.6): GenTA and HCTA (and their greedy-started forms) offer their best allocation after
// every iteration; the callback fires only when it is a new best in the thesis order.
#include <chrono>

#include "common/core/clock.hpp"
#include "coordinator/allocation/memetic_params.hpp"
#include "coordinator/allocation/solution.hpp"

namespace tcf::alloc {

class ProgressReporter {
 public:
  using Clock = std::chrono::steady_clock;

  /// `callback` may be empty (then offer() does nothing); times are seconds since `started`.
  explicit ProgressReporter(const ProgressCallback& callback,
                            Clock::time_point started = Clock::now())
      : callback_(callback), started_(started) {}

  /// False without a callback: searches skip finding their best member then.
  bool active() const { return static_cast<bool>(callback_); }

  /// Reports `e` if it is better (more tasks allocated, or as many and a lower F) than
  /// everything reported so far.
  void offer(const Evaluation& e) {
    if (!callback_) return;
    if (reported_ &&
        (e.allocated < allocated_ || (e.allocated == allocated_ && !(e.objective < objective_)))) {
      return;
    }
    reported_ = true;
    allocated_ = e.allocated;
    objective_ = e.objective;
    callback_(seconds_since(started_), e.objective, e.allocated);
  }

 private:
  const ProgressCallback& callback_;
  Clock::time_point started_;
  bool reported_ = false;
  int allocated_ = 0;
  double objective_ = 0.0;
};

}  // namespace tcf::alloc
