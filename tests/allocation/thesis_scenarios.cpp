#include "tests/allocation/thesis_scenarios.hpp"

#include <initializer_list>
#include <vector>

namespace tcf::test {
namespace {

struct TaskRow {
  double x, y;
  TaskType type;
  double cost;
  std::vector<int> prerequisites;
};
struct RobotRow {
  RobotType type;
  double x, y;
};

using T = TaskType;
using R = RobotType;

Scenario make(const char* name, std::initializer_list<TaskRow> tasks,
              std::initializer_list<RobotRow> robots) {
  Scenario s;
  s.name = name;
  s.source_path = std::string("<thesis ") + name + ">";
  s.min_suitability = 0.65;  // Table A.1
  s.suitability = thesis_suitability();
  for (int t = 0; t < kRobotTypeCount; ++t) {
    const bool aerial = is_aerial(static_cast<RobotType>(t));
    s.robot_types[t].radius_m = aerial ? 0.7 : 0.3;  // Table A.2
    s.robot_types[t].max_speed_mps = aerial ? 0.5 : 0.26;
    s.robot_types[t].max_yaw_rate_radps = aerial ? 2.5 : 1.82;
  }
  int id = 0;
  for (const TaskRow& row : tasks) {
    Task task;
    task.id = id++;
    task.type = row.type;
    task.location = Eigen::Vector3d(row.x, row.y, 0.0);
    task.cost = row.cost;
    task.prerequisites = row.prerequisites;
    s.tasks.push_back(task);
  }
  id = 0;
  for (const RobotRow& row : robots) {
    Robot robot;
    robot.id = id++;
    robot.type = row.type;
    robot.start = Eigen::Vector3d(row.x, row.y, 0.0);
    s.robots.push_back(robot);
  }
  return s;
}

}  // namespace

SuitabilityTable thesis_suitability() {
  SuitabilityTable table{};
  auto set = [&](RobotType r, std::initializer_list<double> values) {
    int t = 0;
    for (double v : values) table[static_cast<int>(r)][t++] = v;
  };
  //                A1   A2   B    C    D     E     F       (Table A.9)
  set(R::kAlpha, {0.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0});
  set(R::kDelta, {0.0, 1.0, 0.5, 0.9, 0.0, 0.0, 0.0});
  set(R::kRho, {0.0, 1.0, 0.9, 0.5, 0.0, 0.0, 0.0});
  set(R::kBeta, {1.0, 0.0, 0.0, 0.0, 0.90, 0.70, 0.50});
  set(R::kEpsilon, {1.0, 0.0, 0.0, 0.0, 0.70, 0.50, 0.90});
  set(R::kTau, {1.0, 0.0, 0.0, 0.0, 0.50, 0.90, 0.70});
  return table;
}

Scenario scenario_31t_6r() {
  return make("31T-6R", {{-4.711, 5.841, T::kF, 0, {30}}, {-6.616, 6.258, T::kE, 0, {30}},
                         {-6.001, 4.576, T::kF, 0, {30}}, {3.027, 0.691, T::kE, 0, {0}},
                         {-2.314, 2.332, T::kF, 0, {}},   {3.109, 5.388, T::kE, 0, {16}},
                         {-1.226, -2.447, T::kF, 0, {}},  {5.03, -2.214, T::kE, 0, {28}},
                         {7.573, 3.331, T::kF, 0, {29}},  {5.512, 2.319, T::kF, 0, {29}},
                         {7.476, 1.469, T::kE, 0, {29}},  {-6.839, 0.844, T::kF, 0, {27}},
                         {-4.949, 0.777, T::kE, 0, {27}}, {-5.1, -0.626, T::kF, 0, {27}},
                         {-1.127, 5.146, T::kE, 0, {16}}, {0.612, 7.144, T::kF, 0, {}},
                         {1.025, 3.758, T::kD, 16, {}},   {3.642, -2.163, T::kF, 0, {28}},
                         {5.487, -3.395, T::kE, 0, {28}}, {4.232, 7.428, T::kF, 0, {}},
                         {-5.515, 2.709, T::kE, 0, {}},   {9.653, 6.37, T::kF, 0, {}},
                         {1.133, 2.031, T::kE, 0, {16}},  {-2.649, 7.655, T::kF, 0, {}},
                         {7.307, 8.483, T::kE, 0, {}},    {-3.627, -7.308, T::kF, 0, {}},
                         {2.474, -7.203, T::kE, 0, {}},   {-5.5, 0.0, T::kD, 12, {}},
                         {4.5, -2.5, T::kD, 12, {}},      {6.5, 2.5, T::kD, 12, {}},
                         {-5.5, 5.5, T::kD, 12, {}}},
              {{R::kBeta, 5, -8},
               {R::kEpsilon, 6.5, -8},
               {R::kTau, 8, -8},
               {R::kBeta, 5, -6.5},
               {R::kEpsilon, 6.5, -6.5},
               {R::kTau, 8, -6.5}});
}

Scenario scenario_31t_6r_capacities(const double (&capacity)[6]) {
  Scenario s = scenario_31t_6r();
  for (int i = 0; i < 6; ++i) s.robots[i].capacity = capacity[i];
  return s;
}

Scenario scenario_16t_3r() {
  return make("16T-3R",
              {{-3.32, -3.81, T::kC, 24, {}},
               {2.18, 1.01, T::kC, 24, {0}},
               {4.91, 6, T::kC, 24, {10}},
               {-2.04, 7.92, T::kC, 24, {}},
               {12.52, 4.28, T::kC, 24, {}},
               {10.02, -12.01, T::kB, 0, {}},
               {-11.83, 0.489, T::kB, 0, {4}},
               {-10.3, 6.5, T::kB, 0, {}},
               {-8, 9.59, T::kB, 0, {}},
               {-4.95, 3.92, T::kB, 0, {0}},
               {10.1, 7.2, T::kB, 0, {}},
               {10.51, 0, T::kB, 0, {}},
               {4.4, -3.4, T::kB, 0, {}},
               {1.98, -8.3, T::kB, 0, {}},
               {7.7, -6.4, T::kB, 0, {5}},
               {12.56, -9.37, T::kB, 0, {5}}},
              {{R::kAlpha, -12, -12}, {R::kDelta, -12, -15}, {R::kRho, -15, -12}});
}

Scenario scenario_24t_5r() {
  return make("24T-5R", {{2.982, -2.928, T::kD, 2, {1}},       {-2.107, -7.338, T::kD, 4, {}},
                         {-7.177, -9.795, T::kE, 0, {10}},     {-9.085, -5.043, T::kF, 0, {}},
                         {-7.673, 2.794, T::kD, 2, {}},        {-2.921, 2.007, T::kD, 4, {1, 18}},
                         {6.461, 8.59, T::kE, 0, {}},          {-3.828, 9.265, T::kF, 0, {17}},
                         {3.253, -10.438, T::kD, 2, {1}},      {9.297, -5.118, T::kD, 4, {}},
                         {9.002, 3.905, T::kE, 0, {}},         {2.241, 10.508, T::kF, 0, {10}},
                         {-3.756, -13.068, T::kD, 2, {}},      {-5.449, -2.881, T::kD, 4, {18, 22}},
                         {6.218, -7.514, T::kE, 0, {}},        {8.49, -9.776, T::kF, 0, {}},
                         {4.226, 4.587, T::kD, 2, {10}},       {-8.431, 8.449, T::kD, 4, {}},
                         {10.807, 9.2, T::kE, 0, {1}},         {8.369, -0.391, T::kF, 0, {}},
                         {-8.875, -0.335, T::kD, 2, {13, 16}}, {1.472, -6.577, T::kD, 4, {}},
                         {-0.468, 6.415, T::kE, 0, {1}},       {10.76, 1.444, T::kF, 0, {17}}},
              {{R::kBeta, 0, 0},
               {R::kEpsilon, -1.5, -1.5},
               {R::kTau, 1.5, 1.5},
               {R::kBeta, -1.5, 1.5},
               {R::kEpsilon, 1.5, -1.5}});
}

Scenario scenario_6t_2r() {
  return make("6T-2R",
              {{4.10, -0.64, T::kF, 0, {}},
               {0.97, -0.10, T::kD, 2, {}},
               {2.69, 1.75, T::kF, 0, {}},
               {2.30, -1.20, T::kD, 2, {}},
               {-0.38, -1.84, T::kF, 0, {}},
               {3.90, -1.50, T::kF, 0, {}}},
              {{R::kBeta, -1.857, 1.315}, {R::kEpsilon, -1.784, -0.581}});
}

Scenario scenario_11t_2r() {
  return make("11T-2R",
              {{-0.75, -0.5, T::kE, 0, {}},
               {-0.85, 1.25, T::kF, 0, {}},
               {-0.5, 0.3, T::kD, 2.8, {}},
               {0.5, -0.5, T::kF, 0, {}},
               {-0.1, 1, T::kE, 0, {0, 2}},
               {0.8, 0.5, T::kF, 0, {2}},
               {0.45, 0.8, T::kE, 0, {4}},
               {1.5, 0.25, T::kE, 0, {5, 6}},
               {2, 0.75, T::kF, 0, {7}},
               {2, -0.25, T::kE, 0, {7}},
               {2.5, 1, T::kF, 2, {}}},
              {{R::kBeta, -2.021, 1.461}, {R::kEpsilon, -2.023, -0.661}});
}

}  // namespace tcf::test
