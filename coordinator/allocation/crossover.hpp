#pragma once
// CM-PMX: the constrained multi-agent partially mapped crossover of thesis Algorithm 5.
// Two allocations exchange the execution order of their identical order-independent
// agent-task assignments (OIATA: same robot, same task, any order); no task changes robot,
// so suitability (3.15) needs no check.
#include "coordinator/allocation/problem.hpp"
#include "coordinator/allocation/solution.hpp"

namespace tcf::alloc {

/// Children of parents p and q (Algorithm 5), evaluated. For every robot r_i and every task
/// T_j in both TS_p,i and TS_q,i (step 3): child_p moves T_j to the order k_q it has in
/// TS_q,i, child_q moves it to k_p, each by swapping it with the task found at that order
/// (steps 4-6), in the order of TS_p,i (step 7). A swap is made only if both tasks it moves
/// stay after their prerequisites and before their dependants in that sequence (step 5).
/// Children may still break a capacity (3.14) or be cyclic across robots: check them with
/// reorder_admissible() before keeping them.
void cm_pmx(const AllocationProblem& problem, const Solution& p, const Solution& q,
            Solution& child_p, Solution& child_q);

/// For a solution whose robot assignment is admissible and whose sequences keep
/// prerequisite order: capacities hold (3.14) and the wait-for graph is acyclic.
bool reorder_admissible(const AllocationProblem& problem, const Solution& solution);

}  // namespace tcf::alloc
