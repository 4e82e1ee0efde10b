// Tasks requested while the mission runs: `tcf request add|cancel` against a live 16T-3R
// (paced with --rate-hz so the mission outlasts the requests): every bad request is
// rejected with its reason (exit 2) and changes nothing; an added task is done; a queued
// and a running task are cancelled. The same requests scripted as scenario events happen
// at exact steps: two runs give identical trajectories.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include "common/scenario/scenario_io.hpp"
#include "tests/dds_domains.hpp"
#include "tests/online/online_harness.hpp"

namespace tcf::test {
namespace {

using namespace std::chrono_literals;

struct BadRequest {
  std::string task;    // --task of `tcf request add`
  std::string reason;  // a part of the reason printed on stderr
};

const std::vector<BadRequest> kBadAdds = {
    {"{id: 100, type: Q, location: [3, 4]}", "type"},
    {"{id: 5, type: B, location: [3, 4], width_m: 2}", "duplicate task id 5"},
    {"{id: 101, type: B, location: [3, 4], width_m: 2, prerequisites: [99]}", "99"},
    {"{id: 102, type: B, location: [3, 4], width_m: 2, prerequisites: [102]}", "102"},
    {"{id: 103, type: B, location: [.nan, 4], width_m: 2}", "location"},
    {"{id: 104, type: B, location: [3, 4], width_m: -2}", "width_m"},
    {"{id: 105, type: F, location: [3, 4]}", "no live robot is suitable"},
};

// Sends every bad request to the mission in `domain`; each must exit 2 with its reason.
void send_bad_requests(const std::string& out, int domain) {
  const std::string d = std::to_string(domain);
  for (std::size_t i = 0; i < kBadAdds.size(); ++i) {
    const std::string log = fmt::format("{}/bad{}.log", out, i);
    EXPECT_EQ(run_tcf({"request", "add", "--domain", d, "--task", kBadAdds[i].task}, log), 2)
        << kBadAdds[i].task << ": " << read_text(log);
    EXPECT_NE(read_text(log).find(kBadAdds[i].reason), std::string::npos)
        << kBadAdds[i].task << ": " << read_text(log);
  }
  const std::string log = out + "/bad_cancel.log";
  EXPECT_EQ(run_tcf({"request", "cancel", "--domain", d, "--task", "999"}, log), 2);
  EXPECT_NE(read_text(log).find("unknown task 999"), std::string::npos) << read_text(log);
}

// The task a robot performs in the newest complete line of the trajectory log (-1: none;
// the log is written in blocks, so its last line is often cut).
int active_task(const std::string& out) {
  std::ifstream in(out + "/trajectory.jsonl");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  for (auto it = lines.rbegin(); it != lines.rend(); ++it) {
    const nlohmann::json step = nlohmann::json::parse(*it, nullptr, false);
    if (!step.is_object() || !step.contains("robots")) continue;
    for (const auto& robot : step["robots"]) {
      if (robot.value("phase", "") == "active" && robot.value("task", -1) >= 0) {
        return robot["task"].get<int>();
      }
    }
    return -1;
  }
  return -1;
}

TEST(Requests, RejectedRequestsChangeNothing) {
  const std::string clean = fresh_dir("request_clean");
  ASSERT_EQ(
      run_launcher(scenario_path("16T-3R"), clean, domain::kRequestClean, {"--camera", "off"}), 0);
  const std::string out = fresh_dir("request_bad");
  ProcessGroup group;
  const pid_t launcher = group.start(launcher_argv("16T-3R", out, domain::kRequestRejected,
                                                   {"--camera", "off", "--rate-hz", "300"}, 200),
                                     out + ".launch.log", {dds_env()});
  ASSERT_TRUE(wait_for_steps(out, 50)) << read_text(out + ".launch.log");
  send_bad_requests(out, 197);
  const std::optional<int> code = group.wait(launcher, 150s);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 0) << read_text(out + ".launch.log");
  const nlohmann::json report = read_json(out + "/report.json");
  EXPECT_TRUE(report["replans"].empty());
  EXPECT_EQ(report["requests"].size(), kBadAdds.size() + 1);
  for (const auto& r : report["requests"]) EXPECT_FALSE(r["accepted"].get<bool>());
  EXPECT_TRUE(read_text(clean + "/trajectory.jsonl") == read_text(out + "/trajectory.jsonl"))
      << "rejected requests changed the mission";
}

TEST(Requests, AddedTaskIsDoneQueuedAndRunningTasksAreCancelled) {
  const std::string out = fresh_dir("request_live");
  ProcessGroup group;
  const pid_t launcher = group.start(launcher_argv("16T-3R", out, domain::kRequestAdded,
                                                   {"--camera", "off", "--rate-hz", "200"}, 200),
                                     out + ".launch.log", {dds_env()});
  ASSERT_TRUE(wait_for_steps(out, 50)) << read_text(out + ".launch.log");
  const std::string d = "198";
  // A task a robot is performing right now.
  int running = -1;
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (running < 0 && std::chrono::steady_clock::now() < deadline) {
    running = active_task(out);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_GE(running, 0) << "no robot was active";
  const std::string cancel_log = out + "/cancel_running.log";
  const int cancel_code =
      run_tcf({"request", "cancel", "--domain", d, "--task", std::to_string(running)}, cancel_log);
  ASSERT_EQ(run_tcf({"request", "add", "--domain", d, "--json", "--task",
                     "{id: 100, type: B, location: [3, 4], width_m: 2}"},
                    out + "/add100.log"),
            0)
      << read_text(out + "/add100.log");
  const nlohmann::json reply =
      nlohmann::json::parse(read_text(out + "/add100.log"), nullptr, false);
  ASSERT_TRUE(reply.is_object()) << read_text(out + "/add100.log");
  EXPECT_TRUE(reply["accepted"].get<bool>());
  EXPECT_GE(reply["robot"].get<int>(), 0);
  EXPECT_GE(reply["plan_id"].get<int>(), 2);
  // A task added and cancelled before any robot starts it.
  ASSERT_EQ(run_tcf({"request", "add", "--domain", d, "--task",
                     "{id: 101, type: B, location: [-6, 2], width_m: 2}"},
                    out + "/add101.log"),
            0);
  ASSERT_EQ(run_tcf({"request", "cancel", "--domain", d, "--task", "101"}, out + "/cancel101.log"),
            0)
      << read_text(out + "/cancel101.log");
  const std::optional<int> code = group.wait(launcher, 150s);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 0) << read_text(out + ".launch.log");
  const nlohmann::json report = read_json(out + "/report.json");
  EXPECT_TRUE(report["completed"].get<bool>());
  EXPECT_EQ(task_entry(report, 100)["state"], "done");
  EXPECT_EQ(task_entry(report, 100)["source"], "request");
  EXPECT_GE(task_entry(report, 100)["requested_step"].get<long long>(), 0);
  EXPECT_EQ(task_entry(report, 101)["state"], "cancelled");
  // The running task was either cancelled at once or (a race the test cannot exclude) done
  // before the request arrived, which is then rejected as done.
  if (cancel_code == 0) {
    EXPECT_EQ(task_entry(report, running)["state"], "cancelled") << read_text(cancel_log);
  } else {
    EXPECT_EQ(cancel_code, 2);
    EXPECT_NE(read_text(cancel_log).find("is done"), std::string::npos);
  }
  expect_sound_mission(load_scenario(scenario_path("16T-3R")), out, report);
}

// 16T-3R with events appended: add a task at step 300, cancel task 15 at 400 (task 15 has
// no dependants), fail robot 1 at 500.
std::string events_scenario(const std::string& dir) {
  const std::string path = dir + "/16T-3R-events.yaml";
  std::ofstream(path) << read_text(scenario_path("16T-3R")) << "\n"
                      << "events:\n"
                      << "  - {step: 300, add: {id: 100, type: B, location: [3, 4], width_m: 2}}\n"
                      << "  - {step: 400, cancel: 15}\n"
                      << "  - {step: 500, fail: 1}\n";
  return path;
}

TEST(Requests, ScriptedEventsHappenAtTheirStepsReproducibly) {
  std::string logs[2];
  for (int run = 0; run < 2; ++run) {
    const std::string out = fresh_dir(fmt::format("request_events{}", run));
    const std::string scenario = events_scenario(out);
    ASSERT_EQ(run_launcher(scenario, out,
                           run == 0 ? domain::kRequestEventsFirst : domain::kRequestEventsSecond,
                           {"--camera", "off"}),
              0)
        << read_text(out + ".launch.log");
    const nlohmann::json report = read_json(out + "/report.json");
    EXPECT_TRUE(report["completed"].get<bool>());
    EXPECT_EQ(task_entry(report, 100)["state"], "done");
    EXPECT_EQ(task_entry(report, 100)["requested_step"], 300);
    EXPECT_EQ(task_entry(report, 15)["state"], "cancelled");
    EXPECT_EQ(report["lost_robots"], nlohmann::json::array({1}));
    ASSERT_GE(report["replans"].size(), 3u);
    EXPECT_EQ(report["replans"][0]["step"], 300);
    EXPECT_EQ(report["replans"][1]["step"], 400);
    EXPECT_EQ(report["replans"][2]["step"], 500);
    logs[run] = read_text(out + "/trajectory.jsonl");
  }
  EXPECT_TRUE(logs[0] == logs[1]) << "scripted events did not reproduce";
}

// mission: {time_limit_s: 30} on 6T-2R: the far task ([100000, 1], 384615 s away at
// a UGV's 0.26 m/s) is rejected when it is requested, naming the limit; the mission ends
// at the limit (its robots need longer), not done.
TEST(Requests, FarTaskIsRejectedByTheTimeLimitAndTheMissionEndsThere) {
  const std::string out = fresh_dir("request_time_limit");
  const std::string path = out + "/6T-2R-timed.yaml";
  std::string text = read_text(scenario_path("6T-2R"));
  text.insert(text.find("robots:"), "mission: {time_limit_s: 30}\n");
  std::ofstream(path) << text;
  ProcessGroup group;
  std::vector<std::string> argv = launcher_argv("6T-2R", out + "/run", domain::kRequestTimeLimit,
                                                {"--camera", "off", "--rate-hz", "20"}, 120);
  argv[2] = path;
  const pid_t launcher = group.start(argv, out + "/launch.log", {dds_env()});
  ASSERT_TRUE(wait_for_steps(out + "/run", 20)) << read_text(out + "/launch.log");
  const std::string log = out + "/far.log";
  EXPECT_EQ(run_tcf({"request", "add", "--domain", std::to_string(domain::kRequestTimeLimit),
                     "--task", "{id: 100, type: F, location: [100000, 1]}"},
                    log),
            2)
      << read_text(log);
  EXPECT_NE(read_text(log).find("task: no live robot can do it within the mission's time limit "
                                "of 30 s"),
            std::string::npos)
      << read_text(log);
  const std::optional<int> code = group.wait(launcher, 150s);
  ASSERT_TRUE(code.has_value());
  const nlohmann::json report = read_json(out + "/run/report.json");
  EXPECT_FALSE(report["completed"].get<bool>());
  EXPECT_NE(report["end_reason"].get<std::string>().find("time limit"), std::string::npos)
      << report["end_reason"];
  EXPECT_GE(report["sim_time_s"].get<double>(), 30.0);
  EXPECT_LE(report["sim_time_s"].get<double>(), 31.0);
  EXPECT_TRUE(task_entry(report, 100).is_null());  // rejected: no trace
}

}  // namespace
}  // namespace tcf::test
