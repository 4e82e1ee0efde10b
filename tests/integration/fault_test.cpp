// Faults: a robot_agent killed mid-mission, malformed messages, and the coordinator
// started before or after the agents.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <fstream>
#include <map>
#include <thread>

#include "common/scenario/scenario_io.hpp"
#include "tests/dds_domains.hpp"
#include "tests/integration/harness.hpp"

namespace tcf::test {
namespace {

using namespace std::chrono_literals;

TEST(Faults, KilledAgentIsReportedLostAndItsTasksAreDoneBySurvivors) {
  const std::string out = fresh_dir("fault_kill");
  ProcessGroup group;
  const pid_t launcher = group.start(
      // --no-respawn: the agent stays dead (with respawn it comes back, agent_restart_test).
      launcher_argv("31T-6R50", out, domain::kFaultKilledAgent,
                    {"--step-timeout-s", "2", "--no-respawn"}),
      out + ".launch.log", {dds_env()});
  // Mid-mission: wait for a few hundred steps in the log.
  const bool started = wait_for_steps(out, 400, 60.0);
  std::map<std::string, pid_t> pids = read_pids(out);
  for (const auto& [label, pid] : pids) group.adopt(pid);
  ASSERT_TRUE(pids.contains("r1")) << read_text(out + ".launch.log");
  ASSERT_TRUE(started) << "mission did not start";
  group.signal(pids["r1"], SIGKILL);

  const std::optional<int> code = group.wait(launcher, 90s);
  ASSERT_TRUE(code.has_value()) << "launcher did not end within 90 s of the kill";
  EXPECT_EQ(*code, 0) << "the survivors take over the lost robot's tasks";
  // No process hangs: all of them ended (the launcher also stops stragglers).
  for (const auto& [label, pid] : pids) EXPECT_FALSE(group.running(pid)) << label;

  const nlohmann::json report = read_json(out + "/report.json");
  EXPECT_TRUE(report["completed"].get<bool>());
  ASSERT_EQ(report["lost_robots"], nlohmann::json::array({1}));
  ASSERT_FALSE(report["replans"].empty());
  for (const auto& task : report["tasks"]) EXPECT_EQ(task["state"], "done") << task["id"];
  EXPECT_NE(read_text(out + "/logs/sim.log").find("robot 1 lost at step"), std::string::npos);
}

TEST(Faults, MalformedMessagesAreRejectedAndChangeNothing) {
  const std::string clean_out = fresh_dir("fault_clean");
  ASSERT_EQ(run_launcher(scenario_path("11T-2R"), clean_out, domain::kFaultClean), 0);

  const std::string out = fresh_dir("fault_malformed");
  ProcessGroup group;
  group.start({TCF_INJECT_BIN, "--domain", std::to_string(domain::kFaultMalformed), "--robot", "0",
               "--linger-s", "60"},
              out + "/inject.log", {dds_env()});
  std::this_thread::sleep_for(500ms);  // its latched samples are waiting for readers
  ASSERT_EQ(run_launcher(scenario_path("11T-2R"), out, domain::kFaultMalformed), 0)
      << read_text(out + ".launch.log");
  group.kill_all();

  const std::string coordinator = read_text(out + "/logs/coordinator.log");
  const std::string sim = read_text(out + "/logs/sim.log");
  const std::string r0 = read_text(out + "/logs/r0.log");
  EXPECT_NE(coordinator.find("rejected mission/task_status: unknown task id 999"),
            std::string::npos);
  EXPECT_NE(coordinator.find("rejected fleet/announce: unknown robot id 77"), std::string::npos);
  EXPECT_NE(coordinator.find("rejected fleet/state of robot 0: non-finite"), std::string::npos);
  EXPECT_NE(sim.find("rejected command on r0/cmd_vel: non-finite"), std::string::npos);
  EXPECT_NE(sim.find("rejected sim/agent_hosts: host 77: robot 77 is not in the scenario"),
            std::string::npos);
  EXPECT_NE(sim.find("rejected sim/host_cmd_vel: no agent host 55 said hello"), std::string::npos);
  EXPECT_NE(r0.find("rejected r0/task_sequence plan 5: task 0: non-finite"), std::string::npos);
  EXPECT_NE(
      r0.find("rejected r0/truth step 1000000: its own pose, velocity or radius is not valid"),
      std::string::npos);
  // Once in a CI run of 35f0d98 this line was missing; the log says what the coordinator saw.
  EXPECT_NE(coordinator.find("rejected sim/truth step 1000000: robot 0 has a non-finite pose"),
            std::string::npos)
      << coordinator;
  EXPECT_NE(coordinator.find("rejected poi/estimates: robot 0 tag 3: non-finite"),
            std::string::npos);
  EXPECT_NE(coordinator.find("rejected poi/detections: unknown robot id 77"), std::string::npos);
  EXPECT_TRUE(read_json(out + "/report.json")["pois"].empty());
  // Nothing else broke: the mission is the same, bit for bit.
  EXPECT_TRUE(read_text(clean_out + "/trajectory.jsonl") == read_text(out + "/trajectory.jsonl"));
  EXPECT_TRUE(read_json(out + "/report.json")["completed"].get<bool>());
}

// Starts sim, agents and coordinator by hand with a pause between agents and coordinator.
std::string mission_with_order(bool coordinator_first, const std::string& name, int domain) {
  const std::string scenario = scenario_path("6T-2R");
  const std::string out = fresh_dir(name);
  const std::vector<std::string> env = {dds_env()};
  const std::string d = std::to_string(domain);
  ProcessGroup group;
  group.start({bin_dir() + "/sim", "--scenario", scenario, "--out", out, "--domain", d},
              out + "/sim.log", env);
  std::vector<pid_t> agents;
  const auto start_agents = [&] {
    for (const int id : {0, 1}) {
      agents.push_back(group.start({bin_dir() + "/robot_agent", "--id", std::to_string(id),
                                    "--scenario", scenario, "--domain", d},
                                   fmt::format("{}/r{}.log", out, id), env));
    }
  };
  if (!coordinator_first) start_agents();
  std::this_thread::sleep_for(1500ms);
  const pid_t coordinator = group.start({bin_dir() + "/coordinator", "--scenario", scenario,
                                         "--algorithm", "grdta", "--out", out, "--domain", d},
                                        out + "/coordinator.log", env);
  if (coordinator_first) {
    std::this_thread::sleep_for(1500ms);
    start_agents();
  }
  const std::optional<int> code = group.wait(coordinator, 90s);
  EXPECT_EQ(code, std::optional<int>(0)) << read_text(out + "/coordinator.log");
  for (const pid_t agent : agents) EXPECT_EQ(group.wait(agent, 10s), std::optional<int>(0));
  return read_text(out + "/trajectory.jsonl");
}

TEST(Faults, CoordinatorBeforeOrAfterAgentsGivesTheSameMission) {
  const std::string after =
      mission_with_order(false, "order_agents_first", domain::kOrderAgentsFirst);
  const std::string before =
      mission_with_order(true, "order_coordinator_first", domain::kOrderCoordinatorFirst);
  ASSERT_GT(after.size(), 1000u);
  EXPECT_TRUE(after == before) << "trajectory logs differ with the start order";
}

TEST(Faults, RobotsThatNeverAnnounceAreNamedAndTheCoordinatorExitsTwo) {
  const std::string out = fresh_dir("fault_no_announce");
  const std::string scenario = scenario_path("6T-2R");
  ProcessGroup group;
  // Only robot 0 comes up.
  group.start({bin_dir() + "/robot_agent", "--id", "0", "--scenario", scenario, "--domain",
               std::to_string(domain::kNeverAnnounce), "--idle-timeout-s", "20"},
              out + "/r0.log", {dds_env()});
  const pid_t coordinator = group.start(
      {bin_dir() + "/coordinator", "--scenario", scenario, "--domain",
       std::to_string(domain::kNeverAnnounce), "--out", out, "--announce-timeout-s", "3"},
      out + "/coordinator.log", {dds_env()});
  EXPECT_EQ(group.wait(coordinator, 30s), std::optional<int>(2));
  EXPECT_NE(read_text(out + "/coordinator.log").find("robots 1 did not announce"),
            std::string::npos)
      << read_text(out + "/coordinator.log");
}

}  // namespace
}  // namespace tcf::test
