#include "coordinator/allocation/problem.hpp"

#include <algorithm>
#include <limits>
#include <unordered_map>

#include "common/core/error.hpp"
#include "common/motion/task_path_environment.hpp"
#include "coordinator/allocation/environment_legs.hpp"

namespace tcf::alloc {

const char* to_string(Objective objective) {
  switch (objective) {
    case Objective::kMinMax:
      return "minmax";
    case Objective::kMinCost:
      return "mincost";
    case Objective::kMakespan:
      return "makespan";
    case Objective::kSum:
      return "sum";
  }
  return "?";
}

std::optional<Objective> objective_from_string(const std::string& name) {
  for (Objective o :
       {Objective::kMinMax, Objective::kMinCost, Objective::kMakespan, Objective::kSum}) {
    if (name == to_string(o)) return o;
  }
  return std::nullopt;
}

ConstraintSwitches constraints_ignoring(const std::vector<std::string>& ignored) {
  ConstraintSwitches on;
  for (const std::string& item : ignored) {
    if (item == "prerequisites") {
      on.prerequisites = false;
    } else if (item == "suitability") {
      on.suitability = false;
    } else if (item == "capacity") {
      on.capacity = false;
    } else {
      throw InputError("--ignore: unknown constraint '" + item +
                       "' (expected prerequisites, suitability, capacity)");
    }
  }
  return on;
}

namespace {
// One CommittedWork vector: `count` zeros when empty, else checked (size, finite, >= 0).
std::vector<double> committed_values(const std::vector<double>& values, int count,
                                     const std::string& name) {
  if (values.empty()) return std::vector<double>(count, 0.0);
  if (static_cast<int>(values.size()) != count) {
    throw InputError("committed." + name + ": " + std::to_string(values.size()) + " values for " +
                     std::to_string(count) + " entries");
  }
  for (double v : values) {
    if (!(std::isfinite(v) && v >= 0.0)) {
      throw InputError("committed." + name + ": values must be finite and >= 0");
    }
  }
  return values;
}
}  // namespace

AllocationProblem::AllocationProblem(const Scenario& scenario, const ProblemOptions& options)
    : task_count_(static_cast<int>(scenario.tasks.size())),
      robot_count_(static_cast<int>(scenario.robots.size())),
      objective_(options.objective),
      constraints_(options.constraints),
      min_suitability_(options.min_suitability.value_or(scenario.min_suitability)),
      return_to_start_(scenario.return_to_start),
      scenario_name_(scenario.name) {
  const int n = task_count_;
  const int m = robot_count_;
  if (m == 0) throw InputError(scenario.source_path + ": robots: no robots to allocate to");
  if (!(min_suitability_ >= 0.0 && min_suitability_ <= 1.0)) {
    throw InputError("min_suitability: must be in [0, 1]");
  }
  std::unordered_map<int, int> task_of_id;
  std::unordered_map<int, int> robot_of_id;
  for (int j = 0; j < n; ++j) task_of_id[scenario.tasks[j].id] = j;
  for (int i = 0; i < m; ++i) robot_of_id[scenario.robots[i].id] = i;

  // Dense distance tables while they are small (a load is cheaper than a hypot); beyond,
  // the accessors compute the same std::hypot on demand, so every value is bit-identical.
  // GrdTA reads each start distance about once, so that table pays off only when small.
  constexpr std::size_t kDenseTaskEntries = std::size_t{1} << 22;   // 32 MB of doubles
  constexpr std::size_t kDenseStartEntries = std::size_t{1} << 20;  // 8 MB
  task_ids_.resize(n);
  task_cost_.resize(n);
  task_xy_.resize(n);
  task_type_.resize(n);
  for (int a = 0; a < n; ++a) {
    const Task& task = scenario.tasks[a];
    task_ids_[a] = task.id;
    task_cost_[a] = task.cost;
    task_xy_[a] = {task.location.x(), task.location.y()};
    task_type_[a] = static_cast<int>(task.type);
  }
  if (static_cast<std::size_t>(n) * n <= kDenseTaskEntries) {
    task_distance_.resize(static_cast<size_t>(n) * n);
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) task_distance_[a * n + b] = planar(task_xy_[a], task_xy_[b]);
    }
  }

  robot_ids_.resize(m);
  capacity_.resize(m);
  max_speed_mps_.resize(m);
  start_xy_.resize(m);
  robot_type_.resize(m);
  for (int i = 0; i < m; ++i) {
    const Robot& robot = scenario.robots[i];
    robot_ids_[i] = robot.id;
    capacity_[i] = constraints_.capacity ? robot.capacity : std::numeric_limits<double>::infinity();
    max_speed_mps_[i] = scenario.params(robot.type).max_speed_mps;
    start_xy_[i] = {robot.start.x(), robot.start.y()};
    robot_type_[i] = static_cast<int>(robot.type);
  }
  if (static_cast<std::size_t>(m) * n <= kDenseStartEntries) {
    start_distance_.resize(static_cast<size_t>(m) * n);
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < n; ++j) start_distance_[i * n + j] = planar(start_xy_[i], task_xy_[j]);
    }
  }
  std::shared_ptr<const LegModel> legs = options.legs;
  if (!legs && !scenario.environment.empty()) legs = std::make_shared<EnvironmentLegs>(scenario);
  if (legs) use_leg_distances(legs->distances(scenario));
  suitability_ = scenario.suitability;
  for (int r = 0; r < kRobotTypeCount; ++r) {
    for (int t = 0; t < kTaskTypeCount; ++t) {
      type_allowed_[r][t] = !constraints_.suitability || suitability_[r][t] >= min_suitability_;
    }  // eq. 3.15
  }
  only_list_.assign(n, -1);
  for (int j = 0; j < n; ++j) {
    const Task& task = scenario.tasks[j];
    if (task.only_robots.empty()) continue;
    std::vector<int> listed;  // robot indices; ids of no robot of this scenario allow none
    for (int id : task.only_robots) {
      const auto it = robot_of_id.find(id);
      if (it != robot_of_id.end()) listed.push_back(it->second);
    }
    std::sort(listed.begin(), listed.end());
    only_list_[j] = static_cast<int>(only_robots_.size());
    only_robots_.push_back(std::move(listed));
  }

  committed_usage_ = committed_values(options.committed.usage_m, m, "usage_m");
  ready_s_ = committed_values(options.committed.ready_s, m, "ready_s");
  release_s_ = committed_values(options.committed.release_s, n, "release_s");

  // Tasks of one type without a robot list share one list of allowed robots.
  allowed_robots_.assign(kTaskTypeCount, {});
  allowed_list_.assign(n, 0);
  std::array<bool, kTaskTypeCount> type_listed{};
  for (int j = 0; j < n; ++j) {
    if (only_list_[j] >= 0) {
      allowed_list_[j] = static_cast<int>(allowed_robots_.size());
      allowed_robots_.emplace_back();
    } else {
      allowed_list_[j] = task_type_[j];
      if (type_listed[task_type_[j]]) continue;
      type_listed[task_type_[j]] = true;
    }
    for (int i = 0; i < m; ++i) {
      if (allowed(i, j)) allowed_robots_[allowed_list_[j]].push_back(i);
    }
  }
  if (legs) use_environment_task_costs(scenario, *legs);

  prerequisites_.assign(n, {});
  dependants_.assign(n, {});
  if (constraints_.prerequisites) {
    for (int j = 0; j < n; ++j) {
      for (int id : scenario.tasks[j].prerequisites) {
        const auto it = task_of_id.find(id);
        if (it == task_of_id.end()) {
          throw InputError(scenario.source_path + ": tasks: task " + std::to_string(task_ids_[j]) +
                           " names unknown prerequisite " + std::to_string(id));
        }
        if (std::find(prerequisites_[j].begin(), prerequisites_[j].end(), it->second) ==
            prerequisites_[j].end()) {
          prerequisites_[j].push_back(it->second);
          dependants_[it->second].push_back(j);
        }
      }
      has_prerequisites_ = has_prerequisites_ || !prerequisites_[j].empty();
    }
    for (auto& list : prerequisites_) std::sort(list.begin(), list.end());
    for (auto& list : dependants_) std::sort(list.begin(), list.end());
  }
}

