#pragma once
// Smallest clearance between a robot body and an obstacle that blocks it, over a run
//: per body, the signed distance from its centre to the nearest blocking
// obstacle's footprint minus its physical body radius; negative means the body overlapped
// the obstacle. Which obstacles block a UAV depends on its actual altitude (a building stops
// it only below height_m + radius_m, environment::blocks), so an aerial type keeps one
// obstacle set per altitude band between those thresholds, built when first flown in.
#include <array>
#include <limits>
#include <memory>
#include <vector>

#include "common/environment/obstacle_set.hpp"
#include "common/scenario/scenario.hpp"

namespace tcf::sim {

struct Body;

struct ObstacleClearanceRecord {
  double clearance_m = std::numeric_limits<double>::infinity();  ///< min distance - body radius
  int robot = -1;       ///< id of the robot of the smallest clearance
  long long step = -1;  ///< step of the smallest clearance
};

class ObstacleClearanceMonitor {
 public:
  /// Copies what it needs of `scenario` (its environment and the robot classes).
  explicit ObstacleClearanceMonitor(const Scenario& scenario);

  /// Folds the poses of step `step` into the record. Nothing to do in an empty world.
  void observe(long long step, const std::vector<Body>& bodies);
  const ObstacleClearanceRecord& record() const { return record_; }
  /// Checkpoint: the record only (the obstacle sets are a cache rebuilt when needed).
  void restore(const ObstacleClearanceRecord& record) { record_ = record; }

 private:
  // The obstacle sets of one robot type: band b holds the altitudes in
  // [thresholds[b - 1], thresholds[b]) (ground types: one band).
  struct TypeSets {
    std::vector<double> thresholds_m;  ///< ascending height_m + radius_m of capped obstacles
    std::vector<environment::RobotClass> classes;  ///< per band
    std::vector<std::shared_ptr<const environment::ObstacleSet>> bands;
  };
  const environment::ObstacleSet& obstacles_for(const Body& body);

  std::shared_ptr<const Environment> environment_;  ///< null in an empty world
  std::array<TypeSets, kRobotTypeCount> types_;
  ObstacleClearanceRecord record_;
};

}  // namespace tcf::sim
