// The pieces of a sim checkpoint without DDS: the two-slot checkpoint file survives a write
// cut short, the world comes back bit for bit (and goes on identically), the trajectory
// log resumes at a byte count, the report's restart counts are read strictly.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/core/checkpoint_file.hpp"
#include "common/core/error.hpp"
#include "coordinator/mission/process_restarts.hpp"
#include "sim/world/trajectory_log.hpp"
#include "sim/world/world.hpp"

namespace tcf {
namespace {

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("tcf_checkpoint_test_" + name);
}

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ByteCodec, RoundTripsValuesVectorsAndStringsAndRejectsTruncation) {
  ByteWriter out;
  out.put(0.1 + 0.2);  // not representable in short decimal: must come back bit for bit
  out.put_vector(std::vector<int>{3, -1, 7});
  out.put_string("end \"reason\"");
  ByteReader in(out.bytes());
  EXPECT_EQ(in.get<double>(), 0.1 + 0.2);
  EXPECT_EQ(in.get_vector<int>(), (std::vector<int>{3, -1, 7}));
  EXPECT_EQ(in.get_string(), "end \"reason\"");
  EXPECT_TRUE(in.at_end());
  ByteReader cut(std::string_view(out.bytes()).substr(0, 12));
  cut.get<double>();
  EXPECT_THROW(cut.get_vector<int>(), std::runtime_error);
}

TEST(CheckpointFile, NewestCompleteSlotWinsAndACutWriteFallsBack) {
  const auto base = temp_path("slots");
  {
    CheckpointFile file(base);
    file.remove();
    EXPECT_FALSE(file.load().has_value());
    EXPECT_TRUE(file.empty());  // no checkpoint, rather than a broken one
    file.save("first");         // slot 1
    EXPECT_FALSE(file.empty());
    file.save("second");  // slot 0
    file.save("third");   // slot 1
  }
  {
    CheckpointFile file(base);
    EXPECT_EQ(file.load(), "third");
  }
  // A kill in the middle of writing slot 1 ("third"): its checksum fails, slot 0 remains.
  std::string cut = read_all(base.string() + ".1");
  cut.back() ^= 0x20;
  std::ofstream(base.string() + ".1", std::ios::binary) << cut;
  {
    CheckpointFile file(base);
    EXPECT_EQ(file.load(), "second");
    file.save("fourth");  // overwrites the older slot, the broken one
    EXPECT_EQ(file.load(), "fourth");
    EXPECT_EQ(file.sequence(), 3u);
    // By sequence number: the one before is still in the other slot, a later one is not.
    EXPECT_EQ(file.load(2), "second");
    EXPECT_FALSE(file.load(5).has_value());
  }
  std::filesystem::remove(base.string() + ".0");
  std::filesystem::remove(base.string() + ".1");
}

Scenario two_robots() {
  Scenario scenario;
  Robot a;
  a.id = 1;
  a.type = RobotType::kBeta;
  a.start = Eigen::Vector3d(0.0, 0.0, 0.0);
  Robot b = a;
  b.id = 2;
  b.start = Eigen::Vector3d(1.0, 0.3, 0.0);
  scenario.robots = {a, b};
  return scenario;
}

TEST(WorldCheckpoint, RestoredWorldContinuesBitForBit) {
  const Scenario scenario = two_robots();
  std::vector<motion::ControlInput> inputs(2);
  inputs[0].forward_mps = 0.21;
  inputs[0].yaw_rate_radps = 0.3;
  inputs[1].forward_mps = 0.13;
  inputs[1].yaw_rate_radps = -0.7;
  sim::World original(scenario, 0.1);
  for (int k = 0; k < 7; ++k) original.advance(inputs);
  original.set_lost(1);
  ByteWriter saved;
  original.save(saved);

  sim::World resumed(scenario, 0.1);
  ByteReader in(saved.bytes());
  resumed.restore(in);
  EXPECT_TRUE(in.at_end());
  for (int k = 0; k < 5; ++k) {
    original.advance(inputs);
    resumed.advance(inputs);
  }
  ASSERT_EQ(resumed.step(), 12);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& a = original.bodies()[i];
    const auto& b = resumed.bodies()[i];
    EXPECT_EQ(a.state.position_m, b.state.position_m);  // exact, not near
    EXPECT_EQ(a.state.yaw_rad, b.state.yaw_rad);
    EXPECT_EQ(a.travelled_m, b.travelled_m);
    EXPECT_EQ(a.lost, b.lost);
  }
  EXPECT_TRUE(resumed.bodies()[1].lost);
  EXPECT_EQ(original.separation().record().clearance_m, resumed.separation().record().clearance_m);
  EXPECT_EQ(original.separation().record().step, resumed.separation().record().step);

  Scenario other = scenario;
  other.robots.pop_back();
  sim::World smaller(other, 0.1);
  ByteReader again(saved.bytes());
  EXPECT_THROW(smaller.restore(again), std::runtime_error);
}

