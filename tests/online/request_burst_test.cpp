// Concurrent clients: 30 `tcf request` processes started at one moment against a live
// 16T-3R, adds and cancels mixed, some bad, one request id sent twice. Every client is
// answered; each accepted add ends done or (cancelled in the burst) cancelled; each accepted
// cancel's task is cancelled; a rejected add leaves no trace; the twice-sent id gets one
// answer, also when it is sent again after the burst.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tests/dds_domains.hpp"
#include "tests/online/online_harness.hpp"

namespace tcf::test {
namespace {

using namespace std::chrono_literals;

constexpr int kDomain = domain::kRequestBurst;
constexpr int kClients = 30;

struct Client {
  std::vector<std::string> args;  // after `tcf request`
  std::string log;
  pid_t pid = -1;
};

// Client i: every sixth cancels the add of the client before it, every tenth adds a task
// whose id the scenario has (rejected), 28 and 29 send one request id twice.
std::vector<std::string> client_args(int i) {
  const std::string d = std::to_string(kDomain);
  std::vector<std::string> args;
  if (i % 6 == 5) {
    args = {"cancel", "--task", std::to_string(300 + i - 1)};
  } else if (i % 10 == 9 && i < 28) {
    args = {"add", "--task", "{id: 5, type: B, location: [1, 1], width_m: 2}"};
  } else {
    args = {"add", "--task",
            fmt::format("{{id: {}, type: B, location: [{}, {}], width_m: 2}}", 300 + i,
                        i % 6 * 3 - 8, i / 6 * 3 - 6)};
  }
  if (i >= 28) {
    args = {"add", "--request-id", "burst-twice", "--task",
            "{id: 400, type: B, location: [6, -6], width_m: 2}"};
  }
  args.insert(args.end(), {"--domain", d, "--json", "--timeout-s", "60"});
  return args;
}

// The --json reply in a client's log (a rejection's reason line on stderr comes first).
nlohmann::json reply_in(const std::string& log) {
  const std::string text = read_text(log);
  const std::size_t brace = text.find('{');
  if (brace == std::string::npos) return nullptr;
  return nlohmann::json::parse(text.substr(brace), nullptr, false);
}

nlohmann::json reply_of(const Client& c) { return reply_in(c.log); }

TEST(RequestBurst, ThirtyConcurrentClientsAreAllAnsweredAndDoWhatTheySay) {
  const std::string out = fresh_dir("request_burst");
  ProcessGroup group;
  const pid_t launcher = group.start(
      launcher_argv("16T-3R", out, kDomain, {"--camera", "off", "--rate-hz", "150"}, 240),
      out + ".launch.log", {dds_env()});
  ASSERT_TRUE(wait_for_steps(out, 100)) << read_text(out + ".launch.log");
  std::vector<Client> clients(kClients);
  for (int i = 0; i < kClients; ++i) {
    clients[i].args = {bin_dir() + "/tcf", "request"};
    const std::vector<std::string> args = client_args(i);
    clients[i].args.insert(clients[i].args.end(), args.begin(), args.end());
    clients[i].log = fmt::format("{}/client{}.log", out, i);
  }
  for (Client& c : clients) c.pid = group.start(c.args, c.log, {dds_env()});
  std::vector<int> codes;
  for (const Client& c : clients) {
    const std::optional<int> code = group.wait(c.pid, 90s);
    ASSERT_TRUE(code.has_value()) << c.log;
    EXPECT_TRUE(*code == 0 || *code == 2) << c.log << ": " << read_text(c.log);
    codes.push_back(*code);
  }
  // The twice-sent id, a third time after the burst: the same answer.
  const std::string again = out + "/again.log";
  std::vector<std::string> args = client_args(28);
  args.insert(args.begin(), "request");
  ASSERT_EQ(run_tcf(args, again), 0) << read_text(again);

  const std::optional<int> code = group.wait(launcher, 200s);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 0) << read_text(out + ".launch.log");
  const nlohmann::json report = read_json(out + "/report.json");
  EXPECT_TRUE(report["completed"].get<bool>()) << report["end_reason"];
  for (int i = 0; i < kClients; ++i) {
    const nlohmann::json reply = reply_of(clients[i]);
    ASSERT_TRUE(reply.is_object()) << clients[i].log << ": " << read_text(clients[i].log);
    EXPECT_EQ(reply["accepted"].get<bool>(), codes[i] == 0) << clients[i].log;
    if (i >= 28) continue;
    const bool cancel = clients[i].args[2] == "cancel";
    const int task = cancel ? 300 + i - 1 : (i % 10 == 9 ? 5 : 300 + i);
    if (!reply["accepted"].get<bool>()) {
      // Rejected: a cancel that overtook its add, or the duplicate id 5 (done as planned).
      if (task == 5) EXPECT_EQ(task_entry(report, 5)["source"], "scenario");
      if (cancel) EXPECT_NE(task_entry(report, task)["state"], "cancelled") << task;
      continue;
    }
    EXPECT_EQ(reply["task_id"].get<int>(), task) << clients[i].log;
    if (cancel) {
      EXPECT_EQ(task_entry(report, task)["state"], "cancelled") << task;
    } else {
      const std::string state = task_entry(report, task)["state"];
      const bool cancelled_in_burst = i % 6 == 4 && codes[i + 1] == 0;
      EXPECT_EQ(state, cancelled_in_burst ? "cancelled" : "done") << task;
    }
  }
  const nlohmann::json first = reply_of(clients[28]), second = reply_of(clients[29]),
                       third = reply_in(again);
  ASSERT_TRUE(third.is_object()) << read_text(again);
  for (const char* key : {"accepted", "task_id", "plan_id", "robot", "step", "reason"}) {
    EXPECT_EQ(first[key], second[key]) << key;
    EXPECT_EQ(first[key], third[key]) << key;
  }
  EXPECT_EQ(task_entry(report, 400)["state"], "done");
  // 16 scenario tasks, 400, and the adds that are not the rejected duplicates of 5.
  int adds = 0;
  for (int i = 0; i < 28; ++i) adds += i % 6 != 5 && i % 10 != 9;
  EXPECT_EQ(report["tasks"].size(), 16u + 1u + adds);
  // Every distinct request id is in the report once, with where its answer's time went.
  EXPECT_EQ(report["requests"].size(), 29u);
  for (const auto& r : report["requests"]) {
    EXPECT_GE(r["taken_after_write_s"].get<double>(), 0.0) << r;
    EXPECT_GE(r["replied_after_take_s"].get<double>(), 0.0) << r;
  }
  // The agents' no-progress events, carried to the report over fleet/state: per robot as
  // each agent logged its count when the sim stopped, and their sum.
  const std::map<int, int> logged = logged_no_progress_events(out);
  ASSERT_EQ(logged.size(), 3u);
  int total = 0;
  for (const auto& [id, events] : logged) {
    EXPECT_EQ(report["no_progress_events"]["robots"][std::to_string(id)].get<int>(), events);
    total += events;
  }
  EXPECT_EQ(report["no_progress_events"]["total"].get<int>(), total);
}

}  // namespace
}  // namespace tcf::test
