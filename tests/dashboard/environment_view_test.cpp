// The environment and the global paths in the dashboard's views, from hand-made obstacles,
// map and paths: the environment JSON the web page draws (obstacles by kind with height, map
// cells as merged rectangles with exact corners), the robots' paths in the state, the web
// frames (full and delta) and the map JSON, the recording form of fleet/path, and the
// terminal's character map cell by cell.
#include <gtest/gtest.h>

#include <cmath>

#include "common/core/error.hpp"
#include "dashboard/dds/message_cdr.hpp"
#include "dashboard/dds/recorded_sample.hpp"
#include "dashboard/state/environment_json.hpp"
#include "dashboard/state/message_json.hpp"
#include "dashboard/state/state_json.hpp"
#include "dashboard/state/web_frames.hpp"
#include "dashboard/terminal/terminal_map.hpp"

namespace tcf::dash {
namespace {

using nlohmann::json;
using V = Eigen::Vector2d;

Obstacle square(double x0, double y0, double x1, double y1, Blocks blocks,
                std::optional<double> height_m) {
  return Obstacle{{V(x0, y0), V(x1, y0), V(x1, y1), V(x0, y1)}, height_m, blocks, 0};
}

// A 4 x 3 grid of 0.5 m cells at (10, 20): cells (0..1, rows 0..1) occupied (one 1 x 1 m
// rectangle once merged), and cell (3, row 2) (a 0.5 m square).
OccupancyGrid small_map() {
  OccupancyGrid grid;
  grid.resolution_m = 0.5;
  grid.origin_m = {10.0, 20.0};
  grid.width_cells = 4;
  grid.height_cells = 3;
  grid.occupied = {1, 1, 0, 0,  //
                   1, 1, 0, 0,  //
                   0, 0, 0, 1};
  return grid;
}

Environment campus_like() {
  Environment env;
  env.obstacles.push_back(square(0, 0, 2, 1, Blocks::kAll, 6.0));
  env.obstacles.push_back(Obstacle{{V(4, 0), V(6, 0), V(5, 2)}, std::nullopt, Blocks::kAerial, 0});
  env.map = small_map();
  return env;
}

TEST(EnvironmentJson, ObstaclesByKindAndMapCellsAsMergedRectangles) {
  const json j = environment_json(campus_like());
  ASSERT_EQ(j["obstacles"].size(), 2u);
  EXPECT_EQ(j["obstacles"][0]["blocks"], "all");
  EXPECT_EQ(j["obstacles"][0]["height_m"], 6.0);
  EXPECT_EQ(j["obstacles"][0]["vertices"], json::parse("[[0,0],[2,0],[2,1],[0,1]]"));
  EXPECT_EQ(j["obstacles"][1]["blocks"], "aerial");
  EXPECT_TRUE(j["obstacles"][1]["height_m"].is_null());
  EXPECT_EQ(j["obstacles"][1]["vertices"].size(), 3u);
  // Four occupied cells of the first two rows are one rectangle, the fifth is its own.
  ASSERT_EQ(j["map_cells"].size(), 2u);
  EXPECT_EQ(j["map_cells"][0], json::parse("[10.0, 20.0, 11.0, 21.0]"));
  EXPECT_EQ(j["map_cells"][1], json::parse("[11.5, 21.0, 12.0, 21.5]"));
  EXPECT_EQ(j["bounds"], json::parse(R"({"xmin":0,"xmax":12,"ymin":0,"ymax":21.5})"));
}

TEST(EnvironmentJson, EmptyWorldHasNothingToDraw) {
  const json j = environment_json(Environment{});
  EXPECT_TRUE(j["obstacles"].empty());
  EXPECT_TRUE(j["map_cells"].empty());
  EXPECT_TRUE(j["bounds"].is_null());
}

TEST(EnvironmentJson, AThousandCellMapIsAFewRectangles) {
  // 1000 x 1000 cells with ten full-height shelves of 3 columns: ten rectangles, not 30000.
  OccupancyGrid grid;
  grid.width_cells = grid.height_cells = 1000;
  grid.occupied.assign(1000 * 1000, 0);
  for (int shelf = 0; shelf < 10; ++shelf) {
    for (int row = 0; row < 1000; ++row) {
      for (int c = 0; c < 3; ++c) grid.occupied[row * 1000 + shelf * 100 + c] = 1;
    }
  }
  Environment env;
  env.map = grid;
  const json j = environment_json(env);
  ASSERT_EQ(j["map_cells"].size(), 10u);
  EXPECT_EQ(j["map_cells"][1], json::parse("[5.0, 0.0, 5.15, 50.0]"));
}

PathMsg path(int robot, long long step, std::vector<std::array<double, 2>> points, int task = 4) {
  return PathMsg{robot, 1, step, task, static_cast<int>(step), true, std::move(points)};
}

DashboardState with_robot() {
  DashboardState state;
  Scenario scenario;
  scenario.robots.push_back(Robot{3, RobotType::kBeta, Eigen::Vector3d(0, 0, 0), 0.0, 100.0});
  scenario.environment = campus_like();
  state.set_scenario(scenario);
  return state;
}

TEST(DashboardPaths, StateKeepsTheNewestPathOfEachRobot) {
  DashboardState state = with_robot();
  EXPECT_EQ(state.environment(), campus_like());
  state.apply(path(3, 10, {{0, 0}, {3, 2}, {6, 2}}));
  const RobotEntry& r = state.robots().at(3);
  EXPECT_EQ(r.path, (std::vector<Point2>{{0, 0}, {3, 2}, {6, 2}}));
  EXPECT_EQ(r.path_step, 10);
  EXPECT_EQ(r.path_task, 4);
  state.apply(path(3, 5, {{9, 9}, {8, 8}}));  // an older leg's, arriving late: ignored
  EXPECT_EQ(r.path.size(), 3u);
  state.apply(path(3, 40, {}, -1));  // the leg ended
  EXPECT_TRUE(r.path.empty());
  EXPECT_EQ(r.path_generation, 2);
  // No path found: a note, the straight leg kept as the path.
  PathMsg none = path(3, 50, {{0, 0}, {6, 2}});
  none.found = false;
  const auto notes = state.apply(none);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0], "r3: no global path to T4 at step 50 (drives straight)");
}

