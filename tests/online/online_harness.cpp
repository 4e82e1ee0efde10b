#include "tests/online/online_harness.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <thread>

namespace tcf::test {

std::vector<std::string> launcher_argv(const std::string& scenario_file, const std::string& out,
                                       int domain, const std::vector<std::string>& extra) {
  std::vector<std::string> argv = {"/bin/bash", source_dir() + "/scripts/launch.sh",
                                   scenario_file, "--out", out, "--domain",
                                   std::to_string(domain), "--bin", bin_dir(), "--timeout",
                                   "200"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

std::map<std::string, pid_t> read_pids(const std::string& out) {
  std::map<std::string, pid_t> pids;
  std::ifstream in(out + "/pids");
  std::string label;
  pid_t pid = 0;
  while (in >> label >> pid) pids[label] = pid;
  return pids;
}

long long count_lines(const std::string& path) {
  std::ifstream in(path);
  long long n = 0;
  std::string line;
  while (std::getline(in, line)) ++n;
  return n;
}

bool wait_for_steps(const std::string& out, long long lines, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (count_lines(out + "/trajectory.jsonl") < lines) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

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
