#pragma once
// GrdTA followed by a metaheuristic (thesis Section 3.2.3): GrdHCTA (Algorithm 6) and
// GrdGenTA (Algorithm 7). Neither is ever worse than GrdTA alone: the greedy solution is
// the hill climber's start and a member of the genetic algorithm's first population.
#include "common/core/rng.hpp"
#include "coordinator/allocation/params.hpp"
#include "coordinator/allocation/problem.hpp"
#include "coordinator/allocation/progress.hpp"
#include "coordinator/allocation/search.hpp"

namespace tcf::alloc {

/// Algorithm 6: HCTA started from the GrdTA solution TA_0.
/// `progress` (optional) hears of TA_0 and every new best.
SearchResult greedy_hill_climb(const AllocationProblem& problem, const SearchParams& params,
                               Rng& rng, ProgressReporter* progress = nullptr);

/// Algorithm 7: GenTA whose first population is TA_0 (GrdTA), params.greedy_mutants copies of
/// TA_0 each changed by one admissible mutation (TA_1..TA_G), and random allocations.
SearchResult greedy_genetic(const AllocationProblem& problem, const SearchParams& params, Rng& rng,
                            ProgressReporter* progress = nullptr);

}  // namespace tcf::alloc
