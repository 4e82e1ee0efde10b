#pragma once
// VelocityPublisher (Table 5.2 velocity_publisher): converts v_opt into the control input
// v_in of the robot's kinematic model (quadcopter eq. 4.9-4.16 with the waypoint's height
// and heading; differential drive eq. 4.21-4.25 through the planner) and publishes it on
// r<i>/cmd_vel stamped with the step it answers, with the robot's progress.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "common/dds/participant.hpp"
#include "common/dds/topic.hpp"
#include "common/motion/kinematics.hpp"
#include "common/motion/task_path.hpp"
#include "robot_agent/agent/observation.hpp"
#include "robot_agent/agent/status_task_manager.hpp"

namespace tcf::agent {

class VelocityPublisher {
 public:
  VelocityPublisher(const dds::Participant& participant, int robot_id, RobotType type,
                    const RobotTypeParams& params);

  /// v_in for v_opt; `planner_input` is the planner's own input for ground robots.
  motion::ControlInput to_input(const Observation& observation, const Eigen::Vector2d& v_opt,
                                const std::optional<motion::Waypoint>& target,
                                const motion::ControlInput& planner_input) const;

  /// Publishes the command answering step `step`; `poi_revision`: PoiEstimate samples
  /// written so far (the sim relays it so the coordinator knows when it has them all).
  void publish(long long step, int plan_id, const motion::ControlInput& input,
               const Progress& progress, double usage_m, int poi_revision);
  /// Writes the command compose() made last (a restarted agent's answer to the step it
  /// replayed last: the one of the process that died may not have reached the sim).
  void publish_composed() { writer_.write(msg_); }
  /// The command compose() made last.
  const tcf_msg_VelocityCommand& composed() const { return msg_; }
  /// The same command, not written: for the batch of an agent host. Its task lists borrow
  /// this publisher's storage, valid until the next compose() or publish().
  const tcf_msg_VelocityCommand& compose(long long step, int plan_id,
                                         const motion::ControlInput& input,
                                         const Progress& progress, double usage_m,
                                         int poi_revision);

 private:
  int robot_id_;
  motion::KinematicModel model_;
  motion::KinematicLimits limits_;
  dds::Topic<tcf_msg_VelocityCommand> topic_;
  dds::Writer<tcf_msg_VelocityCommand> writer_;
  std::vector<int32_t> done_, failed_;  // reused per step
  tcf_msg_VelocityCommand msg_{};       // the last composed
};

}  // namespace tcf::agent
