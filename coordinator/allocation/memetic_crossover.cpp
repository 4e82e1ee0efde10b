#include "coordinator/allocation/memetic_crossover.hpp"

#include <algorithm>

namespace tcf::alloc::memetic {

std::vector<int> order_crossover(const std::vector<int>& parent1, const std::vector<int>& parent2,
                                 int task_count, Rng& rng) {
  std::vector<char> in_child(task_count, 0);
  std::vector<char> in_any(task_count, 0);
  for (int t : parent1) in_any[t] = 1;
  for (int t : parent2) in_any[t] = 1;
  const int size = static_cast<int>(std::count(in_any.begin(), in_any.end(), 1));
  const int n1 = static_cast<int>(parent1.size());
  if (n1 == 0) return parent2;
  std::vector<int> child(size, -1);
  const int start = uniform_int(rng, 0, n1 - 1);
  int end = uniform_int(rng, 0, n1 - 1);
  while (end == start && n1 > 1) end = uniform_int(rng, 0, n1 - 1);
  // Slice parent1[start..end] (cyclic) keeps its positions.
  int at = start;
  for (int k = start;; k = (k + 1) % n1) {
    child[at % size] = parent1[k];
    in_child[parent1[k]] = 1;
    at = (at + 1) % size;
    if (k == end) break;
  }
  // The rest from parent 2 in its order from just after the slice, then parent 1's leftovers.
  auto fill_from = [&](const std::vector<int>& parent, int from) {
    const int np = static_cast<int>(parent.size());
    for (int k = 0; k < np; ++k) {
      const int t = parent[(from + k) % np];
      if (in_child[t]) continue;
      while (child[at] != -1) at = (at + 1) % size;
      child[at] = t;
      in_child[t] = 1;
    }
  };
  if (!parent2.empty()) fill_from(parent2, (end + 1) % static_cast<int>(parent2.size()));
  fill_from(parent1, (end + 1) % n1);
  return child;
}

std::vector<std::vector<int>> route_crossover(const Solution& parent1, const Solution& parent2,
                                              int task_count, Rng& rng) {
  const int m = static_cast<int>(parent1.sequences.size());
  std::vector<int> source(m);
  for (int r = 0; r < m; ++r) source[r] = uniform_int(rng, 0, 1);
  std::vector<std::vector<int>> child(m);
  std::vector<char> placed(task_count, 0);
  // Parent 1's routes first, whole; then parent 2's without what is placed.
  for (int pass = 0; pass < 2; ++pass) {
    for (int r = 0; r < m; ++r) {
      if (source[r] != pass) continue;
      const auto& from = (pass == 0 ? parent1 : parent2).sequences[r];
      for (int t : from) {
        if (!placed[t]) {
          child[r].push_back(t);
          placed[t] = 1;
        }
      }
    }
  }
  return child;
}

}  // namespace tcf::alloc::memetic
