#pragma once
// The allocation problem of thesis Section 3.1, prepared once from a tcf::Scenario so that
// every solver sees only dense indices and precomputed tables:
//   tasks 0..N-1 (eq. 3.1-3.2) and robots 0..M-1 (eq. 3.3-3.4), in scenario order;
//   planar distances task-task and robot-start-task (eq. 3.9): tables up to a few million
//   entries, computed on demand beyond (4000 tasks would need 128 MB), bit-identical; or, in
//   a world with obstacles, the planned path lengths per robot class (LegDistances);
//   the admissible (robot, task) mask: suitability s_ij >= s_min (eq. 3.15) and Task::only_robots;
//   prerequisites P_j and dependants as index lists (eq. 3.16);
//   capacities u_i,max (eq. 3.14); the objective (MinMax eq. 3.12 or MinCost eq. 3.26).
// Each constraint can be switched off; a switched-off constraint is simply absent from the
// tables (empty prerequisite lists, all-true suitability, infinite capacities), so solvers
// never test the switches themselves.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/scenario/scenario.hpp"

namespace tcf::environment {
class PathPlanner;
}

namespace tcf::alloc {

/// Global objective. MinMax: F = C + max u_i (eq. 3.12), local f = c_ij + u_i (eq. 3.17).
/// MinCost: F = C (eq. 3.26), local f = c_ij (eq. 3.27).
/// Beyond the thesis, the classic multi-robot routing objectives:
/// Makespan: F = max u_i, the longest robot usage (with return_to_start and zero task costs
///   this is exactly the min-max mTSP's longest tour).
/// Sum: F = sum_i u_i = C, every leg and every task cost counted once (MinMax counts the
///   longest route twice); the min-sum mTSP. Same value as MinCost's F.
enum class Objective { kMinMax, kMinCost, kMakespan, kSum };

const char* to_string(Objective objective);
std::optional<Objective> objective_from_string(const std::string& name);

/// Which constraints of Section 3.1.3 are enforced (the thesis's test cases switch them).
struct ConstraintSwitches {
  bool prerequisites = true;  ///< eq. 3.16; off: every task's prerequisite list is empty
  bool suitability = true;    ///< eq. 3.15; off: every robot may take every task
  bool capacity = true;       ///< eq. 3.14; off: every capacity is infinite
};

/// Every constraint on but the named ones ("prerequisites", "suitability", "capacity"), as
/// the thesis's test cases switch them; throws InputError naming an unknown name.
ConstraintSwitches constraints_ignoring(const std::vector<std::string>& ignored);

/// Beyond the thesis: work a running mission has already committed when its remainder is
/// re-planned (replan.hpp). Each vector is empty (all zero: a mission not yet started) or has
/// one entry per robot / task in scenario order. The scenario's robot starts and capacities
/// are then those of the remainder (where each robot starts it, what capacity is left).
struct CommittedWork {
  /// Per robot: usage already spent, m (>= 0). Counts in u_i of the objective (eq. 3.10-3.12)
  /// but not against capacity(), which is already the remaining one.
  std::vector<double> usage_m;
  /// Per robot: when it is free to begin its sequence, s from now (>= 0); timeline only.
  std::vector<double> ready_s;
  /// Per task: earliest start, s from now (>= 0), e.g. the end of a prerequisite in
  /// progress that is not part of the problem; timeline only.
  std::vector<double> release_s;
};

/// Beyond the thesis: travel lengths in a world with obstacles, where the leg between two
/// places is the planned path of the robot's class (inflated by its radius, aerial or ground),
/// not the straight line of eq. 3.9. The tables of one problem's robots and tasks.
struct LegDistances {
  /// Distance class of each robot, scenario order, in [0, task_task_m.size()).
  std::vector<int> robot_class;
  /// Per class: task-to-task path lengths, N x N row-major, metres; infinity: no path.
  std::vector<std::vector<double>> task_task_m;
  /// Robot start to task, in the robot's own class, M x N row-major, metres; infinity: no path
  /// (the task is then not allowed to that robot).
  std::vector<double> start_task_m;
};

/// Where the leg tables come from: asked once per problem, for that problem's scenario (a
/// mission, or a re-plan's remainder whose robots start where they stand). An implementation
/// plans paths and caches them (coordinator/allocation/environment_legs.hpp), so every solver,
/// the exact one, the memetic and the re-planner, reads the same lengths.
class LegModel {
 public:
  virtual ~LegModel() = default;
  /// Tables for the scenario's robots and tasks, in scenario order.
  virtual LegDistances distances(const Scenario& scenario) const = 0;
  /// Length of the path a robot of `type` travels between two places, m (infinity: none).
  virtual double travel_m(const Scenario& scenario, RobotType type, const Eigen::Vector3d& from,
                          const Eigen::Vector3d& to) const = 0;
  /// The planner of a robot type's class, whose obstacles the task paths go around
  /// (common/motion/task_path_environment.hpp); nullptr: free-world task paths.
  virtual const environment::PathPlanner* task_planner(RobotType) const { return nullptr; }
};

/// How the problem is built from a scenario.
struct ProblemOptions {
  Objective objective = Objective::kMinMax;
  ConstraintSwitches constraints;
  /// s_min (Table A.1), in [0, 1]; unset: the scenario's min_suitability.
  std::optional<double> min_suitability;
  /// Work committed before this problem's sequences begin (re-planning); default none.
  CommittedWork committed = {};
  /// Planned path lengths (obstacles); null: planar distances (eq. 3.9), one class, or, when
  /// the scenario has obstacles or a map, a leg model made for this problem alone (callers
  /// that build many problems keep one: leg_model_for(), environment_legs.hpp).
  std::shared_ptr<const LegModel> legs = {};
};

class AllocationProblem {
 public:
  AllocationProblem(const Scenario& scenario, const ProblemOptions& options);

