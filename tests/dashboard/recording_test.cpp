// Recordings are MCAP (dashboard --record, --replay): every message kind survives the trip
// message -> raw CDR sample -> MCAP file -> decoded message, the replay builds the same state,
// the samples of one step come back in a live poll's order, and bad files or samples are
// rejected naming the file, the offset or channel, and the reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "common/core/error.hpp"
#include "common/record/mcap_writer.hpp"
#include "dashboard/dds/cdr.hpp"
#include "dashboard/dds/message_cdr.hpp"
#include "dashboard/dds/recording_reader.hpp"
#include "dashboard/dds/recording_writer.hpp"
#include "dashboard/state/message_json.hpp"
#include "dashboard/state/state_json.hpp"
#include "dashboard/state/tables.hpp"
#include "tests/dashboard/plan_changes_fixture.hpp"

namespace tcf::dash {
namespace {

std::string temp_file(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          (name + "_" + std::to_string(::getpid()) + ".mcap"))
      .string();
}

/// Each message's JSON form, sorted: the same multiset means nothing was lost or changed.
std::vector<std::string> sorted_json(const std::vector<Message>& messages) {
  std::vector<std::string> out;
  for (const Message& m : messages) out.push_back(to_json(m).dump());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Message> replayed(const std::string& path) {
  std::vector<Message> out;
  for (const RecordedMessage& r : read_recording(path)) out.push_back(r.message);
  return out;
}

TEST(Recording, RoundTripGivesTheSameMessagesAndState) {
  const auto messages = test::fixture_messages();
  const std::string path = temp_file("dash_roundtrip");
  write_recording(path, messages);
  const auto read = replayed(path);
  EXPECT_EQ(sorted_json(read), sorted_json(messages));
  DashboardState a;
  DashboardState b;
  a.set_robot_types(test::fixture_robot_types());
  b.set_robot_types(test::fixture_robot_types());
  for (const Message& m : messages) a.apply(m);
  for (const Message& m : read) b.apply(m);
  EXPECT_EQ(snapshot_json(a), snapshot_json(b));
  std::filesystem::remove(path);
}

TEST(Recording, ReplansAndRequestRepliesRoundTrip) {
  auto messages = test::fixture_messages();
  for (const auto& m : test::loss_replan_messages()) messages.push_back(m);
  messages.push_back(RequestReplyMsg{"r-7", true, 100, 3, 1, 50, ""});
  messages.push_back(ReplanMsg{3, 50, "r-7: add task 100", {}, {100}, {}, {}, 0.004});
  messages.push_back(SequenceMsg{1, 3, 8.0, false, {{100, "B", 3.0, 4.0, 0.0, 0.0, {}, {}}}});
  // A rejected reply has no step of its own: it is stamped with the newest truth (55), so it
  // replays after r-7's (50) as it arrived.
  messages.push_back(test::truth_r0_lost(55));
  messages.push_back(RequestReplyMsg{"r-8", false, 7, 0, -1, -1, "type: unknown task type 'Z'"});
  const std::string path = temp_file("dash_replan_roundtrip");
  write_recording(path, messages);
  const auto read = replayed(path);
  EXPECT_EQ(sorted_json(read), sorted_json(messages));
  DashboardState a;
  DashboardState b;
  for (const Message& m : messages) a.apply(m);
  for (const Message& m : read) b.apply(m);
  EXPECT_EQ(b.replans().size(), 2u);
  EXPECT_EQ(b.replies().size(), 2u);
  EXPECT_EQ(snapshot_json(a), snapshot_json(b));
  EXPECT_EQ(final_state_json(a), final_state_json(b));
  std::filesystem::remove(path);
}

TEST(Recording, UnlimitedCapacityAndTaskGeometrySurvive) {
  TaskGeometry g;
  g.height_m = 3.0;
  g.heading_rad = -0.5;
  const std::vector<Message> messages{
      AnnounceMsg{4, "rho", {1.0, 2.0, 0.0, 0.25}, std::numeric_limits<double>::infinity()},
      SequenceMsg{4, 1, 2.5, true, {{9, "B", 1.0, 2.0, 3.0, 0.5, {1, 2}, g}}}};
  const std::string path = temp_file("dash_inf");
  write_recording(path, messages);
  const auto read = replayed(path);
  ASSERT_EQ(read.size(), 2u);
  const auto& announce = std::get<AnnounceMsg>(read[0]);
  EXPECT_TRUE(std::isinf(announce.capacity_m));
  EXPECT_EQ(announce.start.yaw_rad, 0.25);
  const auto& task = std::get<SequenceMsg>(read[1]).tasks.at(0);
  EXPECT_EQ(task.geometry, g);
  EXPECT_EQ(task.prerequisites, (std::vector<int>{1, 2}));
  EXPECT_TRUE(std::get<SequenceMsg>(read[1]).return_to_start);
  std::filesystem::remove(path);
}

TEST(Recording, SamplesOfOneStepComeInALivePollsOrder) {
  // Written status first: in the file "fleet/task_status" sorts before "sim/truth", but a
  // live poll takes truth, then states, then statuses, then POI estimates.
  TruthMsg truth = test::truth(10, 1.0, 1.0);
  const std::vector<Message> messages{
      truth,
      PoiEstimateMsg{1, 3, 1.0, 2.0, 0.0, 2, 11},
      TaskStatusMsg{0, 0, 1, TaskState::kActive, 11, -1, 1.0},
      StateMsg{0, 1, 11, {}, 1.0, false, 0, 0},
      test::truth(11, 1.5, 1.0),
  };
  const std::string path = temp_file("dash_order");
  write_recording(path, messages);
  const auto read = read_recording(path);
  ASSERT_EQ(read.size(), 5u);
  // The status keeps no step in the dashboard's message: stamped with the newest step before
  // it (the POI estimate's, 11). Step 10: truth; step 11: truth, state, status, POI.
  EXPECT_EQ(read[0].message.index(), Message(TruthMsg{}).index());
  EXPECT_EQ(read[1].message.index(), Message(TruthMsg{}).index());
  EXPECT_EQ(read[2].message.index(), Message(StateMsg{}).index());
  EXPECT_EQ(read[3].message.index(), Message(TaskStatusMsg{}).index());
  EXPECT_EQ(read[4].message.index(), Message(PoiEstimateMsg{}).index());
  EXPECT_EQ(std::get<TruthMsg>(read[1].message).step, 11);
  EXPECT_DOUBLE_EQ(read[1].time_s, read[4].time_s);
  EXPECT_NEAR(read[1].time_s - read[0].time_s, truth.dt_s, 1e-12);
  std::filesystem::remove(path);
}

/// A recording with one channel of `schema` and the message `cdr`.
std::string one_sample_file(const std::string& name, const std::string& schema,
                            const std::string& cdr) {
  const std::string path = temp_file(name);
  record::McapWriter w(path);
  const auto s = w.add_schema(schema, "ros2idl", "");
  w.write(w.add_channel(s, "fleet/state", "cdr"), 0, 0, cdr);
  w.close();
  return path;
}

std::string error_of(const std::string& path) {
  try {
    read_recording(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Recording, BadFilesAndSamplesNameFileChannelAndReason) {
  const std::string bad_cdr =
      one_sample_file("dash_badcdr", "tcf/msg/RobotState", std::string("\x00\x01\x00\x00\x01", 5));
  EXPECT_EQ(error_of(bad_cdr), bad_cdr +
                                   ": channel 'fleet/state' message 0: not a valid "
                                   "tcf/msg/RobotState sample in CDR (or one of an older "
                                   "idl/*.idl)");
  tcf_msg_RobotState nan{};
  nan.pose.x = std::nan("");
  const std::string nan_file = one_sample_file("dash_nan", "tcf/msg/RobotState", to_cdr(nan));
  EXPECT_EQ(error_of(nan_file).rfind(nan_file + ": channel 'fleet/state' message 0: "
                                                "tcf/msg/RobotState sample rejected: ",
                                     0),
            0u)
      << error_of(nan_file);
  // A camera image (not a type the dashboard reads) is skipped, not an error.
  EXPECT_EQ(error_of(one_sample_file("dash_image", "sensor_msgs/msg/CompressedImage", "x")), "");
  // The old JSON-lines recordings are refused as not MCAP.
  const std::string jsonl = temp_file("dash_jsonl");
  std::ofstream(jsonl) << R"({"kind":"announce","msg":{}})"
                       << "\n";
  EXPECT_EQ(error_of(jsonl), jsonl + ": offset 0: not an MCAP file (no MCAP magic at the start)");
  // Truncated: the recording of a dashboard killed before it closed the file.
  const std::string good = temp_file("dash_good");
  write_recording(good, test::fixture_messages());
  std::ifstream in(good, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), {}};
  EXPECT_EQ(read_recording_bytes(bytes, "x.mcap").size(), test::fixture_messages().size());
  try {
    read_recording_bytes(bytes.substr(0, bytes.size() - 100), "x.mcap");
    ADD_FAILURE() << "a truncated file was read";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "x.mcap: offset " + std::to_string(bytes.size() - 100) +
                  ": truncated (no footer and closing magic: the recording was not closed)");
  }
  std::filesystem::remove(good);
  for (const std::string& p : {bad_cdr, nan_file, jsonl}) std::filesystem::remove(p);
  EXPECT_EQ(error_of(jsonl), jsonl + ": cannot open");  // missing file
}

}  // namespace
}  // namespace tcf::dash
