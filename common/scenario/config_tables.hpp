#pragma once
// Readers of the shared tables: robot types (Table A.2, cameras) and suitability (Table A.9).
#include <array>
#include <string>

#include "common/scenario/scenario.hpp"

namespace tcf {

/// Reads configs/robot_types.yaml: every robot type mapped to its RobotTypeParams.
std::array<RobotTypeParams, kRobotTypeCount> load_robot_types(const std::string& path);

/// Reads configs/suitability.yaml: robot type -> {task type: value in [0, 1]}. Every task
/// type must be listed for each robot type given; robot types not given are unsuitable (0).
SuitabilityTable load_suitability(const std::string& path);

}  // namespace tcf
