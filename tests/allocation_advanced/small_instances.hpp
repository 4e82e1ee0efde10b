#pragma once
// Instances shared by the tests: tiny seeded random scenarios from the generator and the
// thesis's scenarios from configs/scenarios/.
#include <cstdint>
#include <string>

#include "common/scenario/scenario.hpp"
#include "coordinator/allocation/problem.hpp"

namespace tcf::test {

struct TinyOptions {
  int tasks = 5;
  int robots = 2;
  bool prerequisites = false;  ///< chains over about half the tasks
  bool capacities = false;     ///< tight enough that some tasks may stay unallocated
  bool return_to_start = false;
  bool mixed_types = true;  ///< suitability matters (Table A.9)
};

/// A seeded random scenario in a 10 m square (generator.hpp).
Scenario tiny_scenario(const TinyOptions& options, std::uint64_t seed);

/// configs/scenarios/<name>.yaml.
Scenario thesis_scenario(const std::string& name);

/// All constraints of Section 3.1.3 off.
inline constexpr alloc::ConstraintSwitches kNoConstraints{false, false, false};
/// Only suitability (3.15) on.
inline constexpr alloc::ConstraintSwitches kSuitabilityOnly{false, true, false};

alloc::ProblemOptions options_for(alloc::Objective objective,
                                  alloc::ConstraintSwitches constraints = {});

}  // namespace tcf::test
