#include "tests/online/online_harness.hpp"

#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <fstream>

namespace tcf::test {

KilledRun run_killing(const std::string& scenario, const std::string& out, int domain,
                      const std::vector<std::string>& extra, const std::vector<Kill>& kills,
                      int timeout_s) {
  KilledRun run;
  ProcessGroup group;
  const pid_t launcher = group.start(launcher_argv(scenario, out, domain, extra, timeout_s),
                                     out + ".launch.log", {dds_env()});
  for (const Kill& kill : kills) {
    if (!wait_for_steps(out, kill.at_lines, 180.0)) {
      ADD_FAILURE() << "no step " << kill.at_lines << ": " << read_text(out + ".launch.log");
      return run;  // the group stops the launcher, which stops the rest
    }
    std::map<std::string, pid_t> pids = read_pids(out);
    for (const auto& [label, pid] : pids) group.adopt(pid);
    if (!pids.contains(kill.label)) {
      ADD_FAILURE() << "no process " << kill.label << " in " << out << "/pids";
      return run;
    }
    group.signal(pids[kill.label], SIGKILL);
  }
  // The launcher gives up after timeout_s; it then needs a moment to stop the rest.
  const std::optional<int> code = group.wait(launcher, std::chrono::seconds(timeout_s + 60));
  for (const auto& [label, pid] : read_pids(out)) group.adopt(pid);
  run.log = read_text(out + ".launch.log");
  if (!code) {
    ADD_FAILURE() << "launcher did not end: " << run.log;
    return run;
  }
  run.exit_code = *code;
  run.report = read_json(out + "/report.json");
  run.trajectory = read_text(out + "/trajectory.jsonl");
  return run;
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
