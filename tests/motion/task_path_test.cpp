// Task paths of Section 4.2: waypoints and lengths for known tasks, and the cost model of
// Table 6.1 computed from the same generator.
#include "common/motion/task_path.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "common/core/error.hpp"
#include "common/scenario/scenario_io.hpp"

namespace tcf::motion {
namespace {

constexpr double kPi = std::numbers::pi;

Task raster_task(double side, double swath, double height) {
  Task t;
  t.id = 7;
  t.type = TaskType::kC;
  t.location = {0.0, 0.0, 0.0};
  t.geometry.side_m = side;
  t.geometry.swath_m = swath;
  t.geometry.height_m = height;
  return t;
}

RobotTypeParams alpha_params() {
  RobotTypeParams p;
  p.radius_m = 0.7;
  p.max_speed_mps = 0.5;
  p.max_yaw_rate_radps = 2.5;
  p.cruise_height_m = 2.0;
  return p;
}

TEST(Raster, WaypointsOfTheThesisTaskL4Ws08) {
  // 16T-3R task 0 geometry: L = 4, w_s = 0.8, h = 2. Five transitions reach the top edge.
  const auto w = raster_waypoints({0.0, 0.0}, 4.0, 0.8, 2.0);
  const double expect[][2] = {{-2, -2}, {2, -2},   {2, -1.2}, {-2, -1.2}, {-2, -0.4}, {2, -0.4},
                              {2, 0.4}, {-2, 0.4}, {-2, 1.2}, {2, 1.2},   {2, 2}};
  ASSERT_EQ(w.size(), 11u);
  for (std::size_t i = 0; i < w.size(); ++i) {
    EXPECT_NEAR(w[i].x(), expect[i][0], 1e-12) << i;
    EXPECT_NEAR(w[i].y(), expect[i][1], 1e-12) << i;
    EXPECT_EQ(w[i].z(), 2.0);
  }
  const Task t = raster_task(4.0, 0.8, 2.0);
  const TaskPath path = plan_task_path(t, RobotType::kAlpha, alpha_params(), {5, 5, 0});
  EXPECT_NEAR(path.length_m(), 24.0, 1e-9);  // 5 passes of 4 m + 5 transitions of 0.8 m
  EXPECT_NEAR(task_cost(t, RobotType::kAlpha, alpha_params()), 24.0, 1e-9);
  EXPECT_NEAR(table_6_1_cost(t, alpha_params()), 16.0 / 0.8 + 4.0, 1e-12);  // eq. 4.35
}

TEST(Raster, PathLengthEqualsTable61WhenSideOverSwathIsOddInteger) {
  for (const auto& [side, swath] : {std::pair{4.0, 0.8}, {3.0, 1.0}, {6.0, 2.0}, {2.1, 0.3}}) {
    const Task t = raster_task(side, swath, 2.0);
    EXPECT_NEAR(task_cost(t, RobotType::kAlpha, alpha_params()), side * side / swath + side, 1e-9)
        << side << " / " << swath;
  }
}

TEST(Raster, OtherRatiosFollowTheGeneratorNotTheApproximation) {
  // L / w_s = 4 (even): the pattern needs n + 1 = 5 passes: 5 * 4 + 4 = 24 (Table 6.1: 20).
  EXPECT_NEAR(task_cost(raster_task(4.0, 1.0, 2.0), RobotType::kAlpha, alpha_params()), 24.0, 1e-9);
  // L / w_s = 2.67: 3 transitions (the last clamped to the edge), 3 passes: 3 * 4 + 4 = 16.
  const Task t = raster_task(4.0, 1.5, 2.0);
  EXPECT_NEAR(task_cost(t, RobotType::kAlpha, alpha_params()), 16.0, 1e-9);
  EXPECT_NEAR(table_6_1_cost(t, alpha_params()), 16.0 / 1.5 + 4.0, 1e-12);
}

TEST(Raster, SwathFromCameraWhenNotGiven) {
  Task t = raster_task(4.0, 1.0, 2.0);
  t.geometry.swath_m.reset();
  // RB5 camera: alpha = pi/4, vartheta = 2 atan(240 / 500); w_c = 2 h (tan a - tan(a - v/2)).
  const double v = 2 * std::atan(240.0 / 500.0);
  const double wc = 2 * 2.0 * (1.0 - std::tan(kPi / 4 - v / 2));
  EXPECT_NEAR(raster_swath(t, alpha_params(), {}), 0.8 * wc, 1e-12);  // eq. 4.31, k = 0.8
}

TEST(Patrol, SquareOfSideLIsFourL) {
  const auto w = patrol_waypoints({1.0, -1.0}, 0.7);
  ASSERT_EQ(w.size(), 5u);
  EXPECT_NEAR(w[0].x(), 0.65, 1e-12);
  EXPECT_NEAR(w[0].y(), -1.35, 1e-12);
  EXPECT_NEAR(w[1].y(), -0.65, 1e-12);  // leg 1 goes up the left side
  EXPECT_NEAR(w[2].x(), 1.35, 1e-12);
  EXPECT_TRUE(w[4].isApprox(w[0]));
  Task t;
  t.type = TaskType::kD;
  t.location = {1.0, -1.0, 0.0};
  t.geometry.side_m = 0.7;
  RobotTypeParams ugv;
  EXPECT_NEAR(task_cost(t, RobotType::kBeta, ugv), 2.8, 1e-12);  // 11T-2R task 2: c_j = 2.8
  EXPECT_NEAR(table_6_1_cost(t, ugv), 2.8, 1e-12);
}

TEST(StationaryObservation, GoalPoseFromCameraGeometry) {
  Task t;
  t.id = 5;
  t.type = TaskType::kB;
  t.location = {10.0, 0.0, 0.0};
  t.geometry.width_m = 2.0;
  const RobotTypeParams p = alpha_params();
  // Robot west of the target: phi_d = atan2(0, 10 - 0) = 0 (eq. 4.30).
  const TaskPath path = plan_task_path(t, RobotType::kAlpha, p, {0, 0, 0});
  ASSERT_EQ(path.waypoints.size(), 1u);
  const double v = 2 * std::atan(240.0 / 500.0);
  const double h = 2.0 / (2 * (1.0 - std::tan(kPi / 4 - v / 2)));  // eq. 4.28: 1.5417 m
  EXPECT_NEAR(h, 1.48 / 0.96, 1e-12);      // tan(pi/4 - atan 0.48) = 0.52 / 1.48
  const double r = h * std::tan(kPi / 4);  // eq. 4.26
  const Waypoint& w = path.waypoints[0];
  EXPECT_NEAR(w.position_m.x(), 10.0 - (r + 0.087), 1e-12);
  EXPECT_NEAR(w.position_m.y(), 0.0, 1e-12);
  EXPECT_NEAR(w.position_m.z(), h + 0.001, 1e-12);
  ASSERT_TRUE(w.yaw_rad.has_value());
  EXPECT_NEAR(*w.yaw_rad, 0.0, 1e-12);
  EXPECT_EQ(task_cost(t, RobotType::kAlpha, p), 0.0);
  // From the north the drone faces south and hovers north of the target.
  const TaskPath north = plan_task_path(t, RobotType::kAlpha, p, {10, 20, 0});
  EXPECT_NEAR(*north.waypoints[0].yaw_rad, -kPi / 2, 1e-12);
  EXPECT_NEAR(north.waypoints[0].position_m.y(), r + 0.087, 1e-12);
}

TEST(GoToGoal, GroundAtZeroAerialAtCruiseHeight) {
  Task t;
  t.type = TaskType::kE;
  t.location = {1.0, 2.0, 0.0};
  const TaskPath g = plan_task_path(t, RobotType::kBeta, RobotTypeParams{}, {0, 0, 0});
  ASSERT_EQ(g.waypoints.size(), 1u);
  EXPECT_TRUE(g.waypoints[0].position_m.isApprox(Eigen::Vector3d(1, 2, 0)));
  const TaskPath a = plan_task_path(t, RobotType::kAlpha, alpha_params(), {0, 0, 0});
  EXPECT_EQ(a.waypoints[0].position_m.z(), 2.0);
  EXPECT_EQ(task_cost(t, RobotType::kBeta, RobotTypeParams{}), 0.0);
}

TEST(TaskPath, MissingGeometryIsAnInputErrorNamingTheKey) {
  Task t = raster_task(4.0, 0.8, 2.0);
  t.geometry.side_m.reset();
  try {
    task_cost(t, RobotType::kAlpha, alpha_params());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("task 7 (C): geometry key side_m is missing"),
              std::string::npos)
        << e.what();
  }
}

TEST(TaskPath, CostsOfEveryThesisScenarioMatchTheirTables) {
  // Every C and D task of the transcribed scenarios: generated length == the c_j listed.
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::filesystem::path(TCF_SOURCE_DIR) / "configs" / "scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    const Scenario s = load_scenario(entry.path());
    for (const Task& t : s.tasks) {
      if (t.type != TaskType::kC && t.type != TaskType::kD) continue;
      if (!t.geometry.side_m) continue;
      const RobotType type = t.type == TaskType::kC ? RobotType::kAlpha : RobotType::kBeta;
      EXPECT_NEAR(task_cost(t, type, s.params(type)), t.cost, 1e-9)
          << entry.path().filename() << " task " << t.id;
      ++checked;
    }
  }
  EXPECT_GT(checked, 10);
}

}  // namespace
}  // namespace tcf::motion
