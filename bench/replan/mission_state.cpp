#include "bench/replan/mission_state.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "coordinator/allocation/allocator.hpp"

namespace tcf::bench {

Plan coordinator_plan(const Scenario& scenario) {
  alloc::AllocatorOptions options;  // GrdGenTA, MinMax, SearchParams defaults
  Rng rng(1);
  const alloc::AllocationResult result = alloc::allocate(scenario, options, rng);
  Plan plan;
  for (const alloc::RobotPlan& robot : result.robots) plan[robot.robot_id] = robot.task_ids;
  return plan;
}

alloc::ReplanRequest interrupt(const Scenario& scenario, const Plan& plan, double share,
                               const std::vector<int>& lost) {
  std::map<int, std::size_t> prefix;  // robot id -> tasks done
  for (const auto& [robot, ids] : plan) {
    prefix[robot] = static_cast<std::size_t>(std::lround(share * static_cast<double>(ids.size())));
  }
  std::set<int> done;
  for (bool changed = true; changed;) {  // cut each prefix at a task whose prerequisite is not done
    changed = false;
    done.clear();
    for (const auto& [robot, ids] : plan) done.insert(ids.begin(), ids.begin() + prefix[robot]);
    for (const auto& [robot, ids] : plan) {
      for (std::size_t k = 0; k < prefix[robot]; ++k) {
        const Task& task = scenario.tasks[scenario.task_index(ids[k])];
        const bool ready = std::all_of(task.prerequisites.begin(), task.prerequisites.end(),
                                       [&](int p) { return done.count(p) > 0; });
        if (!ready) {
          prefix[robot] = k;
          changed = true;
          break;
        }
      }
    }
  }
  alloc::ReplanRequest request;
  request.scenario = &scenario;
  request.done = done;
  for (const Robot& robot : scenario.robots) {
    const auto it = plan.find(robot.id);
    const std::vector<int> ids = it == plan.end() ? std::vector<int>{} : it->second;
    const std::size_t k = prefix[robot.id];
    request.current[robot.id].assign(ids.begin() + k, ids.end());
    if (std::find(lost.begin(), lost.end(), robot.id) != lost.end()) continue;
    alloc::LiveRobot live{robot.id, robot.start, 0.0, -1};
    for (std::size_t q = 0; q < k; ++q) {  // eq. 3.8-3.10 along the done prefix
      const Task& task = scenario.tasks[scenario.task_index(ids[q])];
      live.usage_m += std::hypot(task.location.x() - live.position_m.x(),
                                 task.location.y() - live.position_m.y()) +
                      task.cost;
      live.position_m = task.location;
    }
    if (k < ids.size()) {
      const Task& next = scenario.tasks[scenario.task_index(ids[k])];
      if (std::all_of(next.prerequisites.begin(), next.prerequisites.end(),
                      [&](int p) { return done.count(p) > 0; })) {
        live.frozen_task = next.id;
      }
    }
    request.live.push_back(live);
  }
  return request;
}

}  // namespace tcf::bench
