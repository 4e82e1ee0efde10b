// Missions among obstacles over DDS: the warehouse (a map_server map, UGVs) and
// the campus (buildings, a no-fly zone, a flower bed; UAVs and UGVs) complete with every
// task done (campus-detours: a patrol around the flower bed, a raster over a kiosk), no
// robot body ever inside an obstacle that blocks it (checked from the
// trajectory log with the environment library, and the report's min_obstacle_clearance_m),
// flown usage within 5 % of the planned one, and the same trajectory byte for byte on a
// rerun; the warehouse and the campus also with a robot lost mid-mission (--fail).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "common/environment/obstacle_set.hpp"
#include "common/scenario/scenario_io.hpp"
#include "tests/dds_domains.hpp"
#include "tests/integration/harness.hpp"

namespace tcf::test {
namespace {

struct EnvironmentCase {
  std::string scenario;
  int domain;                      ///< for the run and then the rerun
  std::vector<std::string> extra;  ///< launcher options (a scripted loss)
  std::string name;                ///< of the test case
};

void PrintTo(const EnvironmentCase& c, std::ostream* os) { *os << c.name; }

// The obstacles that stop a robot at its height, one ObstacleSet per distinct blocking set
// (a UAV's changes with its altitude only where it crosses a roof's clearance).
class BlockingSets {
 public:
  explicit BlockingSets(const Scenario& scenario) : scenario_(scenario) {}

  const environment::ObstacleSet& at(RobotType type, double z_m) {
    const environment::RobotClass robot = environment::robot_class(scenario_, type, z_m);
    std::vector<bool> key;
    for (const Obstacle& o : scenario_.environment.obstacles) {
      key.push_back(environment::blocks(o, robot));
    }
    key.push_back(scenario_.environment.map &&
                  environment::blocks(*scenario_.environment.map, robot));
    auto it = sets_.find(key);
    if (it == sets_.end()) {
      it = sets_.emplace(key, environment::ObstacleSet(scenario_.environment, robot)).first;
    }
    return it->second;
  }

 private:
  const Scenario& scenario_;
  std::map<std::vector<bool>, environment::ObstacleSet> sets_;
};

struct BodyClearance {
  double min_m = 1e9;  ///< over steps and robots: distance to the nearest blocking obstacle
                       ///< minus the body radius
  std::string where;
};

BodyClearance obstacle_clearance(const std::string& trajectory, const Scenario& scenario) {
  BlockingSets sets(scenario);
  BodyClearance out;
  std::ifstream in(trajectory);
  std::string line;
  while (std::getline(in, line)) {
    const nlohmann::json step = nlohmann::json::parse(line);
    for (const auto& r : step.at("robots")) {
      const Robot& robot =
          scenario.robots[static_cast<std::size_t>(scenario.robot_index(r.at("id")))];
      const double z = r.at("z");
      const Eigen::Vector2d p(r.at("x").get<double>(), r.at("y").get<double>());
      const double clearance =
          sets.at(robot.type, z).clearance_m(p) - scenario.params(robot.type).body_radius_m;
      if (clearance < out.min_m) {
        out.min_m = clearance;
        out.where = fmt::format("r{} at step {} ({:.3f}, {:.3f}, {:.3f})", robot.id,
                                step.at("step").get<long long>(), p.x(), p.y(), z);
      }
    }
  }
  return out;
}

class EnvironmentMission : public ::testing::TestWithParam<EnvironmentCase> {};

TEST_P(EnvironmentMission, CompletesOutsideEveryObstacleAndRerunsIdentically) {
  const EnvironmentCase& c = GetParam();
  const Scenario scenario = load_scenario(scenario_path(c.scenario));
  ASSERT_FALSE(scenario.environment.empty());
  const std::string out = fresh_dir("environment_" + c.name);
  ASSERT_EQ(run_launcher(scenario_path(c.scenario), out, c.domain, c.extra, 100.0), 0)
      << read_text(out + ".launch.log");

  const nlohmann::json report = read_json(out + "/report.json");
  EXPECT_TRUE(report["completed"].get<bool>());
  EXPECT_EQ(report["tasks_done"].get<int>(), static_cast<int>(scenario.tasks.size()));
  for (const auto& task : report["tasks"]) EXPECT_EQ(task["state"], "done") << task["id"];
  const TrajectoryFacts facts = read_trajectory(out + "/trajectory.jsonl", scenario);
  EXPECT_EQ(facts.end_reason, "every live robot completed its sequence");
  if (!c.extra.empty()) {  // the loss was re-planned on path lengths round the obstacles
    EXPECT_GE(report["replans"].size(), 1u);
    EXPECT_EQ(report["lost_robots"].size(), 1u);
    // Every task stayed allocatable to a survivor, and was done (checked above).
    EXPECT_EQ(report["tasks_unallocatable"].get<int>(), 0);
  }
  EXPECT_GE(report["min_obstacle_clearance_m"].get<double>(), 0.0);  // the sim's own check
  EXPECT_GT(facts.min_clearance_m, 0.0) << facts.closest;
  const BodyClearance walls = obstacle_clearance(out + "/trajectory.jsonl", scenario);
  EXPECT_GE(walls.min_m, 0.0) << walls.where;
  for (const auto& robot : report["robots"]) {
    if (!c.extra.empty()) break;  // with a loss the plan of the report is the first one
    const double planned = robot["planned_path_usage"];
    if (robot["sequence"].empty()) continue;
    EXPECT_NEAR(robot["actual_usage"].get<double>(), planned, 0.05 * planned)
        << "robot " << robot["id"];
  }

  const std::string rerun = fresh_dir("environment_" + c.name + "_rerun");
  ASSERT_EQ(run_launcher(scenario_path(c.scenario), rerun, c.domain, c.extra, 100.0), 0)
      << read_text(rerun + ".launch.log");
  EXPECT_TRUE(read_text(out + "/trajectory.jsonl") == read_text(rerun + "/trajectory.jsonl"))
      << "the rerun's trajectory differs";
}

INSTANTIATE_TEST_SUITE_P(
    Shipped, EnvironmentMission,
    ::testing::Values(
        EnvironmentCase{
            "warehouse-shelves", domain::kEnvironmentWarehouse, {}, "warehouse_shelves"},
        EnvironmentCase{"warehouse-shelves",
                        domain::kEnvironmentWarehouseFail,
                        {"--fail", "1@400"},
                        "warehouse_shelves_fail"},
        EnvironmentCase{"campus", domain::kEnvironmentCampus, {}, "campus"},
        // The UAV with the most tasks (rho, robot 2: five B and A2 tasks) lost a quarter
        // in: the others take its tasks round the buildings.
        EnvironmentCase{
            "campus", domain::kEnvironmentCampusFail, {"--fail", "2@1000"}, "campus_fail"},
        EnvironmentCase{"campus-detours", domain::kEnvironmentCampusDetours, {}, "campus_detours"}),
    [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace tcf::test
