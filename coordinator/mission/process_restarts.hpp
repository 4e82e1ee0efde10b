#pragma once
// How often the launcher restarted each process of the mission (scripts/launch.sh writes
// DIR/logs/restarts.json, whole, at every restart): the report's `restarts`.
#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace tcf::mission {

struct ProcessRestarts {
  int sim = 0;
  int coordinator = 0;
  std::map<int, int> agents;  ///< robot id -> restarts of the agent process that has it
};

/// Reads {"sim": n, "coordinator": n, "agents": {"<id>": n}}; all zero when `path` does not
/// exist (no restart, or not launched by launch.sh). Throws InputError naming the file, the
/// key and the reason when it is malformed.
ProcessRestarts read_process_restarts(const std::string& path);

/// The report's form: {"sim": n, "coordinator": n, "agents": {"<id>": n}}.
nlohmann::json to_json(const ProcessRestarts& restarts);

}  // namespace tcf::mission
