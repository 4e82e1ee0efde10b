#include "coordinator/allocation/hill_climbing.hpp"

#include <utility>

#include "coordinator/allocation/mutation.hpp"
#include "coordinator/allocation/random_allocation.hpp"

namespace tcf::alloc {

SearchResult hill_climb_from(const AllocationProblem& problem, Solution start,
                             const SearchParams& params, Rng& rng, ProgressReporter* progress) {
  SearchResult result{std::move(start), 0};
  const StopRule stop(params);
  const bool report = progress != nullptr && progress->active();
  if (report) progress->offer(result.best.eval);
  while (stop.keep_going(result.iterations)) {
    // Steps 2-3: a mutated allocation replaces the current one only if it is better.
    const bool accepted =
        mutate(problem, result.best, rng, Acceptance::kImprovementOnly, target_robots(params));
    ++result.iterations;  // step 4
    if (report && accepted) progress->offer(result.best.eval);
  }
  return result;
}

SearchResult hill_climb(const AllocationProblem& problem, const SearchParams& params, Rng& rng,
                        ProgressReporter* progress) {
  Solution start = random_allocation(problem, rng);  // step 1
  return hill_climb_from(problem, std::move(start), params, rng, progress);
}

}  // namespace tcf::alloc