  int task_count() const { return task_count_; }    ///< N
  int robot_count() const { return robot_count_; }  ///< M
  Objective objective() const { return objective_; }
  const ConstraintSwitches& constraints() const { return constraints_; }
  double min_suitability() const { return min_suitability_; }
  /// Routes end at each robot's start: usage includes the final leg home.
  bool return_to_start() const { return return_to_start_; }

  /// Distance classes: robots of one class travel the same legs (1 in an empty world).
  int class_count() const { return class_count_; }
  int robot_class(int robot) const { return robot_class_.empty() ? 0 : robot_class_[robot]; }
  /// Δs between task locations a and b for robots of class `cls`, metres: eq. 3.9's planar
  /// distance in an empty world, the planned path length with obstacles.
  double class_task_distance(int cls, int a, int b) const {
    return class_task_distance_.empty()
               ? task_distance(a, b)
               : class_task_distance_[cls][static_cast<std::size_t>(a) * task_count_ + b];
  }
  /// Δs between task locations a and b travelled by robot i, metres.
  double task_distance(int robot, int a, int b) const {
    return class_task_distance(robot_class(robot), a, b);
  }
  /// The shortest Δs between a and b over every class, metres: a lower bound on any robot's
  /// leg (and the planar distance of eq. 3.9 in an empty world). Heuristics and bounds only.
  double task_distance(int a, int b) const {
    return task_distance_.empty() ? planar(task_xy_[a], task_xy_[b])
                                  : task_distance_[static_cast<std::size_t>(a) * task_count_ + b];
  }
  /// The longest Δs between a and b over every class, metres (upper bounds only).
  double max_task_distance(int a, int b) const {
    double longest = class_task_distance(0, a, b);
    for (int c = 1; c < class_count_; ++c)
      longest = std::max(longest, class_task_distance(c, a, b));
    return longest;
  }
  /// Δs from robot i's start to task j (eq. 3.9, planar, or its class's path), metres.
  double start_distance(int robot, int task) const {
    return start_distance_.empty()
               ? planar(start_xy_[robot], task_xy_[task])
               : start_distance_[static_cast<std::size_t>(robot) * task_count_ + task];
  }
  /// Δs from `from` (a task index, or -1 for the robot's start) to task j for robot i.
  double leg_distance(int robot, int from, int task) const {
    return from < 0 ? start_distance(robot, task) : task_distance(robot, from, task);
  }
  /// Planar location of task j / robot i's start (x, y), metres.
  double task_x(int task) const { return task_xy_[task].x; }
  double task_y(int task) const { return task_xy_[task].y; }
  double start_x(int robot) const { return start_xy_[robot].x; }
  double start_y(int robot) const { return start_xy_[robot].y; }
  /// c_j: distance travelled while performing task j (eq. 3.8), metres.
  double task_cost(int task) const { return task_cost_[task]; }
  /// May robot i take task j: suitability (if enforced), Task::only_robots (always) and, with
  /// LegDistances, a path from its start.
  bool allowed(int robot, int task) const {
    if (!type_allowed_[robot_type_[robot]][task_type_[task]]) return false;
    if (!class_task_distance_.empty() && !std::isfinite(start_distance(robot, task))) return false;
    const int listed = only_list_[task];
    return listed < 0 ||
           std::binary_search(only_robots_[listed].begin(), only_robots_[listed].end(), robot);
  }
  /// Robots allowed to take task j, ascending.
  std::span<const int> allowed_robots(int task) const {
    return allowed_robots_[allowed_list_[task]];
  }
  /// s_ij from Table A.9 (informational; the mask above already applies s_min).
  double suitability(int robot, int task) const {
    return suitability_[robot_type_[robot]][task_type_[task]];
  }
  /// P_j as task indices, ascending (empty when prerequisites are off).
  std::span<const int> prerequisites(int task) const { return prerequisites_[task]; }
  /// Tasks that list j as a prerequisite, ascending (empty when prerequisites are off).
  std::span<const int> dependants(int task) const { return dependants_[task]; }
  bool has_prerequisites() const { return has_prerequisites_; }
  /// u_i,max in metres; infinity when unlimited or when capacity is off.
  double capacity(int robot) const { return capacity_[robot]; }
  /// V_max of robot i's type (Table A.2), m/s; used only by the timeline.
  double max_speed_mps(int robot) const { return max_speed_mps_[robot]; }
  /// Usage robot i has committed before its sequence (CommittedWork), m; 0 normally.
  double committed_usage(int robot) const { return committed_usage_[robot]; }
  /// When robot i may begin its sequence (CommittedWork), s; 0 normally. Timeline only.
  double ready_s(int robot) const { return ready_s_[robot]; }
  /// Earliest start of task j (CommittedWork), s; 0 normally. Timeline only.
  double release_s(int task) const { return release_s_[task]; }

