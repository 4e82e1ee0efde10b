// The trajectory log's exact line format (the determinism tests compare these bytes).
#include "sim/world/trajectory_log.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/core/error.hpp"

namespace tcf::sim {
namespace {

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(TrajectoryLog, WritesOneJsonObjectPerStepAndAnEndLine) {
  Scenario scenario;
  Robot robot;
  robot.id = 3;
  robot.type = RobotType::kBeta;
  robot.start = Eigen::Vector3d(1.5, -2.0, 0.0);
  scenario.robots = {robot};
  World world(scenario, 0.25);
  const auto path = std::filesystem::temp_directory_path() / "tcf_trajectory_log_test.jsonl";
  {
    TrajectoryLog log(path);
    log.write_step(world, std::vector<AgentReport>{{7, "active", {7}}});
    std::vector<motion::ControlInput> inputs(1);
    inputs[0].forward_mps = 0.2;
    world.advance(inputs);
    log.write_end(world, std::vector<AgentReport>{{-1, "idle", {}}}, "all \"done\"");
  }
  EXPECT_EQ(read_all(path),
            "{\"step\":0,\"t\":0,\"robots\":[{\"id\":3,\"x\":1.5,\"y\":-2,\"z\":0,\"yaw\":0,"
            "\"vx\":0,\"vy\":0,\"vz\":0,\"wz\":0,\"task\":7,\"phase\":\"active\",\"lost\":false,"
            "\"done\":[7]}]}\n"
            "{\"step\":1,\"t\":0.25,\"end\":\"all \\\"done\\\"\",\"robots\":[{\"id\":3,\"x\":1.55,"
            "\"y\":-2,\"z\":0,\"yaw\":0,\"vx\":0.2,\"vy\":0,\"vz\":0,\"wz\":0,\"task\":-1,"
            "\"phase\":\"idle\",\"lost\":false,\"done\":[]}]}\n");
  std::filesystem::remove(path);
}

TEST(TrajectoryLog, UnwritableFileIsInputErrorNamingIt) {
  try {
    TrajectoryLog log("/nonexistent-dir/trajectory.jsonl");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/trajectory.jsonl"), std::string::npos);
  }
}

}  // namespace
}  // namespace tcf::sim
