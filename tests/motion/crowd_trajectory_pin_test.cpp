// Pins the exact trajectory of every crowd scenario: an FNV-1a hash of the bit pattern of
// every agent's position at every step. A speed-up of the planner (neighbour lists, caches,
// layout) must leave these unchanged; a change of the planner's behaviour must update them
// on purpose (and the step counts in docs/benchmarks/motion.md).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>

#include "robot_agent/motion/crowd_scenarios.hpp"

namespace tcf::motion {
namespace {

std::uint64_t trajectory_hash(const CrowdRunResult& r) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64
  auto mix = [&h](double value) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    for (int b = 0; b < 8; ++b) {
      h ^= (bits >> (8 * b)) & 0xffu;
      h *= 1099511628211ull;
    }
  };
  for (const auto& step : r.trajectory) {
    for (const Eigen::Vector2d& p : step) {
      mix(p.x());
      mix(p.y());
    }
  }
  return h;
}

struct Pin {
  const char* scenario;
  int agents;  // circle only
  Planner planner;
  int steps;
  std::uint64_t hash;
};

class CrowdTrajectoryPin : public ::testing::TestWithParam<Pin> {};

TEST_P(CrowdTrajectoryPin, OneAndTwoThreadsGiveThePinnedTrajectory) {
  const Pin& pin = GetParam();
  const CrowdScenario s = make_crowd_scenario(pin.scenario, pin.agents, pin.planner);
  for (const int threads : {1, 2}) {
    CrowdRunOptions o;
    o.threads = threads;
    o.record = true;
    const CrowdRunResult r = run_crowd(s, o);
    EXPECT_EQ(r.steps, pin.steps) << pin.scenario << " threads " << threads;
    EXPECT_EQ(trajectory_hash(r), pin.hash)
        << pin.scenario << " threads " << threads << ": 0x" << std::hex << trajectory_hash(r);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Scenarios, CrowdTrajectoryPin,
    ::testing::Values(Pin{"blocks", 0, Planner::kOrca, 2038, 0x9ac60d4a8379de2eull},
                      Pin{"roadmap", 0, Planner::kOrca, 1559, 0x9d05a750003bd83bull},
                      Pin{"circle", 100, Planner::kOrca, 865, 0x99bb884c42bd3b3dull},
                      Pin{"circle", 250, Planner::kOrca, 1985, 0x4c4938e1a8099f7full},
                      Pin{"circle", 50, Planner::kRvo, 422, 0x7a9b759962865726ull},
                      Pin{"table-a17-1", 0, Planner::kOrca, 116, 0x80e0f124bba3260cull},
                      Pin{"table-a17-3", 0, Planner::kRvo, 67, 0x4ce0b560c6b45613ull},
                      Pin{"table-a22-2", 0, Planner::kOrca, 77, 0xefc963feb1545d3full},
                      Pin{"table-a22-3", 0, Planner::kRvo, 35, 0x9c18e82cb2b2ca11ull}),
    [](const ::testing::TestParamInfo<Pin>& info) {
      std::string name = std::string(info.param.scenario) + "_" + to_string(info.param.planner);
      if (info.param.agents > 0) name += "_" + std::to_string(info.param.agents);
      for (char& c : name) c = c == '-' ? '_' : c;
      return name;
    });

}  // namespace
}  // namespace tcf::motion
