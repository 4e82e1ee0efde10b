// Plan plot (Figure 6.2 style): parses as SVG, one route per robot through its tasks in
// sequence order, one marker per task, bad input rejected.
#include "common/plot/plan_plot.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "common/core/error.hpp"
#include "common/scenario/scenario_io.hpp"
#include "coordinator/allocation/allocator.hpp"
#include "tests/plot/svg_xml.hpp"

namespace tcf::plot {
namespace {

Scenario scenario(const std::string& name) {
  return load_scenario(std::string(TCF_SOURCE_DIR) + "/configs/scenarios/" + name + ".yaml");
}

int vertex_count(const char* d) {
  int n = 0;
  for (const char* c = d; *c != '\0'; ++c) n += (*c == 'M' || *c == 'L') ? 1 : 0;
  return n;
}

TEST(PlanPlot, SixTasksTwoRobotsHandSequences) {
  const Scenario s = scenario("6T-2R");
  PlanPlotInput input;
  input.scenario = &s;
  input.sequences = {{4, 1, 3}, {2, 0, 5}};
  input.usage_m = {10.0, 12.0};
  input.title = "6T-2R";
  const std::string text = plan_plot(input).str();
  const auto svg = test::parse_svg(text);
  ASSERT_EQ(svg.error, tinyxml2::XML_SUCCESS) << svg.error_text;
  const auto routes = test::find_all(svg, "path", "route");
  ASSERT_EQ(routes.size(), 2u);
  EXPECT_STREQ(routes[0]->Attribute("data-robot"), "0");
  EXPECT_STREQ(routes[1]->Attribute("data-robot"), "1");
  EXPECT_EQ(vertex_count(routes[0]->Attribute("d")), 4);  // start + 3 tasks
  EXPECT_EQ(vertex_count(routes[1]->Attribute("d")), 4);
  EXPECT_EQ(test::find_all(svg, "", "task").size(), 6u);
  EXPECT_EQ(test::find_all(svg, "polygon", "robot-start").size(), 2u);
  // Every leg here is longer than the 14 px under which arrows are left out.
  EXPECT_EQ(test::find_all(svg, "g", "seq-arrow").size(), 6u);
  // Positions in the sequence are printed: T3 is robot 0's third task.
  EXPECT_NE(text.find(">T3 D #3<"), std::string::npos);
  EXPECT_NE(text.find("u=12.00 m"), std::string::npos);
}

TEST(PlanPlot, UnallocatedTaskIsGreyWithoutRoute) {
  const Scenario s = scenario("6T-2R");
  PlanPlotInput input;
  input.scenario = &s;
  input.sequences = {{4, 1}, {}};
  const auto svg = test::parse_svg(plan_plot(input).str());
  ASSERT_EQ(svg.error, tinyxml2::XML_SUCCESS);
  EXPECT_EQ(test::find_all(svg, "path", "route").size(), 2u);
  int grey = 0;
  for (const auto* e : test::find_all(svg, "", "task")) {
    const char* fill = e->Attribute("fill");
    if (fill == nullptr) fill = e->FirstChildElement()->Attribute("stroke");  // plus: lines
    grey += std::string(fill) == "#888" ? 1 : 0;
  }
  EXPECT_EQ(grey, 4);
}

TEST(PlanPlot, GreedyPlanOf16T3RHasOneRoutePerRobotCoveringEveryTask) {
  const Scenario s = scenario("16T-3R");
  alloc::AllocatorOptions options;
  options.algorithm = alloc::Algorithm::kGrdTA;
  Rng rng(1);
  const auto plan = alloc::allocate(s, options, rng);
  PlanPlotInput input;
  input.scenario = &s;
  int legs = 0;
  for (const auto& r : plan.robots) {
    input.sequences.push_back(r.task_ids);
    legs += static_cast<int>(r.task_ids.size());
  }
  ASSERT_EQ(legs, 16);
  const auto svg = test::parse_svg(plan_plot(input).str());
  ASSERT_EQ(svg.error, tinyxml2::XML_SUCCESS) << svg.error_text;
  const auto routes = test::find_all(svg, "path", "route");
  ASSERT_EQ(routes.size(), 3u);
  int vertices = 0;
  for (const auto* r : routes) vertices += vertex_count(r->Attribute("d"));
  EXPECT_EQ(vertices, 16 + 3);
}

TEST(PlanPlot, RejectsUnknownTaskAndWrongSequenceCount) {
  const Scenario s = scenario("6T-2R");
  PlanPlotInput input;
  input.scenario = &s;
  input.sequences = {{99}, {}};
  EXPECT_THROW(plan_plot(input), InputError);
  input.sequences = {{}};
  EXPECT_THROW(plan_plot(input), InputError);
}

}  // namespace
}  // namespace tcf::plot
