#pragma once
// Cheapest feasible insertion of unallocated tasks into a memetic working solution. A
// position is feasible when the robot may take the task (eq. 3.15), its capacity holds
// (eq. 3.14), every prerequisite is allocated (eq. 3.16) and, on the same robot, earlier
// (eq. 3.25), and the wait-for graph stays acyclic (foundation's deadlock_free()).
#include <vector>

#include "coordinator/allocation/memetic_routes.hpp"

namespace tcf::alloc::memetic {

class Inserter {
 public:
  explicit Inserter(const AllocationProblem& problem);

  /// Inserts `task` where F grows least (ties: least added usage). False if no feasible
  /// position exists or the task's prerequisites are not all allocated.
  bool insert(Routes& routes, int task);

  /// Inserts the unallocated tasks in `order` (a topological order: prerequisites first),
  /// sweeping until a sweep places none. Returns how many were placed.
  int insert_all(Routes& routes, const std::vector<int>& order);

 private:
  struct Option {
    double objective;
    double added;
    int route;
    int position;
  };

  const AllocationProblem& problem_;
  std::vector<Option> options_;
};

/// Tasks in an order where each task's prerequisites come before it; among ready tasks the
/// one earliest in `preferred` goes first (stable topological sort, O(N log N + E)).
std::vector<int> topological_order(const AllocationProblem& problem,
                                   const std::vector<int>& preferred);

}  // namespace tcf::alloc::memetic
