#pragma once
// What the online-coordination tests share beyond the integration harness (which starts a
// launcher in the background, reads its pids and waits for steps): the tcf client, and
// the checks a mission with re-plans must pass.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/scenario/scenario.hpp"
#include "tests/integration/harness.hpp"

namespace tcf::test {

/// A mission process to SIGKILL (the newest pid of `label` in the run's pids file: "sim",
/// "coordinator", "r1", an agent host "r0-1") once the trajectory log has `at_lines` lines.
struct Kill {
  long long at_lines = 0;
  std::string label;
};

/// How a mission with kills ended; report and trajectory are empty when it did not end.
struct KilledRun {
  int exit_code = -1;  ///< the launcher's, -1: it did not end
  nlohmann::json report;
  std::string trajectory;
  std::string log;  ///< the launcher's output
};

/// Runs `scenario` through the launcher (its --timeout `timeout_s`) with `extra` flags and
/// SIGKILLs each of `kills` in turn (a restarted process's new pid is read for the next
/// one). Every process the launcher started is stopped by pid at the end; a step that never
/// comes, a missing label or a launcher that does not end adds a gtest failure.
KilledRun run_killing(const std::string& scenario, const std::string& out, int domain,
                      const std::vector<std::string>& extra, const std::vector<Kill>& kills,
                      int timeout_s = 300);

/// Runs `build/bin/tcf ARGS...` to completion (bounded); its exit code, output in `log`.
int run_tcf(const std::vector<std::string>& args, const std::string& log);

/// The report's task entry with this id (null json when absent).
nlohmann::json task_entry(const nlohmann::json& report, int id);

/// Checks every mission must pass: all its tasks done or (for the named ids) cancelled,
/// positive clearance, prerequisites in order in the log. Adds gtest failures.
void expect_sound_mission(const Scenario& scenario, const std::string& out,
                          const nlohmann::json& report);

}  // namespace tcf::test
