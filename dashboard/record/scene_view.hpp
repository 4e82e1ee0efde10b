#pragma once
// The mission as foxglove.SceneUpdate entities: robots as cubes in their own frames r<id> (so
// they move with the /tf transforms), sized and coloured by type (aerial flat and high,
// ground boxy), grey once lost; each task as a cube coloured by state with its label and
// path (raster, patrol) as a line; each robot's planned route (start, then its sequence's
// tasks) as a line; POI ground truth (green) and each robot's estimate (orange) as spheres
// with text; each robot's global path (fleet/path) as a line; the scenario's obstacles as
// outlines at the ground and at their height with a label, the map's occupied cells as boxes
// (merged rectangles).
// Written incrementally (SceneTracker): an update holds only the entities that changed
// (Foxglove keeps the others), and a full one at most every `full_every_steps` so that a
// seek shows the whole scene; at 1000 robots a full scene every step cost 0.3 s.
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "dashboard/state/dashboard_state.hpp"

namespace tcf::dash {

class SceneTracker {
 public:
  explicit SceneTracker(long long full_every_steps = 100) : full_every_(full_every_steps) {}

  /// The SceneUpdate (JSON text) to write at `step` (time `ns`), or nothing when no entity
  /// it shows changed since the last call.
  std::optional<std::string> update(const DashboardState& state, long long step, std::uint64_t ns);

 private:
  /// What a robot's own entity shows (its cube and label).
  struct RobotLook {
    std::string type;
    bool lost = false;
    double body_radius_m = 0.0;
    bool operator==(const RobotLook&) const = default;
  };

  void consider(const std::string& id, const nlohmann::json& entity);

  long long full_every_;
  long long last_full_step_ = -1;
  long version_ = -1, structure_ = -1, pois_ = -1;
  std::map<int, std::optional<RobotLook>> robot_looks_;  // robot id -> what its entity shows
  std::map<int, int> path_generations_;                  // robot id -> path generation shown
  bool environment_shown_ = false;
  // Entity id -> the entity's JSON text up to its timestamp (keys sorted: every key before
  // "timestamp"), kept as text: a full scene at 1000 robots and 4000 tasks is then a
  // concatenation, not a json tree copied and dumped again.
  std::map<std::string, std::string> shown_;
  std::map<std::string, const std::string*> changed_;  // of this call, into shown_
};

}  // namespace tcf::dash
