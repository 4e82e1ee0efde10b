// Hand-computed cases for the cost model, the admissibility and deadlock checks, the
// timeline and the CM-PMX crossover.
#include "coordinator/allocation/solution.hpp"

#include <gtest/gtest.h>

#include "coordinator/allocation/crossover.hpp"
#include "tests/allocation/thesis_scenarios.hpp"

namespace tcf::alloc {
namespace {

// Two beta robots (V_max 0.26 m/s, Table A.2) at the origin and tasks of type D (beta: 0.9).
Scenario two_robots(std::initializer_list<std::pair<Eigen::Vector2d, std::vector<int>>> tasks) {
  Scenario s;
  s.name = "hand";
  s.suitability = test::thesis_suitability();
  for (int i = 0; i < 2; ++i) {
    Robot r;
    r.id = i;
    r.type = RobotType::kBeta;
    s.robots.push_back(r);
  }
  int id = 0;
  for (const auto& [xy, prerequisites] : tasks) {
    Task t;
    t.id = id++;
    t.type = TaskType::kD;
    t.location = Eigen::Vector3d(xy.x(), xy.y(), 0);
    t.prerequisites = prerequisites;
    s.tasks.push_back(t);
  }
  return s;
}

Solution with(const AllocationProblem& problem, std::vector<std::vector<int>> sequences) {
  Solution s;
  s.sequences = std::move(sequences);
  evaluate(problem, s);
  return s;
}

TEST(allocation, equality_index_matches_eq_3_28_by_hand) {
  EXPECT_DOUBLE_EQ(equality_index(std::vector<double>{2, 2, 2}), 1.0);
  EXPECT_DOUBLE_EQ(equality_index(std::vector<double>{0, 0, 6}), 1.0 / 3.0);  // E = 1/M
  // sorted 1, 2, 3: GC = 2/3 * (1 + 4 + 9) / 6 - 4/3 = 2/9
  EXPECT_NEAR(equality_index(std::vector<double>{3, 1, 2}), 7.0 / 9.0, 1e-15);
  EXPECT_DOUBLE_EQ(equality_index(std::vector<double>{0, 0}), 1.0);
}

TEST(allocation, usage_and_objectives_by_hand) {
  Scenario s = two_robots({{{3, 4}, {}}, {{3, 0}, {}}});
  s.tasks[1].cost = 2.0;
  const AllocationProblem minmax(s, {});
  const Solution a = with(minmax, {{0, 1}, {}});
  EXPECT_DOUBLE_EQ(a.eval.usage[0], 5.0 + 4.0 + 2.0);  // eq. 3.8-3.10
  EXPECT_DOUBLE_EQ(a.eval.objective, 11.0 + 11.0);     // eq. 3.12
  const AllocationProblem mincost(s, {Objective::kMinCost, {}, {}});
  EXPECT_DOUBLE_EQ(with(mincost, {{0, 1}, {}}).eval.objective, 11.0);  // eq. 3.26
  s.return_to_start = true;
  const AllocationProblem home(s, {});
  EXPECT_DOUBLE_EQ(with(home, {{0, 1}, {}}).eval.usage[0], 11.0 + 3.0);
}

TEST(allocation, more_tasks_beat_lower_objective) {
  Evaluation few{{1.0}, 1.0, 1.0, 2.0, 3};
  Evaluation many{{9.0}, 9.0, 9.0, 18.0, 4};
  EXPECT_TRUE(better(many, few));  // Section 3.1.3, criterion 1
  Evaluation cheaper = few;
  cheaper.objective = 1.5;
  EXPECT_TRUE(better(cheaper, few));  // criterion 2
  EXPECT_FALSE(better(few, few));
}

TEST(allocation, cross_robot_wait_cycle_is_a_deadlock) {
  // r0: a, b; r1: c, d with P_a = {d}, P_c = {b}. Each sequence alone respects eq. 3.25, so
  // the thesis's check accepts it, but r0 waits at a for d while r1 waits at c for b.
  const Scenario s = two_robots({{{1, 0}, {3}}, {{2, 0}, {}}, {{0, 1}, {1}}, {{0, 2}, {}}});
  const AllocationProblem problem(s, {});
  const Solution stuck = with(problem, {{0, 1}, {2, 3}});
  EXPECT_FALSE(deadlock_free(problem, stuck));
  EXPECT_FALSE(compute_timeline(problem, stuck).has_value());
  ASSERT_TRUE(find_violation(problem, stuck).has_value());
  EXPECT_NE(find_violation(problem, stuck)->find("wait on each other"), std::string::npos);
  const Solution fine = with(problem, {{1, 0}, {3, 2}});
  EXPECT_TRUE(deadlock_free(problem, fine));
  EXPECT_EQ(find_violation(problem, fine), std::nullopt);
}

TEST(allocation, violations_name_the_constraint) {
  Scenario s = two_robots({{{1, 0}, {}}, {{2, 0}, {0}}});
  s.robots[1].capacity = 1.5;
  s.tasks[0].type = TaskType::kF;  // beta: s = 0.5 < 0.65
  const AllocationProblem problem(s, {});
  EXPECT_NE(find_violation(problem, with(problem, {{0}, {}}))->find("eq. 3.15"), std::string::npos);
  EXPECT_NE(find_violation(problem, with(problem, {{}, {1}}))->find("eq. 3.14"), std::string::npos);
  const AllocationProblem no_suit(s, {Objective::kMinMax, {true, false, false}, {}});
  EXPECT_NE(find_violation(no_suit, with(no_suit, {{1, 0}, {}}))->find("eq. 3.25"),
            std::string::npos);
  EXPECT_NE(find_violation(no_suit, with(no_suit, {{1}, {}}))->find("unallocated"),
            std::string::npos);
  EXPECT_NE(find_violation(no_suit, with(no_suit, {{0}, {0}}))->find("twice"), std::string::npos);
}

TEST(allocation, timeline_waits_for_prerequisites_of_other_robots) {
  // r0 drives 2.6 m to task 0 (10 s at 0.26 m/s) and patrols 0.52 m (2 s): done at 12 s.
  // r1 drives 1.3 m to task 1 (5 s) and waits there for task 0 until 12 s.
  Scenario s = two_robots({{{2.6, 0}, {}}, {{0, 1.3}, {0}}});
  s.tasks[0].cost = 0.52;
  const AllocationProblem problem(s, {});
  const auto timeline = compute_timeline(problem, with(problem, {{0}, {1}}));
  ASSERT_TRUE(timeline.has_value());
  EXPECT_NEAR(timeline->tasks[0].arrive_s, 10.0, 1e-12);
  EXPECT_NEAR(timeline->tasks[0].finish_s, 12.0, 1e-12);
  EXPECT_NEAR(timeline->tasks[1].arrive_s, 5.0, 1e-12);
  EXPECT_NEAR(timeline->tasks[1].start_s, 12.0, 1e-12);
  EXPECT_NEAR(timeline->makespan_s, 12.0, 1e-12);
}

TEST(allocation, cm_pmx_exchanges_the_order_of_shared_assignments) {
  // Figure 3.3's idea: same robot, same tasks, different order; without constraints each
  // child takes the other parent's order.
  const Scenario s = two_robots({{{1, 0}, {}}, {{2, 0}, {}}, {{3, 0}, {}}, {{0, 4}, {}}});
  const AllocationProblem problem(s, {});
  const Solution p = with(problem, {{0, 1, 2}, {3}});
  const Solution q = with(problem, {{2, 0, 1}, {3}});
  Solution child_p, child_q;
  cm_pmx(problem, p, q, child_p, child_q);
  EXPECT_EQ(child_p.sequences, q.sequences);
  EXPECT_EQ(child_q.sequences, p.sequences);
}

TEST(allocation, cm_pmx_refuses_swaps_that_break_prerequisite_order) {
  // P_1 = {0}. Moving 0 to order 1 would put it after its dependant 1: refused (step 5).
  const Scenario s = two_robots({{{1, 0}, {}}, {{2, 0}, {0}}, {{3, 0}, {}}});
  const AllocationProblem problem(s, {});
  const Solution p = with(problem, {{0, 1, 2}, {}});
  const Solution q = with(problem, {{2, 0, 1}, {}});
  Solution child_p, child_q;
  cm_pmx(problem, p, q, child_p, child_q);
  for (const Solution* c : {&child_p, &child_q}) {
    EXPECT_EQ(find_violation(problem, *c), std::nullopt);
  }
}

}  // namespace
}  // namespace tcf::alloc
