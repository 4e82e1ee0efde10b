// A robot's agent may crash and come back: SIGKILL of a robot_agent process mid-mission (at
// the moment the sim's log reaches a chosen step, so somewhere inside that step or the
// next), the launcher restarts it with --resume, the new one replays its journal and carries
// on where the robot stood. The trajectory log comes out byte-identical to the unkilled
// run's, and so do the POI estimates and the task book; the report counts restarts.agents.
// Also with the coordinator killed after an agent's restart, and for an agent host of two
// robots (batched lockstep) killed twice.
#include <gtest/gtest.h>
#include <signal.h>

#include "common/scenario/scenario_io.hpp"
#include "tests/dds_domains.hpp"
#include "tests/online/online_harness.hpp"

namespace tcf::test {
namespace {

using namespace std::chrono_literals;

TEST(AgentRestart, KilledUavAgentsResumeAndTheTrajectoryIsByteIdentical) {
  // 16T-3R: three UAVs with cameras, image noise and pose noise (the localiser's filters and
  // the pose-error generator come back from the journal). Robot 2 is lost at step 1500, where
  // the sim holds for the re-plan: the last kill comes in that hold or just after. The
  // coordinator killed between them comes back to the restarted agent's writers, whose
  // history (task statuses, POI samples) the replay rebuilt.
  const std::vector<std::string> flags = {
      "--no-record", "--image-noise-gray", "4",     "--pose-noise-m",
      "0.05",        "--pose-noise-rad",   "0.005", "--fail",
      "2@1500"};
  const std::string clean = fresh_dir("agent_restart_uav_clean");
  ASSERT_EQ(run_launcher(scenario_path("16T-3R"), clean, domain::kAgentRestartUavClean, flags, 400),
            0)
      << read_text(clean + ".launch.log");
  const nlohmann::json clean_report = read_json(clean + "/report.json");

  std::vector<std::string> paced = flags;
  paced.insert(paced.end(), {"--rate-hz", "400"});
  const std::string out = fresh_dir("agent_restart_uav_kill");
  const KilledRun run = run_killing("16T-3R", out, domain::kAgentRestartUavKilled, paced,
                                    {{700, "r1"}, {1100, "coordinator"}, {1500, "r0"}});
  ASSERT_EQ(run.exit_code, 0) << run.log;
  EXPECT_NE(run.log.find("launch: r1 died"), std::string::npos) << run.log;
  EXPECT_EQ(run.report["restarts"],
            nlohmann::json::parse(R"({"sim": 0, "coordinator": 1, "agents": {"0": 1, "1": 1}})"));
  EXPECT_TRUE(run.report["completed"].get<bool>());
  EXPECT_EQ(run.report["lost_robots"], nlohmann::json::array({2}));  // only the --fail
  ASSERT_EQ(run.report["replans"].size(), clean_report["replans"].size());
  // Lockstep-exact: the kills changed nothing, not a byte of the log, nor what the cameras
  // made of the tags, nor any task's record.
  EXPECT_EQ(count_lines(out + "/trajectory.jsonl"), count_lines(clean + "/trajectory.jsonl"));
  EXPECT_TRUE(run.trajectory == read_text(clean + "/trajectory.jsonl"));
  EXPECT_EQ(run.report["pois"], clean_report["pois"]);
  EXPECT_EQ(run.report["tasks"], clean_report["tasks"]);
  EXPECT_NE(read_text(out + "/logs/r1.log").find("resumed from the journal at step"),
            std::string::npos);
  expect_sound_mission(load_scenario(scenario_path("16T-3R")), out, run.report);
}

TEST(AgentRestart, KilledAgentHostResumesTwice) {
  // Two robots in one agent process: the new host replays both robots, says hello again
  // (the sim still has it) and sends its batch of the last step again.
  const std::vector<std::string> flags = {"--no-record", "--agents-per-process", "2"};
  const std::string clean = fresh_dir("agent_restart_host_clean");
  ASSERT_EQ(run_launcher(scenario_path("6T-2R"), clean, domain::kAgentRestartHostClean, flags), 0)
      << read_text(clean + ".launch.log");
  std::vector<std::string> paced = flags;
  paced.insert(paced.end(), {"--rate-hz", "300"});
  const std::string out = fresh_dir("agent_restart_host_kill");
  const KilledRun run = run_killing("6T-2R", out, domain::kAgentRestartHostKilled, paced,
                                    {{120, "r0-1"}, {300, "r0-1"}});
  ASSERT_EQ(run.exit_code, 0) << run.log;
  EXPECT_EQ(run.report["restarts"]["agents"], nlohmann::json::parse(R"({"0": 2, "1": 2})"));
  EXPECT_TRUE(run.report["completed"].get<bool>());
  EXPECT_EQ(run.report["lost_robots"], nlohmann::json::array());
  EXPECT_TRUE(run.trajectory == read_text(clean + "/trajectory.jsonl"));
  EXPECT_EQ(run.report["tasks"], read_json(clean + "/report.json")["tasks"]);
}

}  // namespace
}  // namespace tcf::test
