#pragma once
// Seeded random scenarios for the property tests: mixed robot types (Table A.9 suitability),
// random task types and costs, a random prerequisite DAG whose edges cross robots freely,
// sometimes finite capacities, sometimes return_to_start.
#include <utility>
#include <vector>

#include "common/core/rng.hpp"
#include "common/scenario/scenario.hpp"
#include "tests/allocation/thesis_scenarios.hpp"

namespace tcf::test {

inline Scenario random_scenario(std::uint64_t seed) {
  Rng rng(seed);
  Scenario s;
  s.name = "random-" + std::to_string(seed);
  s.source_path = "<" + s.name + ">";
  s.suitability = thesis_suitability();
  s.min_suitability = 0.65;
  const int robots = uniform_int(rng, 1, 5);
  const int tasks = uniform_int(rng, 3, 24);
  const bool limited = uniform_int(rng, 0, 2) == 0;
  s.return_to_start = uniform_int(rng, 0, 3) == 0;
  for (int i = 0; i < robots; ++i) {
    Robot r;
    r.id = 10 + 3 * i;  // ids that are not indices
    r.type = static_cast<RobotType>(uniform_int(rng, 0, kRobotTypeCount - 1));
    r.start = Eigen::Vector3d(uniform01(rng) * 20 - 10, uniform01(rng) * 20 - 10, 0);
    if (limited) r.capacity = 15.0 + 40.0 * uniform01(rng);
    s.robots.push_back(r);
  }
  for (int t = 0; t < kRobotTypeCount; ++t) {
    s.robot_types[t].max_speed_mps = is_aerial(static_cast<RobotType>(t)) ? 0.5 : 0.26;
  }
  std::vector<int> ids(tasks);  // ids that are a shuffled, spread-out copy of the indices
  for (int j = 0; j < tasks; ++j) ids[j] = 100 + 7 * j;
  for (int j = tasks - 1; j > 0; --j) std::swap(ids[j], ids[uniform_int(rng, 0, j)]);
  for (int j = 0; j < tasks; ++j) {
    Task task;
    task.id = ids[j];
    task.type = static_cast<TaskType>(uniform_int(rng, 0, kTaskTypeCount - 1));
    task.location = Eigen::Vector3d(uniform01(rng) * 20 - 10, uniform01(rng) * 20 - 10, 0);
    task.cost = uniform_int(rng, 0, 2) == 0 ? 4.0 * uniform01(rng) : 0.0;
    // Prerequisites among earlier tasks keep the graph acyclic.
    for (int k = 0; k < j; ++k) {
      if (uniform01(rng) < 0.08) task.prerequisites.push_back(s.tasks[k].id);
    }
    if (robots > 1 && uniform01(rng) < 0.1) task.only_robots = {s.robots[0].id};
    s.tasks.push_back(task);
  }
  return s;
}

}  // namespace tcf::test
