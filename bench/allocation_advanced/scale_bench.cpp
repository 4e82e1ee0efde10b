// Time and quality against size on seeded synthetic scenarios (generator.hpp: mixed aerial and
// ground fleet, every task type, suitability, capacities, prerequisite chains): problem set-up,
// GrdTA (Algorithm 1) time and F, and the memetic allocator's first feasible answer, F after
// 1 s and at the time limit, and peak memory. One size per process so the memory figure is
// that size's own; prints one JSON object and, with --markdown-row FILE, appends a table row.
//
//   scale_bench --tasks 1000 --robots 50 [--time-limit 10] [--seed 1] [--objective minmax]
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <vector>

#include "common/core/clock.hpp"
#include "common/core/error.hpp"
#include "coordinator/allocation/generator.hpp"
#include "coordinator/allocation/greedy.hpp"
#include "coordinator/allocation/memetic.hpp"

namespace {

using tcf::seconds_since;

using Clock = std::chrono::steady_clock;

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Allocation time and quality against size (synthetic scenarios)"};
  tcf::alloc::GeneratorParams g;
  g.area_m = 1000.0;
  g.chained_share = 0.1;
  g.capacity_factor = 2.0;
  double time_limit_s = 10.0;
  unsigned long long seed = 1;
  std::string objective_name = "minmax";
  std::string markdown_row;
  app.add_option("--tasks", g.tasks, "N")->required();
  app.add_option("--robots", g.robots, "M")->required();
  app.add_option("--chained-share", g.chained_share, "Share of tasks in prerequisite chains")
      ->capture_default_str();
  app.add_option("--capacity-factor", g.capacity_factor, "Capacity / even share; 0: unlimited")
      ->capture_default_str();
  app.add_option("--time-limit", time_limit_s, "Memetic wall-clock limit (s)")
      ->capture_default_str();
  app.add_option("--seed", seed, "Generator and solver seed")->capture_default_str();
  app.add_option("--objective", objective_name, "minmax, mincost, makespan, sum")
      ->capture_default_str();
  app.add_option("--markdown-row", markdown_row, "Append a markdown table row to this file");
  CLI11_PARSE(app, argc, argv);
  try {
    const auto objective = tcf::alloc::objective_from_string(objective_name);
    if (!objective) throw tcf::InputError("--objective: unknown '" + objective_name + "'");
    tcf::Rng generator_rng(seed);
    const tcf::Scenario scenario = tcf::alloc::generate_scenario(g, generator_rng);

    auto started = Clock::now();
    tcf::alloc::ProblemOptions options;
    options.objective = *objective;
    const tcf::alloc::AllocationProblem problem(scenario, options);
    const double setup_s = seconds_since(started);

    // GrdTA: median of several runs (it is deterministic).
    std::vector<double> greedy_times;
    tcf::alloc::Solution greedy;
    for (int k = 0; k < (g.tasks <= 1000 ? 7 : 3); ++k) {
      started = Clock::now();
      greedy = tcf::alloc::greedy_allocate(problem);
      greedy_times.push_back(seconds_since(started));
    }
    std::sort(greedy_times.begin(), greedy_times.end());
    const double greedy_s = greedy_times[greedy_times.size() / 2];

    tcf::alloc::MemeticParams params;
    params.iterations = std::numeric_limits<long>::max();
    params.time_limit_s = time_limit_s;
    double first_s = -1.0, at_1s = 0.0;
    int allocated_1s = 0;
    tcf::Rng rng(seed);
    const tcf::alloc::MemeticResult result =
        tcf::alloc::memetic_allocate(problem, params, rng, [&](double t, double f, int a) {
          if (first_s < 0.0) first_s = t;
          if (t <= 1.0) at_1s = f, allocated_1s = a;
        });
    const bool admissible = !tcf::alloc::find_violation(problem, result.best).has_value();
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const double rss_mb = usage.ru_maxrss / 1024.0;

    const auto& best = result.best.eval;
    const nlohmann::json out = {{"tasks", g.tasks},
                                {"robots", g.robots},
                                {"objective", objective_name},
                                {"chained_share", g.chained_share},
                                {"capacity_factor", g.capacity_factor},
                                {"seed", seed},
                                {"setup_s", setup_s},
                                {"grdta_s", greedy_s},
                                {"grdta_objective", greedy.eval.objective},
                                {"grdta_allocated", greedy.eval.allocated},
                                {"memetic_first_feasible_s", first_s},
                                {"memetic_objective_1s", at_1s},
                                {"memetic_allocated_1s", allocated_1s},
                                {"memetic_objective", best.objective},
                                {"memetic_allocated", best.allocated},
                                {"memetic_time_limit_s", time_limit_s},
                                {"memetic_iterations", result.iterations},
                                {"admissible", admissible},
                                {"peak_rss_mb", rss_mb}};
    std::cout << out.dump(2) << "\n";
    if (!markdown_row.empty()) {
      // Gain: F lower by this much, or (thesis order) this many more tasks allocated.
      char gain[64];
      if (best.allocated > greedy.eval.allocated) {
        std::snprintf(gain, sizeof gain, "+%d tasks", best.allocated - greedy.eval.allocated);
      } else {
        std::snprintf(gain, sizeof gain, "%.1f %%",
                      (greedy.eval.objective - best.objective) / greedy.eval.objective * 100.0);
      }
      char row[512];
      std::snprintf(
          row, sizeof row,
          "| %d x %d | %.3f | %.1f | %.1f (%d) | %.3f | %.1f (%d) | %.1f (%d) | %s | %ld | "
          "%.0f | %s |\n",
          g.tasks, g.robots, setup_s, greedy_s * 1e3, greedy.eval.objective, greedy.eval.allocated,
          first_s, at_1s, allocated_1s, best.objective, best.allocated, gain, result.iterations,
          rss_mb, admissible ? "yes" : "NO");
      std::ofstream(markdown_row, std::ios::app) << row;
    }
    return admissible ? 0 : 1;
  } catch (const tcf::InputError& e) {
    std::cerr << e.what() << "\n";
    return tcf::kExitBadInput;
  }
}
