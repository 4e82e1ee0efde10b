// The agent's usage measure: planar distance plus the non-motion part of task costs.
#include "robot_agent/agent/robot_usage.hpp"

#include <gtest/gtest.h>

namespace tcf::agent {
namespace {

TEST(RobotUsage, PlanarDistanceIgnoresHeight) {
  RobotUsage usage;
  usage.update({0, 0, 0});
  usage.update({3, 4, 2});  // 5 m in the plane, 2 m up
  usage.update({3, 4, 0});  // straight down: 0 m
  EXPECT_DOUBLE_EQ(usage.travelled_m(), 5.0);
  EXPECT_DOUBLE_EQ(usage.usage_m(), 5.0);
}

TEST(RobotUsage, AddsOnlyTheCostAPathDoesNotTravel) {
  RobotUsage usage;
  usage.add_task(16.0, 16.0);  // patrol: its cost is its path
  usage.add_task(2.0, 0.0);    // a go-to-goal task declaring c_j = 2 (11T-2R task 10)
  usage.add_task(0.0, 3.0);    // path longer than the cost: nothing extra
  EXPECT_DOUBLE_EQ(usage.usage_m(), 2.0);
  EXPECT_DOUBLE_EQ(usage.travelled_m(), 0.0);
}

TEST(RobotUsage, PlanarLengthOfPolyline) {
  EXPECT_DOUBLE_EQ(planar_length({{0, 0, 0}, {1, 0, 5}, {1, 2, 5}}), 3.0);
  EXPECT_DOUBLE_EQ(planar_length({}), 0.0);
}

}  // namespace
}  // namespace tcf::agent
