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

int EnvironmentLegs::class_of(RobotType type) const {
  return class_of_type_[static_cast<int>(type)];
}

const environment::PathPlanner& EnvironmentLegs::planner(RobotType type) const {
  return *classes_[class_of(type)].planner;
}

std::vector<double> EnvironmentLegs::task_table(Class& cls,
                                                const std::vector<Eigen::Vector2d>& xy) const {
  bool all_known = true;
  for (const Eigen::Vector2d& p : xy) {
    if (cls.index_of.contains({p.x(), p.y()})) continue;
    all_known = false;
    cls.index_of.emplace(std::make_pair(p.x(), p.y()), cls.known_xy.size());
    cls.known_xy.push_back(p);
  }
  const std::size_t known = cls.known_xy.size();
  if (!all_known || cls.known_m.size() != known * known) {
    const environment::PathCostTable table(*cls.planner, cls.known_xy, threads_);
    cls.known_m.assign(known * known, 0.0);
    for (std::size_t a = 0; a < known; ++a) {
      for (std::size_t b = 0; b < known; ++b) cls.known_m[a * known + b] = table.length_m(a, b);
    }
  }
  const std::size_t n = xy.size();
  std::vector<std::size_t> index(n);
  for (std::size_t j = 0; j < n; ++j) index[j] = cls.index_of.at({xy[j].x(), xy[j].y()});
  std::vector<double> out(n * n);
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = 0; b < n; ++b) out[a * n + b] = cls.known_m[index[a] * known + index[b]];
  }
  return out;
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
    const int c = class_of(robot.type);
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

double EnvironmentLegs::travel_m(const Scenario& /*scenario*/, RobotType type,
                                 const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
  const std::lock_guard lock(mutex_);
  return classes_[class_of(type)].planner->path_length_m(xy(from), xy(to));
}

std::shared_ptr<const LegModel> leg_model_for(const Scenario& scenario) {
  if (scenario.environment.empty()) return nullptr;
  return std::make_shared<EnvironmentLegs>(scenario);
}

}  // namespace tcf::alloc
