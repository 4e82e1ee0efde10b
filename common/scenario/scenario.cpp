#include "common/scenario/scenario.hpp"

#include <array>

namespace tcf {
namespace {
constexpr std::array<const char*, kRobotTypeCount> kRobotTypeNames = {"alpha", "delta",   "rho",
                                                                      "beta",  "epsilon", "tau"};
constexpr std::array<const char*, kTaskTypeCount> kTaskTypeNames = {"A1", "A2", "B", "C",
                                                                    "D",  "E",  "F"};
}  // namespace

const char* to_string(RobotType type) { return kRobotTypeNames[static_cast<int>(type)]; }
const char* to_string(TaskType type) { return kTaskTypeNames[static_cast<int>(type)]; }

std::optional<RobotType> robot_type_from_string(const std::string& name) {
  for (int i = 0; i < kRobotTypeCount; ++i) {
    if (name == kRobotTypeNames[i]) return static_cast<RobotType>(i);
  }
  return std::nullopt;
}

std::optional<TaskType> task_type_from_string(const std::string& name) {
  for (int i = 0; i < kTaskTypeCount; ++i) {
    if (name == kTaskTypeNames[i]) return static_cast<TaskType>(i);
  }
  return std::nullopt;
}

bool is_aerial(RobotType type) {
  return type == RobotType::kAlpha || type == RobotType::kDelta || type == RobotType::kRho;
}

int Scenario::task_index(int task_id) const {
  // Ids are unique (validated): where id j sits at index j, as generated scenarios and most
  // files number them, that is the answer without a scan (publishing a 4000-task plan
  // looks every task up).
  if (task_id >= 0 && static_cast<std::size_t>(task_id) < tasks.size() &&
      tasks[static_cast<std::size_t>(task_id)].id == task_id) {
    return task_id;
  }
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    if (tasks[i].id == task_id) return static_cast<int>(i);
  }
  return -1;
}

int Scenario::robot_index(int robot_id) const {
  if (robot_id >= 0 && static_cast<std::size_t>(robot_id) < robots.size() &&
      robots[static_cast<std::size_t>(robot_id)].id == robot_id) {
    return robot_id;
  }
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (robots[i].id == robot_id) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace tcf
