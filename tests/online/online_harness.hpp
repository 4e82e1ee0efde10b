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

/// Runs `build/bin/tcf ARGS...` to completion (bounded); its exit code, output in `log`.
int run_tcf(const std::vector<std::string>& args, const std::string& log);

/// The report's task entry with this id (null json when absent).
nlohmann::json task_entry(const nlohmann::json& report, int id);

/// Checks every mission must pass: all its tasks done or (for the named ids) cancelled,
/// positive clearance, prerequisites in order in the log. Adds gtest failures.
void expect_sound_mission(const Scenario& scenario, const std::string& out,
                          const nlohmann::json& report);

}  // namespace tcf::test
