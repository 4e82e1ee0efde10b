// The agent's journal without DDS: a record comes back field for field and bit for bit
// (what a restarted agent replays must be what the dead one decided on), what the codec's
// predictions give costs only the headers, a kill's torn last frame is dropped and the
// journal goes on after it, and anything else that does not hold is refused naming the
// file.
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

// Encodes each step's entries as one frame and decodes them all with a fresh codec.
std::vector<JournalRecord> round_trip(const std::vector<int>& ids,
                                      const std::vector<std::vector<JournalEntry>>& frames,
                                      std::vector<std::size_t>* sizes = nullptr) {
  JournalCodec encoder(ids), decoder(ids);
  std::vector<JournalRecord> records;
  for (const auto& entries : frames) {
    ByteWriter out;
    encoder.encode(out, entries);
    if (sizes) sizes->push_back(out.bytes().size());
    decoder.decode(out.bytes(), &records);
  }
  return records;
}

void expect_same_observation(const Observation& got, const Observation& obs) {
  EXPECT_EQ(got.step, obs.step);
  EXPECT_EQ(bits(got.time_s), bits(obs.time_s));
  EXPECT_EQ(bits(got.dt_s), bits(obs.dt_s));
  EXPECT_EQ(got.plan_id, obs.plan_id);
  expect_same_bits(got.self.position_m, obs.self.position_m);
  EXPECT_EQ(bits(got.self.yaw_rad), bits(obs.self.yaw_rad));
  expect_same_bits(got.self.velocity_mps, obs.self.velocity_mps);
  EXPECT_EQ(bits(got.self.yaw_rate_radps), bits(obs.self.yaw_rate_radps));
  EXPECT_EQ(got.self_lost, obs.self_lost);
  EXPECT_EQ(got.camera_frame, obs.camera_frame);
  EXPECT_EQ(got.finished, obs.finished);
  EXPECT_EQ(got.end_reason, obs.end_reason);
  ASSERT_EQ(got.neighbours.size(), obs.neighbours.size());
  for (std::size_t i = 0; i < obs.neighbours.size(); ++i) {
    EXPECT_TRUE(same_bits(got.neighbours[i], obs.neighbours[i])) << i;
  }
  EXPECT_EQ(got.newly_done, obs.newly_done);
  EXPECT_EQ(got.newly_failed, obs.newly_failed);
  EXPECT_TRUE(got.done_tasks.empty());  // the agent adds the changes up
}

TEST(JournalCodec, RoundTripsEveryFieldBitForBit) {
  const Observation obs = sample_observation(41);
  const TaskSequence sequence = sample_sequence();
  const std::vector<perception::RawObservation> seen = sample_seen();
  Observation other = sample_observation(41);
  other.self_lost = true;
  other.finished = true;
  other.end_reason = "complete";
  other.camera_frame = false;
  other.neighbours = {obs.neighbours[1]};
  other.newly_done.clear();
  other.newly_failed = {-3, 2000000000};
  other.time_s = 4.1;  // not step * dt: written as its residual
  other.dt_s = 0.05;   // not the frame's
  Observation later = sample_observation(42);
  later.plan_id = -7;
  later.self.position_m.x() = std::numeric_limits<double>::quiet_NaN();
  const std::vector<perception::RawObservation> none;
  const auto records = round_trip(
      {1, 4}, {{{1, &obs, &sequence, true, &seen, 17}, {4, &other, nullptr, false, &none, 0}},
               {{1, &later, nullptr, false, &none, 17}}});
  ASSERT_EQ(records.size(), 3u);
  const JournalRecord& r = records[0];
  EXPECT_EQ(r.robot_id, 1);
  expect_same_observation(r.observation, obs);
  EXPECT_TRUE(std::signbit(r.observation.self.position_m.y()));  // -0.0 stays negative
  const Neighbour& n = r.observation.neighbours[0];
  EXPECT_EQ(n.id, 7);
  EXPECT_TRUE(n.lost);
  EXPECT_TRUE(n.standing);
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
  // Without a sequence or a frame, lost, finished, off the frame's step length.
  EXPECT_EQ(records[1].robot_id, 4);
  expect_same_observation(records[1].observation, other);
  EXPECT_FALSE(records[1].adopted.has_value());
  EXPECT_FALSE(records[1].frame_processed);
  EXPECT_TRUE(records[1].seen.empty());
  EXPECT_EQ(records[1].poi_revision, 0);
  // The next frame: predicted from this one (a NaN comes back as its bits).
  EXPECT_EQ(records[2].robot_id, 1);
  expect_same_observation(records[2].observation, later);
  EXPECT_EQ(bits(records[2].observation.self.position_m.x()), bits(later.self.position_m.x()));
  EXPECT_EQ(records[2].poi_revision, 17);
}

