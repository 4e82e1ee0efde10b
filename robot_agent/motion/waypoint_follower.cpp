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

namespace {
// `w` lies under a standing robot (in the plane and in height) and `state` touches it.
bool covered_next_to(const Waypoint& w, const RobotState& state, const StandingRobot& s,
                     double margin_m) {
  const Eigen::Vector2d p = s.position_m.head<2>();
  return (w.position_m.head<2>() - p).norm() < s.reach_m &&
         std::abs(w.position_m.z() - s.position_m.z()) < s.reach_m &&
         (state.position_m.head<2>() - p).norm() <= s.reach_m + margin_m;
}
}  // namespace

bool WaypointFollower::reached(const Waypoint& w, const RobotState& state,
                               std::span<const StandingRobot> standing) const {
  for (const StandingRobot& s : standing) {
    if (covered_next_to(w, state, s, tolerance_.blocked_margin_m)) return true;
  }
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

bool WaypointFollower::at_target(const RobotState& state,
                                 std::span<const StandingRobot> standing) const {
  return (accepted_ && watched_ == index_) || reached(target(), state, standing);
}

bool WaypointFollower::standing_obstacle(const Waypoint& w, const RobotState& state,
                                         std::span<const StandingRobot> standing) const {
  const double m = tolerance_.stall_margin_m;
  for (const StandingRobot& s : standing) {
    const Eigen::Vector2d p = s.position_m.head<2>();
    if ((w.position_m.head<2>() - p).norm() < s.reach_m + m &&
        std::abs(w.position_m.z() - s.position_m.z()) < s.reach_m &&
        (best_m_ <= m || (state.position_m.head<2>() - p).norm() <= s.reach_m + m)) {
      return true;
    }
  }
  return false;
}

bool WaypointFollower::watch_progress(const RobotState& state,
                                      std::span<const StandingRobot> standing, double dt_s) {
  if (done_) return false;
  if (watched_ != index_) {
    watched_ = index_;
    best_m_ = -1.0;
    accepted_ = false;
  }
  // In 3-D for aerial robots: a UAV climbing to a waypoint above it is making progress.
  const Eigen::Vector3d d = target().position_m - state.position_m;
  const double dist_m = tolerance_.check_height ? d.norm() : d.head<2>().norm();
  if (best_m_ < 0.0 || dist_m < best_m_ - tolerance_.progress_m) {
    best_m_ = dist_m;
    since_progress_s_ = 0.0;
    return false;
  }
  since_progress_s_ += dt_s;
  if (since_progress_s_ < tolerance_.stall_s) return false;
  ++no_progress_events_;
  since_progress_s_ = 0.0;
  accepted_ = standing_obstacle(target(), state, standing);
  return true;
}

bool WaypointFollower::update(const RobotState& state, std::span<const StandingRobot> standing) {
  while (!done_ && at_target(state, standing)) {
    if (index_ + 1 == path_.waypoints.size()) {
      done_ = true;
    } else {
      ++index_;
    }
  }
  return done_;
}

}  // namespace tcf::motion
