// The agent's journal without DDS: a record comes back field for field and bit for bit
// (what a restarted agent replays must be what the dead one decided on), a kill's torn last
// record is dropped and the journal goes on after it, and anything else that does not hold
// is refused naming the file.
#include "robot_agent/agent/agent_journal.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <filesystem>
#include <fstream>
#include <limits>

#include "common/core/error.hpp"

namespace tcf::agent {
namespace {

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("tcf_agent_journal_test_" + name);
}

Observation sample_observation(long long step) {
  Observation obs;
  obs.step = step;
  obs.time_s = 0.1 * static_cast<double>(step);  // not short in decimal
  obs.dt_s = 0.1;
  obs.plan_id = 2;
  obs.self.position_m = {0.1 + 0.2, -0.0, 2.0};
  obs.self.yaw_rad = 3.141592653589793;
  obs.self.velocity_mps = {1e-300, -1.5, std::numeric_limits<double>::denorm_min()};
  obs.self.yaw_rate_radps = -0.25;
  obs.camera_frame = true;
  Neighbour n;
  n.id = 7;
  n.position_m = {1.0 / 3.0, 2.0, 0.0};
  n.velocity_mps = {0.0, 0.26, 0.0};
  n.yaw_rad = -1.0;
  n.radius_m = 0.35;
  n.body_radius_m = 0.16;
  n.lost = true;
  n.standing = true;
  obs.neighbours = {n, Neighbour{}};
  obs.newly_done = {4, 9};
  obs.newly_failed = {11};
  obs.end_reason = "";
  return obs;
}

TaskSequence sample_sequence() {
  TaskSequence s;
  s.plan_id = 2;
  s.planned_usage_m = 12.345678901234567;
  s.return_to_start = true;
  Task a;
  a.id = 3;
  a.type = TaskType::kC;
  a.location = {-3.32, -3.81, 2.0};
  a.cost = 24.0;
  a.prerequisites = {0, 1};
  a.geometry.side_m = 4.0;
  a.geometry.swath_m = 0.8;
  a.geometry.height_m = 2.0;
  Task b;
  b.id = 5;
  b.type = TaskType::kB;
  b.geometry.heading_rad = -0.5;
  b.geometry.width_m = 1.25;
  b.only_robots = {1};
  s.tasks = {a, b};
  s.wait_before_travel = {5};
  return s;
}

std::vector<perception::RawObservation> sample_seen() {
  perception::RawObservation o;
  o.tag_id = 12;
  o.position_m = {1.000000000000001, -2.0, 0.0};
  o.camera_m = {0.5, 0.25, 2.0};
  o.range_m = 2.0615528128088303;
  o.step = 41;
  o.robot_id = 1;
  return {o, perception::RawObservation{}};
}

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

void expect_same_bits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  for (int k = 0; k < 3; ++k) EXPECT_EQ(bits(a[k]), bits(b[k])) << k;
}

