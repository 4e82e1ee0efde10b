#pragma once
// Memetic task allocation in the style of HGS-CVRP (Vidal 2022): a population of admissible
// allocations, each child made by crossover (OX on giant tours + Split, or per-robot route
// crossover for fleets whose robots differ in what they may take), educated by local search
// (memetic_local_search.hpp), and kept or not by a biased fitness that rewards diversity.
// Every solution it holds satisfies suitability (3.15), capacity (3.14), prerequisites (3.16,
// 3.25) and the deadlock-free rule; objectives MinMax, MinCost, Makespan and Sum. The first
// individual is GrdTA's allocation (Algorithm 1) after local search, so a feasible answer is
// ready at once even on large instances. Deterministic for a seed when no time limit stops it.
#include "common/core/rng.hpp"
#include "coordinator/allocation/memetic_params.hpp"
#include "coordinator/allocation/problem.hpp"
#include "coordinator/allocation/solution.hpp"

namespace tcf::alloc {

struct MemeticResult {
  Solution best;        ///< evaluated, admissible
  long iterations = 0;  ///< individuals made after the greedy one (see MemeticParams)
  long moves = 0;       ///< local search moves applied
};

/// Runs the memetic search. `progress` (optional) is called on every new best. Throws
/// tcf::InputError for parameters out of range.
MemeticResult memetic_allocate(const AllocationProblem& problem, const MemeticParams& params,
                               Rng& rng, const ProgressCallback& progress = {});

}  // namespace tcf::alloc
