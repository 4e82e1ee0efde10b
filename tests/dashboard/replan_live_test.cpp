// The dashboard live over DDS (domain 223, see live_domain): a tiny publisher in the test writes
// what a coordinator writes around re-plans - announces, the latched task sequences (r1's of plan 3
// has replaced its plan 1), mission/replan records, request replies and a cancelled task status,
// all with the writers' QoS - and the dashboard's web snapshot, its final state and its recording
// (replayed without DDS) show each change. The fleet fixture (Eigen, via the scenario model) comes
// before httplib.h, as in browser_test.cpp: headers httplib pulls in define macros that break
// Eigen's.
#include "tests/dashboard/fleet_fixture.hpp"
// clang-format off
#include <gtest/gtest.h>
#include <httplib.h>
// clang-format on

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <thread>

#include "common/dds/participant.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/topic_names.hpp"
#include "dashboard/dds/online_samples.hpp"
#include "tests/dds_domains.hpp"

namespace tcf::dash {
namespace {

using nlohmann::json;

/// Domain 223 (Cyclone's port mapping, 7400 + 250 id, reaches id 230 at most: the --domain
/// range); TCF_DASHBOARD_LIVE_DOMAIN overrides it.
int live_domain() {
  const char* env = std::getenv("TCF_DASHBOARD_LIVE_DOMAIN");
  return env != nullptr && *env != '\0' ? std::atoi(env) : tcf::test::domain::kDashboardReplanLive;
}

/// Writers of everything the test publishes; samples stay latched while it lives.
struct Publisher {
  explicit Publisher(const dds::DdsOptions& options)
      : participant(options, "replan_publisher"),
        announce_topic(participant, topics::kAnnounce),
        announce(participant, announce_topic, dds::qos::latched()),
        status_topic(participant, topics::kTaskStatus),
        status(participant, status_topic, dds::qos::latched()),
        replan_topic(participant, topics::kReplan),
        replan(participant, replan_topic, dds::qos::latched()),
        reply_topic(participant, topics::kTaskRequestReply),
        reply(participant, reply_topic, dds::qos::latched()),
        r0_topic(participant, topics::task_sequence(0)),
        r0(participant, r0_topic, dds::qos::latched()),
        r1_topic(participant, topics::task_sequence(1)),
        r1(participant, r1_topic, dds::qos::latched()) {}

  void announce_robot(int id, const std::string& type, double x) {
    tcf_msg_RobotAnnounce m{};
    m.robot_id = id;
    m.type = dds::borrow(type);
    m.start.x = x;
    m.capacity_m = 50.0;
    announce.write(m);
  }
  void sequence(const dds::Writer<tcf_msg_TaskSequence>& writer, int robot, int plan,
                const std::vector<int>& ids) {
    static const std::string kType = "F";
    std::vector<tcf_msg_TaskSpec> specs(ids.size());
    for (std::size_t k = 0; k < ids.size(); ++k) {
      specs[k].id = ids[k];
      specs[k].type = dds::borrow(kType);
      specs[k].x = 1.0 + ids[k] % 7;
      specs[k].y = 2.0;
    }
    tcf_msg_TaskSequence m{};
    m.robot_id = robot;
    m.plan_id = plan;
    m.planned_usage_m = 10.0;
    dds::borrow(m.tasks, specs);
    writer.write(m);
  }
  void write_replan(int plan, long long step, const std::string& reason, std::vector<int32_t> moved,
                    std::vector<int32_t> added, std::vector<int32_t> cancelled) {
    std::vector<int32_t> none;
    ReplanSample m{};
    m.plan_id = plan;
    m.step = step;
    m.reason = dds::borrow(reason);
    dds::borrow(m.tasks_moved, moved);
    dds::borrow(m.tasks_added, added);
    dds::borrow(m.tasks_cancelled, cancelled);
    dds::borrow(m.unallocatable, none);
    m.runtime_s = 0.002 * plan;
    replan.write(m);
  }
  void write_reply(const std::string& id, bool accepted, int task, int plan, int robot,
                   long long step, const std::string& reason) {
    RequestReplySample m{};
    m.request_id = dds::borrow(id);
    m.accepted = accepted;
    m.task_id = task;
    m.plan_id = plan;
    m.robot_id = robot;
    m.step = step;
    m.reason = dds::borrow(reason);
    reply.write(m);
  }

