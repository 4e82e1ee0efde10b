// Path-based planned usage: legs to each task's first goal pose plus the paths.
#include "coordinator/mission/path_usage.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tcf::mission {
namespace {

TEST(PathUsage, GoToGoalThenPatrolStartingAtItsBottomLeftCorner) {
  Scenario s;
  Robot r;
  r.id = 0;
  r.type = RobotType::kBeta;
  s.robots = {r};
  Task e;
  e.id = 0;
  e.type = TaskType::kE;
  e.location = {3, 4, 0};
  Task d;
  d.id = 1;
  d.type = TaskType::kD;
  d.location = {10, 4, 0};
  d.cost = 4.0;
  d.geometry.side_m = 1.0;
  s.tasks = {e, d};
  // 5 m to E; then to the patrol's first corner (9.5, 3.5): sqrt(6.5^2 + 0.5^2); patrol 4 m.
  const double expected = 5.0 + std::hypot(6.5, 0.5) + 4.0;
  EXPECT_NEAR(path_usage(s, 0, {0, 1}), expected, 1e-9);
  EXPECT_DOUBLE_EQ(path_usage(s, 0, {}), 0.0);
  // Returning to the start adds the leg home from the patrol's last corner (9.5, 3.5).
  s.return_to_start = true;
  EXPECT_NEAR(path_usage(s, 0, {0, 1}), expected + std::hypot(9.5, 3.5), 1e-9);
}

}  // namespace
}  // namespace tcf::mission
