// Allocation on planned path lengths (LegDistances): a hand-computed case where the ground
// robot's detour decides the plan, every algorithm's numbers recompute with per-class legs,
// unreachable tasks are refused to the robots that cannot reach them, and legs equal to the
// planar distances give the very same plans as no legs at all.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>

#include "common/core/error.hpp"
#include "coordinator/allocation/allocator.hpp"
#include "tests/allocation/random_scenarios.hpp"

namespace tcf::alloc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double planar(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::hypot(b.x() - a.x(), b.y() - a.y());
}

// Class 0 travels straight lines; class 1 travels `stretch` times as far, plus `detour_m` on
// every leg that crosses x = 5 (a wall with a gate far away).
LegDistances stretched_tables(const Scenario& s, const std::vector<int>& classes, double stretch,
                              double detour_m) {
  LegDistances tables;
  LegDistances* legs = &tables;
  const std::size_t n = s.tasks.size(), m = s.robots.size();
  legs->robot_class = classes;
  auto length = [&](int cls, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    if (cls == 0) return planar(a, b);
    const bool crosses = (a.x() < 5.0) != (b.x() < 5.0);
    return stretch * planar(a, b) + (crosses ? detour_m : 0.0);
  };
  legs->task_task_m.assign(2, std::vector<double>(n * n));
  for (int c = 0; c < 2; ++c) {
    for (std::size_t a = 0; a < n; ++a) {
      for (std::size_t b = 0; b < n; ++b) {
        legs->task_task_m[c][a * n + b] = length(c, s.tasks[a].location, s.tasks[b].location);
      }
    }
  }
  legs->start_task_m.resize(m * n);
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      legs->start_task_m[i * n + j] = length(classes[i], s.robots[i].start, s.tasks[j].location);
    }
  }
  return tables;
}

// A LegModel with the tables above, optionally edited by the test.
class StretchedLegs : public LegModel {
 public:
  StretchedLegs(std::vector<int> classes, double stretch, double detour_m)
      : classes_(std::move(classes)), stretch_(stretch), detour_m_(detour_m) {}
  LegDistances distances(const Scenario& s) const override {
    LegDistances tables = stretched_tables(s, classes_, stretch_, detour_m_);
    if (edit) edit(tables);
    return tables;
  }
  double travel_m(const Scenario&, RobotType, const Eigen::Vector3d& from,
                  const Eigen::Vector3d& to) const override {
    return planar(from, to);
  }
  std::function<void(LegDistances&)> edit;

 private:
  std::vector<int> classes_;
  double stretch_, detour_m_;
};

std::shared_ptr<StretchedLegs> stretched_legs(const Scenario&, std::vector<int> classes,
                                              double stretch, double detour_m) {
  return std::make_shared<StretchedLegs>(std::move(classes), stretch, detour_m);
}

Scenario two_robots_two_tasks() {
  Scenario s;
  s.name = "wall";
  s.suitability = test::thesis_suitability();
  s.min_suitability = 0.0;
  s.robots = {{0, RobotType::kAlpha, {0, 0, 0}}, {1, RobotType::kBeta, {0, 1, 0}}};
  for (int id : {0, 1}) {
    Task task;
    task.id = id;
    task.type = TaskType::kE;
    task.location = {id == 0 ? 1.0 : 8.0, 0.0, 0.0};
    s.tasks.push_back(task);
  }
  return s;
}

TEST(LegDistances, DetourMovesBothTasksToTheOtherRobot) {
  const Scenario s = two_robots_two_tasks();
  AllocatorOptions o;
  o.algorithm = Algorithm::kExact;
  o.problem.objective = Objective::kMinCost;
  o.problem.constraints.suitability = false;
  Rng rng(1);
  // Planar: robot 1 takes task 0 (1.414 m) and robot 0 task 1 (8 m), C = 9.414; or robot 0
  // both (1 + 7 = 8 m): C = 8 is the optimum.
  const AllocationResult open = allocate(s, o, rng);
  EXPECT_NEAR(open.total_cost, 8.0, 1e-9);
  // Robot 0 in class 1 (a wall at x = 5 with a 20 m detour), robot 1 in class 0: robot 0 both
  // costs 1 + 27 = 28 m, robot 0 task 0 and robot 1 task 1 1 + hypot(8, 1) = 9.062 m, robot 1
  // both hypot(1, 1) + 7 = 8.414 m: the optimum.
  o.problem.legs = stretched_legs(s, {1, 0}, 1.0, 20.0);
  const AllocationResult walled = allocate(s, o, rng);
  EXPECT_NEAR(walled.total_cost, std::hypot(1.0, 1.0) + 7.0, 1e-9);
  EXPECT_TRUE(walled.robots[0].task_ids.empty());
  EXPECT_EQ(walled.robots[1].task_ids, (std::vector<int>{0, 1}));
}

