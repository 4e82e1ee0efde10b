// Obstacles and the occupancy map in the plan and mission plots: one polygon per
// obstacle, styled by what it blocks, one per merged map rectangle, all under the paths;
// nothing of it in an open world.
#include <gtest/gtest.h>

#include <string>

#include "common/environment/grid_polygons.hpp"
#include "common/plot/mission_plot.hpp"
#include "common/plot/plan_plot.hpp"
#include "common/scenario/scenario_io.hpp"
#include "tests/plot/svg_xml.hpp"

namespace tcf::plot {
namespace {

Scenario scenario(const std::string& name) {
  return load_scenario(std::string(TCF_SOURCE_DIR) + "/configs/scenarios/" + name + ".yaml");
}

std::string plan_svg(const Scenario& s) {
  PlanPlotInput input;
  input.scenario = &s;
  input.sequences.assign(s.robots.size(), {});
  return plan_plot(input).str();
}

int count_blocks(const std::vector<const tinyxml2::XMLElement*>& elements, const char* blocks) {
  int n = 0;
  for (const auto* e : elements) n += std::string(e->Attribute("data-blocks")) == blocks ? 1 : 0;
  return n;
}

// Document order: the first element of class `a` comes before the first of class `b`.
bool before(const std::string& text, const std::string& a, const std::string& b) {
  const auto at_a = text.find("class=\"" + a + "\"");
  const auto at_b = text.find("class=\"" + b + "\"");
  return at_a != std::string::npos && at_b != std::string::npos && at_a < at_b;
}

TEST(EnvironmentPlot, CampusPlanHasOnePolygonPerObstacleByKind) {
  const Scenario s = scenario("campus");
  ASSERT_EQ(s.environment.obstacles.size(), 7u);
  const std::string text = plan_svg(s);
  const auto svg = test::parse_svg(text);
  ASSERT_EQ(svg.error, tinyxml2::XML_SUCCESS) << svg.error_text;
  const auto obstacles = test::find_all(svg, "polygon", "obstacle");
  ASSERT_EQ(obstacles.size(), s.environment.obstacles.size());
  // 5 buildings (blocks: all is the default), the no-fly plaza, the flower bed.
  EXPECT_EQ(count_blocks(obstacles, "all"), 5);
  EXPECT_EQ(count_blocks(obstacles, "aerial"), 1);
  EXPECT_EQ(count_blocks(obstacles, "ground"), 1);
  // The L-shaped lab keeps its 6 corners; the hall's 8 m roof height is written.
  const std::string lab = obstacles[2]->Attribute("points");
  EXPECT_EQ(std::count(lab.begin(), lab.end(), ','), 6);
  EXPECT_STREQ(obstacles[1]->Attribute("data-height-m"), "8");
  EXPECT_STREQ(obstacles[0]->Attribute("fill"), "#9e9e9e");    // buildings grey
  EXPECT_STREQ(obstacles[5]->Attribute("stroke"), "#d32f2f");  // no-fly zone outlined red
  EXPECT_STREQ(obstacles[6]->Attribute("fill"), "#a5d6a7");    // flower bed green
  EXPECT_TRUE(test::find_all(svg, "polygon", "map-cell").empty());
  EXPECT_TRUE(before(text, "environment", "routes"));
  EXPECT_NE(text.find("no-fly zone (aerial)"), std::string::npos);  // legend row
}

TEST(EnvironmentPlot, WarehouseMapCellsAsMergedRectangles) {
  const Scenario s = scenario("warehouse-shelves");
  ASSERT_TRUE(s.environment.map.has_value());
  const std::size_t rectangles = environment::grid_rectangles(*s.environment.map).size();
  ASSERT_GT(rectangles, 0u);
  const std::string text = plan_svg(s);
  const auto svg = test::parse_svg(text);
  ASSERT_EQ(svg.error, tinyxml2::XML_SUCCESS) << svg.error_text;
  const auto cells = test::find_all(svg, "polygon", "map-cell");
  EXPECT_EQ(cells.size(), rectangles);
  EXPECT_EQ(test::find_all(svg, "polygon", "obstacle").size(), s.environment.obstacles.size());
  for (const auto* cell : cells) EXPECT_STREQ(cell->Attribute("fill"), "#424242");
  EXPECT_TRUE(before(text, "map-cell", "routes"));
}

TEST(EnvironmentPlot, OpenWorldDrawsNoEnvironment) {
  const Scenario s = scenario("6T-2R");
  ASSERT_TRUE(s.environment.empty());
  const std::string text = plan_svg(s);
  EXPECT_EQ(text.find("environment"), std::string::npos);
  EXPECT_EQ(text.find("obstacle"), std::string::npos);
}

TEST(EnvironmentPlot, MissionPlotDrawsTheScenariosObstaclesUnderTheTrajectories) {
  const Scenario s = scenario("campus");
  MissionReport report;
  report.scenario = s.name;
  report.algorithm = "grdgenta";
  MissionPlotInput input;
  input.report = &report;
  input.scenario = &s;
  input.trajectories[0] = {{-30.0, 0.0}, {30.0, 0.0}};
  const std::string text = mission_plot(input).str();
  const auto svg = test::parse_svg(text);
  ASSERT_EQ(svg.error, tinyxml2::XML_SUCCESS) << svg.error_text;
  EXPECT_EQ(test::find_all(svg, "polygon", "obstacle").size(), s.environment.obstacles.size());
  EXPECT_TRUE(before(text, "obstacle", "trajectory"));
  // Without a scenario the report alone has no obstacles to draw.
  input.scenario = nullptr;
  EXPECT_TRUE(
      test::find_all(test::parse_svg(mission_plot(input).str()), "polygon", "obstacle").empty());
}

}  // namespace
}  // namespace tcf::plot
