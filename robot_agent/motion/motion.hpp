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
//   linear_program.hpp    ORCA's incremental 2-D LP and 3-D fallback
//   kd_tree.hpp           neighbour search
//   crowd_scenarios.hpp   circle / Table A.17 / Table A.22 crowds and run_crowd()
//
// A robot agent per step: WaypointFollower::update(state) -> target; CrowdPlanner with
// set_state() for every robot in the snapshot, set_goal(own, target.xy),
// compute_velocity(own) -> v_opt; quadcopter_control() / diff_drive_control() (or
// CrowdPlanner::control_input(own) for the ORCA differential-drive adaptation) -> v_in.
#include "common/motion/kinematics.hpp"
#include "common/motion/task_path.hpp"
#include "robot_agent/motion/crowd_planner.hpp"
#include "robot_agent/motion/crowd_scenarios.hpp"
#include "robot_agent/motion/waypoint_follower.hpp"
