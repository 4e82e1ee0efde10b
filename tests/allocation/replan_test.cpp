// Hand-computed re-plans (replan.hpp): two beta robots (V_max 0.26 m/s) on the x axis,
// go-to-goal tasks (A1, s = 1) unless a case needs another type; robot 1 is the one lost.
#include "coordinator/allocation/replan.hpp"

#include <gtest/gtest.h>

#include "common/core/error.hpp"
#include "tests/allocation/thesis_scenarios.hpp"

namespace tcf::alloc {
namespace {

constexpr double kSpeed = 0.26;  // Table A.2, beta

struct TaskSpec {
  int id;
  double x;
  double cost = 0.0;
  std::vector<int> prerequisites = {};
};

Scenario line_scenario(std::initializer_list<TaskSpec> tasks) {
  Scenario s;
  s.name = "replan-hand";
  s.suitability = test::thesis_suitability();
  for (int i = 0; i < 2; ++i) {
    Robot r;
    r.id = i;
    r.type = RobotType::kBeta;
    r.start = Eigen::Vector3d(10.0 * i, 0, 0);
    s.robots.push_back(r);
  }
  for (const TaskSpec& spec : tasks) {
    Task t;
    t.id = spec.id;
    t.type = TaskType::kA1;
    t.location = Eigen::Vector3d(spec.x, 0, 0);
    t.cost = spec.cost;
    t.prerequisites = spec.prerequisites;
    s.tasks.push_back(t);
  }
  return s;
}

// Robot 0 alive at x = 0 with `usage_m` spent; robot 1 lost.
ReplanRequest robot_1_lost(const Scenario& s, std::map<int, std::vector<int>> current,
                           double usage_m = 0.0, int frozen = -1) {
  ReplanRequest request;
  request.scenario = &s;
  request.live = {{0, Eigen::Vector3d::Zero(), usage_m, frozen}};
  request.current = std::move(current);
  return request;
}

ReplanResult run(const ReplanRequest& request) {
  Rng rng(7);
  return replan(request, rng);
}

TEST(replan, lost_robots_task_goes_to_the_cheapest_position) {
  // Robot 0 does 10 (x=2) then 12 (x=6); lost robot 1 had 11 (x=4). Inserting 11 first costs
  // 4+2+4 = 10, in the middle 2+2+2 = 6, last 2+4+2 = 8: the middle it is.
  const Scenario s = line_scenario({{10, 2}, {11, 4}, {12, 6}});
  const ReplanResult r = run(robot_1_lost(s, {{0, {10, 12}}, {1, {11}}}, 5.0));
  EXPECT_EQ(r.sequences.size(), 1u);
  EXPECT_EQ(r.sequences.at(0), (std::vector<int>{10, 11, 12}));
  EXPECT_TRUE(r.unallocatable.empty());
  EXPECT_EQ(r.moved, std::vector<int>{11});
  EXPECT_DOUBLE_EQ(r.objective, (5.0 + 6.0) * 2);            // eq. 3.12: C = max u = 5 so far + 6
  EXPECT_EQ(r.usage_m, (std::map<int, double>{{0, 11.0}}));  // u_0 = 5 so far + 6 to come
  EXPECT_NEAR(r.makespan_s, 6.0 / kSpeed, 1e-12);            // from now: the remainder only
  EXPECT_EQ(r.method, "warm-start");  // greedy finds the same plan; ties stay
}

TEST(replan, frozen_task_stays_first_and_its_work_is_committed) {
  // Robot 0 is on its way to 12 (x=6, c=3): committed 6 + 3, then from x=6: 11 (x=4), 10
  // (x=2) = 4 more. Lost robot 1 had 11.
  const Scenario s = line_scenario({{10, 2}, {11, 4}, {12, 6, 3.0}});
  const ReplanResult r = run(robot_1_lost(s, {{0, {12, 10}}, {1, {11}}}, 0.0, 12));
  EXPECT_EQ(r.sequences.at(0), (std::vector<int>{12, 11, 10}));
  EXPECT_EQ(r.moved, std::vector<int>{11});  // 12 is frozen, not open; 10 stays on robot 0
  EXPECT_DOUBLE_EQ(r.objective, 13.0 * 2);
  EXPECT_DOUBLE_EQ(r.usage_m.at(0), 13.0);  // 6 + 3 committed (frozen 12), then 2 + 2
  EXPECT_NEAR(r.makespan_s, 13.0 / kSpeed, 1e-12);
}

TEST(replan, done_tasks_never_return_and_satisfy_prerequisites) {
  // 11 needs 10, which is done: 11 may be planned at once.
  const Scenario s = line_scenario({{10, 2}, {11, 4, 0.0, {10}}, {12, 6}});
  ReplanRequest request = robot_1_lost(s, {{0, {12}}, {1, {11}}});
  request.done = {10};
  const ReplanResult r = run(request);
  EXPECT_EQ(r.sequences.at(0), (std::vector<int>{11, 12}));
  EXPECT_DOUBLE_EQ(r.objective, 6.0 * 2);
}

TEST(replan, capacity_left_makes_a_task_unallocatable_with_its_reason) {
  // u_max = 20, 12 m spent: 8 m left. 10 (x=2) fits; 11 (x=9) alone needs 9; 12 needs 11.
  Scenario s = line_scenario({{10, 2}, {11, 9}, {12, 4, 0.0, {11}}});
  s.robots[0].capacity = 20.0;
  const ReplanResult r = run(robot_1_lost(s, {{0, {10}}, {1, {11, 12}}}, 12.0));
  EXPECT_EQ(r.sequences.at(0), std::vector<int>{10});
  ASSERT_EQ(r.unallocatable.size(), 2u);
  EXPECT_EQ(r.unallocatable[0].task_id, 11);
  EXPECT_EQ(r.unallocatable[0].reason, "exceeds every live robot's remaining capacity");
  EXPECT_EQ(r.unallocatable[1].task_id, 12);
  EXPECT_EQ(r.unallocatable[1].reason, "prerequisite 11 is unallocatable");
  EXPECT_EQ(r.moved, (std::vector<int>{11, 12}));  // robot 1 -> none
  EXPECT_DOUBLE_EQ(r.objective, (12.0 + 2.0) * 2);
}

TEST(replan, capacity_taken_by_other_tasks_has_its_own_reason) {
  // 8 m left: 10 (x=4) and 11 (x=-4) each fit alone (4 m) but not both (4 + 8 = 12).
  Scenario s = line_scenario({{10, 4}, {11, -4}});
  s.robots[0].capacity = 20.0;
  const ReplanResult r = run(robot_1_lost(s, {{0, {10}}, {1, {11}}}, 12.0));
  EXPECT_EQ(r.sequences.at(0), std::vector<int>{10});  // the warm start keeps its own task
  ASSERT_EQ(r.unallocatable.size(), 1u);
  EXPECT_EQ(r.unallocatable[0].task_id, 11);
  EXPECT_EQ(r.unallocatable[0].reason,
            "exceeds the capacity every live robot has left after its other tasks");
}

TEST(replan, cancelled_prerequisite_makes_its_dependants_unallocatable) {
  const Scenario s = line_scenario({{10, 2}, {11, 4}, {12, 6, 0.0, {11}}, {13, 8, 0.0, {12}}});
  ReplanRequest request = robot_1_lost(s, {{0, {10, 11, 12, 13}}});
  request.live.push_back({1, Eigen::Vector3d(10, 0, 0), 0.0, -1});  // nobody lost here
  request.excluded = {11};
  const ReplanResult r = run(request);
  EXPECT_EQ(r.sequences.at(0), std::vector<int>{10});
  EXPECT_TRUE(r.sequences.at(1).empty());
  ASSERT_EQ(r.unallocatable.size(), 2u);
  EXPECT_EQ(r.unallocatable[0].reason, "prerequisite 11 was cancelled");
  EXPECT_EQ(r.unallocatable[1].task_id, 13);
  EXPECT_EQ(r.unallocatable[1].reason, "prerequisite 12 is unallocatable");
  EXPECT_EQ(r.moved, (std::vector<int>{12, 13}));  // 11 is excluded: not open
}

TEST(replan, unsuitable_task_is_unallocatable) {
  Scenario s = line_scenario({{10, 2}, {11, 4}});
  s.tasks[1].type = TaskType::kB;  // beta: s = 0 (Table A.9)
  const ReplanResult r = run(robot_1_lost(s, {{1, {10, 11}}}));
  EXPECT_EQ(r.sequences.at(0), std::vector<int>{10});
  ASSERT_EQ(r.unallocatable.size(), 1u);
  EXPECT_EQ(r.unallocatable[0].reason, "no live robot is suitable (s_ij < s_min)");
}

TEST(replan, dependant_of_a_frozen_task_waits_for_it_in_the_timeline) {
  // Robot 0 does 10 (x=2, c=4): ready after 6 m. Robot 1 stands at 11 (x=3, c=1), which needs
  // 10: F = (6 + 1) + 6 = 13 on robot 1, (6 + 1 + 1) * 2 = 16 on robot 0. Robot 1 starts 11
  // when 10 ends, at 6 / V, and ends at 7 / V.
  const Scenario s = line_scenario({{10, 2, 4.0}, {11, 3, 1.0, {10}}});
  ReplanRequest request = robot_1_lost(s, {{0, {10}}, {1, {11}}}, 0.0, 10);
  request.live.push_back({1, Eigen::Vector3d(3, 0, 0), 0.0, -1});
  const ReplanResult r = run(request);
  EXPECT_EQ(r.sequences.at(0), std::vector<int>{10});
  EXPECT_EQ(r.sequences.at(1), std::vector<int>{11});
  EXPECT_DOUBLE_EQ(r.objective, 13.0);
  EXPECT_NEAR(r.makespan_s, 7.0 / kSpeed, 1e-12);
  EXPECT_TRUE(r.moved.empty());
}

TEST(replan, makespan_polish_moves_a_task_to_the_faster_robot_at_equal_f) {
  // Robots 0 (beta, 0.26 m/s) and 1 (epsilon, set to 1 m/s) at x = 0; task 10 (D: s = 0.9 and
  // 0.7) at x = 5 planned on robot 0. F = 5 + 5 on either robot, the makespan 5 / 0.26 s on
  // robot 0 and 5 s on robot 1: the polish moves it, F unchanged.
  Scenario s = line_scenario({{10, 5}});
  s.tasks[0].type = TaskType::kD;
  s.robots[1].type = RobotType::kEpsilon;
  s.robots[1].start = Eigen::Vector3d::Zero();
  s.robot_types[static_cast<int>(RobotType::kEpsilon)].max_speed_mps = 1.0;
  ReplanRequest request = robot_1_lost(s, {{0, {10}}});
  request.live.push_back({1, Eigen::Vector3d::Zero(), 0.0, -1});
  const ReplanResult polished = run(request);
  EXPECT_EQ(polished.sequences.at(1), std::vector<int>{10});
  EXPECT_EQ(polished.polish_moves, 1);
  EXPECT_DOUBLE_EQ(polished.objective, 10.0);
  EXPECT_DOUBLE_EQ(polished.makespan_s, 5.0);
  EXPECT_EQ(polished.moved, std::vector<int>{10});
  request.makespan_f_tolerance = -1.0;  // no polish: F ties keep the warm start
  const ReplanResult plain = run(request);
  EXPECT_EQ(plain.sequences.at(0), std::vector<int>{10});
  EXPECT_NEAR(plain.makespan_s, 5.0 / kSpeed, 1e-12);
}

TEST(replan, no_live_robot_leaves_every_open_task_unallocatable) {
  const Scenario s = line_scenario({{10, 2}, {11, 4}});
  ReplanRequest request = robot_1_lost(s, {{0, {10}}, {1, {11}}});
  request.live.clear();
  request.done = {10};
  const ReplanResult r = run(request);
  EXPECT_TRUE(r.sequences.empty());
  ASSERT_EQ(r.unallocatable.size(), 1u);
  EXPECT_EQ(r.unallocatable[0].task_id, 11);
  EXPECT_EQ(r.unallocatable[0].reason, "no robot is live");
  EXPECT_EQ(r.moved, std::vector<int>{11});
}

TEST(replan, inconsistent_requests_are_input_errors_naming_the_field) {
  const Scenario s = line_scenario({{10, 2}, {11, 4}});
  auto message = [&](const ReplanRequest& request) {
    try {
      run(request);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  ReplanRequest unknown = robot_1_lost(s, {});
  unknown.live[0].robot_id = 5;
  EXPECT_EQ(message(unknown), "replan: live robot 5: not in the scenario");
  ReplanRequest frozen_done = robot_1_lost(s, {}, 0.0, 10);
  frozen_done.done = {10};
  EXPECT_EQ(message(frozen_done), "replan: live robot 0: frozen_task 10 is done or excluded");
  ReplanRequest bad_task = robot_1_lost(s, {{1, {99}}});
  EXPECT_EQ(message(bad_task), "replan: current robot 1: unknown task 99");
  ReplanRequest bad_usage = robot_1_lost(s, {}, -1.0);
  EXPECT_EQ(message(bad_usage), "replan: live robot 0: usage_m must be finite and >= 0");
  ReplanRequest none;
  EXPECT_EQ(message(none), "replan: scenario: missing");
}

}  // namespace
}  // namespace tcf::alloc
