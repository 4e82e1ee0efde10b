#pragma once
// Exact task allocation for small instances: the optimum of the thesis's solution order
// (Section 3.1.3: most tasks allocated, then lowest F) under every constraint the problem
// enforces: suitability and only_robots (3.15), capacity (3.14), prerequisites (3.16, 3.25)
// and the cross-robot deadlock-free rule. Used as ground truth for the heuristics.
//
// Two methods, chosen by the problem:
//  - no prerequisites: Held-Karp dynamic programming over subsets per robot (best route
//    through every subset of the tasks that robot may take), then a branch and bound over
//    the assignment of subsets to robots, bounded by exact min-sum and min-max subset DPs;
//  - prerequisites: depth-first branch and bound that builds all routes at once by
//    appending tasks whose prerequisites are done (exactly the deadlock-free allocations),
//    with dominance pruning on (done set, last tasks, usages).
// Instances beyond the limits below are refused with tcf::InputError before any work, and a
// search that exceeds its state budget stops with InputError instead of running for hours.
#include "coordinator/allocation/problem.hpp"
#include "coordinator/allocation/solution.hpp"

namespace tcf::alloc {

struct ExactLimits {
  /// Largest estimated number of elementary steps accepted for the subset method
  /// (Held-Karp sum_i 2^k_i k_i^2 plus (M - 2) 3^N for the assignment DP). > 0.
  double max_subset_work = 6e9;
  /// Largest task count for the subset method (memory grows as M 2^N). [1, 24].
  int max_subset_tasks = 20;
  /// Largest task count when the problem has prerequisites. [1, 24].
  int max_prerequisite_tasks = 12;
  /// States the prerequisite search may store before it gives up with InputError. > 0.
  long max_prerequisite_states = 6'000'000;
};

/// Which method exact_allocate() would use, and its up-front size estimate.
struct ExactPlan {
  bool prerequisite_search = false;  ///< true: construction search; false: subset DP
  double work = 0.0;                 ///< estimated elementary steps (subset method) or
                                     ///< upper bound on states (prerequisite search)
};

ExactPlan plan_exact(const AllocationProblem& problem);

/// The optimal allocation (evaluated). Throws tcf::InputError naming the size and the limit
/// when the instance is too large for an exact answer.
Solution exact_allocate(const AllocationProblem& problem, const ExactLimits& limits = {});

namespace detail {
// The two methods, for tests and for exact_allocate() (which checks the limits first).
Solution exact_by_subsets(const AllocationProblem& problem);
Solution exact_by_construction(const AllocationProblem& problem, long max_states);
}  // namespace detail

}  // namespace tcf::alloc
