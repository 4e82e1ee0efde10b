#pragma once
// tcf_environment: the static world every process respects. No DDS.
//
//   common/scenario/environment.hpp  the model: Obstacle (CCW polygon, height_m, blocks),
//                         OccupancyGrid (ROS map_server semantics), Environment; read from
//                         the scenario's obstacles: and map: keys (environment_yaml.hpp)
//   common/geometry/polygon.hpp  area, orientation, simple-polygon check, point-in-polygon,
//                         point/segment/polygon distances (the reader uses it too)
//   robot_class.hpp       RobotClass {aerial, radius_m, altitude_m}, robot_class(scenario,
//                         type, altitude), blocks(obstacle|map, class): who is stopped by what
//   inflate.hpp           inflate(polygon, radius): Minkowski offset outline (arcs
//                         circumscribed, so never inside the exact inflation)
//   grid_polygons.hpp     grid_rectangles(grid): occupied cells merged into rectangles
//   edge_index.hpp        uniform bucket grid over edges (the segment tests' accelerator)
//   obstacle_set.hpp      ObstacleSet(environment, class): free(p), clearance_m(p) (signed,
//                         uninflated: the sim's overlap check), segment_free(a, b) (inflated,
//                         exact), polygons_near(p, range) (uninflated CCW: ORCA's lines)
//   visibility_graph.hpp  vertices at the inflated outlines' convex corners, tangent edges
//   free_intervals.hpp    free_intervals(obstacles, a, b): the free parts of a segment (the
//                         raster lines and patrol edges of common/motion/task_path_environment)
//   path_planner.hpp      PathPlanner: plan(from, to) -> waypoints, path_length_m (infinity
//                         when none), snap(p) for ends within a radius of a wall
//   path_cost_table.hpp   PathCostTable(planner, points, threads = 2): all-pairs lengths,
//                         Dijkstra per source on 2 std::threads, thread-count independent
//   environment_validate.hpp  validate_environment(scenario): robots, tasks and task
//                         paths reachable; InputError "file:line: key: reason"
//
// Typical use, once per robot class (the coordinator caches it):
//   const RobotClass ugv = robot_class(scenario, RobotType::kBeta);
//   const PathPlanner planner(scenario.environment, ugv);
//   const PathCostTable costs(planner, places);            // allocation costs
//   const auto path = planner.plan(start, goal);           // the agent's global path
//   planner.obstacles().clearance_m(p) - body_radius_m;    // the sim's overlap check
#include "common/environment/obstacle_set.hpp"
#include "common/environment/path_cost_table.hpp"
#include "common/environment/path_planner.hpp"
#include "common/environment/robot_class.hpp"