TEST(LegDistances, UnreachableTaskIsNotAllowedToThatRobot) {
  const Scenario s = two_robots_two_tasks();
  ProblemOptions o;
  o.constraints.suitability = false;
  auto legs = stretched_legs(s, {0, 1}, 1.0, 0.0);
  legs->edit = [](LegDistances& t) { t.start_task_m[1 * 2 + 1] = kInf; };  // robot 1: no path
  o.legs = legs;
  const AllocationProblem problem(s, o);
  EXPECT_TRUE(problem.allowed(1, 0));
  EXPECT_FALSE(problem.allowed(1, 1));
  EXPECT_EQ(problem.class_count(), 2);
  EXPECT_EQ(problem.task_distance(1, 0, 1), 7.0);
}

TEST(LegDistances, MalformedTablesAreRefused) {
  const Scenario s = two_robots_two_tasks();
  ProblemOptions o;
  auto legs = stretched_legs(s, {0, 1}, 1.0, 0.0);
  legs->edit = [](LegDistances& t) { t.robot_class = {0, 2}; };
  o.legs = legs;
  EXPECT_THROW(AllocationProblem(s, o), InputError);
}

// Every algorithm's reported usages recompute with the robots' own class legs, and the
// result is admissible, on seeded random scenarios with two classes.
TEST(LegDistances, EveryAlgorithmRecomputesWithClassLegs) {
  for (std::uint64_t seed = 1; seed <= 25; ++seed) {
    const Scenario s = test::random_scenario(seed);
    std::vector<int> classes;
    for (const Robot& r : s.robots) classes.push_back(is_aerial(r.type) ? 0 : 1);
    for (Algorithm a : {Algorithm::kGrdTA, Algorithm::kGrdGenTA, Algorithm::kGrdHCTA,
                        Algorithm::kMemetic, Algorithm::kExact}) {
      if (a == Algorithm::kExact && s.tasks.size() > 9) continue;
      AllocatorOptions o;
      o.algorithm = a;
      o.search.iterations = 100;
      o.problem.legs = stretched_legs(s, classes, 1.3, 4.0);
      Rng rng(seed);
      AllocationResult r;
      try {
        r = allocate(s, o, rng);
      } catch (const InputError&) {
        continue;  // exact refuses instances with prerequisites it does not handle
      }
      const AllocationProblem problem(s, o.problem);
      Solution sol;
      sol.sequences.resize(problem.robot_count());
      for (const RobotPlan& plan : r.robots) {
        const int i = problem.robot_index(plan.robot_id);
        for (int id : plan.task_ids) sol.sequences[i].push_back(problem.task_index(id));
      }
      evaluate(problem, sol);
      EXPECT_EQ(find_violation(problem, sol), std::nullopt) << seed << " " << to_string(a);
      for (std::size_t i = 0; i < r.robots.size(); ++i) {
        EXPECT_NEAR(r.robots[i].usage, sol.eval.usage[i], 1e-9) << seed << " " << to_string(a);
      }
    }
  }
}

// Legs equal to eq. 3.9's planar distances, one class: the same plans bit for bit.
TEST(LegDistances, PlanarLegsGiveTheSamePlans) {
  for (std::uint64_t seed = 1; seed <= 15; ++seed) {
    const Scenario s = test::random_scenario(seed);
    for (Algorithm a : {Algorithm::kGrdTA, Algorithm::kGrdGenTA, Algorithm::kMemetic}) {
      AllocatorOptions o;
      o.algorithm = a;
      o.search.iterations = 100;
      Rng rng_a(seed), rng_b(seed);
      const AllocationResult plain = allocate(s, o, rng_a);
      auto legs = stretched_legs(s, std::vector<int>(s.robots.size(), 0), 1.0, 0.0);
      legs->edit = [](LegDistances& t) { t.task_task_m.resize(1); };
      o.problem.legs = legs;
      const AllocationResult with_legs = allocate(s, o, rng_b);
      ASSERT_EQ(plain.robots.size(), with_legs.robots.size());
      for (std::size_t i = 0; i < plain.robots.size(); ++i) {
        EXPECT_EQ(plain.robots[i].task_ids, with_legs.robots[i].task_ids) << seed;
        EXPECT_EQ(plain.robots[i].usage, with_legs.robots[i].usage) << seed;
      }
    }
  }
}

}  // namespace
}  // namespace tcf::alloc
