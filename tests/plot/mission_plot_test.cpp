// Mission plot (Fig. 6.3 / 6.4 style) and the readers of report.json and trajectory.jsonl.
#include "common/plot/mission_plot.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "common/core/error.hpp"
#include "common/plot/markers.hpp"
#include "common/plot/mission_data.hpp"
#include "tests/plot/svg_xml.hpp"

namespace tcf::plot {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("plot_mission_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return (path / name).string();
  }
};

constexpr const char* kReport = R"({
  "scenario": "fixture", "algorithm": "grdta", "completed": true, "steps": 30,
  "makespan_s": 3.0, "min_separation_m": 1.5, "lost_robots": [],
  "robots": [
    {"id": 0, "type": "rho", "sequence": [0], "planned_usage": 10.0, "actual_usage": 5.0,
     "tasks_done": 1},
    {"id": 1, "type": "beta", "sequence": [1], "planned_usage": 4.0, "actual_usage": 4.0,
     "tasks_done": 1}],
  "tasks": [{"id": 0, "robot": 0, "state": "done", "start_step": 1, "finish_step": 10},
            {"id": 1, "robot": 1, "state": "done", "start_step": 2, "finish_step": 30}],
  "pois": [{"id": 0, "tag_id": 7, "position": [1.1, 2.0, 0.0], "observations": 12}]
})";

constexpr const char* kTrajectory =
    R"({"step":0,"t":0,"robots":[{"id":0,"x":0,"y":0},{"id":1,"x":5,"y":0}]}
{"step":1,"t":0.1,"robots":[{"id":0,"x":0.001,"y":0},{"id":1,"x":5,"y":0.5}]}
{"step":2,"t":0.2,"robots":[{"id":0,"x":1,"y":0},{"id":1,"x":5,"y":1}]}
)";

Scenario fixture_scenario() {
  Scenario s;
  s.name = "fixture";
  s.robots = {{0, RobotType::kRho, {0, 0, 0}, 0.0, 10.0},
              {1, RobotType::kBeta, {5, 0, 0}, 0.0, 10.0}};
  Task a;
  a.id = 0;
  a.type = TaskType::kC;
  a.location = {1, 0, 0};
  Task b;
  b.id = 1;
  b.type = TaskType::kF;
  b.location = {5, 1, 0};
  s.tasks = {a, b};
  s.pois.push_back({0, 7, Eigen::Vector3d(1.0, 2.0, 0.0), 0.5, 0.0});
  return s;
}

TEST(MissionData, ReadsReportAndDecimatesTrajectory) {
  const TempDir dir;
  const MissionReport r = read_mission_report(dir.write("report.json", kReport));
  EXPECT_EQ(r.scenario, "fixture");
  ASSERT_EQ(r.robots.size(), 2u);
  EXPECT_DOUBLE_EQ(r.robots[0].planned_usage_m, 10.0);
  EXPECT_EQ(r.tasks[1].finish_step, 30);
  ASSERT_EQ(r.pois.size(), 1u);
  EXPECT_EQ(r.pois[0].tag_id, 7);
  const auto t = read_trajectory(dir.write("trajectory.jsonl", kTrajectory), 0.01);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.at(0).size(), 2u);  // the 1 mm step is dropped
  EXPECT_EQ(t.at(1).size(), 3u);
}

TEST(MissionData, BadFilesNameFileLineAndKey) {
  const TempDir dir;
  try {
    read_mission_report(dir.write("r.json", R"({"scenario": "x", "completed": true})"));
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir.path / "r.json").string() + ": steps: missing");
  }
  try {
    read_trajectory(dir.write("t.jsonl", "{\"robots\":[]}\n{\"robots\":[{\"id\":0,\"x\":1}]}\n"));
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir.path / "t.jsonl").string() + ":2: y: missing");
  }
}

TEST(MissionPlot, OnePathPerRobotUsageBarsAndPoiError) {
  const TempDir dir;
  const MissionReport report = read_mission_report(dir.write("report.json", kReport));
  const Scenario scenario = fixture_scenario();
  MissionPlotInput input;
  input.report = &report;
  input.scenario = &scenario;
  input.trajectories = read_trajectory(dir.write("trajectory.jsonl", kTrajectory));
  const auto svg = test::parse_svg(mission_plot(input).str());
  ASSERT_EQ(svg.error, tinyxml2::XML_SUCCESS) << svg.error_text;
  const auto paths = test::find_all(svg, "path", "trajectory");
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_STREQ(paths[0]->Attribute("data-robot"), "0");
  const auto bars = test::find_all(svg, "rect", "usage-bar");
  ASSERT_EQ(bars.size(), 4u);  // planned and actual for 2 robots
  // r0 actual (5 m) is half as tall as r0 planned (10 m).
  EXPECT_NEAR(bars[1]->DoubleAttribute("height"), 0.5 * bars[0]->DoubleAttribute("height"), 0.02);
  EXPECT_STREQ(bars[0]->Attribute("data-series"), "planned");
  EXPECT_EQ(test::find_all(svg, "", "task").size(), 2u);
  EXPECT_EQ(test::find_all(svg, "circle", "poi-estimate").size(), 1u);
  EXPECT_EQ(test::find_all(svg, "g", "poi-truth").size(), 1u);
  // Planar error of tag 7: |(1.1, 2) - (1, 2)| = 0.1 m, printed over its bar.
  const auto errors = test::find_all(svg, "rect", "poi-error");
  ASSERT_EQ(errors.size(), 1u);
  const auto* label = errors[0]->NextSiblingElement("text");
  ASSERT_NE(label, nullptr);
  EXPECT_STREQ(label->GetText(), "0.1");
}

