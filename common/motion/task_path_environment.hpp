#pragma once
// Task paths that respect the environment: a raster search covers the free
// part of its area, a patrol that crosses an obstacle goes around it.
//
// Rule: every leg of the free-world path (task_path.hpp) keeps its free parts
// (environment::free_intervals, against the class's inflated obstacles); consecutive parts
// are joined straight when that leg is free, else by the planner's shortest path. So a
// raster keeps the free pieces of its sweep lines, a patrol edge through an obstacle
// detours around it, and a corner inside an obstacle is skipped (the path goes from the last
// free point before it to the first after it). A part the planner cannot reach from the
// previous one is left out. A path with no free part, a patrol none of whose corners is free
// (or within snapping reach of free space, PathPlanner::snap), or the path of a task that is
// not a raster or a patrol, is returned unchanged: validation refuses the first two then
// (environment_validate.hpp).
// Where nothing blocks the path it is the free-world path, bit for bit.
#include "common/environment/path_planner.hpp"
#include "common/motion/task_path.hpp"

namespace tcf::motion {

/// The C or D path `path` around the planner's obstacles (rule above).
TaskPath around_obstacles(const TaskPath& path, const environment::PathPlanner& planner);

/// Same waypoint positions, in the same order (exact comparison).
bool same_points(const TaskPath& a, const TaskPath& b);

/// plan_task_path, then around_obstacles when `planner` is given (nullptr: the free-world
/// path, as the open-world agents and tests use).
TaskPath plan_task_path(const Task& task, RobotType robot_type, const RobotTypeParams& params,
                        const Eigen::Vector3d& robot_position_m,
                        const environment::PathPlanner* planner, const PathOptions& options = {});

/// c_j of the task around the planner's obstacles (what the allocator and the planned usage
/// price): task.cost when around_obstacles leaves the path as it is; else the length of the
/// path around them plus whatever task.cost adds beyond the free-world path's length (the
/// planned usage of coordinator/mission/path_usage.cpp counts the same).
double environment_task_cost(const Task& task, RobotType robot_type, const RobotTypeParams& params,
                             const environment::PathPlanner& planner,
                             const PathOptions& options = {});

}  // namespace tcf::motion
