// Many agents in one process (robot_agent --ids, launch.sh --agents-per-process K) run the
// same code as one process per robot: a generated 12-robot fleet flies byte-identical
// trajectories both ways (the 4-robot processes with their lockstep batched per process),
// and a generated 100-robot fleet in 4 processes completes every task.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "common/scenario/scenario_io.hpp"
#include "tests/dds_domains.hpp"
#include "tests/integration/harness.hpp"

namespace tcf::test {
namespace {

using namespace std::chrono_literals;

// tcf generate ... into DIR/scenario.yaml.
std::string generated(const std::string& dir, int tasks, int robots, int seed, int area_m) {
  const std::string path = dir + "/scenario.yaml";
  const std::string cmd = bin_dir() + "/tcf generate --tasks " + std::to_string(tasks) +
                          " --robots " + std::to_string(robots) + " --seed " +
                          std::to_string(seed) + " --area " + std::to_string(area_m) + " --out " +
                          path;
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return path;
}

int agent_processes(const std::string& out) {
  int n = 0;
  for (const auto& [label, pid] : read_pids(out)) n += label.rfind('r', 0) == 0 ? 1 : 0;
  return n;
}

// Agent hosts the sim accepted (sim/agent_hosts): each batches its robots' lockstep.
int agent_hosts(const std::string& out) {
  const std::string log = read_text(out + "/logs/sim.log");
  int n = 0;
  for (std::size_t at = log.find("info: agent host "); at != std::string::npos;
       at = log.find("info: agent host ", at + 1)) {
    ++n;
  }
  return n;
}

// The scenario's robots listed in descending id order (tcf generate writes one a line), so
// that a host's ascending ids and the sim's scenario-order indices differ.
std::string with_robots_reversed(const std::string& path) {
  std::istringstream in(read_text(path));
  std::vector<std::string> lines, robots;
  bool in_robots = false;
  for (std::string line; std::getline(in, line);) {
    const bool robot = line.rfind("  - {id:", 0) == 0;
    if (in_robots && robot) {
      robots.push_back(line);
      continue;
    }
    in_robots = line == "robots:";
    lines.push_back(line);
  }
  std::ofstream out(path);
  for (const std::string& line : lines) {
    out << line << "\n";
    if (line == "robots:") {
      for (auto it = robots.rbegin(); it != robots.rend(); ++it) out << *it << "\n";
    }
  }
  return path;
}

TEST(ScaleMission, TwelveRobotsSameTrajectoryInOneOrThreeProcesses) {
  const std::string dir = fresh_dir("scale_twelve");
  const std::string scenario = with_robots_reversed(generated(dir, 24, 12, 3, 30));
  ASSERT_EQ(read_text(scenario).find("robots:\n  - {id: 11,"), read_text(scenario).find("robots:"));
  const std::vector<std::string> off = {"--camera", "off"};
  ASSERT_EQ(run_launcher(scenario, dir + "/single", domain::kScaleOneProcess, off), 0)
      << read_text(dir + "/single.launch.log");
  std::vector<std::string> grouped = off;
  grouped.insert(grouped.end(), {"--agents-per-process", "4"});
  ASSERT_EQ(run_launcher(scenario, dir + "/grouped", domain::kScaleGrouped, grouped), 0)
      << read_text(dir + "/grouped.launch.log");
  std::vector<std::string> unbatched = grouped;
  unbatched.push_back("--per-robot-lockstep");
  ASSERT_EQ(run_launcher(scenario, dir + "/unbatched", domain::kScaleUnbatched, unbatched), 0)
      << read_text(dir + "/unbatched.launch.log");
  EXPECT_EQ(agent_processes(dir + "/single"), 12);
  EXPECT_EQ(agent_processes(dir + "/grouped"), 3);
  EXPECT_EQ(agent_processes(dir + "/unbatched"), 3);
  // One sample per robot and step each way, against one per process of 4 (batched).
  EXPECT_EQ(agent_hosts(dir + "/single"), 0);
  EXPECT_EQ(agent_hosts(dir + "/grouped"), 3);
  EXPECT_EQ(agent_hosts(dir + "/unbatched"), 0);
  const std::string single = read_text(dir + "/single/trajectory.jsonl");
  EXPECT_GT(count_lines(dir + "/single/trajectory.jsonl"), 100);
  EXPECT_TRUE(single == read_text(dir + "/grouped/trajectory.jsonl"))
      << "trajectories differ between one process per robot and 4 robots per process";
  EXPECT_TRUE(single == read_text(dir + "/unbatched/trajectory.jsonl"))
      << "trajectories differ between one process per robot and 4 per process, unbatched";
  const nlohmann::json a = read_json(dir + "/single/report.json");
  const nlohmann::json b = read_json(dir + "/grouped/report.json");
  EXPECT_EQ(a["tasks_done"], 24);
  EXPECT_EQ(a["steps"], b["steps"]);
  EXPECT_EQ(a["actual_total_cost_m"], b["actual_total_cost_m"]);
}

// An agent host killed mid-mission: all its robots are lost at one step, the sim goes on with
// the other hosts' batches, and the survivors take over the lost robots' tasks.
TEST(ScaleMission, KilledAgentHostLosesItsRobotsAndTheOthersFinish) {
  const std::string dir = fresh_dir("scale_kill_host");
  const std::string out = dir + "/out";
  std::vector<std::string> argv = launcher_argv(
      "6T-2R", out, domain::kScaleKilledHost,
      {"--camera", "off", "--agents-per-process", "4", "--step-timeout-s", "2", "--no-respawn"});
  argv[2] = generated(dir, 24, 12, 3, 30);  // the scenario argument
  ProcessGroup group;
  const pid_t launcher = group.start(argv, out + ".launch.log", {dds_env()});
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  // Mid-mission, with every host batched (a late hello would leave robots on their own
  // topics for a few steps).
  while ((count_lines(out + "/trajectory.jsonl") < 60 || agent_hosts(out) < 3) &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(20ms);
  }
  std::map<std::string, pid_t> pids = read_pids(out);
  for (const auto& [label, pid] : pids) group.adopt(pid);
  ASSERT_TRUE(pids.contains("r4-7")) << read_text(out + ".launch.log");
  ASSERT_GE(count_lines(out + "/trajectory.jsonl"), 60) << "mission did not start";
  ASSERT_EQ(agent_hosts(out), 3) << read_text(out + "/logs/sim.log");
  group.signal(pids["r4-7"], SIGKILL);

  const std::optional<int> code = group.wait(launcher, 90s);
  ASSERT_TRUE(code.has_value()) << "launcher did not end within 90 s of the kill";
  EXPECT_EQ(*code, 0) << read_text(out + ".launch.log");
  const nlohmann::json report = read_json(out + "/report.json");
  EXPECT_TRUE(report["completed"].get<bool>());
  EXPECT_EQ(report["lost_robots"], nlohmann::json::array({4, 5, 6, 7}));
  for (const auto& task : report["tasks"]) EXPECT_EQ(task["state"], "done") << task["id"];
}

TEST(ScaleMission, HundredRobotsInFourProcessesCompleteEveryTask) {
  const std::string dir = fresh_dir("scale_hundred");
  const std::string scenario = generated(dir, 100, 100, 5, 60);
  const std::string out = dir + "/out";
  ASSERT_EQ(run_launcher(scenario, out, domain::kScaleHundredRobots,
                         {"--camera", "off", "--agents-per-process", "25"}, 200.0),
            0)
      << read_text(out + ".launch.log");
  EXPECT_EQ(agent_processes(out), 4);
  const nlohmann::json report = read_json(out + "/report.json");
  EXPECT_TRUE(report["completed"].get<bool>());
  EXPECT_EQ(report["tasks_done"], 100);
  EXPECT_EQ(report["robots"].size(), 100u);
  EXPECT_TRUE(report["lost_robots"].empty());
  // Collision avoidance held with neighbourhood truth: no two bodies met.
  EXPECT_GT(report["min_clearance_m"].get<double>(), 0.0);
  const Scenario parsed = load_scenario(scenario);
  EXPECT_TRUE(
      prerequisite_violations(parsed, read_trajectory(out + "/trajectory.jsonl", parsed)).empty());
}

// The issue's own fleet, `tcf generate --tasks 400 --robots 100 --seed 7`: robots park on
// other robots' patrol corners; before the follower counted a covered corner as reached
// next to the parked robot, the patrollers circled them and the mission stalled.
TEST(ScaleMission, GeneratedSeedSevenWithParkedRobotsOnCornersCompletes) {
  const std::string dir = fresh_dir("scale_seed7");
  const std::string path = dir + "/scenario.yaml";
  const std::string cmd =
      bin_dir() + "/tcf generate --tasks 400 --robots 100 --seed 7 --out " + path;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::string out = dir + "/out";
  ASSERT_EQ(run_launcher(path, out, domain::kScaleSeedSeven,
                         {"--camera", "off", "--agents-per-process", "25", "--algorithm", "grdta"},
                         200.0),
            0)
      << read_text(out + ".launch.log");
  const nlohmann::json report = read_json(out + "/report.json");
  EXPECT_TRUE(report["completed"].get<bool>()) << report["end_reason"];
  EXPECT_EQ(report["tasks_done"], 400);
  EXPECT_GT(report["min_clearance_m"].get<double>(), 0.0);
}

// The same fleet as bench/fleet/livelock_sweep.sh runs it (100 agents per process, the
// default algorithm): one robot's no-progress watch fires (robot 62, held up next to a
// standing robot, then on). The report carries every agent's count over fleet/state: per
// robot as the agent logged it when the sim stopped, and the sum.
TEST(ScaleMission, NoProgressEventsOfTheAgentsAreInTheReport) {
  const std::string dir = fresh_dir("scale_no_progress");
  const std::string path = dir + "/scenario.yaml";
  const std::string cmd =
      bin_dir() + "/tcf generate --tasks 400 --robots 100 --seed 7 --out " + path;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::string out = dir + "/out";
  ASSERT_EQ(run_launcher(path, out, domain::kNoProgressReport,
                         {"--no-record", "--agents-per-process", "100"}, 200.0),
            0)
      << read_text(out + ".launch.log");
  const nlohmann::json report = read_json(out + "/report.json");
  EXPECT_TRUE(report["completed"].get<bool>()) << report["end_reason"];
  const std::map<int, int> logged = logged_no_progress_events(out);
  ASSERT_EQ(logged.size(), 100u);
  int total = 0;
  for (const auto& robot : report["robots"]) {
    const int id = robot["id"];
    EXPECT_EQ(robot["no_progress_events"].get<int>(), logged.at(id)) << "robot " << id;
    EXPECT_EQ(report["no_progress_events"]["robots"][std::to_string(id)].get<int>(), logged.at(id));
    total += logged.at(id);
  }
  EXPECT_EQ(report["no_progress_events"]["total"].get<int>(), total);
  EXPECT_GE(total, 1);  // this fleet provokes the watch
}

}  // namespace
}  // namespace tcf::test
