#include "tests/allocation_advanced/small_instances.hpp"

#include "common/core/rng.hpp"
#include "common/scenario/scenario_io.hpp"
#include "coordinator/allocation/generator.hpp"

namespace tcf::test {

Scenario tiny_scenario(const TinyOptions& options, std::uint64_t seed) {
  alloc::GeneratorParams params;
  params.tasks = options.tasks;
  params.robots = options.robots;
  params.area_m = 10.0;
  params.start_spacing = 0.0;  // a 10 m toy for brute force: starts drawn freely, as before
  params.mixed_types = options.mixed_types;
  params.ground_share = options.mixed_types ? 0.5 : 1.0;
  params.chained_share = options.prerequisites ? 0.6 : 0.0;
  params.max_chain_length = 3;
  params.capacity_factor = options.capacities ? 1.0 : 0.0;
  params.return_to_start = options.return_to_start;
  params.name = "tiny-" + std::to_string(seed);
  Rng rng(seed);
  return alloc::generate_scenario(params, rng);
}

Scenario thesis_scenario(const std::string& name) {
  return load_scenario(std::string(TCF_SOURCE_DIR) + "/configs/scenarios/" + name + ".yaml");
}

alloc::ProblemOptions options_for(alloc::Objective objective,
                                  alloc::ConstraintSwitches constraints) {
  alloc::ProblemOptions options;
  options.objective = objective;
  options.constraints = constraints;
  return options;
}

}  // namespace tcf::test
