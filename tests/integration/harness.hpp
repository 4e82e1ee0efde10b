#pragma once
// Shared pieces of the fleet integration tests: where the executables and scripts are,
// running a mission through scripts/launch.sh, reading report.json and trajectory.jsonl,
// and the checks every full mission must pass.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/scenario/scenario.hpp"
#include "tests/integration/process_group.hpp"

namespace tcf::test {

std::string source_dir();
std::string bin_dir();
/// An empty folder for one test's output (under the build tree).
std::string fresh_dir(const std::string& name);
/// CYCLONEDDS_URI pointing at the repository's loopback configuration.
std::string dds_env();
std::string scenario_path(const std::string& name);  ///< configs/scenarios/<name>.yaml

std::string read_text(const std::string& path);
nlohmann::json read_json(const std::string& path);

/// Runs scripts/launch.sh SCENARIO --out DIR --domain N [extra] to completion (bounded),
/// its output in DIR.launch.log; every process it started is killed by pid afterwards.
int run_launcher(const std::string& scenario, const std::string& out_dir, int domain,
                 const std::vector<std::string>& extra = {}, double timeout_s = 150.0);

/// argv of scripts/launch.sh SCENARIO (a name in configs/scenarios) --out OUT --domain N
/// --bin ... --timeout S extra..., for a launcher a test starts in the background.
std::vector<std::string> launcher_argv(const std::string& scenario, const std::string& out,
                                       int domain, const std::vector<std::string>& extra,
                                       int timeout_s = 120);

/// label -> pid of every process the launcher started (OUT/pids).
std::map<std::string, pid_t> read_pids(const std::string& out);

long long count_lines(const std::string& path);
/// Messages per topic of an MCAP recording (every chunk read, CRCs checked); throws
/// std::runtime_error naming the file if it is not a valid MCAP file.
std::map<std::string, long long> mcap_topic_counts(const std::string& path);

/// Waits (bounded by `timeout_s`) until OUT/trajectory.jsonl has `lines` lines.
bool wait_for_steps(const std::string& out, long long lines, double timeout_s = 90.0);

/// What the trajectory log says.
struct TrajectoryFacts {
  long long lines = 0;
  std::string end_reason;
  std::map<int, long long> first_active;  ///< task id -> first step it was performed
                                          ///< (phase active, or done if that is earlier)
  std::map<int, int> performer;           ///< task id -> robot seen performing it
  std::map<int, long long> done_step;     ///< task id -> step its completion was reported
  double min_clearance_m = 1e9;           ///< min over steps and pairs: distance - body radii
  std::string closest;                    ///< "r<a>-r<b> at step k" of min_clearance_m
};

/// Reads trajectory.jsonl; body radii from the scenario's robot types.
TrajectoryFacts read_trajectory(const std::string& path, const Scenario& scenario);

/// Robot id -> the no-progress events its agent logged when the sim stopped (the line
/// "r<i>: sim stopped at step ...; ..., N no-progress events" in OUT/logs/r*.log).
std::map<int, int> logged_no_progress_events(const std::string& out);

/// Violations of the prerequisite order in the log: a dependant performed before its
/// prerequisite's completion was reported (strictly after, across robots).
std::vector<std::string> prerequisite_violations(const Scenario& scenario,
                                                 const TrajectoryFacts& facts);

}  // namespace tcf::test
