// Recordings: every message kind survives a write / read round trip, and bad lines are
// rejected naming the file, the line and the key.
#include "dashboard/state/recording.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/core/error.hpp"
#include "dashboard/state/message_json.hpp"
#include "dashboard/state/state_json.hpp"
#include "tests/dashboard/mission_fixture.hpp"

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
