// What the emulated hosts leave behind when things go wrong: a launcher killed with SIGKILL
// (its watchdog removes every namespace), a robot cut off the network (reported lost), no
// root (exit 2 with the reason), a kernel without netem (said clearly).
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "tests/dds_domains.hpp"
#include "tests/hosts/hosts_harness.hpp"

namespace tcf::test {
namespace {

using namespace std::chrono_literals;

bool wait_until_gone(const std::string& prefix, std::chrono::seconds bound) {
  const auto deadline = std::chrono::steady_clock::now() + bound;
  while (!namespaces_with_prefix(prefix).empty()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(100ms);
  }
  return true;
}

// Running, not merely a zombie waiting for its new parent (here pid 1) to reap it.
bool running(pid_t pid) {
  if (::kill(pid, 0) != 0) return false;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string pid_field, comm, state;
  stat >> pid_field >> comm >> state;  // comm holds no space: our executables' names
  return stat && state != "Z";
}

class HostsCleanup : public ::testing::Test {
 protected:
  void TearDown() override { reap_stale_namespaces(); }
};

TEST_F(HostsCleanup, SigkillOfTheLauncherLeavesNoNamespace) {
  TCF_SKIP_WITHOUT_NETNS();
  const std::string out = fresh_dir("hosts_sigkill");
  ProcessGroup group;
  const pid_t launcher =
      group.start(launcher_argv("31T-6R50", out, domain::kHostsSigkill, {"--hosts"}),
                  out + ".launch.log", {dds_env()});
  const std::string prefix = fmt::format("tcf-{}-", launcher);
  ASSERT_TRUE(wait_for_steps(out, 100, 60.0)) << read_text(out + ".launch.log");
  const std::map<std::string, pid_t> pids = read_pids(out);
  for (const auto& [label, pid] : pids) group.adopt(pid);
  ASSERT_EQ(namespaces_with_prefix(prefix).size(), 9u) << "bridge, sim, coordinator, 6 robots";

  group.signal(launcher, SIGKILL);  // no trap runs: the watchdog must clean up
  const std::optional<int> code = group.wait(launcher, 10s);
  ASSERT_TRUE(code.has_value());
  ASSERT_EQ(*code, 128 + SIGKILL) << "the launcher ended before the kill";
  EXPECT_TRUE(wait_until_gone(prefix, 20s)) << prefix << "* still there 20 s after SIGKILL";
  for (const auto& [label, pid] : pids) {
    EXPECT_FALSE(running(pid)) << label << " (pid " << pid << ") outlived its launcher";
  }
  EXPECT_NE(read_text(out + "/logs/netns-watchdog.log").find("removing " + prefix),
            std::string::npos);
}

TEST_F(HostsCleanup, PartitionedRobotIsReportedLost) {
  TCF_SKIP_WITHOUT_NETNS();
  const std::string out = fresh_dir("hosts_partition");
  ProcessGroup group;
  const pid_t launcher = group.start(
      launcher_argv("31T-6R50", out, domain::kHostsPartition, {"--hosts", "--step-timeout-s", "2"}),
      out + ".launch.log", {dds_env()});
  const std::string prefix = fmt::format("tcf-{}-", launcher);
  ASSERT_TRUE(wait_for_steps(out, 400, 60.0)) << read_text(out + ".launch.log");
  for (const auto& [label, pid] : read_pids(out)) group.adopt(pid);
  // r1's cable is pulled on the bridge side and stays out for the rest of the mission,
  // longer than the 5 s liveliness lease of fleet/state and the 2 s step timeout.
  ASSERT_EQ(shell(fmt::format("ip -n {}br link set v-r1 down", prefix)), 0);

  const std::optional<int> code = group.wait(launcher, 60s);
  ASSERT_TRUE(code.has_value()) << "launcher did not end within 60 s of the partition";
  EXPECT_TRUE(*code == 0 || *code == 1) << "exit " << *code;
  const nlohmann::json report = read_json(out + "/report.json");
  ASSERT_EQ(report["lost_robots"], nlohmann::json::array({1})) << report.dump();
  // Lost by its lockstep silence or its ended liveliness, whichever the sim heard first.
  EXPECT_NE(read_text(out + "/logs/sim.log").find("robot 1 lost at step"), std::string::npos);
  EXPECT_TRUE(namespaces_with_prefix(prefix).empty()) << prefix << "* left behind";
}

TEST_F(HostsCleanup, WithoutRootTheLauncherExits2AndSaysWhy) {
  if (::access("/usr/bin/setpriv", X_OK) != 0) GTEST_SKIP() << "setpriv (util-linux) missing";
  // An output folder an unprivileged user may write.
  const std::string out = fresh_dir("hosts_noroot");
  std::filesystem::permissions(out, std::filesystem::perms::all);
  std::vector<std::string> argv = {"/usr/bin/setpriv", "--reuid=65534", "--regid=65534",
                                   "--clear-groups"};
  // A checkout under a private home folder is out of an unprivileged user's reach.
  std::vector<std::string> probe = argv;
  probe.insert(probe.end(),
               {"/bin/sh", "-c",
                "test -r '" + source_dir() + "/scripts/launch.sh' && test -r '" +
                    scenario_path("6T-2R") + "' && test -x '" + bin_dir() + "/coordinator'"});
  if (run_command(probe, out + "/probe.log", 10s) != 0) {
    GTEST_SKIP() << "user 65534 cannot read this checkout, so it cannot run the launcher";
  }
  const std::vector<std::string> launch =
      launcher_argv("6T-2R", out + "/run", domain::kHostsWithoutRoot, {"--hosts"});
  argv.insert(argv.end(), launch.begin(), launch.end());
  const int code = run_command(argv, out + "/launch.log", 30s, {dds_env()});
  const std::string log = read_text(out + "/launch.log");
  EXPECT_EQ(code, 2) << log;
  EXPECT_NE(log.find("--hosts needs root"), std::string::npos) << log;
}

TEST_F(HostsCleanup, NetemRunsOrSaysTheKernelLacksIt) {
  TCF_SKIP_WITHOUT_NETNS();
  const std::string out = fresh_dir("hosts_netem");
  const int code = run_launcher(scenario_path("6T-2R"), out, domain::kHostsNetem,
                                {"--hosts", "--netem", "delay 2ms 1ms"}, 60);
  const std::string log = read_text(out + ".launch.log");
  if (code == 0) {
    EXPECT_NE(log.find("netem delay 2ms 1ms"), std::string::npos) << log;
  } else {
    EXPECT_EQ(code, 2) << log;
    EXPECT_NE(log.find("this kernel has no netem qdisc"), std::string::npos) << log;
  }
  std::ifstream list(out + "/netns");
  for (std::string name; list >> name;) {
    EXPECT_TRUE(namespaces_with_prefix(name).empty()) << name << " left behind";
  }
}

}  // namespace
}  // namespace tcf::test
