#pragma once
// Cross-field checks of a parsed scenario (ids, references, prerequisite cycles).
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

/// Throws InputError "file:line: key: reason" on the first violation found.
void validate_scenario(const Scenario& scenario, const SourceLines& lines);

}  // namespace tcf