  int task_id(int task) const { return task_ids_[task]; }
  int robot_id(int robot) const { return robot_ids_[robot]; }
  /// Index of the task / robot with this scenario id, or -1.
  int task_index(int id) const;
  int robot_index(int id) const;
  const std::string& scenario_name() const { return scenario_name_; }

 private:
  void use_leg_distances(const LegDistances& legs);
  void use_environment_task_costs(const Scenario& scenario, const LegModel& legs);

  int task_count_ = 0;
  int robot_count_ = 0;
  Objective objective_ = Objective::kMinMax;
  ConstraintSwitches constraints_;
  double min_suitability_ = 0.65;
  bool return_to_start_ = false;
  bool has_prerequisites_ = false;
  std::string scenario_name_;
  struct Point {
    double x, y;
  };
  // eq. 3.9: planar distance; heights do not enter Δs (aerial work is in c_j).
  static double planar(const Point& a, const Point& b) { return std::hypot(b.x - a.x, b.y - a.y); }
  std::vector<Point> task_xy_;
  std::vector<Point> start_xy_;
  std::vector<double> task_distance_;  // N x N, empty: computed on demand; with classes the
                                       // per-entry minimum over classes
  std::vector<std::vector<double>> class_task_distance_;  // per class N x N (LegDistances)
  std::vector<int> robot_class_;                          // per robot (LegDistances), or empty
  int class_count_ = 1;
  std::vector<double> start_distance_;  // M x N, empty: computed on demand
  std::vector<double> task_cost_;
  std::vector<int> robot_type_;  // RobotType per robot
  std::vector<int> task_type_;   // TaskType per task
  SuitabilityTable suitability_{};
  // s_ij >= s_min (eq. 3.15) or suitability off, per (robot type, task type)
  std::array<std::array<bool, kTaskTypeCount>, kRobotTypeCount> type_allowed_{};
  std::vector<int> only_list_;                    // per task: index into only_robots_, or -1
  std::vector<std::vector<int>> only_robots_;     // Task::only_robots as robot indices, ascending
  std::vector<int> allowed_list_;                 // per task: index into allowed_robots_
  std::vector<std::vector<int>> allowed_robots_;  // one list per task type, then per restricted
  std::vector<std::vector<int>> prerequisites_;
  std::vector<std::vector<int>> dependants_;
  std::vector<double> capacity_;
  std::vector<double> max_speed_mps_;
  std::vector<double> committed_usage_;
  std::vector<double> ready_s_;
  std::vector<double> release_s_;
  std::vector<int> task_ids_;
  std::vector<int> robot_ids_;
};

}  // namespace tcf::alloc
