#pragma once
// Cross-field checks of a parsed scenario (ids, references, prerequisite cycles).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/scenario/scenario.hpp"

namespace tcf {

/// Where each entry was in the source file, so messages can name a line.
struct SourceLines {
  std::string file;
  int robots_line = 0;
  std::vector<int> robot_lines;  ///< one per Scenario::robots entry
  std::vector<int> task_lines;   ///< one per Scenario::tasks entry
  std::vector<int> poi_lines;    ///< one per Scenario::pois entry
};

/// A bad field of one entry: its key below the entry (e.g. "prerequisites") and the reason.
struct FieldProblem {
  std::string key;
  std::string reason;
};

/// The references of one task: no self-prerequisite, every prerequisite known to
/// `task_exists`, every only_robots id a robot of the scenario.
std::optional<FieldProblem> task_reference_problem(const Task& task, const Scenario& scenario,
                                                   const std::function<bool(int)>& task_exists);

/// Throws InputError "file:line: key: reason" on the first violation found.
void validate_scenario(const Scenario& scenario, const SourceLines& lines);

}  // namespace tcf
