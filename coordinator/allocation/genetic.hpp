#pragma once
// GenTA: genetic task allocation (thesis Algorithm 3) with the task re-assignment mutation
// (Algorithm 4) and CM-PMX crossover (Algorithm 5).
#include <vector>

#include "common/core/rng.hpp"
#include "coordinator/allocation/params.hpp"
#include "coordinator/allocation/problem.hpp"
#include "coordinator/allocation/progress.hpp"
#include "coordinator/allocation/search.hpp"

namespace tcf::alloc {

/// Algorithm 3 steps 3-8 from `population` (params.population_size admissible, evaluated
/// allocations). The best member never gets worse, so the result is at least as good as the
/// best initial member. `progress` hears of the first population's best and every new best.
SearchResult genetic_from(const AllocationProblem& problem, std::vector<Solution> population,
                          const SearchParams& params, Rng& rng,
                          ProgressReporter* progress = nullptr);

/// Algorithm 3 with a random initial population (step 2).
SearchResult genetic(const AllocationProblem& problem, const SearchParams& params, Rng& rng,
                     ProgressReporter* progress = nullptr);

/// One iteration of Algorithm 3 (steps 3-6) on `population`, exposed for benchmarks.
void genetic_iteration(const AllocationProblem& problem, std::vector<Solution>& population,
                       const SearchParams& params, Rng& rng);

}  // namespace tcf::alloc
