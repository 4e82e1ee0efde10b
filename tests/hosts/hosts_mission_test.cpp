// The lockstep over a lossy network: a mission with every process on its own emulated host,
// 10 % of the UDP datagrams each host sends dropped, gives the trajectory log of the
// loopback run byte for byte; and the launcher leaves no namespace behind.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/dds_domains.hpp"
#include "tests/hosts/hosts_harness.hpp"

namespace tcf::test {
namespace {

class HostsMission : public ::testing::Test {
 protected:
  void TearDown() override { reap_stale_namespaces(); }

  // Trajectory of scenario over loopback (domain_loopback) and over --hosts --loss 10.
  // With dds_loss, also Cyclone's own loss on loopback (--dds-loss 10), no namespace needed.
  void expect_identical(const std::string& scenario, int domain_loopback, int domain_hosts,
                        bool dds_loss = false) {
    const std::string loop = fresh_dir("hosts_" + scenario + "_loopback");
    ASSERT_EQ(run_launcher(scenario_path(scenario), loop, domain_loopback), 0)
        << read_text(loop + ".launch.log");
    if (dds_loss) {
      const std::string lossy_loop = fresh_dir("hosts_" + scenario + "_dds_loss10");
      ASSERT_EQ(run_launcher(scenario_path(scenario), lossy_loop, domain_loopback,
                             {"--dds-loss", "10"}, 60),
                0)
          << read_text(lossy_loop + ".launch.log");
      EXPECT_NE(read_text(lossy_loop + "/dds/sim.xml").find("<XmitLossiness>100<"),
                std::string::npos);
      EXPECT_TRUE(read_text(loop + "/trajectory.jsonl") ==
                  read_text(lossy_loop + "/trajectory.jsonl"))
          << "trajectory with Cyclone's 10 % loss on loopback differs";
    }
    TCF_SKIP_WITHOUT_NETNS();
    const std::string lossy = fresh_dir("hosts_" + scenario + "_loss10");
    const int code =
        run_launcher(scenario_path(scenario), lossy, domain_hosts, {"--hosts", "--loss", "10"}, 90);
    ASSERT_EQ(code, 0) << read_text(lossy + ".launch.log");

    const std::string expected = read_text(loop + "/trajectory.jsonl");
    ASSERT_GT(expected.size(), 1000u);
    EXPECT_TRUE(expected == read_text(lossy + "/trajectory.jsonl"))
        << "trajectory over lossy hosts differs from loopback";
    EXPECT_TRUE(read_json(lossy + "/report.json")["completed"].get<bool>());

    // Each process ran in a namespace of its own, and all of them are gone.
    std::ifstream list(lossy + "/netns");
    std::vector<std::string> made;
    for (std::string name; list >> name;) made.push_back(name);
    const std::size_t robots = read_json(lossy + "/report.json")["robots"].size();
    EXPECT_EQ(made.size(), robots + 3) << "bridge, sim, coordinator and one per robot";
    ASSERT_FALSE(made.empty());
    const std::string prefix = made[0].substr(0, made[0].rfind('-') + 1);
    EXPECT_TRUE(namespaces_with_prefix(prefix).empty()) << prefix << "* left behind";
    EXPECT_NE(read_text(lossy + ".launch.log").find("UDP loss 10 %"), std::string::npos);
  }
};

TEST_F(HostsMission, LockstepHoldsOverLossyHosts6T2R) {
  expect_identical("6T-2R", domain::kHosts6T2RLoopback, domain::kHosts6T2RLossy, /*dds_loss=*/true);
}

TEST_F(HostsMission, LockstepHoldsOverLossyHosts16T3R) {
  expect_identical("16T-3R", domain::kHosts16T3RLoopback, domain::kHosts16T3RLossy);
}

}  // namespace
}  // namespace tcf::test
