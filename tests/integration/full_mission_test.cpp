// Full missions over DDS through scripts/launch.sh (thesis Section 6.1-6.2 scenarios):
// every task done, no two robots closer than the sum of their body radii, actual usage
// close to planned, cross-robot prerequisites respected in the trajectory log.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/scenario/scenario_io.hpp"
#include "tests/dds_domains.hpp"
#include "tests/integration/harness.hpp"

namespace tcf::test {
namespace {

struct MissionCase {
  std::string scenario;
  std::string algorithm;  ///< as in the thesis's run of the scenario
  int domain;
  /// Compare the system's actual total cost C with the allocation's (eq. 3.10-3.11), as
  /// Table 6.7 does (211.20 planned, 205.32 in Gazebo). Not for 16T-3R: its observation and
  /// raster tasks start away from (x_j, y_j), so eq. 3.10 overestimates what any execution
  /// travels (Table 6.3: 250.41 planned, 218.04 in Gazebo, -13 %).
  bool check_total_cost;
  /// Constraints the allocation ignores (launcher --ignore), as the thesis's run did.
  std::string ignore = "";
  /// The thesis's planned F of this run (Tables 6.7-6.11), checked when > 0.
  double thesis_planned_objective = 0.0;

  /// Test and output folder name: the scenario, plus "_as_thesis" when constraints are off.
  std::string label() const {
    std::string name = scenario + (ignore.empty() ? "" : "_as_thesis");
    for (char& ch : name) ch = ch == '-' ? '_' : ch;
    return name;
  }
};

// Keeps ctest's test names readable (gtest would print the struct's bytes).
void PrintTo(const MissionCase& c, std::ostream* os) {
  std::string ignore = c.ignore;  // no commas: ctest's test list splits on them
  for (char& ch : ignore) ch = ch == ',' ? '+' : ch;
  *os << c.scenario << " " << c.algorithm << (ignore.empty() ? "" : " ignoring " + ignore);
}

class FullMission : public ::testing::TestWithParam<MissionCase> {};

TEST_P(FullMission, CompletesSafelyWithPlannedUsageAndPrerequisiteOrder) {
  const MissionCase& c = GetParam();
  Scenario scenario = load_scenario(scenario_path(c.scenario));
  // A mission allocated without prerequisites runs without them (coordinator --ignore).
  if (c.ignore.find("prerequisites") != std::string::npos) {
    for (Task& task : scenario.tasks) task.prerequisites.clear();
  }
  const std::string out = fresh_dir("mission_" + c.label());
  std::vector<std::string> args = {"--algorithm", c.algorithm};
  if (!c.ignore.empty()) args.insert(args.end(), {"--ignore", c.ignore});
  ASSERT_EQ(run_launcher(scenario_path(c.scenario), out, c.domain, args), 0)
      << read_text(out + ".launch.log");

  const nlohmann::json report = read_json(out + "/report.json");
  EXPECT_TRUE(report["completed"].get<bool>());
  EXPECT_EQ(report["scenario"], c.scenario);
  EXPECT_EQ(report["algorithm"], c.algorithm);
  EXPECT_EQ(report["ignored_constraints"].size(),
            c.ignore.empty()
                ? 0u
                : static_cast<std::size_t>(1 + std::count(c.ignore.begin(), c.ignore.end(), ',')));
  if (c.thesis_planned_objective > 0.0) {  // the same allocation as the thesis printed
    EXPECT_NEAR(report["planned_objective"].get<double>(), c.thesis_planned_objective, 0.005);
  }
  EXPECT_EQ(report["tasks_done"].get<int>(), static_cast<int>(scenario.tasks.size()));
  EXPECT_TRUE(report["lost_robots"].empty());
  for (const auto& task : report["tasks"]) {
    EXPECT_EQ(task["state"], "done") << "task " << task["id"];
    EXPECT_GE(task["finish_step"].get<long long>(), task["start_step"].get<long long>());
  }

  const TrajectoryFacts facts = read_trajectory(out + "/trajectory.jsonl", scenario);
  const long long steps = report["steps"];
  EXPECT_EQ(facts.lines, steps + 2);  // steps 0..K answered, plus the end line
  EXPECT_EQ(facts.end_reason, "every live robot completed its sequence");
  // Safety: recomputed from the log with the robots' physical radii.
  EXPECT_GT(facts.min_clearance_m, 0.0) << facts.closest;
  EXPECT_NEAR(report["min_clearance_m"].get<double>(), facts.min_clearance_m, 1e-9);
  // An open world: no obstacle, the sim's "nothing" value.
  EXPECT_EQ(report["min_obstacle_clearance_m"].get<double>(), 1e9);
  // Prerequisites, from the log.
  const std::vector<std::string> violations = prerequisite_violations(scenario, facts);
  EXPECT_TRUE(violations.empty()) << violations.front();
  EXPECT_EQ(facts.done_step.size(), scenario.tasks.size());

  // Usage per robot against its plan executed along the motion library's task paths
  // (legs to each task's first goal pose), and the system's total cost against eq. 3.11.
  for (const auto& robot : report["robots"]) {
    const double actual = robot["actual_usage"];
    const double path_planned = robot["planned_path_usage"];
    EXPECT_EQ(robot["tasks_done"].get<std::size_t>(), robot["sequence"].size());
    if (robot["sequence"].empty()) {
      EXPECT_LT(actual, 0.5) << "robot " << robot["id"] << " has no task";
      continue;
    }
    EXPECT_NEAR(actual, path_planned, 0.10 * path_planned) << "robot " << robot["id"];
  }
  // Aerial observation (with the default sensing model): a scenario
  // with POIs flies its UAV cameras.
  EXPECT_EQ(report["sensing"]["model"], "default");
  if (!scenario.pois.empty()) {
    ASSERT_TRUE(report.contains("poi_evaluation"));
    const nlohmann::json& e = report["poi_evaluation"];
    EXPECT_EQ(e["found"], e["pois"]);
    EXPECT_EQ(e["spurious"], 0);
    EXPECT_LE(e["mean_error_m"].get<double>(), 0.05);
    EXPECT_LE(e["max_error_m"].get<double>(), 0.15);
  }
  // The agents' no-progress events reach the report over fleet/state: per robot as each
  // agent counted them, and their sum.
  const std::map<int, int> logged = logged_no_progress_events(out);
  EXPECT_EQ(logged.size(), scenario.robots.size());
  int logged_total = 0;
  for (const auto& robot : report["robots"]) {
    const int id = robot["id"];
    const int events = logged.contains(id) ? logged.at(id) : -1;
    EXPECT_EQ(robot["no_progress_events"].get<int>(), events) << "robot " << id;
    EXPECT_EQ(report["no_progress_events"]["robots"][std::to_string(id)].get<int>(), events);
    logged_total += events;
  }
  EXPECT_EQ(report["no_progress_events"]["total"].get<int>(), logged_total);
  if (c.check_total_cost) {
    const double planned_total = report["planned_total_cost_m"];
    EXPECT_NEAR(report["actual_total_cost_m"].get<double>(), planned_total, 0.10 * planned_total);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Thesis, FullMission,
    ::testing::Values(MissionCase{"6T-2R", "grdta", domain::kMission6T2R, true},
                      // Section 6.2.2: no suitability, no prerequisites;
                      // Tables 6.8 and 6.10: F = 27.85.
                      MissionCase{"6T-2R", "grdta", domain::kMission6T2RAsThesis, true,
                                  "suitability,prerequisites", 27.85},
                      MissionCase{"11T-2R", "grdta", domain::kMission11T2R, true},
                      MissionCase{"16T-3R", "grdgenta", domain::kMission16T3R, false},
                      MissionCase{"31T-6R50", "grdgenta", domain::kMission31T6R50, true}),
    [](const auto& info) { return info.param.label(); });

}  // namespace
}  // namespace tcf::test
