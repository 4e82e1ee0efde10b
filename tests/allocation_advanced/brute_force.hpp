#pragma once
// Ground truth by enumeration: every assignment of each task to a robot or to nobody, and
// every order of each robot's tasks, judged only by the foundation's find_violation() and
// better(). Independent of the exact solver's methods; for at most ~7 tasks.
#include "coordinator/allocation/problem.hpp"
#include "coordinator/allocation/solution.hpp"

namespace tcf::test {

/// The best admissible allocation in the thesis order (most tasks, then lowest F).
alloc::Solution brute_force(const alloc::AllocationProblem& problem);

}  // namespace tcf::test
