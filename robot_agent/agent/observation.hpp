#pragma once
// What an agent knows at step k, taken from the sim's r<i>/truth (the motion-capture feed):
// its own pose and velocity, its neighbours' (kNeighbourhoodRadiusM), the fleet's done and
// failed tasks.
#include <Eigen/Core>
#include <set>
#include <string>
#include <vector>

#include "common/motion/kinematics.hpp"

namespace tcf::agent {

/// Another robot as the snapshot shows it.
struct Neighbour {
  int id = 0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
  double radius_m = 0.3;        ///< inflated radius the planners keep clear, m
  double body_radius_m = 0.16;  ///< physical radius, m
  bool lost = false;
  bool standing = false;  ///< idle, waiting for a prerequisite, or lost: holds its position
};

struct Observation {
  long long step = 0;         ///< k
  double time_s = 0.0;        ///< k * dt
  double dt_s = 0.1;          ///< step length, s
  int plan_id = 0;            ///< plan being executed
  motion::RobotState self;    ///< this robot's pose and velocity, RF_G
  bool self_lost = false;     ///< the sim has given up on this robot
  bool camera_frame = false;  ///< a camera frame of step k was published for this robot
  std::vector<Neighbour> neighbours;
  std::set<int> done_tasks;       ///< tasks reported done by any robot before step k
  std::set<int> failed_tasks;     ///< tasks reported failed (in their plan) before step k
  std::vector<int> newly_done;    ///< what step k's snapshot added to done_tasks (journal)
  std::vector<int> newly_failed;  ///< what it added to failed_tasks
  bool finished = false;          ///< the sim has stopped
  std::string end_reason;
};

}  // namespace tcf::agent