TEST(JournalRecord, RoundTripsEveryFieldBitForBit) {
  const Observation obs = sample_observation(41);
  const TaskSequence sequence = sample_sequence();
  const std::vector<perception::RawObservation> seen = sample_seen();
  ByteWriter out;
  NeighbourTable table;
  encode_record(out, table, 1, obs, &sequence, true, seen, 17);
  ASSERT_EQ(table.entries().size(), 2u);
  // The table travels as a payload of its own.
  ByteWriter table_bytes;
  encode_table(table_bytes, table.entries());
  EXPECT_EQ(payload_kind(table_bytes.bytes()), JournalPayload::kTable);
  EXPECT_EQ(payload_kind(out.bytes()), JournalPayload::kRecord);
  const JournalRecord r = decode_record(out.bytes(), decode_table(table_bytes.bytes()));
  EXPECT_EQ(r.robot_id, 1);
  const Observation& got = r.observation;
  EXPECT_EQ(got.step, 41);
  EXPECT_EQ(bits(got.time_s), bits(obs.time_s));
  EXPECT_EQ(bits(got.dt_s), bits(0.1));
  EXPECT_EQ(got.plan_id, 2);
  expect_same_bits(got.self.position_m, obs.self.position_m);
  EXPECT_TRUE(std::signbit(got.self.position_m.y()));  // -0.0 stays negative
  EXPECT_EQ(bits(got.self.yaw_rad), bits(obs.self.yaw_rad));
  expect_same_bits(got.self.velocity_mps, obs.self.velocity_mps);
  EXPECT_EQ(bits(got.self.yaw_rate_radps), bits(-0.25));
  EXPECT_FALSE(got.self_lost);
  EXPECT_TRUE(got.camera_frame);
  EXPECT_FALSE(got.finished);
  ASSERT_EQ(got.neighbours.size(), 2u);
  const Neighbour& n = got.neighbours[0];
  EXPECT_EQ(n.id, 7);
  expect_same_bits(n.position_m, obs.neighbours[0].position_m);
  expect_same_bits(n.velocity_mps, obs.neighbours[0].velocity_mps);
  EXPECT_EQ(bits(n.yaw_rad), bits(-1.0));
  EXPECT_EQ(bits(n.radius_m), bits(0.35));
  EXPECT_EQ(bits(n.body_radius_m), bits(0.16));
  EXPECT_TRUE(n.lost);
  EXPECT_TRUE(n.standing);
  EXPECT_FALSE(got.neighbours[1].lost);
  EXPECT_FALSE(got.neighbours[1].standing);
  EXPECT_EQ(got.newly_done, (std::vector<int>{4, 9}));
  EXPECT_EQ(got.newly_failed, (std::vector<int>{11}));
  EXPECT_TRUE(got.done_tasks.empty());  // the agent adds the changes up
  ASSERT_TRUE(r.adopted.has_value());
  EXPECT_EQ(r.adopted->plan_id, 2);
  EXPECT_EQ(bits(r.adopted->planned_usage_m), bits(sequence.planned_usage_m));
  EXPECT_TRUE(r.adopted->return_to_start);
  EXPECT_EQ(r.adopted->tasks, sequence.tasks);  // Task's == compares every field
  EXPECT_EQ(r.adopted->wait_before_travel, sequence.wait_before_travel);
  EXPECT_TRUE(r.frame_processed);
  ASSERT_EQ(r.seen.size(), 2u);
  EXPECT_EQ(r.seen[0].tag_id, 12);
  expect_same_bits(r.seen[0].position_m, seen[0].position_m);
  expect_same_bits(r.seen[0].camera_m, seen[0].camera_m);
  EXPECT_EQ(bits(r.seen[0].range_m), bits(seen[0].range_m));
  EXPECT_EQ(r.seen[0].step, 41);
  EXPECT_EQ(r.seen[0].robot_id, 1);
  EXPECT_EQ(r.poi_revision, 17);

  // Without a sequence or a frame.
  ByteWriter plain;
  encode_record(plain, table, 0, sample_observation(3), nullptr, false, {}, 0);
  const JournalRecord p = decode_record(plain.bytes(), table.entries());
  EXPECT_FALSE(p.adopted.has_value());
  EXPECT_FALSE(p.frame_processed);
  EXPECT_TRUE(p.seen.empty());
}

TEST(JournalRecord, NeighboursSeenByTwoRobotsGoOnceIntoTheTable) {
  NeighbourTable table;
  ByteWriter a, b;
  Observation moved = sample_observation(5);
  encode_record(a, table, 0, sample_observation(5), nullptr, false, {}, 0);
  encode_record(b, table, 2, moved, nullptr, false, {}, 0);
  EXPECT_EQ(table.entries().size(), 2u);        // the same two neighbours for both
  moved.neighbours[0].position_m.x() += 1e-15;  // one bit differs: an entry of its own
  encode_record(b, table, 2, moved, nullptr, false, {}, 0);
  ASSERT_EQ(table.entries().size(), 3u);
  EXPECT_EQ(table.entries()[2].position_m.x(), moved.neighbours[0].position_m.x());
  // A place beyond the table is refused.
  ByteWriter c;
  NeighbourTable other;
  encode_record(c, other, 0, sample_observation(5), nullptr, false, {}, 0);
  EXPECT_THROW(decode_record(c.bytes(), {other.entries()[0]}), std::runtime_error);
}

