#pragma once
// TSPLIB instances (EUC_2D, NODE_COORD_SECTION) and the thesis's encoding of a min-max
// multiple-TSP as a task allocation (Section 3.3.1): city 1 is every robot's start, each
// other city is a go-to-goal task (c_j = 0), and each robot has a return-to-depot task at
// city 1 that only it may take and whose prerequisites are all the city tasks.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "common/scenario/scenario.hpp"

namespace tcf::alloc {

struct TsplibInstance {
  std::string name;                     ///< NAME, else the file stem
  std::string comment;                  ///< COMMENT (may be empty)
  std::vector<Eigen::Vector2d> cities;  ///< in node order; cities[0] is city 1
};

/// Reads a TSPLIB file; throws InputError "file:line: reason" for anything but a valid
/// EUC_2D instance with DIMENSION nodes numbered 1..DIMENSION.
TsplibInstance read_tsplib(const std::filesystem::path& path);

/// Same, from text; `origin` names it in messages.
TsplibInstance parse_tsplib(const std::string& text, const std::string& origin);

enum class TsplibEncoding {
  kThesis,  ///< Section 3.3.1: per-robot return-to-depot tasks after all city tasks
  kMtsp,    ///< beyond the thesis: city tasks only, routes return to start (return_to_start)
};

/// The instance as a scenario named "<name>-m<robots>" with `robots` beta robots (ground,
/// Table A.2) at city 1 and one type A1 (ground go-to-goal) task per other city, ids from 0
/// in city order; kThesis adds the return tasks with ids N-1 .. N+M-2 (robot r_i's is
/// N-1+i). In memory only the suitability entry the tasks use (beta, A1) = 1 is set (Table
/// A.9); written with to_yaml() and read back, the full default tables apply.
Scenario tsplib_scenario(const TsplibInstance& instance, int robots, TsplibEncoding encoding);

}  // namespace tcf::alloc
