#include "robot_agent/motion/waypoint_follower.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "common/geometry/transforms.hpp"

namespace tcf::motion {

WaypointFollower::WaypointFollower(TaskPath path, ArrivalTolerance tolerance)
    : path_(std::move(path)), tolerance_(tolerance) {
  if (path_.waypoints.empty()) throw std::invalid_argument("WaypointFollower: empty path");
}

bool WaypointFollower::reached(const Waypoint& w, const RobotState& state) const {
  const Eigen::Vector2d d = w.position_m.head<2>() - state.position_m.head<2>();
  if (d.norm() > tolerance_.position_m) return false;
  if (tolerance_.check_height &&
      std::abs(w.position_m.z() - state.position_m.z()) > tolerance_.height_m) {
    return false;
  }
  if (w.yaw_rad &&
      std::abs(geometry::wrap_angle(*w.yaw_rad - state.yaw_rad)) > tolerance_.yaw_rad) {
    return false;
  }
  return true;
}

bool WaypointFollower::update(const RobotState& state) {
  while (!done_ && reached(path_.waypoints[index_], state)) {
    if (index_ + 1 == path_.waypoints.size()) {
      done_ = true;
    } else {
      ++index_;
    }
  }
  return done_;
}

}  // namespace tcf::motion
