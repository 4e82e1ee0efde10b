#include "sim/world/separation.hpp"

#include <algorithm>

#include "sim/world/world.hpp"

namespace tcf::sim {

void SeparationMonitor::observe(long long step, const std::vector<Body>& bodies) {
  for (std::size_t a = 0; a < bodies.size(); ++a) {
    for (std::size_t b = a + 1; b < bodies.size(); ++b) {
      const double distance = (bodies[a].state.position_m - bodies[b].state.position_m).norm();
      const double clearance = distance - bodies[a].body_radius_m - bodies[b].body_radius_m;
      record_.distance_m = std::min(record_.distance_m, distance);
      if (clearance < record_.clearance_m) {
        record_.clearance_m = clearance;
        record_.robot_a = bodies[a].id;
        record_.robot_b = bodies[b].id;
        record_.step = step;
      }
    }
  }
}

}  // namespace tcf::sim
