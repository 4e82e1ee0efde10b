#include "coordinator/allocation/environment_legs.hpp"

#include <cmath>

#include "common/environment/path_cost_table.hpp"

namespace tcf::alloc {
namespace {

Eigen::Vector2d xy(const Eigen::Vector3d& p) { return {p.x(), p.y()}; }

}  // namespace

EnvironmentLegs::EnvironmentLegs(const Scenario& scenario, int threads) : threads_(threads) {
  for (int t = 0; t < kRobotTypeCount; ++t) {
    const auto type = static_cast<RobotType>(t);
    const environment::RobotClass robot = environment::robot_class(scenario, type);
    int found = -1;
    for (int c = 0; c < static_cast<int>(classes_.size()); ++c) {
      if (classes_[c].robot == robot) found = c;
    }
    if (found < 0) {
      found = static_cast<int>(classes_.size());
      classes_.push_back(
          {robot, std::make_unique<environment::PathPlanner>(scenario.environment, robot), {}, {}});
    }
    class_of_type_[t] = found;
  }
}

int EnvironmentLegs::class_of(const Scenario&, RobotType type) const {
  return class_of_type_[static_cast<int>(type)];
}

const environment::PathPlanner& EnvironmentLegs::planner(RobotType type) const {
  return *classes_[class_of_type_[static_cast<int>(type)]].planner;
}

const std::vector<double>& EnvironmentLegs::task_table(
    Class& cls, const std::vector<Eigen::Vector2d>& tasks_xy) const {
  if (cls.tasks_xy != tasks_xy || cls.task_task_m.size() != tasks_xy.size() * tasks_xy.size()) {
    const environment::PathCostTable table(*cls.planner, tasks_xy, threads_);
    const std::size_t n = tasks_xy.size();
    cls.task_task_m.assign(n * n, 0.0);
    for (std::size_t a = 0; a < n; ++a) {
      for (std::size_t b = 0; b < n; ++b) cls.task_task_m[a * n + b] = table.length_m(a, b);
    }
    cls.tasks_xy = tasks_xy;
  }
  return cls.task_task_m;
}

LegDistances EnvironmentLegs::distances(const Scenario& scenario) const {
  const std::lock_guard lock(mutex_);
  const std::size_t n = scenario.tasks.size(), m = scenario.robots.size();
  std::vector<Eigen::Vector2d> tasks_xy(n);
  for (std::size_t j = 0; j < n; ++j) tasks_xy[j] = xy(scenario.tasks[j].location);

  // Only the classes some robot has become tables, numbered in order of first use.
  LegDistances legs;
  std::vector<int> table_of_class(classes_.size(), -1);
  legs.robot_class.resize(m);
  legs.start_task_m.resize(m * n);
  for (std::size_t i = 0; i < m; ++i) {
    const Robot& robot = scenario.robots[i];
    const int c = class_of(scenario, robot.type);
    if (table_of_class[c] < 0) {
      table_of_class[c] = static_cast<int>(legs.task_task_m.size());
      legs.task_task_m.push_back(task_table(classes_[c], tasks_xy));
    }
    legs.robot_class[i] = table_of_class[c];
    const environment::PathPlanner& planner = *classes_[c].planner;
    for (std::size_t j = 0; j < n; ++j) {
      legs.start_task_m[i * n + j] = planner.path_length_m(xy(robot.start), tasks_xy[j]);
    }
  }
  return legs;
}

double EnvironmentLegs::travel_m(const Scenario& scenario, RobotType type,
                                 const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
  const std::lock_guard lock(mutex_);
  return classes_[class_of(scenario, type)].planner->path_length_m(xy(from), xy(to));
}

std::shared_ptr<const LegModel> leg_model_for(const Scenario& scenario) {
  if (scenario.environment.empty()) return nullptr;
  return std::make_shared<EnvironmentLegs>(scenario);
}

}  // namespace tcf::alloc
