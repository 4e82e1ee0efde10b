#pragma once
// What every TCF process main shares: the scenario argument (YAML, or the thesis's CSV
// task list with a robots CSV), stop-signal handling, and the exit-code convention
// (tcf::InputError -> message, exit 2; DDS or other failure -> message, exit 1).
#include <functional>
#include <string>

#include "common/scenario/scenario.hpp"

namespace tcf::process {

/// Exit code for a failure that is not bad input (DDS error, lost peer, timeout).
inline constexpr int kExitFailure = 1;

/// Loads `scenario_path`: a .csv is the thesis's task list and needs `robots_csv`
/// (Table A.4 columns); anything else is scenario YAML. Throws InputError.
Scenario load_scenario_arg(const std::string& scenario_path, const std::string& robots_csv);

/// Sets the log name, installs SIGINT/SIGTERM handlers, runs `body` and maps exceptions to
/// exit codes. Returns the process's exit code.
int run_main(const std::string& process_name, const std::function<int()>& body);

}  // namespace tcf::process
