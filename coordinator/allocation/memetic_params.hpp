#pragma once
// Parameters of the memetic allocator (memetic.hpp), in the style of HGS-CVRP's
// AlgorithmParameters: one field a line with meaning, default and valid range.
#include <functional>
#include <optional>
#include <string>

namespace tcf::alloc {

struct MemeticParams {
  /// Generations (one offspring each) after the initial population. >= 0.
  long iterations = 20000;
  /// Wall-clock limit in seconds for the whole run; <= 0 means none. Stops at the first of
  /// iterations / time limit (a time limit makes the result depend on machine speed).
  double time_limit_s = 0.0;
  /// mu: population size kept after survivor selection. >= 2.
  int population_size = 25;
  /// lambda: offspring added before survivors are selected again. >= 1.
  int generation_size = 40;
  /// Individuals of the initial population (the greedy one included); 0: 4 * mu. >= 0.
  int initial_population = 0;
  /// Largest task count for which initial (and restart) individuals are random giant tours
  /// cut by Split; above it they are ruin-and-recreate copies of the best, which the local
  /// search finishes much faster. >= 0.
  int random_start_max_tasks = 400;
  /// Elite individuals protected from the diversity term of the biased fitness. >= 0.
  int elite = 4;
  /// Closest individuals averaged in an individual's diversity contribution. >= 1.
  int close = 5;
  /// Granular neighbourhood: nearest tasks considered as move partners per task. >= 1.
  int neighbours = 16;
  /// Route starts considered as move partners per task (inserting at a route's front). >= 1.
  int start_neighbours = 10;
  /// Longest segment moved by relocate (or-opt). [1, 5].
  int max_relocate_segment = 3;
  /// Longest segment swapped by exchange / cross-exchange. [1, 5].
  int max_exchange_segment = 2;
  /// Generations without a new best before the population restarts (best kept). >= 1.
  long restart_after = 8000;
  /// Cap on applied moves per local search run, a guard against slow convergence. >= 1.
  long max_moves_per_search = 1'000'000;
};

/// Called on every new best solution: seconds since the start, F, allocated task count.
using ProgressCallback = std::function<void(double time_s, double objective, int allocated)>;

/// Empty if every field is in range, else "field: reason".
inline std::optional<std::string> validate(const MemeticParams& p) {
  if (p.iterations < 0) return "iterations: must be >= 0";
  if (!(p.time_limit_s == p.time_limit_s)) return "time_limit_s: must be a number";
  if (p.population_size < 2) return "population_size: must be >= 2";
  if (p.generation_size < 1) return "generation_size: must be >= 1";
  if (p.initial_population < 0) return "initial_population: must be >= 0";
  if (p.random_start_max_tasks < 0) return "random_start_max_tasks: must be >= 0";
  if (p.elite < 0) return "elite: must be >= 0";
  if (p.close < 1) return "close: must be >= 1";
  if (p.neighbours < 1) return "neighbours: must be >= 1";
  if (p.start_neighbours < 1) return "start_neighbours: must be >= 1";
  if (p.max_relocate_segment < 1 || p.max_relocate_segment > 5) {
    return "max_relocate_segment: must be in [1, 5]";
  }
  if (p.max_exchange_segment < 1 || p.max_exchange_segment > 5) {
    return "max_exchange_segment: must be in [1, 5]";
  }
  if (p.restart_after < 1) return "restart_after: must be >= 1";
  if (p.max_moves_per_search < 1) return "max_moves_per_search: must be >= 1";
  return std::nullopt;
}

}  // namespace tcf::alloc