  dds::Participant participant;
  dds::Topic<tcf_msg_RobotAnnounce> announce_topic;
  dds::Writer<tcf_msg_RobotAnnounce> announce;
  dds::Topic<tcf_msg_TaskStatus> status_topic;
  dds::Writer<tcf_msg_TaskStatus> status;
  dds::Topic<ReplanSample> replan_topic;
  dds::Writer<ReplanSample> replan;
  dds::Topic<RequestReplySample> reply_topic;
  dds::Writer<RequestReplySample> reply;
  dds::Topic<tcf_msg_TaskSequence> r0_topic;
  dds::Writer<tcf_msg_TaskSequence> r0;
  dds::Topic<tcf_msg_TaskSequence> r1_topic;
  dds::Writer<tcf_msg_TaskSequence> r1;
};

/// The tables of a full web frame (/api/state): its task rows as objects keyed by the
/// frame's task_fields, and its mission, re-plans and replies as they are.
json tables_of(const json& frame) {
  if (!frame.is_object() || frame.value("full", false) != true) return nullptr;
  json tables = {{"mission", frame["mission"]},
                 {"replans", frame["replans"]},
                 {"replies", frame["replies"]},
                 {"tasks", json::array()}};
  const json& fields = frame["task_fields"];
  for (const json& row : frame["tasks"]) {
    json t;
    for (std::size_t i = 0; i < fields.size(); ++i) t[fields[i].get<std::string>()] = row[i];
    tables["tasks"].push_back(t);
  }
  return tables;
}

const json* task(const json& tables, int id) {
  for (const json& t : tables["tasks"]) {
    if (t["id"] == id) return &t;
  }
  return nullptr;
}

/// Everything published has arrived: three re-plans, two replies, T100 on r1, T0 cancelled.
bool complete(const json& tables) {
  if (!tables.is_object() || !tables.contains("replans") || !tables.contains("replies")) {
    return false;
  }
  const json* t0 = task(tables, 0);
  const json* t100 = task(tables, 100);
  return tables["replans"].size() == 3 && tables["replies"].size() == 2 && t0 != nullptr &&
         (*t0)["state"] == "cancelled" && t100 != nullptr && (*t100)["robot"] == 1;
}

TEST(DashboardReplanLive, ShowsMovedAddedCancelledTasksAndRequestReplies) {
  const int domain = live_domain();
  ASSERT_LE(domain, 230)
      << "DDS domain " << domain
      << " is beyond Cyclone's port mapping (ids up to 230, as --domain accepts): set "
      << "TCF_DASHBOARD_LIVE_DOMAIN to a free id of this folder";
  dds::DdsOptions options;
  options.domain_id = domain;
  Publisher pub(options);
  pub.announce_robot(0, "beta", 0.0);
  pub.announce_robot(1, "epsilon", 5.0);
  pub.sequence(pub.r0, 0, 1, {0, 2});    // r0's plan 1, latched after r0 was lost
  pub.sequence(pub.r1, 1, 3, {2, 100});  // plan 2 moved T2 to r1, plan 3 added T100
  pub.write_replan(2, 40, "robot 0 lost", {2}, {}, {});
  pub.write_replan(3, 50, "r-7: add task 100", {}, {100}, {});
  pub.write_replan(4, 60, "r-9: cancel task 0", {}, {}, {0});
  pub.write_reply("r-7", true, 100, 3, 1, 50, "");
  pub.write_reply("r-8", false, 7, 0, -1, -1, "type: unknown task type 'Z'");
  tcf_msg_TaskStatus cancelled{};
  cancelled.task_id = 0;
  cancelled.robot_id = 0;
  cancelled.plan_id = 4;
  cancelled.state = tcf_msg_TASK_CANCELLED;
  cancelled.start_step = -1;
  cancelled.finish_step = 60;
  pub.status.write(cancelled);

  tcf::test::ProcessGroup group;
  const std::string out = tcf::test::fresh_dir("dashboard_replan_live");
  const pid_t dashboard =
      group.start({test::dashboard_bin(), "--domain", std::to_string(domain), "--quiet", "--http",
                   "127.0.0.1:0", "--port-file", out + "/port", "--timeout-s", "100", "--record",
                   out + "/dashboard.mcap", "--state-out", out + "/state.json"},
                  out + "/dashboard.log", {tcf::test::dds_env()});
  const int port = test::read_port(out + "/port");
  ASSERT_GT(port, 0) << "see " << out << "/dashboard.log";
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(5, 0);
  json tables;
  for (int i = 0; i < 600 && !complete(tables); ++i) {
    if (auto res = client.Get("/api/state"); res && res->status == 200) {
      tables = tables_of(json::parse(res->body, nullptr, false));
    }
    if (!complete(tables)) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_TRUE(complete(tables)) << tables.dump(1);

  EXPECT_EQ((*task(tables, 0))["change"], "cancelled at step 60 (r-9: cancel task 0)");
  EXPECT_EQ((*task(tables, 0))["robot"], 0);
  const json& t2 = *task(tables, 2);
  EXPECT_EQ(t2["robot"], 1);
  EXPECT_EQ(t2["order"], 1);
  EXPECT_EQ(t2["previous_robot"], 0);
  EXPECT_EQ(t2["robots"], json::array({0, 1}));
  EXPECT_EQ(t2["change"], "moved from r0 at step 40 (robot 0 lost)");
  const json& t100 = *task(tables, 100);
  EXPECT_EQ(t100["order"], 2);
  EXPECT_EQ(t100["added"], true);
  EXPECT_EQ(t100["added_step"], 50);
  EXPECT_EQ(t100["change"], "added at step 50 (r-7: add task 100)");
  EXPECT_EQ(tables["replans"][1]["tasks_added"], json::array({100}));
  EXPECT_DOUBLE_EQ(tables["replans"][2]["runtime_s"].get<double>(), 0.008);
  EXPECT_EQ(tables["replies"][1]["reason"], "type: unknown task type 'Z'");
  EXPECT_EQ(tables["mission"]["plan_id"], 4);
  EXPECT_EQ(tables["mission"]["tasks_reassigned"], 1);

  group.signal(dashboard, SIGTERM);
  ASSERT_EQ(group.wait(dashboard, std::chrono::seconds(10)), std::optional<int>(0));
  const json state = tcf::test::read_json(out + "/state.json");
  EXPECT_EQ(state["replans"].size(), 3u);
  EXPECT_EQ(state["requests"].size(), 2u);
  // The recording holds the re-plans and replies, and replays to the same final state.
  auto counts = tcf::test::mcap_topic_counts(out + "/dashboard.mcap");
  EXPECT_EQ(counts["mission/replan"], 3);
  EXPECT_EQ(counts["mission/task_request_reply"], 2);
  ASSERT_EQ(tcf::test::run_command(
                {test::dashboard_bin(), "--replay", out + "/dashboard.mcap", "--replay-speed", "0",
                 "--exit-when-done", "--quiet", "--state-out", out + "/replayed.json"},
                out + "/replay.log", std::chrono::seconds(60)),
            0);
  EXPECT_EQ(tcf::test::read_json(out + "/replayed.json"), state);
}

}  // namespace
}  // namespace tcf::dash