// Two robots of one process cruising side by side, each the other's neighbour, exactly as
// the sim integrates them (p + v dt): after the first frame, nothing is left to write but
// the frame's and records' headers.
TEST(JournalCodec, WhatThePredictionsGiveCostsOnlyTheHeaders) {
  const double dt = 0.1;
  std::vector<Observation> steps[2];
  for (int r = 0; r < 2; ++r) {
    Observation o;
    o.dt_s = dt;
    o.plan_id = 1;
    o.self.position_m = {1.0 + r, -2.0, 0.5};
    o.self.velocity_mps = {0.3, 0.1 * r, 0.0};
    for (long long k = 0; k < 4; ++k) {
      o.step = k;
      o.time_s = static_cast<double>(k) * dt;
      if (k > 0) {
        for (int c = 0; c < 3; ++c) {
          volatile double moved = o.self.velocity_mps[c] * dt;  // as the sim: not fused
          o.self.position_m[c] = o.self.position_m[c] + moved;
        }
      }
      steps[r].push_back(o);
    }
  }
  for (long long k = 0; k < 4; ++k) {
    for (int r = 0; r < 2; ++r) {
      const Observation& mate = steps[1 - r][k];
      Neighbour n;
      n.id = 1 - r;
      n.position_m = mate.self.position_m;
      n.velocity_mps = mate.self.velocity_mps;
      steps[r][k].neighbours = {n};
    }
  }
  std::vector<std::vector<JournalEntry>> frames;
  for (long long k = 0; k < 4; ++k) {
    frames.push_back({{0, &steps[0][k], nullptr, false, nullptr, 0},
                      {1, &steps[1][k], nullptr, false, nullptr, 0}});
  }
  std::vector<std::size_t> sizes;
  const auto records = round_trip({0, 1}, frames, &sizes);
  ASSERT_EQ(records.size(), 8u);
  for (std::size_t i = 0; i < records.size(); ++i) {
    expect_same_observation(records[i].observation, steps[i % 2][i / 2]);
  }
  // 'S', step, dt, count; two records of index and mask; the table's count, two entries of
  // id delta and mask (each entry is its robot's own record of the frame).
  EXPECT_EQ(sizes[2], 4u + 2 * 2 + 1 + 2 * 2);
  EXPECT_EQ(sizes[3], sizes[2]);
  EXPECT_GT(sizes[0], sizes[2] + 8);  // the first frame writes the values themselves
}

TEST(JournalCodec, NeighboursSeenByTwoRobotsGoOnceIntoTheTable) {
  NeighbourTable table;
  const Observation obs = sample_observation(5);
  EXPECT_EQ(table.ref(obs.neighbours[0]), 0u);
  EXPECT_EQ(table.ref(obs.neighbours[1]), 1u);
  EXPECT_EQ(table.ref(obs.neighbours[0]), 0u);  // seen by another robot: the same entry
  Neighbour moved = obs.neighbours[0];
  moved.position_m.x() += 1e-15;  // one bit differs: an entry of its own
  EXPECT_EQ(table.ref(moved), 2u);
  ASSERT_EQ(table.entries().size(), 3u);
  // Both versions of the neighbour come back to the robot that saw each.
  Observation a = obs, b = obs;
  b.neighbours[0] = moved;
  const auto records = round_trip(
      {0, 2}, {{{0, &a, nullptr, false, nullptr, 0}, {2, &b, nullptr, false, nullptr, 0}}});
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(bits(records[0].observation.neighbours[0].position_m.x()),
            bits(obs.neighbours[0].position_m.x()));
  EXPECT_EQ(bits(records[1].observation.neighbours[0].position_m.x()), bits(moved.position_m.x()));
}

TEST(JournalCodec, RefusesTruncatedPaddedAndOutOfRangeBytes) {
  const Observation obs = sample_observation(1);
  const TaskSequence sequence = sample_sequence();
  const auto seen = sample_seen();
  JournalCodec encoder({1});
  ByteWriter out;
  encoder.encode(out, {{1, &obs, &sequence, true, &seen, 3}});
  const std::string& bytes = out.bytes();
  const auto decode = [](std::string_view payload) {
    std::vector<JournalRecord> records;
    JournalCodec({1}).decode(payload, &records);
    return records;
  };
  ASSERT_EQ(decode(bytes).size(), 1u);
  for (const std::size_t cut :
       {std::size_t{0}, std::size_t{5}, bytes.size() / 2, bytes.size() - 1}) {
    EXPECT_THROW(decode(std::string_view(bytes).substr(0, cut)), std::runtime_error) << cut;
  }
  EXPECT_THROW(decode(bytes + "x"), std::runtime_error);
  // The record's robot index, after 'S', the step (1 byte), dt's 62 bits (9 bytes) and the
  // count (1 byte): the journal has one robot.
  std::string bad_robot = bytes;
  ASSERT_EQ(bad_robot[12], 0);
  bad_robot[12] = 1;
  try {
    decode(bad_robot);
    ADD_FAILURE() << "a robot beyond the journal's decoded";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "robot 1 of a journal of 1");
  }
  std::string bad_kind = bytes;
  bad_kind[0] = 'X';
  EXPECT_THROW(decode(bad_kind), std::runtime_error);
  // A robot not of the journal cannot be encoded either.
  EXPECT_THROW(encoder.encode(out, {{2, &obs, nullptr, false, nullptr, 0}}), std::invalid_argument);
}

