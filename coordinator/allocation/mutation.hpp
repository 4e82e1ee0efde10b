#pragma once
// Task re-assignment mutation (thesis Algorithm 4, after the cross-route mutation of [93]):
// one task moves to another robot's sequence at a random order between its latest
// prerequisite and its earliest dependant there, so prerequisite order (3.25) holds.
#include "common/core/rng.hpp"
#include "coordinator/allocation/params.hpp"
#include "coordinator/allocation/problem.hpp"
#include "coordinator/allocation/solution.hpp"

namespace tcf::alloc {

enum class Acceptance {
  kImprovementOnly,  ///< keep the move only if the result is better (Algorithms 2, 3 step 5)
  kAnyAdmissible,    ///< keep any admissible move (Algorithm 7 step 2: mutated copies of TA_0)
};

/// Which robots step 3 draws r_h from.
enum class TargetRobot {
  kOther,  ///< another robot, as Algorithm 4 step 3 (r_i itself only if no other may take T_j)
  kAny,    ///< beyond the thesis: any robot allowed to take T_j, r_i included, so a move can
           ///< also re-order a task within its own sequence (an Or-opt move)
};

/// The rule SearchParams::mutation_within_robot selects.
inline TargetRobot target_robots(const SearchParams& params) {
  return params.mutation_within_robot ? TargetRobot::kAny : TargetRobot::kOther;
}

/// One attempt of Algorithm 4 on `solution` (kept evaluated). Returns true if it changed.
/// Steps: (1) a random robot sequence TS_i, (2) a random task T_j in it, (3) a random other
/// robot r_h allowed to take T_j (s_hj >= s_min), (4) k1/k2 = latest prerequisite / earliest
/// dependant of T_j in TS_h, (5) insert T_j into TS_h at a random order in between.
/// Beyond the thesis: r_h may be r_i (see TargetRobot; always when no other robot may take
/// T_j); when tasks are unallocated, the pool of unallocated tasks is one
/// more sequence to draw from in step 1, so a move can also allocate a task (its
/// prerequisites must be allocated). A move is rejected if it breaks a capacity (3.14) or
/// makes the cross-robot wait-for graph cyclic.
bool mutate(const AllocationProblem& problem, Solution& solution, Rng& rng, Acceptance acceptance,
            TargetRobot target_rule = TargetRobot::kAny);

}  // namespace tcf::alloc
