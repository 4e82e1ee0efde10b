// Re-allocation when a robot is lost: 16T-3R with each UAV failed at step 800 (--fail,
// applied in the lockstep) completes with the survivors, byte-identically twice; a robot
// whose agent is killed (SIGKILL) is re-planned around too.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <thread>

#include "common/scenario/scenario_io.hpp"
#include "tests/dds_domains.hpp"
#include "tests/online/online_harness.hpp"

namespace tcf::test {
namespace {

using namespace std::chrono_literals;

void expect_survivors_finished(int lost, const std::string& out, const nlohmann::json& report) {
  const Scenario scenario = load_scenario(scenario_path("16T-3R"));
  expect_sound_mission(scenario, out, report);
  EXPECT_EQ(report["lost_robots"], nlohmann::json::array({lost}));
  EXPECT_EQ(report["tasks_done"], 16);
  // Everything the lost robot had not finished by step 800 was done by a survivor.
  for (const auto& task : report["tasks"]) {
    if (task["robot"] == lost) {
      EXPECT_LT(task["finish_step"].get<long long>(), 800) << "task " << task["id"];
    }
  }
  ASSERT_FALSE(report["replans"].empty());
  const auto& first = report["replans"][0];
  EXPECT_EQ(first["step"], 800);
  EXPECT_NE(first["reason"].get<std::string>().find(fmt::format("robot {} lost", lost)),
            std::string::npos);
  EXPECT_FALSE(first["tasks_moved"].empty());
  EXPECT_EQ(first["plan_id"], 2);
  EXPECT_LT(first["runtime_s"].get<double>(), 1.0);
}

// Each robot of 16T-3R in turn is lost at step 800, each run in its own DDS domain.
struct LostRobot {
  int robot;
  int domain;
};

// Keeps ctest's test list readable (gtest would print the struct's bytes).
void PrintTo(const LostRobot& c, std::ostream* os) { *os << "robot " << c.robot; }

class ReplanLostRobot : public ::testing::TestWithParam<LostRobot> {};

TEST_P(ReplanLostRobot, SurvivorsFinish) {
  const LostRobot& c = GetParam();
  const std::string out = fresh_dir(fmt::format("replan_fail{}", c.robot));
  ASSERT_EQ(run_launcher(scenario_path("16T-3R"), out, c.domain,
                         {"--camera", "off", "--fail", fmt::format("{}@800", c.robot)}),
            0)
      << read_text(out + ".launch.log");
  expect_survivors_finished(c.robot, out, read_json(out + "/report.json"));
}

INSTANTIATE_TEST_SUITE_P(Replan, ReplanLostRobot,
                         ::testing::Values(LostRobot{0, domain::kReplanLost0},
                                           LostRobot{1, domain::kReplanLost1},
                                           LostRobot{2, domain::kReplanLost2}),
                         [](const auto& info) {
                           return fmt::format("Robot{}LostAtStep800", info.param.robot);
                         });

TEST(Replan, SameFaultsGiveByteIdenticalTrajectories) {
  std::string logs[2];
  for (int run = 0; run < 2; ++run) {
    const std::string out = fresh_dir(fmt::format("replan_repeat{}", run));
    ASSERT_EQ(run_launcher(scenario_path("16T-3R"), out,
                           run == 0 ? domain::kReplanRepeatFirst : domain::kReplanRepeatSecond,
                           {"--camera", "off", "--fail", "1@800", "--fail", "2@1500"}),
              0)
        << read_text(out + ".launch.log");
    const nlohmann::json report = read_json(out + "/report.json");
    EXPECT_EQ(report["lost_robots"], nlohmann::json::array({1, 2}));
    EXPECT_TRUE(report["completed"].get<bool>());
    logs[run] = read_text(out + "/trajectory.jsonl");
  }
  EXPECT_FALSE(logs[0].empty());
  EXPECT_TRUE(logs[0] == logs[1]) << "two runs with the same faults differ";
}

TEST(Replan, KilledAgentIsReplannedAroundAndTheMissionCompletes) {
  const std::string out = fresh_dir("replan_kill");
  ProcessGroup group;
  const pid_t launcher =
      group.start(launcher_argv("16T-3R", out, domain::kReplanKilledAgent,
                                {"--camera", "off", "--step-timeout-s", "2", "--no-respawn"}, 200),
                  out + ".launch.log", {dds_env()});
  ASSERT_TRUE(wait_for_steps(out, 600)) << read_text(out + ".launch.log");
  std::map<std::string, pid_t> pids = read_pids(out);
  for (const auto& [label, pid] : pids) group.adopt(pid);
  ASSERT_TRUE(pids.contains("r1"));
  group.signal(pids["r1"], SIGKILL);
  const std::optional<int> code = group.wait(launcher, 150s);
  ASSERT_TRUE(code.has_value()) << "launcher did not end";
  EXPECT_EQ(*code, 0) << read_text(out + ".launch.log");
  const nlohmann::json report = read_json(out + "/report.json");
  EXPECT_EQ(report["lost_robots"], nlohmann::json::array({1}));
  EXPECT_EQ(report["tasks_done"], 16);
  ASSERT_FALSE(report["replans"].empty());
  EXPECT_NE(report["replans"][0]["reason"].get<std::string>().find("robot 1 lost"),
            std::string::npos);
  expect_sound_mission(load_scenario(scenario_path("16T-3R")), out, report);
}

}  // namespace
}  // namespace tcf::test
