#pragma once
// RobotUsage (Table 5.2 robot_usage): the actual usage u_i, measured the way eq. 3.10
// counts it: the planar distance the robot travelled (eq. 3.9 measures distances in the
// x-y plane) plus, for each completed task, the part of its actuation cost c_j that is not
// motion (c_j minus the length of the task's free-world path, also where the robot flies
// it around obstacles; 0 for patrol and raster tasks, whose cost is their path, and c_j for
// e.g. a go-to-goal task that declares a cost).
#include <Eigen/Core>
#include <optional>
#include <vector>

namespace tcf::agent {

class RobotUsage {
 public:
  /// Adds the planar distance from the previous position; the first call only records.
  void update(const Eigen::Vector3d& position_m);
  /// A task was completed: adds max(0, cost_m - path_length_m).
  void add_task(double cost_m, double path_length_m);

  double travelled_m() const { return travelled_m_; }
  double usage_m() const { return travelled_m_ + actuation_m_; }

 private:
  std::optional<Eigen::Vector2d> last_;
  double travelled_m_ = 0.0;
  double actuation_m_ = 0.0;
};

/// Planar length of a polyline of waypoints, m.
double planar_length(const std::vector<Eigen::Vector3d>& points);

}  // namespace tcf::agent