TEST(TrajectoryLogResume, KeepsTheCountedBytesAndAppendsAfterThem) {
  const Scenario scenario = two_robots();
  sim::World world(scenario, 0.1);
  const auto path = temp_path("trajectory.jsonl");
  std::uint64_t after_first = 0;
  {
    sim::TrajectoryLog log(path);
    log.write_step(world, {});
    log.flush();
    after_first = log.bytes();
    EXPECT_EQ(after_first, read_all(path).size());
    log.write_step(world, {});  // a line the resumed run writes again
  }
  const std::string first_line = read_all(path).substr(0, after_first);
  {
    sim::TrajectoryLog log(path, sim::TrajectoryFormat::kJsonLines, 0.1, after_first);
    log.write_end(world, {}, "done");
    EXPECT_EQ(log.bytes(), read_all(path).size());
  }
  const std::string text = read_all(path);
  EXPECT_EQ(text.substr(0, after_first), first_line);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2);
  EXPECT_NE(text.find("\"end\":\"done\""), std::string::npos);
  // Shorter than the checkpoint says: not this run's log.
  EXPECT_THROW(sim::TrajectoryLog(path, sim::TrajectoryFormat::kJsonLines, 0.1, text.size() + 1),
               InputError);
  std::filesystem::remove(path);
}

// The compact log resumed at a record boundary expands to the JSON lines resumed at the same
// step: the resumed encoder predicts from the last record kept, so the bytes after it are
// those of an unkilled run; a count that is not a record's end is refused.
TEST(TrajectoryLogResume, TheCompactLogResumesAtARecordToTheSameLines) {
  const Scenario scenario = two_robots();
  sim::World world(scenario, 0.1);
  const auto jsonl = temp_path("resume.jsonl");
  const auto compact = temp_path("resume.tcft");
  std::uint64_t after_first = 0;
  {
    sim::TrajectoryLog text_log(jsonl);
    sim::TrajectoryLog log(compact, sim::TrajectoryFormat::kCompact, 0.1);
    text_log.write_step(world, {});
    log.write_step(world, {});
    log.flush();
    after_first = log.bytes();
    EXPECT_EQ(after_first, read_all(compact).size());
    text_log.write_end(world, {}, "done");
    log.write_step(world, {});  // a record the resumed run writes again
  }
  {
    sim::TrajectoryLog log(compact, sim::TrajectoryFormat::kCompact, 0.1, after_first);
    log.write_end(world, {}, "done");
    EXPECT_EQ(log.bytes(), read_all(compact).size());
  }
  trajectory::CompactTrajectoryReader reader(compact);
  trajectory::StepRecord step;
  std::string expanded;
  while (reader.next(step)) trajectory::append_json_line(expanded, step);
  EXPECT_EQ(expanded, read_all(jsonl));
  EXPECT_THROW(sim::TrajectoryLog(compact, sim::TrajectoryFormat::kCompact, 0.1, after_first + 1),
               InputError);
  EXPECT_THROW(sim::TrajectoryLog(compact, sim::TrajectoryFormat::kCompact, 0.2, after_first),
               InputError);
  std::filesystem::remove(jsonl);
  std::filesystem::remove(compact);
}

TEST(ProcessRestarts, ReadsTheLaunchersCountsAndNamesTheKeyAtFault) {
  const auto path = temp_path("restarts.json").string();
  EXPECT_EQ(mission::read_process_restarts(path + ".absent").sim, 0);
  std::ofstream(path) << R"({"sim": 2, "coordinator": 1, "agents": {"4": 1, "5": 3}})";
  const mission::ProcessRestarts r = mission::read_process_restarts(path);
  EXPECT_EQ(r.sim, 2);
  EXPECT_EQ(r.coordinator, 1);
  EXPECT_EQ(r.agents, (std::map<int, int>{{4, 1}, {5, 3}}));
  EXPECT_EQ(mission::to_json(r).dump(), R"({"agents":{"4":1,"5":3},"coordinator":1,"sim":2})");
  std::ofstream(path) << R"({"sim": -1, "coordinator": 0, "agents": {}})";
  try {
    mission::read_process_restarts(path);
    FAIL() << "a negative count was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(": sim: not a restart count"), std::string::npos);
  }
  std::ofstream(path) << R"({"sim": 0, "coordinator": 0, "agents": {"r4": 1}})";
  EXPECT_THROW(mission::read_process_restarts(path), InputError);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace tcf
