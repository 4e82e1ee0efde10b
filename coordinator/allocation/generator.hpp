#pragma once
// Seeded synthetic scenarios for scale tests and benchmarks: a mixed fleet of aerial and
// ground robots (types of Table A.2), tasks of every type with geometry-derived costs
// (Table 6.1), suitability from Table A.9, optional capacities and prerequisite chains.
// Same parameters and seed, same scenario.
#include <optional>
#include <string>

#include "common/core/rng.hpp"
#include "common/scenario/scenario.hpp"

namespace tcf::alloc {

struct GeneratorParams {
  /// Number of tasks N. [1, 50000].
  int tasks = 100;
  /// Number of robots M. [1, 10000].
  int robots = 5;
  /// Side of the square work area, metres. >= 0; 0: auto_area_m(tasks, robots), which grows
  /// with the fleet and the task count (100 m up to 100 robots and 2500 tasks).
  double area_m = 0.0;
  /// Least distance between two robots' starts as a multiple of the sum of their radii
  /// radius_m (Table A.2): 2 keeps two robots of one type two (inflated) diameters apart, so
  /// none starts inside another's collision-avoidance disc. >= 0; 0: starts drawn freely.
  /// Ignored with common_start.
  double start_spacing = 2.0;
  /// Share of ground robots (beta, epsilon, tau); the rest fly (alpha, delta, rho). [0, 1].
  double ground_share = 0.5;
  /// true: task types drawn from A1..F among those some robot of the fleet may take (Table
  /// A.9 with s_min); false: every task is a go-to-goal task any robot may take (A1 for
  /// ground robots, A2 for aerial: only when the fleet is all one kind).
  bool mixed_types = true;
  /// Share of tasks placed around cluster centres instead of uniformly. [0, 1].
  double clustered_share = 0.3;
  /// Share of tasks in prerequisite chains (each chain member needs the one before). [0, 1].
  double chained_share = 0.1;
  /// Longest prerequisite chain. >= 2.
  int max_chain_length = 4;
  /// Capacity u_i,max as a multiple of an even share of the estimated total route length
  /// (0.7124 sqrt(N A) + sum c_j) / M; 0 means unlimited. >= 0; below ~1.2 some tasks may not
  /// fit.
  double capacity_factor = 0.0;
  /// Robots share one start at the area centre (mTSP depot) instead of random starts.
  bool common_start = false;
  /// Routes end at their start (scenario key return_to_start).
  bool return_to_start = false;
  /// Scenario name; empty: "gen-<N>T-<M>R".
  std::string name;
};

/// The side the generator uses when area_m is 0: max(100, 10 sqrt(M), 2 sqrt(N)) metres, i.e.
/// about 100 m^2 of ground per robot and at least 4 m^2 per task, never below 100 m.
double auto_area_m(int tasks, int robots);

/// "field: reason" for the first field out of range, or nullopt.
std::optional<std::string> validate(const GeneratorParams& params);

/// A valid scenario (suitability and robot types from the default config folder). Throws
/// tcf::InputError for out-of-range parameters.
Scenario generate_scenario(const GeneratorParams& params, Rng& rng);

}  // namespace tcf::alloc
