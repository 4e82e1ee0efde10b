#include "coordinator/allocation/genetic.hpp"

#include <algorithm>
#include <array>
#include <numeric>
#include <utility>

#include "coordinator/allocation/crossover.hpp"
#include "coordinator/allocation/mutation.hpp"
#include "coordinator/allocation/random_allocation.hpp"
#include "coordinator/allocation/random_pick.hpp"

namespace tcf::alloc {
namespace {

int best_index(const std::vector<Solution>& population) {
  int best = 0;
  for (int n = 1; n < static_cast<int>(population.size()); ++n) {
    if (better(population[n], population[best])) best = n;
  }
  return best;
}

// Step 4: the worst members (by the thesis order) are replaced by random admissible ones.
void replace_worst(const AllocationProblem& problem, std::vector<Solution>& population,
                   const SearchParams& params, Rng& rng) {
  const int size = static_cast<int>(population.size());
  const int count = std::min(size - 1, static_cast<int>(params.replace_fraction * size + 1e-9));
  if (count <= 0) return;
  thread_local std::vector<int> order;
  order.resize(size);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return better(population[a], population[b]); });
  for (int r = size - count; r < size; ++r) random_allocation(problem, rng, population[order[r]]);
}

// Step 6 for members n and k: of the parents and their CM-PMX children, the two fittest
// admissible allocations are kept in slots n and k (by swapping, never copying).
void crossover_pair(const AllocationProblem& problem, std::vector<Solution>& population, int n,
                    int k) {
  // Identical parents have identical children: nothing would change.
  if (population[n].sequences == population[k].sequences) return;
  thread_local Solution child_n, child_k;
  cm_pmx(problem, population[n], population[k], child_n, child_k);
  // Rank the four; on ties parents first, then children (insertion sort, stable).
  std::array<Solution*, 4> ranked{&population[n], &population[k], &child_n, &child_k};
  for (int a = 1; a < 4; ++a) {
    for (int b = a; b > 0 && better(*ranked[b], *ranked[b - 1]); --b) {
      std::swap(ranked[b], ranked[b - 1]);
    }
  }
  std::array<Solution*, 2> kept{};
  int found = 0;
  for (Solution* candidate : ranked) {
    const bool parent = candidate == &population[n] || candidate == &population[k];
    if (!parent && !reorder_admissible(problem, *candidate)) continue;
    kept[found++] = candidate;
    if (found == 2) break;
  }
  const bool keeps_n = kept[0] == &population[n] || kept[1] == &population[n];
  const bool keeps_k = kept[0] == &population[k] || kept[1] == &population[k];
  if (keeps_n && keeps_k) return;
  Solution* const child_a = (kept[0] == &child_n || kept[0] == &child_k) ? kept[0] : kept[1];
  if (keeps_n) {
    std::swap(population[k], *child_a);
  } else if (keeps_k) {
    std::swap(population[n], *child_a);
  } else {  // both children
    std::swap(population[n], *kept[0]);
    std::swap(population[k], *kept[1]);
  }
}

}  // namespace

void genetic_iteration(const AllocationProblem& problem, std::vector<Solution>& population,
                       const SearchParams& params, Rng& rng) {
  const int size = static_cast<int>(population.size());
  replace_worst(problem, population, params, rng);  // steps 3-4
  for (int n = 0; n < size; ++n) {                  // step 5
    if (uniform01(rng) <= params.mutation_probability) {
      mutate(problem, population[n], rng, Acceptance::kImprovementOnly, target_robots(params));
    }
  }
  for (int n = 0; n < size; ++n) {  // step 6
    if (uniform01(rng) <= params.crossover_probability) {
      int k = pick(rng, size - 1);
      if (k >= n) ++k;
      crossover_pair(problem, population, n, k);
    }
  }
}

SearchResult genetic_from(const AllocationProblem& problem, std::vector<Solution> population,
                          const SearchParams& params, Rng& rng, ProgressReporter* progress) {
  const StopRule stop(params);
  const bool report = progress != nullptr && progress->active();
  if (report) progress->offer(population[best_index(population)].eval);
  long iterations = 0;
  while (stop.keep_going(iterations)) {  // step 7
    genetic_iteration(problem, population, params, rng);
    ++iterations;
    if (report) progress->offer(population[best_index(population)].eval);
  }
  // Step 8: the best admissible allocation of the final population.
  return SearchResult{std::move(population[best_index(population)]), iterations};
}

SearchResult genetic(const AllocationProblem& problem, const SearchParams& params, Rng& rng,
                     ProgressReporter* progress) {
  std::vector<Solution> population(params.population_size);  // step 2
  for (Solution& member : population) random_allocation(problem, rng, member);
  return genetic_from(problem, std::move(population), params, rng, progress);
}

}  // namespace tcf::alloc
