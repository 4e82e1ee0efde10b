// A 6T-2R mission over DDS with the dashboard attached: the dashboard's final state equals
// the coordinator's report, key by key.
#include <gtest/gtest.h>

#include "tests/dashboard/fleet_fixture.hpp"
#include "tests/dds_domains.hpp"

namespace tcf::dash {
namespace {

using nlohmann::json;

TEST(DashboardMission, FinalStateOf6T2REqualsTheCoordinatorsReport) {
  tcf::test::ProcessGroup group;
  const auto run = test::run_watched_mission(group, "6T-2R", "dashboard_6T-2R",
                                             tcf::test::domain::kDashboardMission);
  ASSERT_TRUE(test::watched_run_ok(run));

  const json report = tcf::test::read_json(run.out + "/mission/report.json");
  const json state = tcf::test::read_json(run.out + "/dashboard_state.json");
  for (const char* key : {"scenario", "algorithm", "completed", "steps", "lost_robots"}) {
    EXPECT_EQ(state[key], report[key]) << key;
  }
  EXPECT_EQ(state["completed"], true);
  EXPECT_DOUBLE_EQ(state["makespan_s"].get<double>(), report["makespan_s"].get<double>());
  EXPECT_DOUBLE_EQ(state["min_separation_m"].get<double>(),
                   report["min_separation_m"].get<double>());

  ASSERT_EQ(state["robots"].size(), report["robots"].size());
  ASSERT_EQ(report["robots"].size(), 2u);
  for (std::size_t i = 0; i < report["robots"].size(); ++i) {
    const json& r = report["robots"][i];
    const json& d = state["robots"][i];
    for (const char* key : {"id", "type", "sequence", "tasks_done"}) {
      EXPECT_EQ(d[key], r[key]) << "robot " << i << " " << key;
    }
    EXPECT_DOUBLE_EQ(d["planned_usage"].get<double>(), r["planned_usage"].get<double>());
    EXPECT_DOUBLE_EQ(d["actual_usage"].get<double>(), r["actual_usage"].get<double>());
  }
  ASSERT_EQ(state["tasks"].size(), report["tasks"].size());
  ASSERT_EQ(report["tasks"].size(), 6u);
  for (std::size_t i = 0; i < report["tasks"].size(); ++i) {
    for (const char* key : {"id", "robot", "state", "start_step", "finish_step"}) {
      EXPECT_EQ(state["tasks"][i][key], report["tasks"][i][key]) << "task " << i << " " << key;
    }
  }
  // The recording replays to the same final state without DDS.
  const std::string replayed = run.out + "/replayed_state.json";
  ASSERT_EQ(tcf::test::run_command(
                {test::dashboard_bin(), "--replay", run.out + "/dashboard.mcap", "--replay-speed",
                 "0", "--exit-when-done", "--quiet", "--state-out", replayed},
                run.out + ".replay.log", std::chrono::seconds(60)),
            0);
  EXPECT_EQ(tcf::test::read_json(replayed), state);
}

}  // namespace
}  // namespace tcf::dash
