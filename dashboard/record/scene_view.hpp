#pragma once
// The mission as one foxglove.SceneUpdate: robots as cubes in their own frames r<id> (so
// they move with the /tf transforms), sized and coloured by type (aerial flat and high,
// ground boxy), grey once lost; each task as a cube coloured by state with its label and
// path (raster, patrol) as a line; each robot's planned route (start, then its sequence's
// tasks) as a line; POI ground truth (green) and each robot's estimate (orange) as spheres
// with text.
#include <cstdint>
#include <nlohmann/json.hpp>

#include "dashboard/state/dashboard_state.hpp"

namespace tcf::dash {

nlohmann::json scene_update(const DashboardState& state, std::uint64_t ns);

}  // namespace tcf::dash
