// Samples travel between two participants with the QoS presets: a latched sample reaches
// a reader created after the write; sequences and strings survive the trip.
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "common/dds/participant.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/waitset.hpp"
#include "tests/dds_domains.hpp"

namespace tcf::dds {
namespace {

DdsOptions options_for(int domain) {
  DdsOptions options;
  options.domain_id = domain;
  return options;
}

TEST(DdsRoundTrip, LatchedSampleReachesLateReaderWithSequenceAndString) {
  const DdsOptions options = options_for(tcf::test::domain::kDdsLatched);
  Participant writer_side(options, "test_writer");
  Topic<tcf_msg_TaskSequence> topic_w(writer_side, "r7/task_sequence");
  Writer<tcf_msg_TaskSequence> writer(writer_side, topic_w, qos::latched());

  std::vector<int32_t> prerequisites = {3, 5};
  std::string type = "D";
  std::vector<tcf_msg_TaskSpec> specs(1);
  specs[0].id = 11;
  specs[0].type = borrow(type);
  specs[0].x = 1.5;
  specs[0].cost_m = 4.0;
  borrow(specs[0].prerequisites, prerequisites);
  tcf_msg_TaskSequence sample{};
  sample.robot_id = 7;
  sample.plan_id = 42;
  sample.planned_usage_m = 12.25;
  borrow(sample.tasks, specs);
  writer.write(sample);

  // Reader in another participant, created after the write (transient-local).
  Participant reader_side(options, "test_reader");
  Topic<tcf_msg_TaskSequence> topic_r(reader_side, "r7/task_sequence");
  Reader<tcf_msg_TaskSequence> reader(reader_side, topic_r, qos::latched());
  WaitSet waitset(reader_side);
  waitset.attach(reader.data_available());
  ASSERT_TRUE(waitset.wait(std::chrono::seconds(10)));

  int received = 0;
  reader.take_each([&](const tcf_msg_TaskSequence& s) {
    ++received;
    EXPECT_EQ(s.robot_id, 7);
    EXPECT_EQ(s.plan_id, 42);
    EXPECT_DOUBLE_EQ(s.planned_usage_m, 12.25);
    const auto tasks = view(s.tasks);
    ASSERT_EQ(tasks.size(), 1u);
    EXPECT_EQ(tasks[0].id, 11);
    EXPECT_EQ(text(tasks[0].type), "D");
    EXPECT_DOUBLE_EQ(tasks[0].x, 1.5);
    const auto pre = view(tasks[0].prerequisites);
    ASSERT_EQ(pre.size(), 2u);
    EXPECT_EQ(pre[0], 3);
    EXPECT_EQ(pre[1], 5);
  });
  EXPECT_EQ(received, 1);
}

TEST(DdsRoundTrip, KeepLastOnePerKeyDeliversNewestOnly) {
  const DdsOptions options = options_for(tcf::test::domain::kDdsKeepLast);
  Participant participant(options, "test_status");
  Topic<tcf_msg_TaskStatus> topic(participant, "mission/task_status");
  Writer<tcf_msg_TaskStatus> writer(participant, topic, qos::latched());
  for (int state = tcf_msg_TASK_ASSIGNED; state <= tcf_msg_TASK_DONE; ++state) {
    tcf_msg_TaskStatus status{};
    status.task_id = 4;
    status.state = static_cast<tcf_msg_TaskState>(state);
    writer.write(status);
  }
  Reader<tcf_msg_TaskStatus> reader(participant, topic, qos::latched());
  WaitSet waitset(participant);
  waitset.attach(reader.data_available());
  ASSERT_TRUE(waitset.wait(std::chrono::seconds(10)));
  std::vector<tcf_msg_TaskState> states;
  reader.take_each([&](const tcf_msg_TaskStatus& s) { states.push_back(s.state); });
  ASSERT_EQ(states.size(), 1u);
  EXPECT_EQ(states[0], tcf_msg_TASK_DONE);
}

// Statuses of a task, as task_status() and the latched_keep_all() it replaced deliver them: a
// reader matched before the writes gets every one in order; one that matches late gets the
// newest of each task only (Cyclone's durability service keeps 1 per key by default, whatever
// the writer's history depth).
std::map<int, std::vector<int>> plans_taken(Reader<tcf_msg_TaskStatus>& reader, WaitSet& waitset,
                                            std::size_t per_task) {
  std::map<int, std::vector<int>> plans;  // task -> plan ids, in arrival order
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while ((plans[4].size() < per_task || plans[5].size() < per_task) &&
         std::chrono::steady_clock::now() < deadline) {
    waitset.wait(std::chrono::milliseconds(100));
    reader.take_each([&](const tcf_msg_TaskStatus& s) { plans[s.task_id].push_back(s.plan_id); });
  }
  waitset.wait(std::chrono::milliseconds(200));  // nothing more may come
  reader.take_each([&](const tcf_msg_TaskStatus& s) { plans[s.task_id].push_back(s.plan_id); });
  return plans;
}

// Statuses of tasks 4 and 5 for plans 1..plans, in that order.
void write_plans(Writer<tcf_msg_TaskStatus>& writer, int plans) {
  for (int plan = 1; plan <= plans; ++plan) {
    for (int task = 4; task <= 5; ++task) {
      tcf_msg_TaskStatus status{};
      status.task_id = task;
      status.plan_id = plan;
      writer.write(status);
    }
  }
}

TEST(DdsRoundTrip, TaskStatusDeliversLikeTheKeepAllPresetItReplaced) {
  const DdsOptions options = options_for(tcf::test::domain::kDdsTaskStatusHistory);
  constexpr int kWritten = 300;  // more than kTaskStatusHistoryDepth
  static_assert(kWritten > qos::kTaskStatusHistoryDepth);
  int round = 0;
  for (const Qos& preset : {qos::task_status(), qos::latched_keep_all()}) {
    Participant participant(options, "test_task_status");
    Topic<tcf_msg_TaskStatus> topic(participant, "mission/task_status_" + std::to_string(round++));
    Qos deep = qos::task_status();
    dds_qset_history(deep.get(), DDS_HISTORY_KEEP_LAST, 2 * kWritten);
    Reader<tcf_msg_TaskStatus> live(participant, topic, deep);
    WaitSet live_wait(participant);
    live_wait.attach(live.data_available());
    Writer<tcf_msg_TaskStatus> writer(participant, topic, preset);
    write_plans(writer, kWritten);
    const auto got = plans_taken(live, live_wait, kWritten);
    for (const int task : {4, 5}) {
      ASSERT_EQ(got.at(task).size(), static_cast<std::size_t>(kWritten)) << "task " << task;
      for (int i = 0; i < kWritten; ++i) EXPECT_EQ(got.at(task)[i], i + 1);
    }
    Reader<tcf_msg_TaskStatus> late(participant, topic, deep);
    WaitSet late_wait(participant);
    late_wait.attach(late.data_available());
    const auto newest = plans_taken(late, late_wait, 1);
    for (const int task : {4, 5}) EXPECT_EQ(newest.at(task), std::vector<int>{kWritten});
  }
}

// latched_history(): a reader that matches after the writes gets every sample of each
// instance, in order, where latched_keep_all() gives it the newest only (above).
TEST(DdsRoundTrip, LatchedHistoryGivesALateReaderEverySample) {
  const DdsOptions options = options_for(tcf::test::domain::kDdsLatchedHistory);
  constexpr int kWritten = 300;
  Participant participant(options, "test_latched_history");
  Topic<tcf_msg_TaskStatus> topic(participant, "test/latched_history");
  Writer<tcf_msg_TaskStatus> writer(participant, topic, qos::latched_history());
  write_plans(writer, kWritten);
  Qos deep = qos::latched_keep_all();
  Reader<tcf_msg_TaskStatus> late(participant, topic, deep);
  WaitSet late_wait(participant);
  late_wait.attach(late.data_available());
  const auto got = plans_taken(late, late_wait, kWritten);
  for (const int task : {4, 5}) {
    ASSERT_EQ(got.at(task).size(), static_cast<std::size_t>(kWritten)) << "task " << task;
    for (int i = 0; i < kWritten; ++i) EXPECT_EQ(got.at(task)[i], i + 1);
  }
}

TEST(DdsRoundTrip, WaitTimesOutWithoutData) {
  const DdsOptions options = options_for(tcf::test::domain::kDdsWaitTimeout);
  Participant participant(options, "test_timeout");
  Topic<tcf_msg_TruthSnapshot> topic(participant, "sim/truth");
  Reader<tcf_msg_TruthSnapshot> reader(participant, topic, qos::lockstep());
  WaitSet waitset(participant);
  waitset.attach(reader.data_available());
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(waitset.wait(std::chrono::milliseconds(300)));
  EXPECT_GE(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(300));
}

}  // namespace
}  // namespace tcf::dds
