#pragma once
// What the online-coordination tests share: a launcher run in the background (so a test
// can kill a process or send a request mid-mission), the pids it wrote, and the checks a
// mission with re-plans must pass.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/scenario/scenario.hpp"
#include "tests/integration/harness.hpp"

namespace tcf::test {

/// scripts/launch.sh SCENARIO --out OUT --domain N --bin BIN --timeout 200 [extra].
std::vector<std::string> launcher_argv(const std::string& scenario_file, const std::string& out,
                                       int domain, const std::vector<std::string>& extra = {});

/// The "<label> <pid>" lines of OUT/pids (a label appears again when restarted: the last).
std::map<std::string, pid_t> read_pids(const std::string& out);

/// Lines in a file (0 when it does not exist yet).
long long count_lines(const std::string& path);

/// Waits (bounded by `timeout_s`) until OUT/trajectory.jsonl has `lines` lines.
bool wait_for_steps(const std::string& out, long long lines, double timeout_s = 90.0);

/// Runs `build/bin/tcf ARGS...` to completion (bounded); its exit code, output in `log`.
int run_tcf(const std::vector<std::string>& args, const std::string& log);

/// The report's task entry with this id (null json when absent).
nlohmann::json task_entry(const nlohmann::json& report, int id);

/// Checks every mission must pass: all its tasks done or (for the named ids) cancelled,
/// positive clearance, prerequisites in order in the log. Adds gtest failures.
void expect_sound_mission(const Scenario& scenario, const std::string& out,
                          const nlohmann::json& report);

}  // namespace tcf::test
