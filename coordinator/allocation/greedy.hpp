#pragma once
// GrdTA: the greedy task allocation of thesis Algorithm 1 with the task debit of
// eq. 3.19-3.20. Deterministic: same problem, same solution.
#include "coordinator/allocation/problem.hpp"
#include "coordinator/allocation/solution.hpp"

namespace tcf::alloc {

/// Runs Algorithm 1 until every task is allocated or no admissible agent-task matching is
/// left (capacity, suitability or prerequisites block the rest). The result is evaluated.
Solution greedy_allocate(const AllocationProblem& problem);

}  // namespace tcf::alloc
