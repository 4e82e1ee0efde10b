// bench_allocation: the speed and quality targets against the thesis's Python
// (Section 3.3.1: GrdTA 1.71 s on eil51-m5, 12.3 ms per GA iteration, best GrdGenTA 698.19
// after 120 s; Table 3.2 for the other algorithms). Reports wall time and process CPU time (CPU
// time is robust to other load on a shared machine). Prints one JSON object.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <vector>

#include "bench/allocation/fleet_sizes.hpp"
#include "common/core/clock.hpp"
#include "common/core/cpu_time.hpp"
#include "coordinator/allocation/allocator.hpp"
#include "coordinator/allocation/genetic.hpp"
#include "coordinator/allocation/greedy.hpp"
#include "coordinator/allocation/random_allocation.hpp"
#include "coordinator/allocation/refine.hpp"
#include "coordinator/allocation/tsplib.hpp"

namespace {

using namespace tcf;
using namespace tcf::alloc;
using Clock = std::chrono::steady_clock;

// Times `body` run `count` times, `rounds` rounds; per-call medians and best, microseconds.
template <typename Body>
nlohmann::json time_us(int rounds, int count, Body&& body) {
  std::vector<double> wall, cpu;
  for (int r = 0; r < rounds; ++r) {
    const auto w0 = Clock::now();
    const double c0 = process_cpu_s();
    for (int k = 0; k < count; ++k) body();
    cpu.push_back((process_cpu_s() - c0) * 1e6 / count);
    wall.push_back(tcf::seconds_since(w0) * 1e6 / count);
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {{"calls_per_round", count},
          {"rounds", rounds},
          {"wall_median_us", wall[wall.size() / 2]},
          {"wall_best_us", wall.front()},
          {"cpu_median_us", cpu[cpu.size() / 2]},
          {"cpu_best_us", cpu.front()}};
}

// 1000 go-to-goal tasks, 50 ground robots, uniform in a 1000 m square, 10 % of the tasks
// with one prerequisite among the others (seeded).
Scenario large_scenario(int tasks, int robots) {
  Rng rng(2024);
  Scenario s;
  s.name = std::to_string(tasks) + "T-" + std::to_string(robots) + "R";
  s.suitability[static_cast<int>(RobotType::kBeta)][static_cast<int>(TaskType::kA1)] = 1.0;
  for (int i = 0; i < robots; ++i) {
    Robot r;
    r.id = i;
    r.start = Eigen::Vector3d(uniform01(rng) * 1000, uniform01(rng) * 1000, 0);
    s.robots.push_back(r);
  }
  for (int j = 0; j < tasks; ++j) {
    Task t;
    t.id = j;
    t.type = TaskType::kA1;
    t.location = Eigen::Vector3d(uniform01(rng) * 1000, uniform01(rng) * 1000, 0);
    if (j > 0 && uniform01(rng) < 0.1) t.prerequisites = {uniform_int(rng, 0, j - 1)};
    s.tasks.push_back(t);
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Allocation benchmarks: GrdTA time, GenTA iteration time, GrdGenTA quality"};
  int seeds = 10;
  double limit_s = 2.0;
  bool skip_quality = false;
  bool compare = false;
  bool thesis_mutation = false;
  app.add_option("--seeds", seeds, "GrdGenTA runs (seeds 1..N)")->check(CLI::PositiveNumber);
  app.add_option("--time-limit", limit_s, "GrdGenTA time limit per run, s")
      ->check(CLI::PositiveNumber);
  app.add_flag("--skip-quality", skip_quality, "Only the timings");
  app.add_flag("--compare", compare, "Also run GenTA, HCTA, GrdHCTA like GrdGenTA (Table 3.2)");
  app.add_flag("--thesis-mutation", thesis_mutation,
               "Mutation moves a task to another robot only (Algorithm 4 as printed)");
  bool fleet = false;
  int fleet_rounds = 3;
  app.add_flag("--fleet", fleet,
               "Only the fleet-scale runs: read + GrdTA on generated 1000x50, 4000x1000 and "
               "(reading only) 50000x10000 missions, seed 11");
  app.add_option("--fleet-rounds", fleet_rounds, "Runs per fleet-scale stage (median, best)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (fleet) {
    nlohmann::json out;
    out["fleet"] = bench::fleet_sizes({{1000, 50}, {4000, 1000}}, fleet_rounds, 11);
    out["fleet_read_only"] = bench::fleet_sizes({{50000, 10000}}, 1, 11, false);
    std::cout << out.dump(2) << "\n";
    return 0;
  }

  const Scenario eil51 = tsplib_scenario(read_tsplib(TCF_EIL51_PATH), 5, TsplibEncoding::kThesis);
  const AllocationProblem problem(eil51, {});
  nlohmann::json out;
  Solution greedy;
  out["grdta_eil51_m5"] = time_us(9, 200, [&] { greedy = greedy_allocate(problem); });
  out["grdta_eil51_m5"]["objective"] = greedy.eval.objective;
  out["grdta_eil51_m5"]["thesis_s"] = 1.71;

  const Scenario big = large_scenario(1000, 50);
  const AllocationProblem big_problem(big, {});
  Solution big_greedy;
  out["grdta_1000t_50r"] = time_us(3, 2, [&] { big_greedy = greedy_allocate(big_problem); });
  out["grdta_1000t_50r"]["objective"] = big_greedy.eval.objective;
  out["grdta_1000t_50r"]["allocated"] = big_greedy.eval.allocated;

  // GenTA from a random population (Algorithm 3) and GrdGenTA's population mid-run.
  SearchParams params;
  Rng rng(1);
  std::vector<Solution> population(params.population_size);
  for (Solution& s : population) random_allocation(problem, rng, s);
  out["genta_iteration_eil51_m5"] =
      time_us(9, 1000, [&] { genetic_iteration(problem, population, params, rng); });
  out["genta_iteration_eil51_m5"]["thesis_us"] = 12300;

  if (!skip_quality) {
    std::vector<Algorithm> algorithms{Algorithm::kGrdGenTA};
    if (compare) {
      algorithms.insert(algorithms.end(),
                        {Algorithm::kGenTA, Algorithm::kHCTA, Algorithm::kGrdHCTA});
    }
    SearchParams timed;
    timed.iterations = std::numeric_limits<long>::max();
    timed.time_limit_s = limit_s;
    timed.mutation_within_robot = !thesis_mutation;
    for (Algorithm algorithm : algorithms) {
      std::vector<double> values;
      double iterations = 0.0;
      nlohmann::json runs = nlohmann::json::array();
      for (int seed = 1; seed <= seeds; ++seed) {
        Rng run_rng(seed);
        const SolveOutcome r = solve(problem, algorithm, timed, run_rng);
        values.push_back(r.solution.eval.objective);
        iterations += static_cast<double>(r.iterations) / seeds;
        runs.push_back({{"seed", seed},
                        {"objective", r.solution.eval.objective},
                        {"total_cost", r.solution.eval.total_cost},
                        {"iterations", r.iterations}});
      }
      const double mean = std::accumulate(values.begin(), values.end(), 0.0) / values.size();
      nlohmann::json summary = {
          {"time_limit_s", limit_s},
          {"mutation_within_robot", timed.mutation_within_robot},
          {"runs", runs},
          {"mean_iterations", iterations},
          {"mean_objective", mean},
          {"best_objective", *std::min_element(values.begin(), values.end())},
          {"worst_objective", *std::max_element(values.begin(), values.end())}};
      if (algorithm == Algorithm::kGrdGenTA) summary["target_mean_at_most"] = 698.19;
      out[std::string(to_string(algorithm)) + "_eil51_m5"] = summary;
    }
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}
