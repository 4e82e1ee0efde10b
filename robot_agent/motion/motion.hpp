#pragma once
// tcf_motion: how a robot moves (thesis Chapter 4, Appendix A3). No DDS.
//
//   common/motion/kinematics.hpp  RobotState, ControlInput, control laws eq. 4.9-4.25,
//                         integrate() (forward Euler of eq. 4.8 / 4.20 / A.21; the sim uses
//                         it too, so it lives in common/)
//   common/motion/task_path.hpp  task paths of Section 4.2 (B pose, C raster, D patrol,
//                         go-to-goal) and task_cost(): the allocator's c_j from the same
//                         generator (the coordinator and the dashboard use it too)
//   waypoint_follower.hpp follows a TaskPath with arrival tolerances, reports done
//   crowd_planner.hpp     CrowdPlanner facade: RVO (Appendix A3) or ORCA per agent, two-phase
//                         step from one snapshot, optional worker threads
//   rvo.hpp               the thesis's sampled RVO (eq. A.4-A.20)
//   orca.hpp              ORCA half-planes and the one-step separation barrier
//   obstacle_set.hpp      static polygons as RVO2 keeps them (vertex rings, edge partition),
//                         neighbour edges and visibility queries
//   orca_obstacle.hpp     RVO2's obstacle half-planes (hard, before the agents' ones)
//   roadmap.hpp           RVO2's Roadmap example planning: visibility graph + Dijkstra
//   linear_program.hpp    ORCA's incremental 2-D LP and 3-D fallback
//   kd_tree.hpp           neighbour search
//   global_route.hpp      GlobalRoute: a travel leg's global path (environment PathPlanner),
//                         corners handed out as targets, re-planned when pushed off it
//   crowd_scenarios.hpp   circle / Table A.17 / Table A.22 crowds and run_crowd()
//   rvo2_examples.hpp     RVO2's Blocks and Roadmap examples as crowd scenarios
//
// A robot agent per step: WaypointFollower::update(state) -> target; CrowdPlanner with
// set_state() for every robot in the snapshot, set_goal(own, target.xy),
// compute_velocity(own) -> v_opt; quadcopter_control() / diff_drive_control() (or
// CrowdPlanner::control_input(own) for the ORCA differential-drive adaptation) -> v_in.
// Obstacles: add_obstacle() every polygon of the site once and process_obstacles() (5 ms for
// 100 polygons), or each step set_obstacles(the polygons near the robot) before
// compute_velocity(own): the same velocity when the set holds every polygon within
// time_horizon_obst_s * max_speed_mps + radius_m of it.
#include "common/motion/kinematics.hpp"
#include "common/motion/task_path.hpp"
#include "robot_agent/motion/crowd_planner.hpp"
#include "robot_agent/motion/crowd_scenarios.hpp"
#include "robot_agent/motion/waypoint_follower.hpp"
