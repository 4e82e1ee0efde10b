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
  last_points_.clear();
  for (const Eigen::Vector2d& p : path) last_points_.push_back({p.x(), p.y()});
  last_ = tcf_msg_RobotPath{};
  last_.robot_id = robot_id_;
  last_.plan_id = plan_id;
  last_.step = step;
  last_.task_id = route ? task_id : -1;
  last_.revision = ++revision_;
  last_.found = route == nullptr || route->found();
  dds::borrow(last_.waypoints, last_points_);
  if (!muted_) writer_.write(last_);
  return true;
}

void PathPublisher::set_muted(bool muted) {
  const bool unmuted = muted_ && !muted;
  muted_ = muted;
  if (unmuted && revision_ > 0) writer_.write(last_);
}

}  // namespace tcf::agent
