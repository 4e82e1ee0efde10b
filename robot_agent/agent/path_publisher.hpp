#pragma once
// Publishes the global path the robot follows (fleet/path, RobotPath) for the dashboard:
// once when a travel leg begins, again when the robot re-plans, and an empty path when the
// leg ends. Written after the step's decisions, from what they left in the route; nothing
// of the lockstep reads the topic, so publishing cannot change a trajectory.
#include <Eigen/Core>
#include <vector>

#include "common/dds/participant.hpp"
#include "common/dds/topic.hpp"
#include "robot_agent/motion/global_route.hpp"

namespace tcf::agent {

class PathPublisher {
 public:
  /// Writer on fleet/path with the latched preset (reliable, transient-local, keep last 1
  /// per robot), so a dashboard that joins late still gets each robot's current path.
  PathPublisher(const dds::Participant& participant, int robot_id);

  /// After step `step` was decided: writes when `route` (nullptr: no travel leg) holds a
  /// different planned path than the one written last. `task_id`: the leg's task, -1 home.
  /// Returns whether it wrote.
  bool update(long long step, int plan_id, int task_id, const motion::GlobalRoute* route);

  /// While muted, update() keeps what it would write without writing it (a journal replay);
  /// unmuting writes the current path once when there is one (the new writer's latched
  /// sample for the dashboard).
  void set_muted(bool muted);

  /// Paths written so far (the revision of the last one).
  int revision() const { return revision_; }

 private:
  int robot_id_;
  dds::Topic<tcf_msg_RobotPath> topic_;
  dds::Writer<tcf_msg_RobotPath> writer_;
  std::vector<Eigen::Vector2d> written_;  // the path written last, empty: none or no leg
  int revision_ = 0;
  bool muted_ = false;
  tcf_msg_RobotPath last_{};                 // the last path update() decided on
  std::vector<tcf_msg_Point2> last_points_;  // its points
};

}  // namespace tcf::agent
