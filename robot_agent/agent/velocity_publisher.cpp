#include "robot_agent/agent/velocity_publisher.hpp"

#include "common/dds/qos.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/topic_names.hpp"

namespace tcf::agent {

VelocityPublisher::VelocityPublisher(const dds::Participant& participant, int robot_id,
                                     RobotType type, const RobotTypeParams& params)
    : robot_id_(robot_id),
      model_(motion::model_for(type)),
      limits_(motion::limits_from(params)),
      topic_(participant, topics::cmd_vel(robot_id)),
      writer_(participant, topic_, dds::qos::lockstep()) {}

motion::ControlInput VelocityPublisher::to_input(const Observation& observation,
                                                 const Eigen::Vector2d& v_opt,
                                                 const std::optional<motion::Waypoint>& target,
                                                 const motion::ControlInput& planner_input) const {
  motion::ControlInput input;
  if (model_ == motion::KinematicModel::kQuadcopter) {
    // Hold the current height while waiting or idle; the waypoint's height and heading else.
    const double goal_z = target ? target->position_m.z() : observation.self.position_m.z();
    const std::optional<double> goal_yaw = target ? target->yaw_rad : std::nullopt;
    input = motion::quadcopter_control(observation.self, v_opt, goal_z, goal_yaw, limits_);
  } else {
    input = planner_input;
  }
  return motion::clamp_input(model_, input, limits_);
}

void VelocityPublisher::publish(long long step, int plan_id, const motion::ControlInput& input,
                                const Progress& progress, double usage_m, int poi_revision) {
  writer_.write(compose(step, plan_id, input, progress, usage_m, poi_revision));
}

const tcf_msg_VelocityCommand& VelocityPublisher::compose(long long step, int plan_id,
                                                          const motion::ControlInput& input,
                                                          const Progress& progress, double usage_m,
                                                          int poi_revision) {
  done_.assign(progress.done_tasks.begin(), progress.done_tasks.end());
  failed_.assign(progress.failed_tasks.begin(), progress.failed_tasks.end());
  tcf_msg_VelocityCommand& msg = msg_;
  msg = tcf_msg_VelocityCommand{};
  msg.robot_id = robot_id_;
  msg.step = step;
  msg.plan_id = plan_id;
  msg.v_forward_mps = input.forward_mps;
  msg.v_left_mps = input.lateral_mps;
  msg.v_up_mps = input.vertical_mps;
  msg.yaw_rate_radps = input.yaw_rate_radps;
  msg.task_id = progress.task_id;
  msg.phase = progress.phase;
  msg.usage_m = usage_m;
  dds::borrow(msg.done_tasks, done_);
  dds::borrow(msg.failed_tasks, failed_);
  msg.sequence_complete = progress.sequence_complete;
  msg.poi_revision = poi_revision;
  return msg;
}

}  // namespace tcf::agent
