#pragma once
// Which obstacles stop which robot: a robot class is what the planner needs of a robot type
// (aerial or not, inflated radius, flight height).
#include "common/scenario/scenario.hpp"

namespace tcf::environment {

struct RobotClass {
  bool aerial = false;
  double radius_m = 0.3;    ///< inflated radius kept clear of obstacles, > 0 (Table A.2)
  double altitude_m = 0.0;  ///< aerial: flight height, m

  friend bool operator==(const RobotClass&, const RobotClass&) = default;
};

/// The class of a robot type: its radius_m; aerial ones at `altitude_m`, else at their
/// cruise_height_m.
RobotClass robot_class(const Scenario& scenario, RobotType type,
                       std::optional<double> altitude_m = std::nullopt);

/// Whether the obstacle stops the class. Ground robots: blocks all or ground. Aerial ones:
/// blocks all or aerial, unless the obstacle has a height_m and the robot flies at or above
/// height_m + radius_m (its radius doubles as the vertical clearance).
bool blocks(const Obstacle& obstacle, const RobotClass& robot);

/// Whether the map stops the class: ground robots always, aerial ones with blocks: all.
bool blocks(const OccupancyGrid& map, const RobotClass& robot);

}  // namespace tcf::environment
