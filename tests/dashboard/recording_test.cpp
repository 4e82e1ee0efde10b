// Recordings: every message kind survives a write / read round trip, and bad lines are
// rejected naming the file, the line and the key.
#include "dashboard/state/recording.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/core/error.hpp"
#include "dashboard/state/message_json.hpp"
#include "dashboard/state/state_json.hpp"
#include "dashboard/state/tables.hpp"
#include "tests/dashboard/plan_changes_fixture.hpp"

namespace tcf::dash {
namespace {

std::string temp_file(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          (name + "_" + std::to_string(::getpid()) + ".jsonl"))
      .string();
}

TEST(Recording, RoundTripGivesTheSameState) {
  const auto messages = test::fixture_messages();
  const std::string path = temp_file("dash_roundtrip");
  {
    Recorder recorder(path);
    for (std::size_t i = 0; i < messages.size(); ++i) recorder.write(messages[i], 0.5 * i);
  }
  const auto read = read_recording(path);
  ASSERT_EQ(read.size(), messages.size());
  EXPECT_DOUBLE_EQ(read[3].wall_s, 1.5);
  DashboardState a;
  DashboardState b;
  a.set_robot_types(test::fixture_robot_types());
  b.set_robot_types(test::fixture_robot_types());
  for (std::size_t i = 0; i < messages.size(); ++i) {
    EXPECT_EQ(messages[i].index(), read[i].message.index()) << "line " << i + 1;
    EXPECT_EQ(to_json(messages[i]), to_json(read[i].message)) << "line " << i + 1;
    a.apply(messages[i]);
    b.apply(read[i].message);
  }
  EXPECT_EQ(snapshot_json(a), snapshot_json(b));
  std::filesystem::remove(path);
}

TEST(Recording, ReplansAndRequestRepliesRoundTrip) {
  auto messages = test::fixture_messages();
  for (const auto& m : test::loss_replan_messages()) messages.push_back(m);
  messages.push_back(RequestReplyMsg{"r-7", true, 100, 3, 1, 50, ""});
  messages.push_back(ReplanMsg{3, 50, "r-7: add task 100", {}, {100}, {}, {}, 0.004});
  messages.push_back(SequenceMsg{1, 3, 8.0, false, {{100, "B", 3.0, 4.0, 0.0, 0.0, {}, {}}}});
  messages.push_back(RequestReplyMsg{"r-8", false, 7, 0, -1, -1, "type: unknown task type 'Z'"});
  const std::string path = temp_file("dash_replan_roundtrip");
  {
    Recorder recorder(path);
    for (std::size_t i = 0; i < messages.size(); ++i) recorder.write(messages[i], 0.25 * i);
  }
  const auto read = read_recording(path);
  ASSERT_EQ(read.size(), messages.size());
  DashboardState a;
  DashboardState b;
  for (std::size_t i = 0; i < messages.size(); ++i) {
    EXPECT_EQ(to_json(messages[i]), to_json(read[i].message)) << "line " << i + 1;
    a.apply(messages[i]);
    b.apply(read[i].message);
  }
  EXPECT_EQ(b.replans().size(), 2u);
  EXPECT_EQ(b.replies().size(), 2u);
  EXPECT_EQ(snapshot_json(a), snapshot_json(b));
  EXPECT_EQ(final_state_json(a), final_state_json(b));
  // The lines carry the IDL's field names.
  const auto replan = to_json(messages[messages.size() - 3]);
  EXPECT_EQ(replan, nlohmann::json::parse(R"({"kind": "replan", "msg": {"plan_id": 3,
      "step": 50, "reason": "r-7: add task 100", "tasks_moved": [], "tasks_added": [100],
      "tasks_cancelled": [], "unallocatable": [], "runtime_s": 0.004}})"));
  EXPECT_EQ(to_json(messages.back()),
            nlohmann::json::parse(R"({"kind": "request_reply", "msg": {"request_id": "r-8",
      "accepted": false, "task_id": 7, "plan_id": 0, "robot_id": -1, "step": -1,
      "reason": "type: unknown task type 'Z'"}})"));
  std::filesystem::remove(path);
}

TEST(Recording, RecordingsWithoutReplansStillReplay) {
  // Two lines as the dashboard wrote them before mission/replan existed.
  const std::string path = temp_file("dash_old");
  {
    std::ofstream f(path);
    f << R"({"kind":"announce","msg":{"capacity_m":50.0,"robot_id":0,"start":{"x":0.0,"y":0.0,)"
      << R"("yaw":0.0,"z":0.0},"type":"beta"},"wall_s":0.0})"
      << "\n"
      << R"({"kind":"sequence","msg":{"plan_id":1,"planned_usage_m":4.0,"return_to_start":false,)"
      << R"("robot_id":0,"tasks":[{"cost_m":0.0,"geometry":{},"id":0,"prerequisites":[],)"
      << R"("type":"F","x":2.0,"y":0.0,"z":0.0}]},"wall_s":0.5})"
      << "\n";
  }
  const auto read = read_recording(path);
  ASSERT_EQ(read.size(), 2u);
  DashboardState state;
  for (const auto& r : read) state.apply(r.message);
  const Tables t = make_tables(state);
  ASSERT_EQ(t.tasks.size(), 1u);
  EXPECT_EQ(t.tasks[0].robot, 0);
  EXPECT_EQ(t.tasks[0].change, "");
  EXPECT_TRUE(t.replans.empty());
  EXPECT_TRUE(t.replies.empty());
  std::filesystem::remove(path);
}

TEST(Recording, UnlimitedCapacityIsWrittenAsNullAndReadAsInfinity) {
  const Message m = AnnounceMsg{4, "rho", {}, std::numeric_limits<double>::infinity()};
  const auto j = to_json(m);
  EXPECT_TRUE(j["msg"]["capacity_m"].is_null());
  const auto back = std::get<AnnounceMsg>(message_from_json(j));
  EXPECT_TRUE(std::isinf(back.capacity_m));
}

TEST(Recording, BadLinesNameFileLineAndKey) {
  const std::string path = temp_file("dash_bad");
  const auto expect_error = [&](const std::string& second_line, const std::string& message) {
    {
      std::ofstream f(path);
      f << to_json(test::fixture_messages()[0]).dump() << "\n" << second_line << "\n";
    }
    try {
      read_recording(path);
      ADD_FAILURE() << "no error for " << second_line;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), path + ":2: " + message);
    }
  };
  expect_error(R"({"kind":"nope","msg":{}})", "kind: unknown message kind 'nope'");
  expect_error(R"({"kind":"state","msg":{"robot_id":0}})", "plan_id: missing");
  expect_error(R"({"kind":"poi","msg":{"robot_id":"a"}})", "robot_id: expected a number");
  expect_error(R"({"kind":"replan","msg":{"plan_id":2}})", "step: missing");
  expect_error(R"({"kind":"request_reply","msg":{"request_id":"r","accepted":1}})",
               "accepted: expected true or false");
  expect_error(
      R"({"kind":"task_status","msg":{"task_id":1,"robot_id":0,"plan_id":1,"state":"gone"}})",
      "state: unknown value 'gone'");
  {
    std::ofstream f(path);
    f << "\n{not json\n";
  }
  try {
    read_recording(path);
    ADD_FAILURE() << "no error for bad JSON";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":2: not JSON", 0), 0u) << e.what();
  }
  std::filesystem::remove(path);
  EXPECT_THROW(read_recording(path), InputError);  // missing file
}

}  // namespace
}  // namespace tcf::dash
