#pragma once
// Crossovers of the memetic allocator. Both give a child that Split / the inserter and the
// local search then turn into an admissible, locally optimal allocation.
//   order_crossover (OX, as HGS-CVRP): a slice of parent 1's giant tour at its place, the
//     rest in parent 2's order; the child is a giant tour for Split.
//   route_crossover: robot by robot, the route of parent 1 or parent 2 (fleets whose robots
//     differ in what they may take keep each robot's own kind of work); duplicates dropped.
#include <vector>

#include "common/core/rng.hpp"
#include "coordinator/allocation/solution.hpp"

namespace tcf::alloc::memetic {

/// OX on giant tours; tasks of only one parent are kept too (parents may allocate
/// different task sets when not every task fits).
std::vector<int> order_crossover(const std::vector<int>& parent1, const std::vector<int>& parent2,
                                 int task_count, Rng& rng);

/// Per robot the route of one parent (chosen at random), tasks already placed dropped.
std::vector<std::vector<int>> route_crossover(const Solution& parent1, const Solution& parent2,
                                              int task_count, Rng& rng);

}  // namespace tcf::alloc::memetic
