#pragma once
// HCTA: hill climbing task allocation (thesis Algorithm 2).
#include "common/core/rng.hpp"
#include "coordinator/allocation/params.hpp"
#include "coordinator/allocation/problem.hpp"
#include "coordinator/allocation/progress.hpp"
#include "coordinator/allocation/search.hpp"

namespace tcf::alloc {

/// Algorithm 2 from `start` (admissible): mutate (Algorithm 4), keep the result if better,
/// until params.iterations or params.time_limit_s. `progress` hears of the start and of
/// every accepted mutation.
SearchResult hill_climb_from(const AllocationProblem& problem, Solution start,
                             const SearchParams& params, Rng& rng,
                             ProgressReporter* progress = nullptr);

/// Algorithm 2 from a random admissible allocation (step 1).
SearchResult hill_climb(const AllocationProblem& problem, const SearchParams& params, Rng& rng,
                        ProgressReporter* progress = nullptr);

}  // namespace tcf::alloc
