#pragma once
// Parameters of the iterative allocators (Table A.1 and Section 3.2.2). One field a line,
// each with its meaning, default and valid range. validate() names the first bad field.
#include <optional>
#include <string>

namespace tcf::alloc {

struct SearchParams {
  /// n_iter: iterations of HCTA / GenTA (Algorithms 2-3). Section 3.3.2 used 1000. >= 0.
  long iterations = 1000;
  /// Wall-clock limit in seconds for the iterative part; <= 0 means none. Stops at the first
  /// of iterations / time limit. A time limit makes results depend on machine speed.
  double time_limit_s = 0.0;
  /// n_p: GenTA population size (Table A.1). >= 2.
  int population_size = 10;
  /// p_m: probability that a population member is mutated in an iteration (Table A.1). [0, 1].
  double mutation_probability = 0.7;
  /// p_c: probability that a population member is crossed over in an iteration (Table A.1).
  /// [0, 1].
  double crossover_probability = 0.7;
  /// Share of the population replaced by random admissible allocations each iteration
  /// (Algorithm 3 step 4: the worst 40 %). [0, 1); at least one member always survives.
  double replace_fraction = 0.4;
  /// Mutation step 3 (Algorithm 4) may pick the task's own robot, re-ordering the task within
  /// its sequence. Beyond the thesis, which picks another robot; on eil51-m5 it lowers
  /// GrdGenTA's 2 s result by about 25 (docs/benchmarks/allocation.md). false: as the thesis.
  bool mutation_within_robot = true;
  /// G of Algorithm 7: how many members of GrdGenTA's first population are mutated copies of
  /// the GrdTA solution (the rest are random). The thesis leaves G open. [0, n_p - 1].
  int greedy_mutants = 4;
};

/// Empty if every field is in range, else "field: reason".
inline std::optional<std::string> validate(const SearchParams& p) {
  if (p.iterations < 0) return "iterations: must be >= 0";
  if (!(p.time_limit_s == p.time_limit_s)) return "time_limit_s: must be a number";
  if (p.population_size < 2) return "population_size: must be >= 2";
  if (!(p.mutation_probability >= 0.0 && p.mutation_probability <= 1.0)) {
    return "mutation_probability: must be in [0, 1]";
  }
  if (!(p.crossover_probability >= 0.0 && p.crossover_probability <= 1.0)) {
    return "crossover_probability: must be in [0, 1]";
  }
  if (!(p.replace_fraction >= 0.0 && p.replace_fraction < 1.0)) {
    return "replace_fraction: must be in [0, 1)";
  }
  if (p.greedy_mutants < 0 || p.greedy_mutants > p.population_size - 1) {
    return "greedy_mutants: must be in [0, population_size - 1]";
  }
  return std::nullopt;
}

}  // namespace tcf::alloc
