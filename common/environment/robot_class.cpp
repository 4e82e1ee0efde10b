#include "common/environment/robot_class.hpp"

namespace tcf::environment {

RobotClass robot_class(const Scenario& scenario, RobotType type, std::optional<double> altitude_m) {
  const RobotTypeParams& params = scenario.params(type);
  RobotClass robot;
  robot.aerial = is_aerial(type);
  robot.radius_m = params.radius_m;
  robot.altitude_m = robot.aerial ? altitude_m.value_or(params.cruise_height_m) : 0.0;
  return robot;
}

bool blocks(const Obstacle& obstacle, const RobotClass& robot) {
  if (!robot.aerial) return obstacle.blocks != Blocks::kAerial;
  if (obstacle.blocks == Blocks::kGround) return false;
  return !obstacle.height_m || robot.altitude_m < *obstacle.height_m + robot.radius_m;
}

bool blocks(const OccupancyGrid& map, const RobotClass& robot) {
  return !robot.aerial || map.blocks == Blocks::kAll;
}

}  // namespace tcf::environment
