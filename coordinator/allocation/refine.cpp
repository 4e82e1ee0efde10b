#include "coordinator/allocation/refine.hpp"

#include <utility>
#include <vector>

#include "coordinator/allocation/genetic.hpp"
#include "coordinator/allocation/greedy.hpp"
#include "coordinator/allocation/hill_climbing.hpp"
#include "coordinator/allocation/mutation.hpp"
#include "coordinator/allocation/random_allocation.hpp"

namespace tcf::alloc {

SearchResult greedy_hill_climb(const AllocationProblem& problem, const SearchParams& params,
                               Rng& rng, ProgressReporter* progress) {
  return hill_climb_from(problem, greedy_allocate(problem), params, rng, progress);  // steps 1-2
}

SearchResult greedy_genetic(const AllocationProblem& problem, const SearchParams& params, Rng& rng,
                            ProgressReporter* progress) {
  // Step 1: TA_0 from GrdTA. Step 2: TA_1..TA_G mutated copies, the rest random.
  std::vector<Solution> population(params.population_size);
  population[0] = greedy_allocate(problem);
  for (int n = 1; n < params.population_size; ++n) {
    if (n <= params.greedy_mutants) {
      population[n] = population[0];
      mutate(problem, population[n], rng, Acceptance::kAnyAdmissible, target_robots(params));
    } else {
      random_allocation(problem, rng, population[n]);
    }
  }
  return genetic_from(problem, std::move(population), params, rng, progress);  // step 3
}

}  // namespace tcf::alloc