TEST(JournalRecord, RefusesTruncatedPaddedAndOutOfRangeBytes) {
  ByteWriter out;
  NeighbourTable table;
  const TaskSequence sequence = sample_sequence();
  encode_record(out, table, 1, sample_observation(1), &sequence, true, sample_seen(), 3);
  const std::vector<Neighbour>& entries = table.entries();
  const std::string& bytes = out.bytes();
  for (const std::size_t cut :
       {std::size_t{0}, std::size_t{5}, bytes.size() / 2, bytes.size() - 1}) {
    EXPECT_THROW(decode_record(std::string_view(bytes).substr(0, cut), entries), std::runtime_error)
        << cut;
  }
  EXPECT_THROW(decode_record(bytes + "x", entries), std::runtime_error);
  std::string bad_flags = bytes;
  bad_flags[1 + 4 + 8 + 8 + 8 + 4 + 8 * 8] = 9;  // the self flags byte: only 0..7 are flags
  EXPECT_THROW(decode_record(bad_flags, entries), std::runtime_error);
  std::string bad_kind = bytes;
  bad_kind[0] = 'X';
  EXPECT_THROW(payload_kind(bad_kind), std::runtime_error);
  EXPECT_THROW(decode_record(bad_kind, entries), std::runtime_error);
}

void write_steps(AgentJournal& journal, long long from, long long to) {
  for (long long k = from; k < to; ++k) {
    for (const int id : {0, 2}) journal.add(id, sample_observation(k), nullptr, false, {}, 0);
    journal.flush();
  }
}

TEST(AgentJournal, ResumesWhatWasWrittenAndDropsOnlyATornLastRecord) {
  const auto path = temp_path("resume");
  std::filesystem::remove(path);
  {
    AgentJournal journal(path, {0, 2}, false);
    EXPECT_TRUE(journal.records().empty());
    write_steps(journal, 0, 3);
  }
  const auto whole = std::filesystem::file_size(path);
  {
    AgentJournal journal(path, {0, 2}, true);
    ASSERT_EQ(journal.records().size(), 6u);
    const auto by_robot = records_by_robot(journal.records(), {0, 2}, path.string());
    ASSERT_EQ(by_robot[1].size(), 3u);
    EXPECT_EQ(by_robot[1][2]->robot_id, 2);
    EXPECT_EQ(by_robot[1][2]->observation.step, 2);
    EXPECT_EQ(journal.size_bytes(), whole);
  }
  // A kill in the middle of the last write: that record is gone, the others stay, and the
  // journal goes on right after them.
  std::filesystem::resize_file(path, whole - 5);
  {
    AgentJournal journal(path, {0, 2}, true);
    ASSERT_EQ(journal.records().size(), 5u);
    EXPECT_EQ(journal.records().back().robot_id, 0);
    EXPECT_LT(journal.size_bytes(), whole - 5);
    journal.add(2, sample_observation(2), nullptr, false, {}, 0);
    journal.flush();  // the record again, after a neighbour table of its own
    EXPECT_GT(journal.size_bytes(), whole);
  }
  EXPECT_EQ(AgentJournal(path, {0, 2}, true).records().size(), 6u);
  // A fresh start forgets an old journal.
  EXPECT_TRUE(AgentJournal(path, {0, 2}, false).records().empty());
  EXPECT_TRUE(AgentJournal(path, {0, 2}, true).records().empty());
  std::filesystem::remove(path);
}

std::string error_of(const std::filesystem::path& path, const std::vector<int>& ids) {
  try {
    AgentJournal journal(path, ids, true);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(AgentJournal, RefusesABrokenJournalNamingTheFile) {
  const auto path = temp_path("broken");
  {
    AgentJournal journal(path, {0, 2}, false);
    write_steps(journal, 0, 3);
  }
  // Another process's journal.
  const std::string other = error_of(path, {0, 1});
  EXPECT_NE(other.find(path.string()), std::string::npos) << other;
  EXPECT_NE(other.find("not the journal of robots [0,1]"), std::string::npos) << other;
  // A byte changed in the first record (not the last: no kill does that).
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(80);
    f.put('\x7f');
  }
  const std::string flipped = error_of(path, {0, 2});
  EXPECT_NE(flipped.find(path.string() + ": record at byte"), std::string::npos) << flipped;
  EXPECT_NE(flipped.find("checksum does not hold"), std::string::npos) << flipped;
  // Not a journal at all.
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f << "tasks:\n  - {id: 0, type: C}\n";
  }
  const std::string garbage = error_of(path, {0, 2});
  EXPECT_NE(garbage.find(path.string()), std::string::npos) << garbage;
  EXPECT_NE(garbage.find("not an agent journal"), std::string::npos) << garbage;
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace tcf::agent
