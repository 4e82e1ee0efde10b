// Raw POI detections from a live aerial mission (RB5 replica over DDS) into the report and
// into `tcf plot mission` (thesis Figures 6.3, 6.4): every detection an agent localised
// reaches the coordinator on poi/detections, the fused estimates count exactly the raw
// detections they were made of, and the picture has one dot per detection.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <utility>

#include "common/perception/poi_estimate.hpp"
#include "common/scenario/scenario_io.hpp"
#include "tests/dds_domains.hpp"
#include "tests/integration/harness.hpp"
#include "tests/plot/svg_xml.hpp"

namespace tcf::plot {
namespace {

using nlohmann::json;
namespace svg_test = tcf::plot::test;

TEST(AerialMissionPlot, Rb5RawDetectionsReachTheReportAndThePlot) {
  const std::string out = tcf::test::fresh_dir("plot_rb5_detections");
  const Scenario scenario = load_scenario(tcf::test::scenario_path("rb5-replica"));
  ASSERT_EQ(tcf::test::run_launcher(tcf::test::scenario_path("rb5-replica"), out,
                                    tcf::test::domain::kPlotRb5),
            0)
      << tcf::test::read_text(out + ".launch.log");
  const json report = tcf::test::read_json(out + "/report.json");
  ASSERT_TRUE(report.contains("poi_detections"));
  const json& detections = report["poi_detections"];
  ASSERT_FALSE(detections.empty());

  // Every detection: a UAV of the scenario, a step of the mission, a finite 3-D position;
  // listed by step, then robot.
  std::map<std::pair<int, int>, int> per_robot_tag;
  long long last_step = -1;
  for (const json& d : detections) {
    const int robot = d.at("robot").get<int>();
    const long long step = d.at("step").get<long long>();
    ASSERT_GE(scenario.robot_index(robot), 0) << d;
    EXPECT_TRUE(is_aerial(scenario.robots[scenario.robot_index(robot)].type)) << d;
    EXPECT_GE(step, last_step) << d;
    EXPECT_LE(step, report["steps"].get<long long>()) << d;
    last_step = step;
    ASSERT_EQ(d.at("position").size(), 3u) << d;
    ++per_robot_tag[{robot, d.at("tag_id").get<int>()}];
  }

  // By design: a robot publishes its estimate of a tag once it has min_observations raw
  // detections of it, counting all of them; the coordinator fuses the robots' latest
  // estimates by summing their counts. So a fused POI's observations are exactly the raw
  // detections of its tag by the robots that saw it at least min_observations times.
  const int min_observations = perception::GroupingParams{}.min_observations;
  std::map<int, int> expected;  // tag id -> observations of the fused estimate
  for (const auto& [key, n] : per_robot_tag) {
    if (n >= min_observations) expected[key.second] += n;
  }
  std::map<int, int> fused;
  for (const json& p : report["pois"]) {
    fused[p.at("tag_id").get<int>()] = p.at("observations").get<int>();
  }
  EXPECT_EQ(fused, expected);
  EXPECT_EQ(fused.size(), scenario.pois.size());  // every tag of the replica was estimated

  // The picture: one dot per raw detection, one estimate per fused POI, one cross per tag.
  const std::string svg_path = out + "/mission.svg";
  ASSERT_EQ(
      tcf::test::run_command({TCF_CLI_BIN, "plot", "mission", out + "/report.json", "--scenario",
                              tcf::test::scenario_path("rb5-replica"), "--out", svg_path},
                             out + ".plot.log", std::chrono::seconds(60)),
      0)
      << tcf::test::read_text(out + ".plot.log");
  const auto svg = svg_test::parse_svg(tcf::test::read_text(svg_path));
  ASSERT_EQ(svg.error, tinyxml2::XML_SUCCESS) << svg.error_text;
  EXPECT_EQ(svg_test::find_all(svg, "circle", "poi-detection").size(), detections.size());
  EXPECT_EQ(svg_test::find_all(svg, "circle", "poi-estimate").size(), report["pois"].size());
  EXPECT_EQ(svg_test::find_all(svg, "g", "poi-truth").size(), scenario.pois.size());
}

}  // namespace
}  // namespace tcf::plot
