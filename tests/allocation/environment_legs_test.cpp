// EnvironmentLegs: the allocation's legs are the paths the agents will plan (the same
// PathPlanner per class), a UAV above a low building flies the straight line while a UGV goes
// round it, a task no robot of a class can reach is not allowed to it, and a scenario with
// obstacles allocates on these legs by itself (tcf allocate and the coordinator agree).
#include "coordinator/allocation/environment_legs.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/scenario/scenario_io.hpp"
#include "coordinator/allocation/allocator.hpp"
#include "tests/allocation/random_scenarios.hpp"

namespace tcf::alloc {
namespace {

Obstacle square(double x0, double y0, double x1, double y1, std::optional<double> height_m) {
  Obstacle o;
  o.vertices = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  o.height_m = height_m;
  return o;
}

Task task_at(int id, double x, double y) {
  Task t;
  t.id = id;
  t.type = TaskType::kE;
  t.location = {x, y, 0.0};
  return t;
}

// A UAV (alpha, flying at 10 m) and a UGV (beta) at the origin, a 3 m high building
// between them and task 0, task 1 in the open.
Scenario building_scenario() {
  Scenario s;
  s.name = "building";
  s.suitability = test::thesis_suitability();
  s.robot_types[static_cast<int>(RobotType::kAlpha)].cruise_height_m = 10.0;
  s.robots = {{0, RobotType::kAlpha, {0, 0, 0}}, {1, RobotType::kBeta, {0, 0, 0}}};
  s.tasks = {task_at(0, 10, 0), task_at(1, 0, 5)};
  s.environment.obstacles.push_back(square(4, -2, 6, 2, 3.0));
  return s;
}

TEST(EnvironmentLegs, LegsAreThePlannersPathsPerClass) {
  const Scenario s = building_scenario();
  const EnvironmentLegs model(s);
  const LegDistances legs = model.distances(s);
  ASSERT_EQ(legs.task_task_m.size(), 2u);  // two classes, in order of first use
  EXPECT_EQ(legs.robot_class, (std::vector<int>{0, 1}));
  // The UAV passes above the building: straight lines.
  EXPECT_DOUBLE_EQ(legs.start_task_m[0 * 2 + 0], 10.0);
  EXPECT_DOUBLE_EQ(legs.task_task_m[0][0 * 2 + 1], std::hypot(10.0, 5.0));
  // The UGV goes round it: longer than the corner path of the bare square, and exactly the
  // planner's path, which the agent will follow.
  const double ugv_m = legs.start_task_m[1 * 2 + 0];
  EXPECT_GT(ugv_m, 2.0 * std::hypot(4.0, 2.0) + 2.0);
  EXPECT_DOUBLE_EQ(ugv_m, model.planner(RobotType::kBeta).path_length_m({0, 0}, {10, 0}));
  EXPECT_DOUBLE_EQ(model.travel_m(s, RobotType::kBeta, {0, 0, 0}, {10, 0, 0}), ugv_m);
  EXPECT_DOUBLE_EQ(legs.start_task_m[1 * 2 + 1], 5.0);  // in the open
}

TEST(EnvironmentLegs, TaskInsideAWallIsNotAllowedToGroundRobots) {
  Scenario s = building_scenario();
  s.environment.obstacles[0].height_m.reset();  // unbounded: blocks the UAV too
  s.environment.obstacles.push_back(square(-1, 9, 1, 11, 1.0));
  s.tasks.push_back(task_at(2, 0, 10));  // inside the low block: only the UAV reaches it
  ProblemOptions o;
  o.constraints.suitability = false;
  const AllocationProblem problem(s, o);  // no model given: the problem plans its own legs
  EXPECT_EQ(problem.class_count(), 2);
  EXPECT_TRUE(problem.allowed(0, 2));
  EXPECT_FALSE(problem.allowed(1, 2));
  EXPECT_GT(problem.start_distance(0, 0), 10.0);  // the UAV now goes round the tower too
}

TEST(EnvironmentLegs, AModelGivenOrMadeGivesTheSamePlan) {
  const Scenario s = building_scenario();
  AllocatorOptions given;
  given.algorithm = Algorithm::kGrdGenTA;
  given.problem.constraints.suitability = false;
  given.problem.legs = leg_model_for(s);
  AllocatorOptions made = given;
  made.problem.legs = nullptr;
  Rng a(3), b(3);
  const AllocationResult with_model = allocate(s, given, a);
  const AllocationResult without = allocate(s, made, b);
  for (std::size_t i = 0; i < with_model.robots.size(); ++i) {
    EXPECT_EQ(with_model.robots[i].task_ids, without.robots[i].task_ids);
    EXPECT_EQ(with_model.robots[i].usage, without.robots[i].usage);
  }
  EXPECT_EQ(leg_model_for(Scenario{}), nullptr);  // the open plane: planar legs
}

// The shipped campus: the coordinator's one model (kept for re-plans) and a model made per
// problem give the same tables and the same plan.
TEST(EnvironmentLegs, ShippedCampusPlansTheSameWithAKeptModel) {
  const Scenario s = load_scenario(std::string(TCF_ALLOCATION_DATA_DIR) +
                                   "/../../../configs/scenarios/campus.yaml");
  AllocatorOptions kept;
  kept.problem.legs = leg_model_for(s);
  AllocatorOptions made = kept;
  made.problem.legs = nullptr;
  Rng a(1), b(1);
  EXPECT_EQ(allocate(s, kept, a).objective_value, allocate(s, made, b).objective_value);
  const LegDistances first = kept.problem.legs->distances(s);
  const LegDistances fresh = EnvironmentLegs(s).distances(s);
  EXPECT_EQ(first.start_task_m, fresh.start_task_m);
  EXPECT_EQ(first.task_task_m, fresh.task_task_m);
  const std::size_t n = s.tasks.size();
  for (std::size_t j = 0; j < n; ++j) {  // validate_environment: someone reaches every task
    bool reached = false;
    for (std::size_t i = 0; i < s.robots.size(); ++i) {
      reached = reached || std::isfinite(first.start_task_m[i * n + j]);
    }
    EXPECT_TRUE(reached) << "task " << s.tasks[j].id;
  }
}

}  // namespace
}  // namespace tcf::alloc
