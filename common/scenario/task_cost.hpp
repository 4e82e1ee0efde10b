#pragma once
// Actuation cost c_j of a task from its geometry (Table 6.1, eq. 4.35). The motion
// library's path generators produce paths whose length equals these values (tested there).
#include <optional>
#include <string>

#include "common/scenario/scenario.hpp"

namespace tcf {

/// c_j from the task's type and geometry, or nullopt with `missing` naming the key needed.
/// B, E, F, A1, A2: 0. C raster: L^2 / w_s + L (eq. 4.35). D patrol: 4 L.
std::optional<double> actuation_cost(TaskType type, const TaskGeometry& geometry,
                                     std::string* missing = nullptr);

}  // namespace tcf