// The journal's add() keeps references: the steps live here until they are flushed.
void write_steps(AgentJournal& journal, long long from, long long to) {
  for (long long k = from; k < to; ++k) {
    Observation steps[2] = {sample_observation(k), sample_observation(k)};
    steps[1].self.position_m.x() += 1.0;
    steps[0].self.velocity_mps.x() += 0.01 * static_cast<double>(k);
    journal.add(0, steps[0], nullptr, false, {}, 0);
    journal.add(2, steps[1], nullptr, false, {}, 0);
    journal.flush();
  }
}

TEST(AgentJournal, ResumesWhatWasWrittenAndDropsOnlyATornLastFrame) {
  const auto path = temp_path("resume");
  std::filesystem::remove(path);
  {
    AgentJournal journal(path, {0, 2}, false);
    EXPECT_EQ(journal.record_count(), 0u);
    write_steps(journal, 0, 3);
  }
  const auto whole = std::filesystem::file_size(path);
  {
    AgentJournal journal(path, {0, 2}, true);
    EXPECT_EQ(journal.record_count(), 6u);
    const std::vector<JournalRecord> records = journal.records();
    ASSERT_EQ(records.size(), 6u);
    EXPECT_EQ(records[5].robot_id, 2);
    EXPECT_EQ(records[5].observation.step, 2);
    // replay() gives them again, in the order written, as often as asked.
    std::vector<int> robots;
    journal.replay([&](const JournalRecord& r) { robots.push_back(r.robot_id); });
    EXPECT_EQ(robots, (std::vector<int>{0, 2, 0, 2, 0, 2}));
    EXPECT_EQ(journal.size_bytes(), whole);
  }
  // A kill in the middle of the last write: that step's frame is gone, the others stay, and
  // the journal goes on right after them, encoding against what it read.
  std::filesystem::resize_file(path, whole - 5);
  {
    AgentJournal journal(path, {0, 2}, true);
    const std::vector<JournalRecord> records = journal.records();
    ASSERT_EQ(records.size(), 4u);
    EXPECT_EQ(records.back().robot_id, 2);
    EXPECT_EQ(records.back().observation.step, 1);
    EXPECT_LT(journal.size_bytes(), whole - 5);
    write_steps(journal, 2, 5);  // the step again, and two more
    EXPECT_GT(journal.size_bytes(), whole);
  }
  AgentJournal resumed(path, {0, 2}, true);
  const std::vector<JournalRecord> all = resumed.records();
  ASSERT_EQ(all.size(), 10u);
  // Every step as written, the ones after the resume too (their predictions went on from
  // the frames read).
  for (std::size_t i = 0; i < 10; ++i) {
    const JournalRecord& r = all[i];
    const long long k = static_cast<long long>(i / 2);
    Observation expected = sample_observation(k);
    if (i % 2 == 1) expected.self.position_m.x() += 1.0;
    if (i % 2 == 0) expected.self.velocity_mps.x() += 0.01 * static_cast<double>(k);
    EXPECT_EQ(r.robot_id, i % 2 == 0 ? 0 : 2);
    expect_same_observation(r.observation, expected);
  }
  // A fresh start forgets an old journal.
  EXPECT_EQ(AgentJournal(path, {0, 2}, false).record_count(), 0u);
  EXPECT_EQ(AgentJournal(path, {0, 2}, true).record_count(), 0u);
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
  // A journal of the format before (its header's magic "TCFAJRN1"): named as such.
  {
    ByteWriter header;
    header.append("TCFAJRN1");
    header.put<std::uint64_t>(2);
    for (const std::int32_t id : {0, 2}) header.put(id);
    ByteWriter framed;
    framed.put<std::uint64_t>(header.bytes().size());
    framed.put<std::uint64_t>(fnv1a64(header.bytes()));
    framed.append(header.bytes());
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f << framed.bytes();
  }
  const std::string old = error_of(path, {0, 2});
  EXPECT_NE(old.find(path.string() + ": an agent journal of format 1"), std::string::npos) << old;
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
