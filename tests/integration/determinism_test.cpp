// Lockstep determinism: the same mission twice gives byte-identical trajectory logs, also
// while two busy processes load both cores.
#include <gtest/gtest.h>

#include "tests/dds_domains.hpp"
#include "tests/integration/harness.hpp"

namespace tcf::test {
namespace {

std::string run_mission(const std::string& scenario, const std::string& name, int domain) {
  const std::string out = fresh_dir(name);
  const int code = run_launcher(scenario_path(scenario), out, domain);
  EXPECT_EQ(code, 0) << read_text(out + ".launch.log");
  return read_text(out + "/trajectory.jsonl");
}

TEST(Determinism, SameMissionTwiceGivesIdenticalTrajectory) {
  const std::string first = run_mission("11T-2R", "det_11T_a", domain::kDeterminism11T2R);
  const std::string second = run_mission("11T-2R", "det_11T_b", domain::kDeterminism11T2R);
  ASSERT_GT(first.size(), 1000u);
  EXPECT_TRUE(first == second) << "trajectory logs differ";
}

TEST(Determinism, IdenticalWhileBothCoresAreLoaded) {
  const std::string quiet = run_mission("31T-6R50", "det_31T_quiet", domain::kDeterminism31T6R50);
  std::string loaded;
  {
    ProcessGroup load;  // two busy loops, killed by pid when this scope ends
    const std::string log = fresh_dir("det_load") + "/load.log";
    load.start({"/bin/sh", "-c", "while :; do :; done"}, log);
    load.start({"/bin/sh", "-c", "while :; do :; done"}, log);
    loaded = run_mission("31T-6R50", "det_31T_loaded", domain::kDeterminism31T6R50);
  }
  ASSERT_GT(quiet.size(), 1000u);
  EXPECT_TRUE(quiet == loaded) << "trajectory logs differ under load";
}

}  // namespace
}  // namespace tcf::test
