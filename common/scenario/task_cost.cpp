#include "common/scenario/task_cost.hpp"

namespace tcf {

std::optional<double> actuation_cost(TaskType type, const TaskGeometry& geometry,
                                     std::string* missing) {
  auto need = [&](const char* key) -> std::optional<double> {
    if (missing) *missing = key;
    return std::nullopt;
  };
  switch (type) {
    case TaskType::kC: {
      if (!geometry.side_m) return need("side_m");
      if (!geometry.swath_m) return need("swath_m");
      const double side = *geometry.side_m;
      return side * side / *geometry.swath_m + side;  // eq. 4.35
    }
    case TaskType::kD:
      if (!geometry.side_m) return need("side_m");
      return 4.0 * *geometry.side_m;  // Table 6.1: the square's perimeter
    default:
      return 0.0;  // Table 6.1: observation from a pose and go-to-goal add no travel
  }
}

}  // namespace tcf