void AllocationProblem::use_leg_distances(const LegDistances& legs) {
  const std::size_t n = task_count_, m = robot_count_;
  const int classes = static_cast<int>(legs.task_task_m.size());
  if (classes < 1 || legs.robot_class.size() != m || legs.start_task_m.size() != m * n) {
    throw InputError("legs: need one class per robot, N x N per class and M x N starts");
  }
  for (const auto& table : legs.task_task_m) {
    if (table.size() != n * n) throw InputError("legs: a class table is not N x N");
  }
  for (int c : legs.robot_class) {
    if (c < 0 || c >= classes) throw InputError("legs: robot class out of range");
  }
  class_count_ = classes;
  robot_class_ = legs.robot_class;
  class_task_distance_ = legs.task_task_m;
  start_distance_ = legs.start_task_m;
  task_distance_ = class_task_distance_[0];  // per entry the minimum over classes
  for (int c = 1; c < classes; ++c) {
    for (std::size_t e = 0; e < n * n; ++e) {
      task_distance_[e] = std::min(task_distance_[e], class_task_distance_[c][e]);
    }
  }
}

// c_j of a raster or patrol whose area an obstacle blocks: the length of the path around it
// (environment_task_cost), the largest over the robot types allowed to take it, so no robot
// that may take it is planned short. A task whose path nothing blocks keeps Task::cost.
void AllocationProblem::use_environment_task_costs(const Scenario& scenario, const LegModel& legs) {
  for (int j = 0; j < task_count_; ++j) {
    const Task& task = scenario.tasks[j];
    if (task.type != TaskType::kC && task.type != TaskType::kD) continue;
    std::array<bool, kRobotTypeCount> seen{};
    std::optional<double> cost;
    for (const int i : allowed_robots(j)) {
      const auto type = static_cast<RobotType>(robot_type_[i]);
      if (seen[robot_type_[i]]) continue;
      seen[robot_type_[i]] = true;
      const environment::PathPlanner* planner = legs.task_planner(type);
      if (planner == nullptr) continue;
      const double c = motion::environment_task_cost(task, type, scenario.params(type), *planner);
      cost = std::max(cost.value_or(c), c);
    }
    if (cost) task_cost_[j] = *cost;
  }
}

int AllocationProblem::task_index(int id) const {
  if (id >= 0 && id < task_count_ && task_ids_[id] == id) return id;  // ids are unique
  const auto it = std::find(task_ids_.begin(), task_ids_.end(), id);
  return it == task_ids_.end() ? -1 : static_cast<int>(it - task_ids_.begin());
}

int AllocationProblem::robot_index(int id) const {
  if (id >= 0 && id < robot_count_ && robot_ids_[id] == id) return id;
  const auto it = std::find(robot_ids_.begin(), robot_ids_.end(), id);
  return it == robot_ids_.end() ? -1 : static_cast<int>(it - robot_ids_.begin());
}

}  // namespace tcf::alloc
