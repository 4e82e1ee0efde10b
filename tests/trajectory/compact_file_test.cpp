// trajectory.tcft files: written and read back step by step to the same JSON bytes; a file
// cut anywhere reads its whole steps and then names the record that is cut; a file that is
// not one, or a damaged frame, is refused naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/core/error.hpp"
#include "common/trajectory/compact_trajectory_file.hpp"

namespace tcf::trajectory {
namespace {

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "-" + name);
}

std::vector<StepRecord> walk(int steps) {
  std::vector<StepRecord> out(steps);
  for (int k = 0; k < steps; ++k) {
    out[k].step = k;
    out[k].t_s = k * 0.1;
    for (int i = 0; i < 3; ++i) {
      RobotRecord r;
      r.id = i;
      r.vx_mps = 0.5 + 0.1 * i;
      r.x_m = (k * 0.1) * r.vx_mps;
      r.task_id = k > 5 ? i : -1;
      r.phase = k > 5 ? Phase::kTravelling : Phase::kIdle;
      out[k].robots.push_back(r);
    }
  }
  out.back().end_reason = "done";
  return out;
}

std::string json_of(const std::vector<StepRecord>& steps) {
  std::string text;
  for (const auto& s : steps) append_json_line(text, s);
  return text;
}

std::vector<StepRecord> read_all(const std::filesystem::path& path) {
  CompactTrajectoryReader reader(path);
  std::vector<StepRecord> out;
  StepRecord step;
  while (reader.next(step)) out.push_back(step);
  return out;
}

std::string bytes_of(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(CompactTrajectoryFile, ReadsBackTheSameLines) {
  const auto path = temp_path("walk.tcft");
  const auto steps = walk(20);
  {
    CompactTrajectoryWriter writer(path, 0.1);
    for (const auto& s : steps) writer.write(s);
  }
  EXPECT_EQ(json_of(read_all(path)), json_of(steps));
  EXPECT_DOUBLE_EQ(CompactTrajectoryReader(path).dt_s(), 0.1);
  std::filesystem::remove(path);
}

TEST(CompactTrajectoryFile, ACutFileNamesTheRecordThatIsCut) {
  const auto path = temp_path("whole.tcft");
  const auto steps = walk(4);
  {
    CompactTrajectoryWriter writer(path, 0.1);
    for (const auto& s : steps) writer.write(s);
  }
  const std::string whole = bytes_of(path);
  const auto cut_path = temp_path("cut.tcft");
  for (std::size_t size = 16; size < whole.size(); ++size) {
    std::ofstream(cut_path, std::ios::binary).write(whole.data(), static_cast<long>(size));
    CompactTrajectoryReader reader(cut_path);
    StepRecord step;
    int read = 0;
    try {
      while (reader.next(step)) ++read;
      // Only a cut between two records reads as a shorter file.
      EXPECT_LT(read, 4) << size;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("cut.tcft: step record " + std::to_string(read + 1)),
                std::string::npos)
          << e.what();
    }
  }
  std::filesystem::remove(path);
  std::filesystem::remove(cut_path);
}

TEST(CompactTrajectoryFile, OtherFilesAndDamagedFramesAreRefused) {
  const auto path = temp_path("other.tcft");
  std::ofstream(path) << "{\"step\":0}\n";
  try {
    CompactTrajectoryReader reader(path);
    FAIL() << "a JSON-lines file was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a TCF compact trajectory"), std::string::npos);
  }
  {
    CompactTrajectoryWriter writer(path, 0.1);
    for (const auto& s : walk(2)) writer.write(s);
  }
  std::string bytes = bytes_of(path);
  bytes[16 + 8 + 4] ^= 0x55;  // inside the first zstd frame's header
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<long>(bytes.size()));
  CompactTrajectoryReader reader(path);
  StepRecord step;
  EXPECT_THROW(reader.next(step), InputError);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace tcf::trajectory
