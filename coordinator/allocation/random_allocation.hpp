#pragma once
// Random admissible task allocation (Algorithms 2-3, step "generate a random allocation"):
// complies with capacity (3.14), suitability (3.15) and prerequisites (3.16).
#include "common/core/rng.hpp"
#include "coordinator/allocation/problem.hpp"
#include "coordinator/allocation/solution.hpp"

namespace tcf::alloc {

/// Repeatedly appends a uniformly random eligible task (every prerequisite allocated) to a
/// uniformly random robot that may take it within its capacity, until no task can be
/// placed. Appending in allocation order keeps the wait-for graph acyclic. Evaluated.
Solution random_allocation(const AllocationProblem& problem, Rng& rng);

/// Same, writing into `out` (reuses its buffers).
void random_allocation(const AllocationProblem& problem, Rng& rng, Solution& out);

}  // namespace tcf::alloc
