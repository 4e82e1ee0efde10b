// The thesis scenarios load with the values of Appendix A1; YAML round-trips.
#include <gtest/gtest.h>

#include <cmath>

#include "common/scenario/scenario_io.hpp"
#include "common/scenario/task_cost.hpp"

namespace tcf {
namespace {

std::filesystem::path scenario_file(const std::string& name) {
  return std::filesystem::path(TCF_SOURCE_DIR) / "configs" / "scenarios" / (name + ".yaml");
}

TEST(Scenario, loads_16T_3R_as_tables_a5_a6) {
  const Scenario s = load_scenario(scenario_file("16T-3R"));
  EXPECT_EQ(s.name, "16T-3R");
  ASSERT_EQ(s.robots.size(), 3u);
  ASSERT_EQ(s.tasks.size(), 16u);
  EXPECT_EQ(s.robots[1].type, RobotType::kDelta);
  EXPECT_DOUBLE_EQ(s.robots[2].start.x(), -15.0);
  EXPECT_TRUE(std::isinf(s.robots[0].capacity));
  EXPECT_EQ(s.tasks[0].type, TaskType::kC);
  EXPECT_DOUBLE_EQ(s.tasks[0].cost, 24.0);
  EXPECT_EQ(s.tasks[6].prerequisites, std::vector<int>{4});
  EXPECT_DOUBLE_EQ(s.tasks[6].location.y(), 0.489);
  EXPECT_DOUBLE_EQ(s.min_suitability, 0.65);
  EXPECT_DOUBLE_EQ(s.suitability_of(RobotType::kDelta, TaskType::kC), 0.9);
  EXPECT_DOUBLE_EQ(s.suitability_of(RobotType::kRho, TaskType::kB), 0.9);
  EXPECT_DOUBLE_EQ(s.params(RobotType::kAlpha).max_speed_mps, 0.5);
  EXPECT_DOUBLE_EQ(s.params(RobotType::kTau).max_yaw_rate_radps, 1.82);
}

TEST(Scenario, aerial_types_carry_their_camera_by_name) {
  const Scenario s = load_scenario(scenario_file("16T-3R"));
  const auto& camera = s.params(RobotType::kAlpha).camera;
  ASSERT_TRUE(camera.has_value());
  EXPECT_EQ(camera->width_px, 640);
  EXPECT_DOUBLE_EQ(camera->focal_px, 268.51);  // configs/cameras.yaml hector_downward
  EXPECT_DOUBLE_EQ(camera->body_to_link[4], 1.5707963267948966);
  EXPECT_FALSE(s.params(RobotType::kBeta).camera.has_value());
}

TEST(Scenario, loads_capacity_variants_of_table_3_16) {
  const Scenario s = load_scenario(scenario_file("31T-2R65-4R25"));
  ASSERT_EQ(s.robots.size(), 6u);
  const std::vector<double> expected = {25, 65, 25, 25, 65, 25};
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(s.robots[i].capacity, expected[i]);
  EXPECT_EQ(s.tasks[20].prerequisites, std::vector<int>{});
  EXPECT_EQ(s.tasks[0].prerequisites, std::vector<int>{30});
}

TEST(Scenario, every_shipped_scenario_is_valid) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::filesystem::path(TCF_SOURCE_DIR) / "configs" / "scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(load_scenario(entry.path())) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 8);
}

TEST(Scenario, yaml_round_trips_to_the_same_model) {
  const Scenario original = load_scenario(scenario_file("24T-5R"));
  const Scenario again = parse_scenario(to_yaml(original), scenario_file("24T-5R"));
  ASSERT_EQ(again.tasks.size(), original.tasks.size());
  for (std::size_t i = 0; i < original.tasks.size(); ++i) {
    EXPECT_EQ(again.tasks[i].id, original.tasks[i].id);
    EXPECT_EQ(again.tasks[i].type, original.tasks[i].type);
    EXPECT_EQ(again.tasks[i].location, original.tasks[i].location);
    EXPECT_EQ(again.tasks[i].cost, original.tasks[i].cost);
    EXPECT_EQ(again.tasks[i].prerequisites, original.tasks[i].prerequisites);
  }
  ASSERT_EQ(again.robots.size(), original.robots.size());
  EXPECT_EQ(again.robots[3].start, original.robots[3].start);
}

TEST(TaskCost, matches_table_6_1_by_hand) {
  TaskGeometry raster;
  raster.side_m = 4.0;
  raster.swath_m = 0.8;
  EXPECT_DOUBLE_EQ(*actuation_cost(TaskType::kC, raster), 4.0 * 4.0 / 0.8 + 4.0);  // 24
  TaskGeometry patrol;
  patrol.side_m = 0.7;
  EXPECT_DOUBLE_EQ(*actuation_cost(TaskType::kD, patrol), 2.8);
  EXPECT_DOUBLE_EQ(*actuation_cost(TaskType::kB, {}), 0.0);
  std::string missing;
  EXPECT_FALSE(actuation_cost(TaskType::kD, {}, &missing).has_value());
  EXPECT_EQ(missing, "side_m");
}

}  // namespace
}  // namespace tcf
