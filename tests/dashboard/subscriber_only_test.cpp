// The dashboard joins the fleet's domain as a subscriber only: discovery (Cyclone's builtin
// topics, read from a second participant) shows its readers on every fleet topic and not
// a single writer.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <set>
#include <thread>

#include "common/dds/participant.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/topic.hpp"
#include "tests/dashboard/fleet_fixture.hpp"
#include "tests/dds_domains.hpp"

namespace tcf::dash {
namespace {

bool same_guid(const dds_guid_t& a, const dds_guid_t& b) { return std::memcmp(a.v, b.v, 16) == 0; }

/// Takes every sample of a builtin-topic reader and calls fn for each valid one.
template <class T, class F>
void take_builtin(dds_entity_t reader, F&& fn) {
  void* samples[32] = {};
  dds_sample_info_t infos[32];
  for (;;) {
    const dds_return_t n = dds_take(reader, samples, infos, 32, 32);
    ASSERT_GE(n, 0) << dds_strretcode(n);
    for (int i = 0; i < n; ++i) {
      if (infos[i].valid_data) fn(*static_cast<const T*>(samples[i]));
    }
    if (n > 0) dds_return_loan(reader, samples, n);
    if (n < 32) return;
  }
}

TEST(DashboardSubscriberOnly, ReadsEveryFleetTopicAndWritesNone) {
  tcf::test::ProcessGroup group;
  const std::string out = tcf::test::fresh_dir("dashboard_subscriber_only");
  const pid_t dashboard =
      group.start({test::dashboard_bin(), "--domain",
                   std::to_string(tcf::test::domain::kDashboardSubscriberOnly), "--quiet",
                   "--timeout-s", "60", "--scenario", tcf::test::scenario_path("6T-2R")},
                  out + "/dashboard.log", {tcf::test::dds_env()});

  dds::DdsOptions options;
  options.domain_id = tcf::test::domain::kDashboardSubscriberOnly;
  dds::Participant observer(options, "observer");
  const dds_entity_t participants =
      dds_create_reader(observer.get(), DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr);
  const dds_entity_t publications =
      dds_create_reader(observer.get(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
  const dds_entity_t subscriptions =
      dds_create_reader(observer.get(), DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr);
  ASSERT_GT(participants, 0);
  ASSERT_GT(publications, 0);
  ASSERT_GT(subscriptions, 0);
  // Control: a writer of the observer itself must show up, so a writer of the dashboard
  // would too.
  dds::Topic<tcf_msg_MissionStatus> control_topic(observer, "dashboard_test/control");
  dds::Writer<tcf_msg_MissionStatus> control(observer, control_topic, dds::qos::latched());
  dds_guid_t observer_key;
  ASSERT_EQ(dds_get_guid(observer.get(), &observer_key), DDS_RETCODE_OK);

  std::vector<std::pair<dds_guid_t, std::string>> readers;
  std::vector<dds_guid_t> writer_owners;
  std::optional<dds_guid_t> dashboard_key;
  const std::set<std::string> expected = {"fleet/announce",
                                          "fleet/state",
                                          "fleet/path",
                                          "mission/status",
                                          "mission/task_status",
                                          "mission/replan",
                                          "mission/task_request_reply",
                                          "sim/truth",
                                          "poi/estimates",
                                          "r0/task_sequence",
                                          "r1/task_sequence"};
  std::set<std::string> seen;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < deadline) {
    take_builtin<dds_builtintopic_participant_t>(participants, [&](const auto& p) {
      char* name = nullptr;
      if (dds_qget_entity_name(p.qos, &name) && name != nullptr) {
        if (std::string(name) == "dashboard") dashboard_key = p.key;
        dds_free(name);
      }
    });
    take_builtin<dds_builtintopic_endpoint_t>(
        publications, [&](const auto& e) { writer_owners.push_back(e.participant_key); });
    take_builtin<dds_builtintopic_endpoint_t>(subscriptions, [&](const auto& e) {
      readers.emplace_back(e.participant_key, e.topic_name == nullptr ? "" : e.topic_name);
    });
    if (dashboard_key) {
      seen.clear();
      for (const auto& [owner, topic] : readers) {
        if (same_guid(owner, *dashboard_key)) seen.insert(topic);
      }
      if (seen == expected) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  // Let discovery settle a little longer so a late writer would show up too.
  std::this_thread::sleep_for(std::chrono::seconds(1));
  take_builtin<dds_builtintopic_endpoint_t>(
      publications, [&](const auto& e) { writer_owners.push_back(e.participant_key); });

  ASSERT_TRUE(dashboard_key.has_value()) << "no participant named 'dashboard' discovered";
  EXPECT_EQ(seen, expected);
  int dashboard_writers = 0;
  int observer_writers = 0;
  for (const auto& owner : writer_owners) {
    dashboard_writers += same_guid(owner, *dashboard_key);
    observer_writers += same_guid(owner, observer_key);
  }
  EXPECT_EQ(dashboard_writers, 0);
  EXPECT_EQ(observer_writers, 1);

  group.signal(dashboard, SIGTERM);
  EXPECT_EQ(group.wait(dashboard, std::chrono::seconds(10)), std::optional<int>(0));
}

}  // namespace
}  // namespace tcf::dash
