#pragma once
// Processes an integration test starts: each in its own process group, output to a log
// file, killed by pid (and group) when the group goes out of scope, also when the test
// fails or throws. A child also dies with SIGKILL if the test process itself dies.
#include <sys/types.h>

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace tcf::test {

class ProcessGroup {
 public:
  ProcessGroup() = default;
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  /// Starts argv[0] (a path) with argv, stdout and stderr appended to `log_path`, extra
  /// environment `env` ("NAME=value"). Returns its pid.
  pid_t start(const std::vector<std::string>& argv, const std::string& log_path,
              const std::vector<std::string>& env = {});

  /// Waits for `pid` to exit, at most `timeout`; its exit code (128 + signal when killed),
  /// or nullopt on timeout (the process keeps running).
  std::optional<int> wait(pid_t pid, std::chrono::duration<double> timeout);

  /// Sends `signal` to one process.
  void signal(pid_t pid, int signal);

  /// Also kill this pid on cleanup (e.g. a process another script started).
  void adopt(pid_t pid);

  /// TERM to every process and group, then KILL after `grace`; reaps the children.
  void kill_all(std::chrono::duration<double> grace = std::chrono::seconds(3));

  /// True while `pid` has not exited.
  bool running(pid_t pid);

 private:
  std::vector<pid_t> children_;  // started here, each leads its own process group
  std::vector<pid_t> adopted_;   // started elsewhere, killed by pid
  std::map<pid_t, int> reaped_;  // exit code (128 + signal when killed) of each reaped child
};

/// Runs a command to completion (bounded), returning its exit code; output to log_path.
int run_command(const std::vector<std::string>& argv, const std::string& log_path,
                std::chrono::duration<double> timeout, const std::vector<std::string>& env = {});

}  // namespace tcf::test
