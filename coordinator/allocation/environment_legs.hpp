#pragma once
// The allocation's leg lengths in a world with obstacles: the planned path of each robot's
// class (common/environment), not eq. 3.9's straight line. Built once per mission (the
// coordinator keeps it for every re-plan, tcf allocate builds the same), it plans each class's
// table of task places on both cores and keeps it: a problem over known places (the mission,
// a re-plan's remainder) reads the task-to-task lengths from it, one with new places (an added
// task) plans the table again over old and new, and only the robots' starts are planned per
// problem.
#include <map>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "common/environment/path_planner.hpp"
#include "common/environment/robot_class.hpp"
#include "coordinator/allocation/problem.hpp"

namespace tcf::alloc {

class EnvironmentLegs : public LegModel {
 public:
  /// Planners for every robot class of the scenario's robot types (its environment must be
  /// the one of every scenario later asked about). `threads` >= 1 plan the tables.
  explicit EnvironmentLegs(const Scenario& scenario, int threads = 2);

  LegDistances distances(const Scenario& scenario) const override;
  double travel_m(const Scenario& scenario, RobotType type, const Eigen::Vector3d& from,
                  const Eigen::Vector3d& to) const override;

  /// The class of a robot type and its planner.
  const environment::PathPlanner& planner(RobotType type) const;
  const environment::PathPlanner* task_planner(RobotType type) const override {
    return &planner(type);
  }

 private:
  struct Class {
    environment::RobotClass robot;
    std::unique_ptr<environment::PathPlanner> planner;
    // Every task place asked about so far, its index in the table, and the table (row-major).
    std::vector<Eigen::Vector2d> known_xy;
    std::map<std::pair<double, double>, std::size_t> index_of;
    std::vector<double> known_m;
  };
  int class_of(RobotType type) const;
  std::vector<double> task_table(Class& cls, const std::vector<Eigen::Vector2d>& xy) const;

  int threads_;
  mutable std::mutex mutex_;            // distances() may be asked from several threads
  mutable std::vector<Class> classes_;  // one per distinct RobotClass
  std::array<int, kRobotTypeCount> class_of_type_{};
};

/// The scenario's leg model: EnvironmentLegs when it has obstacles or a map, else null
/// (planar distances).
std::shared_ptr<const LegModel> leg_model_for(const Scenario& scenario);

}  // namespace tcf::alloc
