#include "tests/online/online_harness.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>

namespace tcf::test {

int run_tcf(const std::vector<std::string>& args, const std::string& log) {
  std::vector<std::string> argv = {bin_dir() + "/tcf"};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_command(argv, log, std::chrono::seconds(60), {dds_env()});
}

nlohmann::json task_entry(const nlohmann::json& report, int id) {
  for (const auto& task : report["tasks"]) {
    if (task["id"] == id) return task;
  }
  return nullptr;
}

void expect_sound_mission(const Scenario& scenario, const std::string& out,
                          const nlohmann::json& report) {
  EXPECT_TRUE(report["completed"].get<bool>()) << report["end_reason"];
  for (const auto& task : report["tasks"]) {
    EXPECT_TRUE(task["state"] == "done" || task["state"] == "cancelled")
        << "task " << task["id"] << " " << task["state"];
  }
  const TrajectoryFacts facts = read_trajectory(out + "/trajectory.jsonl", scenario);
  EXPECT_GT(facts.min_clearance_m, 0.0) << facts.closest;
  const std::vector<std::string> violations = prerequisite_violations(scenario, facts);
  EXPECT_TRUE(violations.empty()) << violations.front();
}

}  // namespace tcf::test
