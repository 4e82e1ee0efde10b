#pragma once
// Population of the memetic allocator, managed as in HGS-CVRP: individuals ranked by a
// biased fitness that adds to their objective rank the rank of their diversity contribution
// (mean broken-pairs distance to their closest individuals), binary-tournament parent
// selection, and survivor selection that removes clones first, then the worst biased
// fitness, down to mu. Only admissible allocations are kept.
#include <memory>
#include <vector>

#include "common/core/rng.hpp"
#include "coordinator/allocation/memetic_params.hpp"
#include "coordinator/allocation/solution.hpp"

namespace tcf::alloc::memetic {

struct Individual {
  Solution solution;             ///< evaluated, admissible
  std::vector<int> successor;    ///< per task: next task, -1 at route end, -2 unallocated
  std::vector<int> predecessor;  ///< per task: previous task, -1 at route start
  double biased_fitness = 0.0;
};

class Population {
 public:
  Population(int task_count, const MemeticParams& params);

  /// Adds a copy of `solution`; selects survivors when the population reaches mu + lambda.
  void add(const Solution& solution);
  /// Binary tournament on the biased fitness.
  const Individual& select(Rng& rng) const;
  int size() const { return static_cast<int>(members_.size()); }
  /// Drops everyone (restart).
  void clear() {
    members_.clear();
    distances_.clear();
  }

 private:
  double distance(const Individual& a, const Individual& b) const;
  void update_biased_fitness();
  void remove_worst();

  int task_count_;
  MemeticParams params_;
  std::vector<std::unique_ptr<Individual>> members_;
  std::vector<std::vector<double>> distances_;  // broken-pairs distance between members
};

}  // namespace tcf::alloc::memetic
