#pragma once
// Local search of the memetic allocator (the "education" of HGS-CVRP). Neighbourhoods, over
// granular pairs (task u, one of its nearest tasks or route starts v):
//   relocate (or-opt): a segment of 1-3 tasks at u moves next to v, in either orientation;
//   exchange / cross-exchange: segments of 1-3 tasks at u and after v swap routes;
//   2-opt*: two routes exchange tails (two variants, one reversing);
//   2-opt: a segment of one route is reversed.
// Every applied move keeps the allocation admissible: suitability and only_robots (3.15),
// capacity (3.14), prerequisite order (3.25) and the deadlock-free rule; the last two are
// checked with the foundation's deadlock_free() (a same-robot order violation is a cycle of
// the wait-for graph too). A move is applied when it lowers F; when F ties (often for the
// max-based objectives) when it lowers the larger of the two routes' usages, then their sum,
// so that non-critical routes keep improving. Each step strictly lowers (F, sorted usages),
// so the search ends. Unallocated tasks are inserted whenever a feasible place exists.
#include <chrono>
#include <functional>
#include <span>
#include <vector>

#include "common/core/rng.hpp"
#include "coordinator/allocation/memetic_insert.hpp"
#include "coordinator/allocation/memetic_params.hpp"
#include "coordinator/allocation/memetic_routes.hpp"

namespace tcf::alloc::memetic {

class LocalSearch {
 public:
  LocalSearch(const AllocationProblem& problem, const MemeticParams& params);

  using Clock = std::chrono::steady_clock;
  struct Hooks {
    /// Stop (leaving the routes admissible) once this time has passed.
    Clock::time_point deadline = Clock::time_point::max();
    /// Called with the current routes every `checkpoint_s` seconds (they only get better as
    /// the search goes on), e.g. to report progress during a long first search.
    std::function<void(const Routes&)> checkpoint;
    double checkpoint_s = 0.2;
  };

  /// Improves `routes` in place until no move improves it (or the move cap or the deadline
  /// is hit).
  void run(Routes& routes, Rng& rng, const Hooks& hooks);

  /// Applied moves over all runs (for statistics).
  long moves_applied() const { return moves_applied_; }

 private:
  bool improve_pair(int u, int rv, int iv);
  bool relocate(int ru, int a, int b, int rv, int p, bool reversed);
  bool exchange(int ru, int a1, int b1, int rv, int a2, int b2, bool reversed2);
  bool two_opt_star(int ru, int iu, int rv, int iv, bool reversing);
  bool two_opt(int r, int i, int j);
  double prefix_then(int robot, int r, int k, int s, int first, int last, bool reversed) const;
  /// Applies the move giving route r1 (and r2 >= 0) the pieces, if admissible and accepted.
  bool commit(int r1, double c1, std::span<const Piece> p1, int r2, double c2,
              std::span<const Piece> p2);
  bool accepts(int r1, double c1, int r2, double c2) const;
  void refresh_top();
  bool insert_unallocated();

  const AllocationProblem& problem_;
  MemeticParams params_;
  Inserter inserter_;
  std::vector<std::vector<int>> neighbours_;        // nearest tasks of each task
  std::vector<std::vector<int>> start_neighbours_;  // robots whose start is nearest
  std::vector<int> insertion_order_;                // a topological order of all tasks
  bool all_allowed_ = true;
  bool uses_max_;        // F has a max u_i term (MinMax, Makespan)
  bool uses_sum_;        // F has the C term (MinMax, MinCost, Sum)
  double before_ = 0.0;  // F of the current routes
  double eps_ = 0.0;     // tolerance on F comparisons
  Routes* routes_ = nullptr;
  // Bookkeeping to skip pairs whose routes did not change since the last test (HGS).
  long stamp_ = 0;
  long moves_applied_ = 0;
  long moves_this_run_ = 0;
  std::vector<long> route_changed_;
  std::vector<long> task_tested_;
  // The three largest usages (route, usage) and the total, for O(1) objective deltas.
  struct Top {
    int route;
    double usage;
  };
  Top top_[3] = {};
  double total_ = 0.0;
  std::vector<int> buffer1_, buffer2_, saved1_, saved2_;
};

}  // namespace tcf::alloc::memetic