TEST(MissionPlot, WithoutScenarioOrTrajectoryStillValid) {
  const TempDir dir;
  const MissionReport report = read_mission_report(dir.write("report.json", kReport));
  MissionPlotInput input;
  input.report = &report;
  const auto svg = test::parse_svg(mission_plot(input).str());
  ASSERT_EQ(svg.error, tinyxml2::XML_SUCCESS) << svg.error_text;
  EXPECT_EQ(test::find_all(svg, "path", "trajectory").size(), 0u);
  EXPECT_EQ(test::find_all(svg, "rect", "usage-bar").size(), 4u);
}

// Raw detections of tag 7 by both robots: 3 of r0, 2 of r1 (the filtered estimate above
// counts 12 observations; the plot draws what the list holds, one dot each).
constexpr const char* kDetections = R"(,
  "poi_detections": [
    {"robot": 0, "step": 3, "tag_id": 7, "position": [1.05, 2.01, 0.0]},
    {"robot": 0, "step": 4, "tag_id": 7, "position": [1.12, 1.98, 0.0]},
    {"robot": 1, "step": 4, "tag_id": 7, "position": [1.09, 2.03, 0.0]},
    {"robot": 0, "step": 5, "tag_id": 7, "position": [1.15, 2.02]},
    {"robot": 1, "step": 6, "tag_id": 7, "position": [0.9, 1.9, 0.1]}]
})";

std::string report_with_detections() {
  std::string text = kReport;
  text.erase(text.rfind('}'));
  return text + kDetections;
}

TEST(MissionData, ReadsRawDetections) {
  const TempDir dir;
  const MissionReport r = read_mission_report(dir.write("report.json", report_with_detections()));
  ASSERT_EQ(r.poi_detections.size(), 5u);
  EXPECT_EQ(r.poi_detections[2].robot, 1);
  EXPECT_EQ(r.poi_detections[2].step, 4);
  EXPECT_EQ(r.poi_detections[2].tag_id, 7);
  EXPECT_DOUBLE_EQ(r.poi_detections[4].position.z(), 0.1);
  EXPECT_DOUBLE_EQ(r.poi_detections[3].position.z(), 0.0);  // [x, y] allowed
  try {
    std::string bad = kReport;
    bad.erase(bad.rfind('}'));
    read_mission_report(dir.write("bad.json", bad + R"(, "poi_detections": [{"robot": 0}]})"));
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir.path / "bad.json").string() + ": poi_detections[0]: position: missing");
  }
}

TEST(MissionPlot, OneDotPerRawDetectionInTheRobotsColour) {
  const TempDir dir;
  const MissionReport report =
      read_mission_report(dir.write("report.json", report_with_detections()));
  const Scenario scenario = fixture_scenario();
  MissionPlotInput input;
  input.report = &report;
  input.scenario = &scenario;
  const auto svg = test::parse_svg(mission_plot(input).str());
  ASSERT_EQ(svg.error, tinyxml2::XML_SUCCESS) << svg.error_text;
  const auto dots = test::find_all(svg, "circle", "poi-detection");
  ASSERT_EQ(dots.size(), report.poi_detections.size());
  int of_r0 = 0;
  for (const auto* dot : dots) {
    const int robot = dot->IntAttribute("data-robot", -1);
    EXPECT_STREQ(dot->Attribute("fill"), robot_colour(robot).c_str());  // report order 0, 1
    EXPECT_STREQ(dot->Attribute("data-tag"), "7");
    of_r0 += robot == 0 ? 1 : 0;
  }
  EXPECT_EQ(of_r0, 3);
  EXPECT_EQ(test::find_all(svg, "circle", "poi-estimate").size(), 1u);
  EXPECT_EQ(test::find_all(svg, "g", "poi-truth").size(), 1u);
  // Legend rows for the truth, the filtered estimate and each robot's raw detections.
  std::vector<std::string> legend;
  for (const auto* text : test::find_all(svg, "text", "")) {
    if (text->GetText() != nullptr) legend.emplace_back(text->GetText());
  }
  const auto has = [&](const std::string& prefix) {
    return std::any_of(legend.begin(), legend.end(),
                       [&](const std::string& t) { return t.rfind(prefix, 0) == 0; });
  };
  EXPECT_TRUE(has("POI ground truth"));
  EXPECT_TRUE(has("POI estimate (filtered)"));
  EXPECT_TRUE(has("r0 raw detections (3)"));
  EXPECT_TRUE(has("r1 raw detections (2)"));
}

TEST(MissionPlot, GroundTruthGivenApartFromTheScenario) {
  const TempDir dir;
  const MissionReport report =
      read_mission_report(dir.write("report.json", report_with_detections()));
  const std::vector<Poi> truth = {{0, 7, Eigen::Vector3d(1.0, 2.0, 0.0), 0.5, 0.0},
                                  {1, 8, Eigen::Vector3d(3.0, 2.0, 0.0), 0.5, 0.0}};
  MissionPlotInput input;
  input.report = &report;
  input.ground_truth = &truth;
  const auto svg = test::parse_svg(mission_plot(input).str());
  ASSERT_EQ(svg.error, tinyxml2::XML_SUCCESS) << svg.error_text;
  EXPECT_EQ(test::find_all(svg, "g", "poi-truth").size(), 2u);
  EXPECT_EQ(test::find_all(svg, "rect", "poi-error").size(), 1u);  // only tag 7 was estimated
}

}  // namespace
}  // namespace tcf::plot
