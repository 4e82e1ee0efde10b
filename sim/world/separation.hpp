#pragma once
// Smallest distance between any two robots over a run: centre distance (3-D) and clearance
// (centre distance minus both physical body radii; negative means the bodies overlapped).
#include <limits>
#include <vector>

namespace tcf::sim {

struct Body;

struct SeparationRecord {
  double distance_m = std::numeric_limits<double>::infinity();   ///< min centre distance
  double clearance_m = std::numeric_limits<double>::infinity();  ///< min distance - radii
  int robot_a = -1;  ///< ids of the pair with the smallest clearance
  int robot_b = -1;
  long long step = -1;  ///< step of the smallest clearance
};

class SeparationMonitor {
 public:
  /// Folds the poses of step `step` into the record.
  void observe(long long step, const std::vector<Body>& bodies);
  const SeparationRecord& record() const { return record_; }
  void restore(const SeparationRecord& record) { record_ = record; }  ///< checkpoint

 private:
  SeparationRecord record_;
};

}  // namespace tcf::sim
