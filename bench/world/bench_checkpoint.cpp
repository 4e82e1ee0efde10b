// bench_checkpoint: what the sim's per-step checkpoint costs (sim/sim_checkpoint.hpp), apart
// from DDS: for fleets of 3, 100 and 1000 robots (beta, on a line), each step writes the
// checkpoint (flush of the log, one pwrite of the slot), then the trajectory line and
// advances the world, as the sim does; the save calls alone are timed. Best of 5 rounds of
// 2000 steps (a shared machine only ever slows a round down), wall and CPU time, in a
// temporary folder. No cameras (their slot pair is written only after a frame). Prints one
// JSON object.
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "common/core/cpu_time.hpp"
#include "sim/sim_checkpoint.hpp"

namespace {

using namespace tcf;
using Clock = std::chrono::steady_clock;
constexpr int kSteps = 2000;
constexpr int kRounds = 5;

Scenario fleet(int robots) {
  Scenario scenario;
  for (int i = 0; i < robots; ++i) {
    Robot robot;
    robot.id = i;
    robot.type = RobotType::kBeta;
    robot.start = Eigen::Vector3d(1.0 * i, 0.0, 0.0);
    scenario.robots.push_back(robot);
  }
  return scenario;
}

struct Cost {
  double wall_us = 1e18;
  double cpu_us = 1e18;
};

// Per step: the checkpoint's save, best of the rounds.
Cost time_saves(const Scenario& scenario, const std::filesystem::path& dir) {
  Cost best;
  for (int round = 0; round < kRounds; ++round) {
    sim::World world(scenario, 0.1);
    sim::TrajectoryLog log(dir / "trajectory.jsonl");
    sim::SimCheckpoint checkpoint(dir);
    sim::LockstepState state;
    state.reports.resize(scenario.robots.size());
    state.revisions_at_hold.resize(scenario.robots.size());
    state.plan_id = 1;
    std::vector<sim::AgentReport> rows(scenario.robots.size());
    std::vector<motion::ControlInput> inputs(scenario.robots.size());
    for (auto& input : inputs) input.forward_mps = 0.2;
    double wall = 0.0;
    double cpu = 0.0;
    for (int k = 0; k < kSteps; ++k) {
      const auto start = Clock::now();
      const double start_cpu = thread_cpu_s();
      checkpoint.save(world, state, nullptr, log);
      wall += std::chrono::duration<double>(Clock::now() - start).count();
      cpu += thread_cpu_s() - start_cpu;
      log.write_step(world, rows);
      world.advance(inputs);
    }
    best.wall_us = std::min(best.wall_us, 1e6 * wall / kSteps);
    best.cpu_us = std::min(best.cpu_us, 1e6 * cpu / kSteps);
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1) {
    std::cout << "bench_checkpoint: prints the per-step cost of the sim's checkpoint at 3, 100 "
                 "and 1000 robots as JSON (no options)\n";
    return std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" ? 0 : 2;
  }
  const auto dir = std::filesystem::temp_directory_path() /
                   ("tcf_bench_checkpoint_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  nlohmann::json out;
  out["steps"] = kSteps;
  out["rounds"] = kRounds;
  for (const int robots : {3, 100, 1000}) {
    const Scenario scenario = fleet(robots);
    const Cost cost = time_saves(scenario, dir);
    out["fleets"].push_back(
        {{"robots", robots},
         {"checkpoint_bytes", std::filesystem::file_size(dir / "sim_checkpoint.0")},
         {"checkpoint_us", cost.wall_us},
         {"checkpoint_cpu_us", cost.cpu_us}});
  }
  std::filesystem::remove_all(dir);
  std::cout << out.dump(2) << "\n";
  return 0;
}
