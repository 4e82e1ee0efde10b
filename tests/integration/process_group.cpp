#include "tests/integration/process_group.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace tcf::test {

namespace {
int exit_code(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

// A child's process group outlives the child while anything it started still runs (a
// launcher's sim and agents); the pid cannot be reused while the group exists.
bool group_alive(pid_t leader) { return ::kill(-leader, 0) == 0; }
}  // namespace

ProcessGroup::~ProcessGroup() { kill_all(); }

pid_t ProcessGroup::start(const std::vector<std::string>& argv, const std::string& log_path,
                          const std::vector<std::string>& env) {
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);  // the test died before prctl
    const int fd = open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      close(fd);
    }
    for (const std::string& e : env) putenv(const_cast<char*>(e.c_str()));
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execve(args[0], args.data(), environ);
    _exit(127);
  }
  setpgid(pid, pid);
  children_.push_back(pid);
  return pid;
}

std::optional<int> ProcessGroup::wait(pid_t pid, std::chrono::duration<double> timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (const auto it = reaped_.find(pid); it != reaped_.end()) return it->second;
    int status = 0;
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) {
      reaped_[pid] = exit_code(status);
      return reaped_[pid];
    }
    if (r < 0) return -1;  // not our child or already reaped
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void ProcessGroup::signal(pid_t pid, int signal) { ::kill(pid, signal); }

void ProcessGroup::adopt(pid_t pid) { adopted_.push_back(pid); }

bool ProcessGroup::running(pid_t pid) {
  if (reaped_.count(pid) != 0) return false;
  int status = 0;
  const pid_t r = waitpid(pid, &status, WNOHANG);
  if (r == pid) {
    reaped_[pid] = exit_code(status);
    return false;
  }
  if (r == 0) return true;
  return ::kill(pid, 0) == 0;  // adopted: not our child
}

void ProcessGroup::kill_all(std::chrono::duration<double> grace) {
  const auto live = [&](pid_t pid) { return running(pid); };
  // A child or its group (what it started, even after the child itself has exited).
  const auto child_live = [&](pid_t pid) { return running(pid) || group_alive(pid); };
  for (const pid_t pid : children_) {
    if (group_alive(pid)) ::kill(-pid, SIGTERM);
    if (live(pid)) ::kill(pid, SIGTERM);
  }
  for (const pid_t pid : adopted_) {
    if (live(pid)) ::kill(pid, SIGTERM);
  }
  const auto deadline = std::chrono::steady_clock::now() + grace;
  while (std::chrono::steady_clock::now() < deadline &&
         (std::any_of(children_.begin(), children_.end(), child_live) ||
          std::any_of(adopted_.begin(), adopted_.end(), live))) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (const pid_t pid : children_) {
    if (group_alive(pid)) ::kill(-pid, SIGKILL);  // the group too: whatever the child started
    if (live(pid)) ::kill(pid, SIGKILL);
  }
  for (const pid_t pid : adopted_) {
    if (live(pid)) ::kill(pid, SIGKILL);
  }
  for (const pid_t pid : children_) {
    if (reaped_.count(pid) == 0) {
      int status = 0;
      waitpid(pid, &status, 0);
      reaped_[pid] = exit_code(status);
    }
  }
  children_.clear();
  adopted_.clear();
}

int run_command(const std::vector<std::string>& argv, const std::string& log_path,
                std::chrono::duration<double> timeout, const std::vector<std::string>& env) {
  ProcessGroup group;
  const pid_t pid = group.start(argv, log_path, env);
  const std::optional<int> code = group.wait(pid, timeout);
  return code ? *code : -1;  // the group kills it on timeout
}

}  // namespace tcf::test
