#pragma once
// The thesis's allocation scenarios built in memory from Appendix A1 (Tables A.3-A.14 with
// suitability Table A.9), so the golden tests do not depend on the YAML readers.
#include "common/scenario/scenario.hpp"

namespace tcf::test {

Scenario scenario_31t_6r();  // Tables A.3, A.4
Scenario scenario_16t_3r();  // Tables A.5, A.6
Scenario scenario_24t_5r();  // Tables A.7, A.8
Scenario scenario_6t_2r();   // Tables A.11, A.12
Scenario scenario_11t_2r();  // Tables A.13, A.14
/// 31T-6R with every robot's capacity set (the 31T-6R50 family of Table 3.16).
Scenario scenario_31t_6r_capacities(const double (&capacity)[6]);

/// Table A.9 and Table A.2 in the model's types.
SuitabilityTable thesis_suitability();

}  // namespace tcf::test
