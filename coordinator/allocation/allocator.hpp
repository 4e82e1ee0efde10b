#pragma once
// The allocation library's one public entry point: allocate(scenario, options, rng) runs one
// of the thesis's algorithms (GrdTA, HCTA, GenTA, GrdHCTA, GrdGenTA; Section 3.2) and
// reports the result by scenario ids, with its costs, equality index and timeline.
#include <optional>
#include <string>
#include <vector>

#include "common/core/rng.hpp"
#include "common/scenario/scenario.hpp"
#include "coordinator/allocation/memetic_params.hpp"
#include "coordinator/allocation/params.hpp"
#include "coordinator/allocation/problem.hpp"
#include "coordinator/allocation/solution.hpp"

namespace tcf::alloc {

enum class Algorithm {
  kGrdTA,     ///< greedy, Algorithm 1 (deterministic)
  kHCTA,      ///< hill climbing from a random allocation, Algorithm 2
  kGenTA,     ///< genetic from a random population, Algorithm 3
  kGrdHCTA,   ///< greedy then hill climbing, Algorithm 6
  kGrdGenTA,  ///< greedy then genetic, Algorithm 7
  kExact,     ///< optimal, small instances only (exact.hpp); refuses larger ones
  kMemetic,   ///< HGS-style memetic search (memetic.hpp)
};

const char* to_string(Algorithm algorithm);  ///< "grdta", "hcta", ...
std::optional<Algorithm> algorithm_from_string(const std::string& name);
/// Every algorithm name, in enum order.
std::vector<std::string> algorithm_names();

struct AllocatorOptions {
  Algorithm algorithm = Algorithm::kGrdGenTA;
  ProblemOptions problem;  ///< objective, constraint switches, s_min
  SearchParams search;     ///< iterations, time limit, GA parameters (unused by GrdTA)
  /// Called on every new best (seconds, F, allocated tasks) of every algorithm; GrdTA and
  /// exact call it once. Empty: no reports (and no cost).
  ProgressCallback progress;
};

struct RobotPlan {
  int robot_id = 0;
  std::vector<int> task_ids;  ///< TS_i in execution order
  double usage = 0.0;         ///< u_i (eq. 3.10), metres
  double finish_s = 0.0;      ///< when the robot is done (timeline)
};

struct TaskTime {
  int task_id = 0;
  int robot_id = 0;
  double arrive_s = 0.0;
  double start_s = 0.0;  ///< after waiting for prerequisites held by other robots
  double finish_s = 0.0;
};

struct AllocationResult {
  std::string scenario;
  Algorithm algorithm = Algorithm::kGrdTA;
  Objective objective = Objective::kMinMax;
  std::vector<RobotPlan> robots;  ///< in scenario order
  double objective_value = 0.0;   ///< F (eq. 3.12 or 3.26)
  double total_cost = 0.0;        ///< C (eq. 3.11)
  double max_usage = 0.0;         ///< max u_i
  double equality_index = 1.0;    ///< E (eq. 3.28)
  int allocated_tasks = 0;
  std::vector<int> unallocated;    ///< task ids, ascending index order
  double makespan_s = 0.0;         ///< timeline: last robot done
  std::vector<TaskTime> timeline;  ///< allocated tasks, by start time
  long iterations = 0;             ///< iterations of the metaheuristic (1 for GrdTA)
  double runtime_s = 0.0;          ///< wall-clock time of the solver
};

/// Runs options.algorithm on the scenario. Throws tcf::InputError for bad options.
/// The result is always admissible (find_violation() is nullopt).
AllocationResult allocate(const Scenario& scenario, const AllocatorOptions& options, Rng& rng);

/// The solver alone, on a prepared problem.
struct SolveOutcome {
  Solution solution;
  long iterations = 0;
};
/// The memetic search takes iterations and time limit from `params` (its other parameters
/// keep their MemeticParams defaults). Every algorithm reports its new bests to `progress`
/// (times from the call; memetic's from its own start).
SolveOutcome solve(const AllocationProblem& problem, Algorithm algorithm,
                   const SearchParams& params, Rng& rng, const ProgressCallback& progress = {});

/// Describes `solution` by scenario ids (costs, E, timeline); runtime and iterations unset.
AllocationResult describe(const AllocationProblem& problem, const Solution& solution,
                          Algorithm algorithm);

}  // namespace tcf::alloc
