// bench_allocation --fleet: the fleet-scale targets (docs/benchmarks.md) on the missions `tcf
// generate --tasks T --robots R --seed 11` writes: reading the scenario file (YAML through the
// scenario reader), building the allocation problem, and GrdTA through alloc::allocate()
// as the coordinator's mission planner calls it (target: < 1 s for 1000 x 50 and
// 4000 x 1000). Each stage: median and best of `rounds` runs, wall and process CPU time.
#include "bench/allocation/fleet_sizes.hpp"

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "common/core/clock.hpp"
#include "common/core/cpu_time.hpp"
#include "common/scenario/scenario_io.hpp"
#include "coordinator/allocation/allocator.hpp"
#include "coordinator/allocation/generator.hpp"
#include "coordinator/allocation/greedy.hpp"

namespace tcf::bench {
namespace {

using Clock = std::chrono::steady_clock;

// Runs body `rounds` times: median and best wall / CPU seconds.
template <typename Body>
nlohmann::json seconds(int rounds, Body&& body) {
  std::vector<double> wall, cpu;
  for (int r = 0; r < rounds; ++r) {
    const auto w0 = Clock::now();
    const double c0 = process_cpu_s();
    body();
    cpu.push_back(process_cpu_s() - c0);
    wall.push_back(seconds_since(w0));
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {{"rounds", rounds},
          {"wall_median_s", wall[wall.size() / 2]},
          {"wall_best_s", wall.front()},
          {"cpu_median_s", cpu[cpu.size() / 2]},
          {"cpu_best_s", cpu.front()}};
}

}  // namespace

nlohmann::json fleet_sizes(const std::vector<std::pair<int, int>>& sizes, int rounds,
                           std::uint64_t seed, bool allocate) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [tasks, robots] : sizes) {
    alloc::GeneratorParams params;
    params.tasks = tasks;
    params.robots = robots;
    Rng rng(seed);
    const std::string yaml = to_yaml(alloc::generate_scenario(params, rng));
    Scenario scenario;
    nlohmann::json row = {
        {"tasks", tasks},
        {"robots", robots},
        {"command", "tcf generate --tasks " + std::to_string(tasks) + " --robots " +
                        std::to_string(robots) + " --seed " + std::to_string(seed)},
        {"yaml_bytes", yaml.size()}};
    row["read_scenario"] = seconds(
        rounds, [&] { scenario = parse_scenario(yaml, default_config_dir() / "generated.yaml"); });
    if (!allocate) {
      out.push_back(row);
      continue;
    }
    row["build_problem"] =
        seconds(rounds, [&] { const alloc::AllocationProblem problem(scenario, {}); });
    const alloc::AllocationProblem problem(scenario, {});
    alloc::Solution greedy;
    row["grdta_solve"] = seconds(rounds, [&] { greedy = alloc::greedy_allocate(problem); });
    alloc::AllocatorOptions options;
    options.algorithm = alloc::Algorithm::kGrdTA;
    alloc::AllocationResult result;
    row["grdta_allocate"] = seconds(rounds, [&] {
      Rng solver_rng(1);
      result = alloc::allocate(scenario, options, solver_rng);
    });
    row["grdta_allocate"]["target_wall_s"] = 1.0;
    row["objective"] = result.objective_value;
    row["allocated"] = result.allocated_tasks;
    row["planned_makespan_s"] = result.makespan_s;
    out.push_back(row);
  }
  return out;
}

}  // namespace tcf::bench
