#include "robot_agent/motion/global_route.hpp"

#include <utility>

namespace tcf::motion {

GlobalRoute::GlobalRoute(const environment::PathPlanner& planner, const Eigen::Vector3d& from_m,
                         Waypoint goal, double pass_tolerance_m)
    : planner_(&planner), goal_(std::move(goal)), pass_tolerance_m_(pass_tolerance_m) {
  goal_free_ = free_stand_in(goal_.position_m.head<2>());
  plan(from_m.head<2>());
  replans_ = 0;
}

Eigen::Vector2d GlobalRoute::free_stand_in(const Eigen::Vector2d& p) const {
  const auto snapped = planner_->snap(p);
  return snapped ? *snapped : p;
}

bool GlobalRoute::sees(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const {
  return planner_->obstacles().segment_free(free_stand_in(from), to);
}

void GlobalRoute::plan(const Eigen::Vector2d& from) {
  ++replans_;
  corners_.clear();
  const auto path = planner_->plan(from, goal_.position_m.head<2>());
  found_ = path.has_value();
  // Without a path the robot heads straight for the goal (ORCA's obstacle lines still keep
  // it off the walls); validation refuses scenarios where that can happen at the start.
  if (path) corners_.assign(path->begin() + 1, path->end() - 1);
  set_corner();
  set_planned(from);
}

void GlobalRoute::set_planned(const Eigen::Vector2d& from) {
  planned_.assign(1, from);
  planned_.insert(planned_.end(), corners_.begin(), corners_.end());
  planned_.push_back(goal_.position_m.head<2>());
}

void GlobalRoute::set_corner() {
  if (corners_.empty()) return;
  corner_.position_m =
      Eigen::Vector3d(corners_.front().x(), corners_.front().y(), goal_.position_m.z());
  corner_.yaw_rad.reset();
}

const Waypoint& GlobalRoute::update(const Eigen::Vector3d& position_m) {
  const Eigen::Vector2d p = position_m.head<2>();
  bool passed = false;
  while (!corners_.empty()) {
    const Eigen::Vector2d& after = corners_.size() > 1 ? corners_[1] : goal_free_;
    if ((corners_.front() - p).norm() > pass_tolerance_m_ && !sees(p, after)) break;
    corners_.erase(corners_.begin());
    passed = true;
  }
  if (passed) set_corner();
  // Pushed off: the next corner (or the goal) is out of sight from here.
  const Eigen::Vector2d& next = corners_.empty() ? goal_free_ : corners_.front();
  if (found_ && !sees(p, next)) plan(p);
  return target();
}

}  // namespace tcf::motion
