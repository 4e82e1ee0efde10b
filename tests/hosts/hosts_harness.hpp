#pragma once
// Pieces of the emulated-hosts tests: whether network namespaces can be made here, which
// namespaces of a launcher exist, a launcher started in the background.
#include <string>
#include <vector>

#include "tests/integration/harness.hpp"

namespace tcf::test {

/// Why `scripts/launch.sh --hosts` cannot run here (not root, no `ip netns`, ...); empty
/// when it can.
std::string netns_unavailable();

/// Namespaces whose name starts with `prefix` ("tcf-<launcher pid>-").
std::vector<std::string> namespaces_with_prefix(const std::string& prefix);

/// Removes the namespaces of launchers that no longer run (scripts/lib/netns.sh --reap-stale).
void reap_stale_namespaces();

/// Runs `command` with /bin/sh; its exit code.
int shell(const std::string& command);

}  // namespace tcf::test

// Skips the test, saying why, where namespaces cannot be made.
#define TCF_SKIP_WITHOUT_NETNS()                                                   \
  do {                                                                             \
    const std::string reason = ::tcf::test::netns_unavailable();                   \
    if (!reason.empty()) GTEST_SKIP() << "emulated hosts unavailable: " << reason; \
  } while (0)
