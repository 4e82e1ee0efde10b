#include "robot_agent/agent/robot_usage.hpp"

#include <algorithm>
#include <vector>

namespace tcf::agent {

void RobotUsage::update(const Eigen::Vector3d& position_m) {
  const Eigen::Vector2d xy = position_m.head<2>();
  if (last_) travelled_m_ += (xy - *last_).norm();
  last_ = xy;
}

void RobotUsage::add_task(double cost_m, double path_length_m) {
  actuation_m_ += std::max(0.0, cost_m - path_length_m);
}

double planar_length(const std::vector<Eigen::Vector3d>& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    length += (points[i].head<2>() - points[i - 1].head<2>()).norm();
  }
  return length;
}

}  // namespace tcf::agent
