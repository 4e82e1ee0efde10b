#pragma once
// Shared by the dashboard's fleet tests: start the dashboard (as a process of the group),
// run a mission with scripts/launch.sh in the same DDS domain, wait for the dashboard to
// see the mission end. Uses the integration harness (tests/integration) for processes.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/integration/harness.hpp"
#include "tests/integration/process_group.hpp"

namespace tcf::dash::test {

/// The dashboard executable under test.
inline std::string dashboard_bin() { return TCF_DASHBOARD_BIN; }

struct MissionRun {
  int launcher_exit = -1;             ///< scripts/launch.sh exit code
  std::optional<int> dashboard_exit;  ///< nullopt if it did not end in time
  std::string out;                    ///< report.json, trajectory.jsonl, dashboard files
};

/// Live mission of `scenario` in `domain` with the dashboard attached from the start:
/// it records to out/dashboard.mcap and writes its final state to out/dashboard_state.json.
inline MissionRun run_watched_mission(tcf::test::ProcessGroup& group, const std::string& scenario,
                                      const std::string& name, int domain) {
  MissionRun run;
  run.out = tcf::test::fresh_dir(name);
  const pid_t dashboard =
      group.start({dashboard_bin(), "--domain", std::to_string(domain), "--plain",
                   "--exit-when-done", "--timeout-s", "170", "--state-out",
                   run.out + "/dashboard_state.json", "--record", run.out + "/dashboard.mcap"},
                  run.out + ".dashboard.log", {tcf::test::dds_env()});
  run.launcher_exit = tcf::test::run_launcher(tcf::test::scenario_path(scenario),
                                              run.out + "/mission", domain, {}, 150.0);
  run.dashboard_exit = group.wait(dashboard, std::chrono::seconds(30));
  return run;
}

/// Waits (bounded) for the port file the dashboard writes once it listens; 0 if it never
/// does.
inline int read_port(const std::string& path) {
  for (int i = 0; i < 300; ++i) {
    std::ifstream in(path);
    int port = 0;
    if (in >> port && port > 0) return port;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return 0;
}

/// Success when the mission completed (launcher exit 0) and the dashboard saw it end and
/// exited 0; the failure message names the log to read.
inline ::testing::AssertionResult watched_run_ok(const MissionRun& run) {
  if (run.launcher_exit != 0) {
    return ::testing::AssertionFailure()
           << "launcher exit " << run.launcher_exit << ", see " << run.out << "/mission.launch.log";
  }
  if (!run.dashboard_exit) {
    return ::testing::AssertionFailure() << "the dashboard did not see the mission end";
  }
  if (*run.dashboard_exit != 0) {
    return ::testing::AssertionFailure()
           << "dashboard exit " << *run.dashboard_exit << ", see " << run.out << ".dashboard.log";
  }
  return ::testing::AssertionSuccess();
}

}  // namespace tcf::dash::test
