#pragma once
// A task allocation TA = {TS_i} (eq. 3.5-3.7) over an AllocationProblem, its evaluation
// (c_ij eq. 3.8-3.9, u_i eq. 3.10, C eq. 3.11, F eq. 3.12 / 3.26, E eq. 3.28-3.29), the
// thesis's ordering of solutions (Section 3.1.3: more allocated tasks first, then lower F),
// admissibility (capacity 3.14, suitability 3.15, prerequisite order 3.16/3.25), and two
// checks beyond the thesis: the cross-robot wait-for graph must be acyclic (no two robots
// waiting on each other forever) and a timeline from robot speeds with prerequisite waits.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "coordinator/allocation/problem.hpp"

namespace tcf::alloc {

/// Result of evaluating a solution; filled by evaluate().
/// With committed work (CommittedWork, re-planning) usage[i] is the sequence's own part
/// (what capacity() bounds) and the totals add each robot's committed usage to it.
struct Evaluation {
  std::vector<double> usage;  ///< u_i per robot (eq. 3.10) of its sequence, metres
  double total_cost = 0.0;    ///< C (eq. 3.11), committed usage included
  double max_usage = 0.0;     ///< max u_i, committed usage included
  double objective = 0.0;     ///< F: C + max u_i (eq. 3.12) or C (eq. 3.26)
  int allocated = 0;          ///< number of tasks in some sequence
};

/// One allocation: task sequence TS_i (task indices, in execution order) per robot.
struct Solution {
  std::vector<std::vector<int>> sequences;
  Evaluation eval;
};

/// M empty sequences, evaluated (usage 0).
Solution empty_solution(const AllocationProblem& problem);

/// u_i of one sequence (eq. 3.10): Σ (Δs_ij + c_j) from the robot's start, plus the leg back
/// to the start when the problem returns to start.
double sequence_usage(const AllocationProblem& problem, int robot, std::span<const int> sequence);

/// F from usages (eq. 3.12 or 3.26).
double objective_of(Objective objective, double total_cost, double max_usage);

/// Recomputes solution.eval from solution.sequences.
void evaluate(const AllocationProblem& problem, Solution& solution);

/// Recomputes e.total_cost, e.max_usage and e.objective from e.usage (and the problem's
/// committed usage).
void total_up(const AllocationProblem& problem, Evaluation& e);

/// Thesis order (Section 3.1.3): true if a is strictly better than b: more tasks allocated,
/// or as many and a lower F.
bool better(const Evaluation& a, const Evaluation& b);
inline bool better(const Solution& a, const Solution& b) { return better(a.eval, b.eval); }

/// Equality index E = 1 - GC (eq. 3.28-3.29); 1 when every usage is zero.
double equality_index(std::span<const double> usage);

/// Where every task is: robot index and position in that robot's sequence, -1 if unallocated.
struct Placement {
  std::vector<int> robot;
  std::vector<int> position;
};

/// Fills `placement` for `solution` (reusing its buffers).
void locate(const AllocationProblem& problem, const Solution& solution, Placement& placement);

/// Task indices in no sequence, ascending.
std::vector<int> unallocated_tasks(const AllocationProblem& problem, const Solution& solution);

/// True if the wait-for graph is acyclic: edges from each task to its successor in its
/// robot's sequence and from each allocated prerequisite to its dependant, across robots.
/// A cycle means some robots would wait on each other forever.
bool deadlock_free(const AllocationProblem& problem, const Solution& solution);

/// Admissibility of a solution: indices valid, each task at most once, every task allowed
/// for its robot (3.15, only_robots), u_i <= u_i,max (3.14), every allocated task's
/// prerequisites allocated and, on the same robot, earlier (3.16, 3.25), and no deadlock.
/// Returns the first violation found as a readable reason (using scenario ids), or nullopt.
std::optional<std::string> find_violation(const AllocationProblem& problem,
                                          const Solution& solution);

/// When each task starts and finishes if every robot drives at V_max (Table A.2) and waits
/// at a task until all its prerequisites, held by any robot, have finished.
struct TaskTiming {
  int robot = -1;         ///< robot index, -1 if the task is unallocated
  double arrive_s = 0.0;  ///< reaches the task location
  double start_s = 0.0;   ///< begins the task (arrive_s + prerequisite wait)
  double finish_s = 0.0;  ///< start_s + c_j / V_max
};

struct Timeline {
  std::vector<TaskTiming> tasks;       ///< per task index
  std::vector<double> robot_finish_s;  ///< per robot: last task done (and back home if the
                                       ///< problem returns to start)
  double makespan_s = 0.0;             ///< max of robot_finish_s
};

/// The timeline, or nullopt if the wait-for graph has a cycle (deadlock).
std::optional<Timeline> compute_timeline(const AllocationProblem& problem,
                                         const Solution& solution);

}  // namespace tcf::alloc
