// The sim may crash and come back: SIGKILL of the sim mid-mission (at the moment its log
// reaches a chosen step, so somewhere inside that step or the next), the launcher restarts
// it with --resume, the new one goes on from its checkpoint at the step the old one was
// at. The trajectory log comes out byte-identical to the unkilled run's, and the report
// counts restarts.sim. Also with agent hosts (batched lockstep) and with two kills.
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

TEST(Restart, KilledSimResumesAndTheTrajectoryIsByteIdentical) {
  // 16T-3R: UAV cameras with image noise (the generators' state is checkpointed), POI holds.
  const std::vector<std::string> flags = {"--no-record", "--image-noise-gray", "4"};
  const std::string clean = fresh_dir("restart_sim_clean");
  // 8 s on an idle machine; the bound is for a shared one.
  ASSERT_EQ(run_launcher(scenario_path("16T-3R"), clean, domain::kRestartSimClean, flags, 400), 0)
      << read_text(clean + ".launch.log");
  const std::string clean_trajectory = read_text(clean + "/trajectory.jsonl");

  std::vector<std::string> paced = flags;
  paced.insert(paced.end(), {"--rate-hz", "400"});
  const std::string out = fresh_dir("restart_sim_kill");
  const KilledRun run =
      run_killing("16T-3R", out, domain::kRestartSimKilled, paced, {{700, "sim"}}, 200);
  ASSERT_EQ(run.exit_code, 0) << run.log;
  EXPECT_NE(run.log.find("sim died"), std::string::npos) << run.log;
  EXPECT_EQ(run.report["restarts"]["sim"], 1);
  EXPECT_EQ(run.report["restarts"]["coordinator"], 0);
  EXPECT_EQ(run.report["restarts"]["agents"], nlohmann::json::object());
  EXPECT_TRUE(run.report["completed"].get<bool>());
  EXPECT_EQ(run.report["lost_robots"], nlohmann::json::array());
  // Lockstep-exact: the kill changed nothing, not a byte of the log.
  EXPECT_EQ(count_lines(out + "/trajectory.jsonl"), count_lines(clean + "/trajectory.jsonl"));
  EXPECT_TRUE(run.trajectory == clean_trajectory);
  expect_sound_mission(load_scenario(scenario_path("16T-3R")), out, run.report);
}

TEST(Restart, KilledSimResumesWithAgentHostsTwice) {
  // Two robots in one agent process (one truth and one command sample per step): the
  // resumed sim takes the host's batch again before it steps. Robot 1 is lost at step 200,
  // where the sim holds for the re-plan: the second kill comes in that hold or just after.
  const std::vector<std::string> flags = {"--no-record", "--agents-per-process", "2", "--fail",
                                          "1@200"};
  const std::string clean = fresh_dir("restart_hosts_clean");
  ASSERT_EQ(run_launcher(scenario_path("6T-2R"), clean, domain::kRestartHostsClean, flags), 0)
      << read_text(clean + ".launch.log");
  std::vector<std::string> paced = flags;
  paced.insert(paced.end(), {"--rate-hz", "300"});
  const std::string out = fresh_dir("restart_hosts_kill");
  const KilledRun run = run_killing("6T-2R", out, domain::kRestartHostsSimKilled, paced,
                                    {{120, "sim"}, {200, "sim"}}, 200);
  ASSERT_EQ(run.exit_code, 0) << run.log;
  EXPECT_EQ(run.report["restarts"]["sim"], 2);
  EXPECT_TRUE(run.report["completed"].get<bool>());
  EXPECT_EQ(run.report["lost_robots"], nlohmann::json::array({1}));
  ASSERT_EQ(run.report["replans"].size(), 1u);  // the hold was answered once
  EXPECT_EQ(run.report["replans"][0]["step"], 200);
  EXPECT_TRUE(run.trajectory == read_text(clean + "/trajectory.jsonl"));
}

TEST(Restart, NoRespawnLeavesAKilledSimDead) {
  const std::string out = fresh_dir("restart_sim_off");
  ProcessGroup group;
  const pid_t launcher =
      group.start(launcher_argv("6T-2R", out, domain::kRestartSimNoRespawn,
                                {"--no-record", "--rate-hz", "300", "--no-respawn"}, 200),
                  out + ".launch.log", {dds_env()});
  ASSERT_TRUE(wait_for_steps(out, 100)) << read_text(out + ".launch.log");
  std::map<std::string, pid_t> pids = read_pids(out);
  for (const auto& [label, pid] : pids) group.adopt(pid);
  group.signal(pids["sim"], SIGKILL);
  // Nobody steps any more: the launcher is stopped by its own --timeout or the
  // coordinator's silence limit; what matters is that no sim came back.
  std::this_thread::sleep_for(3s);
  const std::map<std::string, pid_t> after = read_pids(out);
  EXPECT_EQ(after.at("sim"), pids.at("sim"));
  EXPECT_EQ(read_text(out + ".launch.log").find("sim died"), std::string::npos);
  group.signal(launcher, SIGTERM);
  EXPECT_TRUE(group.wait(launcher, 60s).has_value());
}

}  // namespace
}  // namespace tcf::test
