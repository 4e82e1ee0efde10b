#include "robot_agent/agent/path_publisher.hpp"

#include "common/dds/qos.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/topic_names.hpp"

namespace tcf::agent {

PathPublisher::PathPublisher(const dds::Participant& participant, int robot_id)
    : robot_id_(robot_id),
      topic_(participant, topics::kPath),
      writer_(participant, topic_, dds::qos::latched()) {}

bool PathPublisher::update(long long step, int plan_id, int task_id,
                           const motion::GlobalRoute* route) {
  static const std::vector<Eigen::Vector2d> kNone;
  const std::vector<Eigen::Vector2d>& path = route ? route->planned() : kNone;
  if (path == written_) return false;
  written_ = path;
  std::vector<tcf_msg_Point2> points;
  points.reserve(path.size());
  for (const Eigen::Vector2d& p : path) points.push_back({p.x(), p.y()});
  tcf_msg_RobotPath msg{};
  msg.robot_id = robot_id_;
  msg.plan_id = plan_id;
  msg.step = step;
  msg.task_id = route ? task_id : -1;
  msg.revision = ++revision_;
  msg.found = route == nullptr || route->found();
  dds::borrow(msg.waypoints, points);
  writer_.write(msg);
  return true;
}

}  // namespace tcf::agent
