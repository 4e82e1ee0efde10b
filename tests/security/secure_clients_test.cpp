// DDS Security for the fleet's clients and the online-coordination topics: a secured
// dashboard (permissions to read everything, publish nothing) follows a secured mission to
// its end, including a task added by a secured `tcf request add` (mission/task_request and
// its reply, sim/control, mission/replan all under access control); a valid identity
// without permission for mission/task_request gets nothing accepted and the mission stays
// byte-identical. DDS domains 224-227.
#include <gtest/gtest.h>

#include "tests/dds_domains.hpp"
#include "tests/online/online_harness.hpp"
#include "tests/security/secure_harness.hpp"

namespace tcf::test {
namespace {

using namespace std::chrono_literals;

const std::string kAddedTask = "{id: 100, type: F, location: [1.5, 0.5], cost: 0}";

// `tcf request add` of kAddedTask into `domain` with the environment `env`; its exit code.
int request_add(int domain, const std::string& env, const std::string& log) {
  return run_command({"/usr/bin/env", env, bin_dir() + "/tcf", "request", "add", "--domain",
                      std::to_string(domain), "--json", "--timeout-s", "20", "--task", kAddedTask},
                     log, 40s);
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(SecureClients, DashboardFollowsAMissionWithASecuredRequest) {
  const std::string certs = make_certs("security_clients_certs");
  // The dashboard's permissions grant it no topic to publish: any writer it made would fail.
  EXPECT_FALSE(contains(read_text(certs + "/dashboard/permissions.xml"), "<publish>"));
  const std::string out = fresh_dir("security_clients");
  ProcessGroup group;
  const pid_t dashboard = group.start(
      {bin_dir() + "/dashboard", "--domain", std::to_string(domain::kSecureClientsDashboard),
       "--plain", "--exit-when-done", "--timeout-s", "100", "--state-out",
       out + "/dashboard_state.json", "--record", out + "/dashboard.mcap"},
      out + "/dashboard.log", {secure_env(certs, "dashboard", out + "/dashboard.xml")});
  const pid_t launcher =
      group.start(launcher_argv("6T-2R", out + "/mission", domain::kSecureClientsDashboard,
                                {"--secure", certs, "--rate-hz", "100"}, 90),
                  out + "/mission.launch.log", {dds_env()});
  ASSERT_TRUE(wait_for_steps(out + "/mission", 20)) << read_text(out + "/mission.launch.log");
  const std::string request_log = out + "/request.log";
  ASSERT_EQ(request_add(domain::kSecureClientsDashboard,
                        secure_env(certs, "request", out + "/request.xml"), request_log),
            0)
      << read_text(request_log);
  // The log holds the client's stderr too: Cyclone's security plugin may print a line there
  // before the reply ("Remote secure participant ... not allowed", a participant of the
  // fleet that the client's permissions do not let it match). The reply is the JSON object
  // that starts on a line of its own (this once made the test fail with a valid reply).
  const std::string request_text = read_text(request_log);
  const std::size_t object = request_text.rfind("\n{") == std::string::npos
                                 ? request_text.find('{')
                                 : request_text.rfind("\n{") + 1;
  const nlohmann::json reply =
      object == std::string::npos
          ? nlohmann::json()
          : nlohmann::json::parse(request_text.substr(object), nullptr, false);
  ASSERT_TRUE(reply.is_object()) << read_text(request_log);
  EXPECT_TRUE(reply["accepted"].get<bool>());
  EXPECT_EQ(reply["task_id"], 100);
  const std::optional<int> code = group.wait(launcher, 100s);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 0) << read_text(out + "/mission.launch.log");
  const std::optional<int> dashboard_code = group.wait(dashboard, 60s);
  ASSERT_TRUE(dashboard_code.has_value()) << read_text(out + "/dashboard.log");
  EXPECT_EQ(*dashboard_code, 0) << read_text(out + "/dashboard.log");

  const nlohmann::json report = read_json(out + "/mission/report.json");
  EXPECT_TRUE(report["completed"].get<bool>());
  EXPECT_EQ(task_entry(report, 100)["state"], "done");
  ASSERT_EQ(report["replans"].size(), 1u);
  ASSERT_EQ(report["requests"].size(), 1u);
  // The dashboard saw the fleet, the added task, the re-plan and the reply.
  const nlohmann::json state = read_json(out + "/dashboard_state.json");
  EXPECT_EQ(state["completed"], true);
  EXPECT_EQ(state["steps"], report["steps"]);
  ASSERT_EQ(state["robots"].size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(state["robots"][i]["tasks_done"], report["robots"][i]["tasks_done"]) << i;
  }
  EXPECT_EQ(state["tasks"].size(), 7u);
  ASSERT_EQ(state["replans"].size(), 1u);
  EXPECT_EQ(state["replans"][0]["tasks_added"], nlohmann::json::array({100}));
  ASSERT_EQ(state["requests"].size(), 1u);
  EXPECT_EQ(state["requests"][0]["accepted"], true);
  for (const std::string label : {"sim", "coordinator", "r0", "r1"}) {
    const std::string log = read_text(out + "/mission/logs/" + label + ".log");
    EXPECT_FALSE(contains(log, "Not Allowed")) << label << ":\n" << log;
  }
  EXPECT_FALSE(contains(read_text(out + "/dashboard.log"), "Not Allowed"));
}

TEST(SecureClients, IdentityWithoutRequestPermissionChangesNothing) {
  // "dashboard" is a valid identity of the fleet's CA that may read every topic, the
  // request replies included, but publish none.
  const std::string certs = make_certs("security_unpermitted_certs");
  const std::string reference = fresh_dir("security_unpermitted_reference");
  ASSERT_EQ(run_launcher(scenario_path("6T-2R"), reference, domain::kSecureClientsReference), 0);
  const std::string out = fresh_dir("security_unpermitted");
  ProcessGroup group;
  const pid_t launcher = group.start(launcher_argv("6T-2R", out, domain::kSecureClientsUnpermitted,
                                                   {"--secure", certs, "--rate-hz", "100"}, 90),
                                     out + ".launch.log", {dds_env()});
  ASSERT_TRUE(wait_for_steps(out, 20)) << read_text(out + ".launch.log");
  const std::string request_log = out + "/request.log";
  const int request_code =
      request_add(domain::kSecureClientsUnpermitted,
                  secure_env(certs, "dashboard", out + "/unpermitted.xml"), request_log);
  // Refused by its own access control plugin when it makes the writer (the coordinator's
  // plugin would refuse the remote writer too: the same CA-signed permissions document).
  EXPECT_EQ(request_code, 1) << read_text(request_log);
  EXPECT_TRUE(contains(read_text(request_log), "mission/task_request: Not Allowed By Security"))
      << read_text(request_log);
  const std::optional<int> code = group.wait(launcher, 100s);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 0) << read_text(out + ".launch.log");

  const nlohmann::json report = read_json(out + "/report.json");
  EXPECT_TRUE(report["requests"].empty());
  EXPECT_TRUE(report["replans"].empty());
  EXPECT_TRUE(task_entry(report, 100).is_null());
  EXPECT_TRUE(read_text(reference + "/trajectory.jsonl") == read_text(out + "/trajectory.jsonl"))
      << "the mission changed";
}

}  // namespace
}  // namespace tcf::test
