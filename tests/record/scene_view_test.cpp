// The Foxglove scene (/scene, foxglove.SceneUpdate) of a hand-made environment and path:
// one entity per obstacle (outline at the ground and at its height, its vertical edges, a
// label naming its kind and height), the map's occupied cells as boxes of the merged
// rectangles, each robot's global path as a line that a new path replaces and the end of
// the leg empties; the static world is sent once and then only in full scenes.
#include "dashboard/record/scene_view.hpp"

#include <gtest/gtest.h>

namespace tcf::dash {
namespace {

using nlohmann::json;
using V = Eigen::Vector2d;

Scenario scene_scenario() {
  Scenario scenario;
  scenario.robots.push_back(Robot{2, RobotType::kBeta, Eigen::Vector3d(0, 0, 0), 0.0, 100.0});
  scenario.environment.obstacles.push_back(
      Obstacle{{V(0, 0), V(2, 0), V(2, 1), V(0, 1)}, 6.0, Blocks::kAll, 0});
  scenario.environment.obstacles.push_back(
      Obstacle{{V(4, 0), V(6, 0), V(5, 2)}, std::nullopt, Blocks::kAerial, 0});
  OccupancyGrid grid;
  grid.resolution_m = 0.5;
  grid.origin_m = {10.0, 20.0};
  grid.width_cells = 2;
  grid.height_cells = 2;
  grid.occupied = {1, 1, 0, 1};  // a 1 x 0.5 m run, then a 0.5 m cell above its right half
  scenario.environment.map = grid;
  return scenario;
}

std::map<std::string, json> entities(const std::string& update) {
  std::map<std::string, json> out;
  const json scene = json::parse(update);  // kept: the loop must not run over a temporary's
  for (const json& e : scene.at("entities")) out[e.at("id").get<std::string>()] = e;
  return out;
}

TEST(SceneView, ObstaclesMapCellsAndGlobalPaths) {
  DashboardState state;
  state.set_scenario(scene_scenario());
  state.apply(PathMsg{2, 1, 0, 5, 1, true, {{0, -1}, {3, -1}, {3, 3}}});
  SceneTracker tracker(100);
  const auto first = entities(*tracker.update(state, 0, 0));
  std::string ids;
  for (const auto& [id, e] : first) ids += id + " ";
  ASSERT_EQ(first.count("obstacle/0"), 1u) << ids;
  ASSERT_EQ(first.count("obstacle/1"), 1u);
  ASSERT_EQ(first.count("map"), 1u);
  ASSERT_EQ(first.count("path/2"), 1u);
  // A building: 4 vertical edges, then the ground and roof loops (type 1) at 0 and 6 m.
  const json& building = first.at("obstacle/0");
  ASSERT_EQ(building["lines"].size(), 6u);
  EXPECT_EQ(building["lines"][4]["type"], 1);
  EXPECT_EQ(building["lines"][5]["points"][2], json::parse(R"({"x":2.0,"y":1.0,"z":6.0})"));
  EXPECT_EQ(building["texts"][0]["text"], "obstacle 0: all, 6 m");
  EXPECT_EQ(first.at("obstacle/1")["texts"][0]["text"], "obstacle 1: aerial, unbounded");
  // Map: two boxes, the 1 x 0.5 m run and the cell above its right half, 0.5 m tall.
  const json& cubes = first.at("map")["cubes"];
  ASSERT_EQ(cubes.size(), 2u);
  EXPECT_EQ(cubes[0]["size"], json::parse(R"({"x":1.0,"y":0.5,"z":0.5})"));
  EXPECT_EQ(cubes[0]["pose"]["position"], json::parse(R"({"x":10.5,"y":20.25,"z":0.25})"));
  EXPECT_EQ(cubes[1]["pose"]["position"], json::parse(R"({"x":10.75,"y":20.75,"z":0.25})"));
  // The path: one line through its three points.
  const json& line = first.at("path/2")["lines"];
  ASSERT_EQ(line.size(), 1u);
  EXPECT_EQ(line[0]["points"].size(), 3u);
  EXPECT_EQ(line[0]["points"][1], json::parse(R"({"x":3.0,"y":-1.0,"z":0.0})"));

  // A re-plan: only the path changes (no full scene before step 100).
  state.apply(PathMsg{2, 1, 7, 5, 2, true, {{1, -1}, {3, 3}}});
  const auto second = entities(*tracker.update(state, 7, 700));
  EXPECT_EQ(second.size(), 1u);
  ASSERT_EQ(second.count("path/2"), 1u);
  EXPECT_EQ(second.at("path/2")["lines"][0]["points"].size(), 2u);
  // The leg ended: the path entity is emptied, not left standing.
  state.apply(PathMsg{2, 1, 9, -1, 3, true, {}});
  const auto third = entities(*tracker.update(state, 9, 900));
  ASSERT_EQ(third.count("path/2"), 1u);
  EXPECT_TRUE(third.at("path/2")["lines"].empty());
  // A full scene (100 steps on) repeats the static world.
  state.apply(StateMsg{2, 1, 120, Pose{0.5, 0, 0, 0}, 0.5, false, 5, 0});
  state.apply(PathMsg{2, 1, 120, 6, 4, true, {{0.5, 0}, {3, 3}}});
  const auto full = entities(*tracker.update(state, 120, 12000));
  EXPECT_EQ(full.count("obstacle/0"), 1u);
  EXPECT_EQ(full.count("map"), 1u);
}

}  // namespace
}  // namespace tcf::dash