TEST(DashboardPaths, ALostRobotFollowsNoPath) {
  DashboardState state = with_robot();
  state.apply(path(3, 10, {{0, 0}, {3, 2}}));
  TruthMsg truth;
  truth.step = 12;
  truth.dt_s = 0.1;
  truth.robots.push_back(RobotTruthMsg{3, "beta", Pose{1, 1, 0, 0}, 0.3, 0.2, true});
  state.apply(truth);
  EXPECT_TRUE(state.robots().at(3).path.empty());
  state.apply(path(3, 11, {{0, 0}, {3, 2}}));  // its latched path, read late
  state.apply(path(3, 13, {{1, 1}, {3, 2}}));
  EXPECT_TRUE(state.robots().at(3).path.empty());
}

TEST(DashboardPaths, WebFramesSendEachPathOnceAndClearIt) {
  DashboardState state = with_robot();
  state.apply(path(3, 10, {{0, 0}, {3, 2}, {6, 2}}));
  WebFrames frames;
  const json full = json::parse(frames.full(state).json);
  EXPECT_EQ(full["paths"], json::parse("[[3, 0, 0, 3, 2, 6, 2]]"));
  // A step without a new path: no "paths" in the delta.
  state.apply(StateMsg{3, 1, 11, Pose{0.1, 0, 0, 0}, 0.1, false, 4, 0});
  const json quiet = json::parse(frames.next(state).json);
  ASSERT_FALSE(quiet["full"].get<bool>());
  EXPECT_FALSE(quiet.contains("paths"));
  // A re-plan replaces the whole path; the leg's end clears it with [id].
  state.apply(path(3, 20, {{1.5, 1}, {6, 2}}));
  const json replanned = json::parse(frames.next(state).json);
  ASSERT_FALSE(replanned["full"].get<bool>());
  EXPECT_EQ(replanned["paths"], json::parse("[[3, 1.5, 1, 6, 2]]"));
  state.apply(path(3, 30, {}, -1));
  EXPECT_EQ(json::parse(frames.next(state).json)["paths"], json::parse("[[3]]"));
}

TEST(DashboardPaths, MapJsonHasEachRobotsPath) {
  DashboardState state = with_robot();
  state.apply(path(3, 10, {{0, 0}, {3, 2}, {60, 2}}));
  const json map = map_json(state);
  ASSERT_EQ(map["robots"].size(), 1u);
  EXPECT_EQ(map["robots"][0]["path"].size(), 3u);
  EXPECT_EQ(map["bounds"]["xmax"], 60.0);  // the path's goal counts in the bounds
}

