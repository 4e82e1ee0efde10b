// The coordinator may crash and come back: SIGKILL of the coordinator mid-mission, the
// launcher restarts it with --resume, the new one takes over from its journal and DDS
// without re-planning what runs; the report is complete and says coordinator_restarts: 1
// (and restarts.coordinator: 1),
// and the same task set is done as in a run without the kill. A loss while the coordinator
// is away waits for the new one (the sim holds).
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>

#include "common/scenario/scenario_io.hpp"
#include "tests/dds_domains.hpp"
#include "tests/online/online_harness.hpp"

namespace tcf::test {
namespace {

using namespace std::chrono_literals;

std::set<int> done_tasks(const nlohmann::json& report) {
  std::set<int> done;
  for (const auto& task : report["tasks"]) {
    if (task["state"] == "done") done.insert(task["id"].get<int>());
  }
  return done;
}

TEST(Respawn, KilledCoordinatorIsRestartedAndTheReportIsComplete) {
  const std::string clean = fresh_dir("respawn_clean");
  ASSERT_EQ(
      run_launcher(scenario_path("16T-3R"), clean, domain::kRespawnClean, {"--fail", "2@1200"}), 0)
      << read_text(clean + ".launch.log");
  const nlohmann::json clean_report = read_json(clean + "/report.json");

  const std::string out = fresh_dir("respawn_kill");
  const KilledRun run =
      run_killing("16T-3R", out, domain::kRespawnKilled, {"--fail", "2@1200", "--rate-hz", "400"},
                  {{400, "coordinator"}}, 200);
  ASSERT_EQ(run.exit_code, 0) << run.log;
  const nlohmann::json& report = run.report;
  EXPECT_EQ(report["coordinator_restarts"], 1);
  EXPECT_EQ(report["restarts"],
            nlohmann::json::parse(R"({"sim": 0, "coordinator": 1, "agents": {}})"));
  EXPECT_TRUE(report["completed"].get<bool>());
  EXPECT_EQ(report["tasks"].size(), 16u);
  EXPECT_EQ(report["lost_robots"], nlohmann::json::array({2}));
  EXPECT_EQ(done_tasks(report), done_tasks(clean_report));
  // The re-plan for the loss at 1200 was made once, by whichever coordinator saw it.
  ASSERT_EQ(report["replans"].size(), 1u);
  EXPECT_EQ(report["replans"][0]["step"], 1200);
  EXPECT_EQ(report["pois"].size(), clean_report["pois"].size());
  // Lockstep-exact: the kill changed nothing the robots did.
  EXPECT_TRUE(read_text(clean + "/trajectory.jsonl") == read_text(out + "/trajectory.jsonl"));
  expect_sound_mission(load_scenario(scenario_path("16T-3R")), out, report);
}

// 16T-3R-2UGV re-plans at every tag its UAVs find (a ground task each), drawing from the
// re-plan generator. A coordinator killed after 15 of them re-plans the rest exactly as the
// unkilled run: the journal carries the generator (before it, the first re-plan after the
// restart ordered r3's tasks differently, and from step 1289 on the robots did too).
TEST(Respawn, CoordinatorKilledAfterReplansPlansLikeTheUnkilledRun) {
  const std::string clean = fresh_dir("respawn_replans_clean");
  ASSERT_EQ(run_launcher(scenario_path("16T-3R-2UGV"), clean, domain::kRespawnReplansClean), 0)
      << read_text(clean + ".launch.log");
  const nlohmann::json clean_report = read_json(clean + "/report.json");
  ASSERT_GE(clean_report["replans"].size(), 20u);

  const std::string out = fresh_dir("respawn_replans_kill");
  const KilledRun run = run_killing("16T-3R-2UGV", out, domain::kRespawnReplansKilled,
                                    {"--rate-hz", "400"}, {{1000, "coordinator"}}, 200);
  ASSERT_EQ(run.exit_code, 0) << run.log;
  const nlohmann::json& report = run.report;
  EXPECT_EQ(report["coordinator_restarts"], 1);
  ASSERT_EQ(report["replans"].size(), clean_report["replans"].size());
  for (std::size_t i = 0; i < report["replans"].size(); ++i) {
    EXPECT_EQ(report["replans"][i]["step"], clean_report["replans"][i]["step"]) << i;
    EXPECT_EQ(report["replans"][i]["tasks_moved"], clean_report["replans"][i]["tasks_moved"]) << i;
  }
  EXPECT_TRUE(read_text(clean + "/trajectory.jsonl") == read_text(out + "/trajectory.jsonl"));
}

// The detections as a sorted list of their JSON texts (a restarted coordinator takes them in
// another order).
std::vector<std::string> sorted_detections(const nlohmann::json& report) {
  std::vector<std::string> texts;
  for (const auto& d : report["poi_detections"]) texts.push_back(d.dump());
  std::sort(texts.begin(), texts.end());
  return texts;
}

// A robot lost, then the coordinator killed: the lost robot's agent has stopped, and its POI
// samples with its writers. 50-run chaos, run 22 (16T-3R-2UGV --fail 2@413, coordinator
// killed at step 880): the new coordinator waited 10 s at every hold for UAV 2's 6 estimates
// and the mission crawled at 3 steps/s. Now they come from coordinator_lost_pois.json: the
// same trajectory, the same detections (every frame, also the live robots' older ones).
TEST(Respawn, CoordinatorKilledAfterALossKeepsTheLostRobotsPois) {
  const std::vector<std::string> fail = {"--fail", "2@413"};
  const std::string clean = fresh_dir("respawn_lost_pois_clean");
  ASSERT_EQ(run_launcher(scenario_path("16T-3R-2UGV"), clean, domain::kRespawnLostPoisClean, fail),
            0)
      << read_text(clean + ".launch.log");
  const nlohmann::json clean_report = read_json(clean + "/report.json");

  std::vector<std::string> paced = fail;
  paced.insert(paced.end(), {"--rate-hz", "400"});
  const std::string out = fresh_dir("respawn_lost_pois_kill");
  const KilledRun run = run_killing("16T-3R-2UGV", out, domain::kRespawnLostPoisKilled, paced,
                                    {{880, "coordinator"}}, 200);
  ASSERT_EQ(run.exit_code, 0) << run.log;
  EXPECT_EQ(run.report["coordinator_restarts"], 1);
  EXPECT_EQ(run.report["lost_robots"], nlohmann::json::array({2}));
  EXPECT_EQ(run.log.find("still missing"), std::string::npos) << run.log;
  EXPECT_EQ(run.report["tasks_done"], 46);
  EXPECT_EQ(run.report["pois"], clean_report["pois"]);
  EXPECT_EQ(sorted_detections(run.report), sorted_detections(clean_report));
  EXPECT_TRUE(read_text(clean + "/trajectory.jsonl") == run.trajectory);
}

TEST(Respawn, NoRespawnEndsWithoutAReport) {
  const std::string out = fresh_dir("respawn_off");
  ProcessGroup group;
  const pid_t launcher =
      group.start(launcher_argv("16T-3R", out, domain::kRespawnNoRespawn,
                                {"--camera", "off", "--rate-hz", "400", "--no-respawn"}, 200),
                  out + ".launch.log", {dds_env()});
  ASSERT_TRUE(wait_for_steps(out, 200)) << read_text(out + ".launch.log");
  std::map<std::string, pid_t> pids = read_pids(out);
  for (const auto& [label, pid] : pids) group.adopt(pid);
  group.signal(pids["coordinator"], SIGKILL);
  const std::optional<int> code = group.wait(launcher, 60s);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 1);
  EXPECT_NE(read_text(out + ".launch.log").find("without"), std::string::npos);
}

}  // namespace
}  // namespace tcf::test
