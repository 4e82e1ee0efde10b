#include "coordinator/allocation/hill_climbing.hpp"

#include <utility>

#include "coordinator/allocation/mutation.hpp"
#include "coordinator/allocation/random_allocation.hpp"

namespace tcf::alloc {

SearchResult hill_climb_from(const AllocationProblem& problem, Solution start,
                             const SearchParams& params, Rng& rng) {
  SearchResult result{std::move(start), 0};
  const StopRule stop(params);
  while (stop.keep_going(result.iterations)) {
    // Steps 2-3: a mutated allocation replaces the current one only if it is better.
    mutate(problem, result.best, rng, Acceptance::kImprovementOnly, target_robots(params));
    ++result.iterations;  // step 4
  }
  return result;
}

SearchResult hill_climb(const AllocationProblem& problem, const SearchParams& params, Rng& rng) {
  Solution start = random_allocation(problem, rng);  // step 1
  return hill_climb_from(problem, std::move(start), params, rng);
}

}  // namespace tcf::alloc
