#include "coordinator/allocation/replan_remainder.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "common/core/error.hpp"

namespace tcf::alloc {
namespace {

enum class State { kOpen, kDone, kExcluded, kFrozen };

// eq. 3.9: planar distance, as the problem tables use it.
double planar(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::hypot(b.x() - a.x(), b.y() - a.y());
}

int task_index_of(const Scenario& scenario, int id, const std::string& field) {
  const int index = scenario.task_index(id);
  if (index < 0) throw InputError(field + ": unknown task " + std::to_string(id));
  return index;
}

// Per scenario task its state; per scenario robot the LiveRobot (or null). Throws InputError
// for contradictions.
std::vector<State> classify(const ReplanRequest& request,
                            std::vector<const LiveRobot*>& live_of_robot) {
  const Scenario& s = *request.scenario;
  std::vector<State> state(s.tasks.size(), State::kOpen);
  for (int id : request.done) state[task_index_of(s, id, "replan: done")] = State::kDone;
  for (int id : request.excluded) {
    const int j = task_index_of(s, id, "replan: excluded");
    if (state[j] == State::kDone) {
      throw InputError("replan: excluded: task " + std::to_string(id) + " is also done");
    }
    state[j] = State::kExcluded;
  }
  live_of_robot.assign(s.robots.size(), nullptr);
  for (const LiveRobot& live : request.live) {
    const std::string field = "replan: live robot " + std::to_string(live.robot_id);
    const int i = s.robot_index(live.robot_id);
    if (i < 0) throw InputError(field + ": not in the scenario");
    if (live_of_robot[i] != nullptr) throw InputError(field + ": listed twice");
    if (!live.position_m.allFinite()) throw InputError(field + ": position_m must be finite");
    if (!(std::isfinite(live.usage_m) && live.usage_m >= 0.0)) {
      throw InputError(field + ": usage_m must be finite and >= 0");
    }
    live_of_robot[i] = &live;
    if (live.frozen_task < 0) continue;
    const int j = task_index_of(s, live.frozen_task, field + ": frozen_task");
    if (state[j] != State::kOpen) {
      throw InputError(field + ": frozen_task " + std::to_string(live.frozen_task) +
                       (state[j] == State::kFrozen ? " is frozen on another robot too"
                                                   : " is done or excluded"));
    }
    state[j] = State::kFrozen;
  }
  for (const auto& [robot_id, ids] : request.current) {
    const std::string field = "replan: current robot " + std::to_string(robot_id);
    if (s.robot_index(robot_id) < 0) throw InputError(field + ": not in the scenario");
    for (int id : ids) task_index_of(s, id, field);
  }
  return state;
}

// The robot's frozen task (scenario index) or -1.
int frozen_index(const Scenario& s, const LiveRobot& live) {
  return live.frozen_task < 0 ? -1 : s.task_index(live.frozen_task);
}

}  // namespace

Remainder build_remainder(const ReplanRequest& request) {
  if (request.scenario == nullptr) throw InputError("replan: scenario: missing");
  const Scenario& s = *request.scenario;
  const ProblemOptions& options = request.problem;
  const double s_min = options.min_suitability.value_or(s.min_suitability);
  std::vector<const LiveRobot*> live_of;
  const std::vector<State> state = classify(request, live_of);
  const int n = static_cast<int>(s.tasks.size());

  Remainder out;
  out.scenario.name = s.name + "-remainder";
  out.scenario.source_path = s.source_path;
  out.scenario.min_suitability = s.min_suitability;
  out.scenario.suitability = s.suitability;
  out.scenario.robot_types = s.robot_types;
  out.scenario.return_to_start = s.return_to_start;
  out.scenario.environment = s.environment;
  ProblemOptions remainder_options = options;
  CommittedWork& committed = remainder_options.committed;
  committed = CommittedWork{};
  std::vector<double> ready_of_task(n, 0.0);  // frozen task index -> its robot's ready time
  for (int i = 0; i < static_cast<int>(s.robots.size()); ++i) {
    if (live_of[i] == nullptr) continue;
    const LiveRobot& live = *live_of[i];
    Robot robot = s.robots[i];
    const double speed = s.params(robot.type).max_speed_mps;
    const int f = frozen_index(s, live);
    double usage = live.usage_m, ready = 0.0;
    robot.start = live.position_m;
    if (f >= 0) {  // eq. 3.8: the leg to the frozen task and its cost are committed
      const double leg_m =
          options.legs ? options.legs->travel_m(s, robot.type, live.position_m, s.tasks[f].location)
                       : planar(live.position_m, s.tasks[f].location);
      const double work = leg_m + s.tasks[f].cost;
      usage += work;
      ready = work / speed;
      ready_of_task[f] = ready;
      robot.start = s.tasks[f].location;
    }
    if (std::isfinite(robot.capacity)) robot.capacity = std::max(0.0, robot.capacity - usage);
    committed.usage_m.push_back(usage);
    committed.ready_s.push_back(ready);
    out.frozen.push_back(f < 0 ? -1 : s.tasks[f].id);
    out.scenario.robots.push_back(robot);
  }

  // Open tasks in a topological order of the open prerequisite graph (Kahn, FIFO from the
  // scenario order), so that a task's reason can name an unallocatable prerequisite.
  const bool with_prerequisites = options.constraints.prerequisites;
  std::vector<int> waiting(n, 0);
  std::vector<std::vector<int>> dependants(n);
  for (int j = 0; j < n; ++j) {
    if (state[j] != State::kOpen) continue;
    out.open.push_back(s.tasks[j].id);
    if (!with_prerequisites) continue;
    for (int id : s.tasks[j].prerequisites) {
      const int p = task_index_of(s, id, "tasks: task " + std::to_string(s.tasks[j].id));
      if (state[p] != State::kOpen) continue;
      ++waiting[j];
      dependants[p].push_back(j);
    }
  }
  std::sort(out.open.begin(), out.open.end());
  std::deque<int> ready;
  for (int j = 0; j < n; ++j) {
    if (state[j] == State::kOpen && waiting[j] == 0) ready.push_back(j);
  }
  std::vector<char> kept(n, 0);
  std::vector<int> order;
  while (!ready.empty()) {
    const int j = ready.front();
    ready.pop_front();
    order.push_back(j);
    for (int d : dependants[j]) {
      if (--waiting[d] == 0) ready.push_back(d);
    }
  }
  if (static_cast<int>(order.size()) != static_cast<int>(out.open.size())) {
    throw InputError("replan: scenario: the open tasks' prerequisites form a cycle");
  }

  for (int j : order) {
    const Task& task = s.tasks[j];
    std::string reason;
    std::vector<int> prerequisites = with_prerequisites ? task.prerequisites : std::vector<int>{};
    std::sort(prerequisites.begin(), prerequisites.end());
    for (int id : prerequisites) {  // eq. 3.16: every prerequisite done, frozen or planned
      const int p = s.task_index(id);
      if (state[p] == State::kExcluded) {
        reason = "prerequisite " + std::to_string(id) + " was cancelled";
      } else if (state[p] == State::kOpen && !kept[p]) {
        reason = "prerequisite " + std::to_string(id) + " is unallocatable";
      }
      if (!reason.empty()) break;
    }
    if (reason.empty()) {
      bool suitable = false, both = false, fits = false;
      for (const Robot& robot : out.scenario.robots) {
        const bool ok_type = !options.constraints.suitability ||
                             s.suitability_of(robot.type, task.type) >= s_min;  // eq. 3.15
        const bool ok_list =
            task.only_robots.empty() || std::find(task.only_robots.begin(), task.only_robots.end(),
                                                  robot.id) != task.only_robots.end();
        suitable = suitable || ok_type;
        if (!ok_type || !ok_list) continue;
        both = true;
        const auto leg_m = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
          return options.legs ? options.legs->travel_m(s, robot.type, a, b) : planar(a, b);
        };
        const double alone = leg_m(robot.start, task.location) + task.cost +
                             (s.return_to_start ? leg_m(task.location, robot.start) : 0.0);
        fits = fits || !options.constraints.capacity || alone <= robot.capacity;  // eq. 3.14
      }
      if (out.scenario.robots.empty()) {
        reason = "no robot is live";
      } else if (!suitable) {
        reason = "no live robot is suitable (s_ij < s_min)";
      } else if (!both) {
        reason = "no live robot is both suitable and in its only_robots";
      } else if (!fits) {
        reason = "exceeds every live robot's remaining capacity";
      }
    }
    if (!reason.empty()) {
      out.unallocatable.push_back({task.id, reason});
      continue;
    }
    kept[j] = 1;
  }

  for (int j = 0; j < n; ++j) {  // scenario order, as the problem's indices
    if (!kept[j]) continue;
    Task task = s.tasks[j];
    double release = 0.0;
    std::vector<int> prerequisites;
    for (int id : with_prerequisites ? task.prerequisites : std::vector<int>{}) {
      const int p = s.task_index(id);
      if (state[p] == State::kFrozen) release = std::max(release, ready_of_task[p]);
      if (kept[p]) prerequisites.push_back(id);
    }
    task.prerequisites = std::move(prerequisites);
    committed.release_s.push_back(release);
    out.scenario.tasks.push_back(std::move(task));
  }
  if (!out.scenario.robots.empty()) {
    out.problem = std::make_unique<AllocationProblem>(out.scenario, remainder_options);
  }
  return out;
}

}  // namespace tcf::alloc
