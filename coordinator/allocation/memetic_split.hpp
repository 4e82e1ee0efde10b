#pragma once
// Giant tours and Split (HGS-CVRP's representation): a giant tour lists every allocated task
// once; Split cuts it into one route per robot. Robots take tasks in robot order: robot k
// walks the tasks left, takes each one it may take (eq. 3.15) while its usage stays within a
// bound B and its capacity (eq. 3.14), skips those it may not take, and stops at the first
// one that would exceed the bound. Split tries a bisection on B (the least B covering every
// coverable task: the min-max cut) and a few larger B up to unlimited, and keeps the cut
// with most tasks and lowest F. When the giant tour is in a topological order of the
// prerequisites every cut is deadlock-free, since every edge of the wait-for graph then goes
// forward along the tour. Tasks left over, and tasks whose prerequisites were left over,
// stay unallocated for the inserter.
#include <vector>

#include "coordinator/allocation/memetic_routes.hpp"

namespace tcf::alloc::memetic {

/// Routes of `solution` concatenated in robot order.
std::vector<int> giant_tour(const Solution& solution);

class Splitter {
 public:
  explicit Splitter(const AllocationProblem& problem);

  /// Cuts `tour` (topologically ordered if the problem has prerequisites) into `routes`.
  void split(const std::vector<int>& tour, Routes& routes);

 private:
  struct Cut {
    int covered = 0;
    double objective = 0.0;
  };
  /// Greedy cut with bound B; fills sequences_ when `keep`.
  Cut cut(const std::vector<int>& tour, double bound, bool keep);
  bool better_cut(const Cut& a, const Cut& b) const;

  const AllocationProblem& problem_;
  std::vector<char> taken_;
  std::vector<std::vector<int>> sequences_;
};

/// Drops from `routes` every task with an unallocated prerequisite (eq. 3.16), and, if the
/// wait-for graph has a cycle, tasks that block it together with their dependants, until the
/// allocation is admissible again. Dropped tasks are left for the inserter.
void repair_prerequisites(const AllocationProblem& problem, Routes& routes);

/// Removes `task` and, transitively, every allocated task that depends on it (eq. 3.16).
void drop_with_dependants(const AllocationProblem& problem, Routes& routes, int task);

}  // namespace tcf::alloc::memetic
