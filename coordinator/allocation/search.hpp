#pragma once
// What the iterative allocators share: when to stop (iterations or wall-clock limit) and
// what they return (best solution and how many iterations ran).
#include <chrono>
#include <limits>

#include "coordinator/allocation/params.hpp"
#include "coordinator/allocation/solution.hpp"

namespace tcf::alloc {

struct SearchResult {
  Solution best;
  long iterations = 0;  ///< iterations of Algorithm 2 / 3 actually run
};

/// Stops after params.iterations iterations or params.time_limit_s seconds, whichever
/// comes first (no time limit when time_limit_s <= 0).
class StopRule {
 public:
  explicit StopRule(const SearchParams& params)
      : iterations_(params.iterations),
        limited_(params.time_limit_s > 0.0),
        deadline_(std::chrono::steady_clock::now() +
                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                      std::chrono::duration<double>(limited_ ? params.time_limit_s : 0.0))) {}

  /// True if iteration number `done` (0-based count of finished iterations) may start.
  bool keep_going(long done) const {
    if (done >= iterations_) return false;
    return !limited_ || std::chrono::steady_clock::now() < deadline_;
  }

 private:
  long iterations_;
  bool limited_;
  std::chrono::steady_clock::time_point deadline_;
};

}  // namespace tcf::alloc