TEST(DashboardPaths, RecordingRoundTripAndBadWaypoints) {
  const Message m = path(3, 10, {{0, 0}, {3.25, 2}});
  EXPECT_EQ(to_json(m)["kind"], "path");
  // Recorded as the fleet/path sample's CDR and decoded back, as --replay reads it.
  const RawSample raw = raw_sample(m);
  EXPECT_EQ(raw.topic, "fleet/path");
  EXPECT_EQ(raw.step, 10);
  const auto back = decode_recorded("tcf/msg/RobotPath", raw.cdr);
  ASSERT_TRUE(back.has_value());
  const auto& p = std::get<PathMsg>(*back);
  EXPECT_EQ(p.waypoints, std::get<PathMsg>(m).waypoints);
  EXPECT_EQ(p.step, 10);
  const RawSample bad = raw_sample(path(3, 10, {{0, 0}, {std::nan(""), 1}}));
  try {
    decode_recorded("tcf/msg/RobotPath", bad.cdr);
    FAIL() << "a waypoint that is not a number was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("waypoints: not finite"), std::string::npos) << e.what();
  }
}

// Bounds x 0..9, y -0.3..4 (and half a metre round) in 10 x 5 cells: 1 m a column, 2 m a
// row; column c covers x in [c - 0.5, c + 0.5), row r covers y in (4.85 - 2 r, 6.85 - 2 r].
DashboardState terminal_scene() {
  DashboardState state;
  Scenario scenario;
  scenario.robots.push_back(Robot{3, RobotType::kBeta, Eigen::Vector3d(0, 0, 0), 0.0, 100.0});
  scenario.environment.obstacles.push_back(square(5.7, -0.3, 8.3, 2.3, Blocks::kAll, 2.0));
  Task task;
  task.id = 1;
  task.type = TaskType::kA1;
  task.location = Eigen::Vector3d(9, 4, 0);
  scenario.tasks.push_back(task);
  state.set_scenario(scenario);
  state.apply(path(3, 10, {{0, 0}, {0, 4}, {9, 4}}, 1));
  return state;
}

TEST(TerminalMap, ObstaclePathTaskAndRobotInTheirCells) {
  const auto lines = render_map(terminal_scene(), 10, 6);
  ASSERT_EQ(lines.size(), 6u);
  EXPECT_EQ(lines[0], "MAP 1.00 m");  // the header, cut to the width
  EXPECT_EQ(lines[1], "          ");
  EXPECT_EQ(lines[2], ".........o");  // the path along y = 4 to the task at (9, 4)
  EXPECT_EQ(lines[3], ".     ### ");  // the building's cells (x 5.7..8.3, y -0.3..2.3)
  EXPECT_EQ(lines[4], "3     ### ");  // robot 3 at (0, 0)
  EXPECT_EQ(lines[5], "          ");
}

TEST(TerminalMap, KindsHaveTheirCharactersAndMapCellsStayVisible) {
  DashboardState state;
  Scenario scenario;
  scenario.environment = campus_like();
  state.set_scenario(scenario);
  const auto lines = render_map(state, 60, 20);
  std::string all;
  for (std::size_t i = 1; i < lines.size(); ++i) all += lines[i];
  EXPECT_NE(all.find('#'), std::string::npos);  // the building and the map cells
  EXPECT_NE(all.find(':'), std::string::npos);  // the no-fly zone
  EXPECT_EQ(all.find('~'), std::string::npos);  // no ground-only obstacle
  // The 0.5 m map square at x 11.5..12, y 21..21.5 is under a quarter column wide and
  // still drawn: the top-right corner of the scene is a '#'.
  ASSERT_NE(lines[1].rfind('#'), std::string::npos);
  EXPECT_EQ(lines[1].find_last_not_of(' '), lines[1].rfind('#'));
}

TEST(TerminalMap, BesideTheTablesOnlyOnWideScreens) {
  const DashboardState state = terminal_scene();
  const Tables tables = make_tables(state);
  const auto narrow = render_screen_with_map(state, tables, {100, 24});
  EXPECT_EQ(narrow, render_screen(tables, {100, 24}));
  const auto wide = render_screen_with_map(state, tables, {140, 24});
  ASSERT_GE(wide.size(), 24u);
  for (const auto& line : wide) EXPECT_LE(line.size(), 140u) << line;
  EXPECT_EQ(wide[0].substr(81, 4), "MAP ");
  EXPECT_EQ(wide[0].substr(0, 9), "TCF fleet");
}

}  // namespace
}  // namespace tcf::dash
