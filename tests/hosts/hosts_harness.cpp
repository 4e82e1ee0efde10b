#include "tests/hosts/hosts_harness.hpp"

#include <stdio.h>
#include <sys/wait.h>

#include <array>
#include <sstream>

namespace tcf::test {

namespace {
// stdout (and stderr when `with_stderr`) of a shell command.
std::string capture(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return "popen failed: " + command;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) out += buffer.data();
  pclose(pipe);
  return out;
}
}  // namespace

std::string netns_unavailable() {
  const std::string script = source_dir() + "/scripts/lib/netns.sh";
  std::string reason = capture("bash '" + script + "' --check 2>&1");
  while (!reason.empty() && reason.back() == '\n') reason.pop_back();
  if (reason.empty() && shell("bash '" + script + "' --check >/dev/null 2>&1") != 0)
    reason = "netns.sh --check failed";
  return reason;
}

std::vector<std::string> namespaces_with_prefix(const std::string& prefix) {
  std::istringstream list(capture("ip netns list 2>/dev/null"));
  std::vector<std::string> found;
  std::string line;
  while (std::getline(list, line)) {
    const std::string name = line.substr(0, line.find(' '));
    if (name.rfind(prefix, 0) == 0) found.push_back(name);
  }
  return found;
}

void reap_stale_namespaces() {
  shell("bash '" + source_dir() + "/scripts/lib/netns.sh' --reap-stale >/dev/null 2>&1");
}

int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace tcf::test
