// Live POI estimates in the dashboard: an RB5-replica mission (one UAV with a camera,
// six tags) over DDS with the dashboard attached from the start. The dashboard's final POI
// table - fused from the poi/estimates it saw live, not from a replay - equals the
// coordinator's report: the same tags, positions within 1e-6 m, the same observation counts.
#include <gtest/gtest.h>

#include <map>

#include "tests/dashboard/fleet_fixture.hpp"
#include "tests/dds_domains.hpp"

namespace tcf::dash {
namespace {

using nlohmann::json;

TEST(DashboardPoiMission, LivePoiTableOfRb5ReplicaEqualsTheReport) {
  tcf::test::ProcessGroup group;
  const auto run = test::run_watched_mission(group, "rb5-replica", "dashboard_rb5_pois",
                                             tcf::test::domain::kDashboardRb5Pois);
  ASSERT_TRUE(test::watched_run_ok(run));

  const json report = tcf::test::read_json(run.out + "/mission/report.json");
  const json state = tcf::test::read_json(run.out + "/dashboard_state.json");
  ASSERT_EQ(report["pois"].size(), 6u);  // the replica's six tags, all estimated
  std::map<int, const json*> shown;
  for (const json& p : state["pois"]) shown[p.at("tag_id").get<int>()] = &p;
  ASSERT_EQ(shown.size(), report["pois"].size());
  for (const json& r : report["pois"]) {
    const int tag = r.at("tag_id").get<int>();
    ASSERT_TRUE(shown.contains(tag)) << "tag " << tag << " missing from the dashboard";
    const json& d = *shown.at(tag);
    EXPECT_EQ(d.at("observations"), r.at("observations")) << "tag " << tag;
    EXPECT_GE(d.at("observations").get<int>(), 2) << "tag " << tag;
    const json& position = r.at("position");
    EXPECT_NEAR(d.at("x").get<double>(), position[0].get<double>(), 1e-6) << "tag " << tag;
    EXPECT_NEAR(d.at("y").get<double>(), position[1].get<double>(), 1e-6) << "tag " << tag;
    EXPECT_NEAR(d.at("z").get<double>(), position[2].get<double>(), 1e-6) << "tag " << tag;
  }
  // What it saw came live over DDS: the recording holds the estimates it fused.
  EXPECT_GT(tcf::test::mcap_topic_counts(run.out + "/dashboard.mcap")["poi/estimates"], 0);
}

}  // namespace
}  // namespace tcf::dash
