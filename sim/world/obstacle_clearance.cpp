#include "sim/world/obstacle_clearance.hpp"

#include <algorithm>

#include "sim/world/world.hpp"

namespace tcf::sim {

ObstacleClearanceMonitor::ObstacleClearanceMonitor(const Scenario& scenario) {
  if (scenario.environment.empty()) return;
  environment_ = std::make_shared<const Environment>(scenario.environment);
  for (int t = 0; t < kRobotTypeCount; ++t) {
    const auto type = static_cast<RobotType>(t);
    TypeSets& sets = types_[static_cast<std::size_t>(t)];
    if (is_aerial(type)) {
      // blocks(): a kAll obstacle with a height stops a UAV flying below height + radius.
      const double radius_m = scenario.params(type).radius_m;
      for (const Obstacle& obstacle : scenario.environment.obstacles) {
        if (obstacle.blocks == Blocks::kAll && obstacle.height_m) {
          sets.thresholds_m.push_back(*obstacle.height_m + radius_m);
        }
      }
      std::sort(sets.thresholds_m.begin(), sets.thresholds_m.end());
      sets.thresholds_m.erase(std::unique(sets.thresholds_m.begin(), sets.thresholds_m.end()),
                              sets.thresholds_m.end());
    }
    // Any altitude of a band selects the same obstacles: its lower threshold, or one metre
    // below the first threshold for the lowest band.
    for (std::size_t band = 0; band <= sets.thresholds_m.size(); ++band) {
      const double altitude_m =
          band == 0 ? (sets.thresholds_m.empty() ? 0.0 : sets.thresholds_m.front() - 1.0)
                    : sets.thresholds_m[band - 1];
      sets.classes.push_back(environment::robot_class(scenario, type, altitude_m));
    }
    sets.bands.resize(sets.classes.size());
  }
}

const environment::ObstacleSet& ObstacleClearanceMonitor::obstacles_for(const Body& body) {
  TypeSets& sets = types_[static_cast<std::size_t>(body.type)];
  const double z_m = body.state.position_m.z();
  const auto band = static_cast<std::size_t>(
      std::upper_bound(sets.thresholds_m.begin(), sets.thresholds_m.end(), z_m) -
      sets.thresholds_m.begin());
  auto& slot = sets.bands[band];
  if (!slot) {
    slot = std::make_shared<const environment::ObstacleSet>(*environment_, sets.classes[band]);
  }
  return *slot;
}

void ObstacleClearanceMonitor::observe(long long step, const std::vector<Body>& bodies) {
  if (!environment_) return;
  for (const Body& body : bodies) {
    const environment::ObstacleSet& obstacles = obstacles_for(body);
    if (obstacles.empty()) continue;
    const double clearance_m =
        obstacles.clearance_m(body.state.position_m.head<2>()) - body.body_radius_m;
    if (clearance_m < record_.clearance_m) {
      record_.clearance_m = clearance_m;
      record_.robot = body.id;
      record_.step = step;
    }
  }
}

}  // namespace tcf::sim
