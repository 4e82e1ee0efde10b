#include "robot_agent/motion/orca.hpp"

#include <algorithm>
#include <cmath>

namespace tcf::motion {

bool step_barrier(const Eigen::Vector2d& relative_position_m, double combined_radius_m,
                  const Eigen::Vector2d& neighbor_velocity_mps, bool cooperative, double share,
                  double dt_s, double max_speed_mps, HalfPlane& out) {
  constexpr double kMargin_m = 1e-6;  // absorbs rounding so touching never reads as overlap
  const double dist = relative_position_m.norm();
  if (dist <= 0.0) return false;
  const Eigen::Vector2d unit = relative_position_m / dist;
  const double gap = std::max(0.0, dist - combined_radius_m - kMargin_m);
  const double bound =
      cooperative ? share * gap / dt_s : neighbor_velocity_mps.dot(unit) + gap / dt_s;
  if (bound >= max_speed_mps) return false;
  out.point = bound * unit;
  out.direction = Eigen::Vector2d(-unit.y(), unit.x());  // permitted: v . unit <= bound
  return true;
}

}  // namespace tcf::motion
