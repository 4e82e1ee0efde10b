// bench_replan: the re-plan targets (docs/benchmarks/replan.md). A mission is
// planned as the coordinator plans it (GrdGenTA, default iterations, seed 1), interrupted with
// every robot a share of the way through its sequence, robots lost; then
//   (1) 16T-3R, each of the 3 robots lost in turn: replan() time, target < 20 ms;
//   (2) generated 1000 tasks x 50 robots (tcf generate --seed 11), 10 lost, 30 % done:
//       replan() time, target < 1 s;
//   (3) makespan of the re-plan vs a from-scratch plan of the same remainder (the better of
//       GrdGenTA with the coordinator's iterations and memetic with a time limit), target
//       within 10 %. Prints one JSON object; times are wall and process CPU over several runs.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <vector>

#include "bench/replan/mission_state.hpp"
#include "common/core/clock.hpp"
#include "common/core/cpu_time.hpp"
#include "common/core/error.hpp"
#include "common/scenario/scenario_io.hpp"
#include "coordinator/allocation/allocator.hpp"
#include "coordinator/allocation/environment_legs.hpp"
#include "coordinator/allocation/generator.hpp"
#include "coordinator/allocation/replan.hpp"
#include "coordinator/allocation/replan_remainder.hpp"

namespace {

using namespace tcf;
using namespace tcf::alloc;
using namespace tcf::bench;
using Clock = std::chrono::steady_clock;

nlohmann::json spread(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return {{"min", values.front()}, {"median", values[values.size() / 2]}, {"max", values.back()}};
}

// The mission `tcf generate --tasks T --robots R --seed S` writes.
Scenario generated(int tasks, int robots, std::uint64_t seed) {
  GeneratorParams params;
  params.tasks = tasks;
  params.robots = robots;
  Rng rng(seed);
  return generate_scenario(params, rng);
}

// replan() `runs` times (seed 1 each, so every run computes the same plan): its result and
// the wall / CPU milliseconds per run.
nlohmann::json time_replan(const ReplanRequest& request, int runs, ReplanResult& result) {
  std::vector<double> wall, cpu;
  for (int k = 0; k < runs; ++k) {
    Rng rng(1);
    const auto w0 = Clock::now();
    const double c0 = process_cpu_s();
    result = replan(request, rng);
    cpu.push_back((process_cpu_s() - c0) * 1e3);
    wall.push_back(tcf::seconds_since(w0) * 1e3);
  }
  return {{"runs", runs}, {"wall_ms", spread(wall)}, {"cpu_ms", spread(cpu)}};
}

nlohmann::json describe(const ReplanRequest& request, const ReplanResult& r) {
  int open = 0;
  for (const auto& [robot, ids] : r.sequences) open += static_cast<int>(ids.size());
  return {{"done", request.done.size()},
          {"live_robots", request.live.size()},
          {"planned", open},
          {"unallocatable", r.unallocatable.size()},
          {"moved", r.moved.size()},
          {"method", r.method},
          {"improve_moves", r.improve_moves},
          {"polish_moves", r.polish_moves},
          {"objective", r.objective},
          {"makespan_s", r.makespan_s}};
}

// GrdGenTA and memetic on the remainder, from scratch: each one's plan, the better by the
// thesis order (more tasks, then lower F; the target's baseline) and the shorter makespan.
nlohmann::json from_scratch(const ReplanRequest& request, double memetic_limit_s) {
  const Remainder remainder = build_remainder(request);
  const AllocationProblem& problem = *remainder.problem;
  nlohmann::json out;
  Solution best;
  double best_makespan = 0.0, shortest = std::numeric_limits<double>::infinity();
  for (Algorithm algorithm : {Algorithm::kGrdGenTA, Algorithm::kMemetic}) {
    SearchParams params;  // the coordinator's defaults (1000 iterations)
    if (algorithm == Algorithm::kMemetic) {
      params.iterations = std::numeric_limits<long>::max();
      params.time_limit_s = memetic_limit_s;
    }
    Rng rng(1);
    const SolveOutcome r = solve(problem, algorithm, params, rng);
    const double makespan = compute_timeline(problem, r.solution)->makespan_s;
    out[to_string(algorithm)] = {{"allocated", r.solution.eval.allocated},
                                 {"objective", r.solution.eval.objective},
                                 {"makespan_s", makespan}};
    if (best.sequences.empty() || better(r.solution, best)) {
      best = r.solution;
      best_makespan = makespan;
      out["better"] = to_string(algorithm);
    }
    shortest = std::min(shortest, makespan);
  }
  out["better_makespan_s"] = best_makespan;
  out["shortest_makespan_s"] = shortest;
  return out;
}

// Adds the from-scratch baselines and the makespan ratios to case `c`.
void compare(nlohmann::json& c, const ReplanRequest& request, const ReplanResult& result,
             double memetic_limit_s, std::vector<double>& ratios,
             std::vector<double>& shortest_ratios) {
  c["from_scratch"] = from_scratch(request, memetic_limit_s);
  const double ratio = result.makespan_s / c["from_scratch"]["better_makespan_s"].get<double>();
  const double shortest =
      result.makespan_s / c["from_scratch"]["shortest_makespan_s"].get<double>();
  c["makespan_ratio"] = ratio;
  c["makespan_ratio_vs_shortest"] = shortest;
  ratios.push_back(ratio);
  shortest_ratios.push_back(shortest);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Re-plan benchmarks: replan() time on 16T-3R and on 1000 tasks x 50 robots, "
      "and the re-plan's makespan against a from-scratch plan of the same remainder. Prints "
      "JSON"};
  std::string scenario_path = std::string(TCF_SOURCE_DIR) + "/configs/scenarios/16T-3R.yaml";
  int runs = 20;
  int large_runs = 5;
  double memetic_limit_s = 2.0;
  bool skip_quality = false;
  double f_tolerance = alloc::ReplanRequest{}.makespan_f_tolerance;
  app.add_option("--f-tolerance", f_tolerance,
                 "ReplanRequest::makespan_f_tolerance (< 0: no makespan polish)")
      ->capture_default_str();
  app.add_option("--scenario", scenario_path, "The small scenario")->capture_default_str();
  std::string campus_path = std::string(TCF_SOURCE_DIR) + "/configs/scenarios/campus.yaml";
  app.add_option("--campus", campus_path, "The scenario with obstacles")->capture_default_str();
  app.add_option("--runs", runs, "Timed runs per 16T-3R case")->check(CLI::PositiveNumber);
  app.add_option("--large-runs", large_runs, "Timed runs of the 1000 x 50 case")
      ->check(CLI::PositiveNumber);
  app.add_option("--memetic-limit-s", memetic_limit_s, "Memetic time limit of the baseline, s")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--skip-quality", skip_quality, "Only the timings (no from-scratch baselines)");
  CLI11_PARSE(app, argc, argv);

  nlohmann::json out;
  try {
    // (1) and (3) on 16T-3R: each robot lost in turn, at 20, 40 and 60 % of the sequences.
    const Scenario small = load_scenario(scenario_path);
    const Plan small_plan = coordinator_plan(small);
    nlohmann::json cases = nlohmann::json::array();
    std::vector<double> worst_ms, ratios, shortest;
    for (double share : {0.2, 0.4, 0.6}) {
      for (const Robot& lost : small.robots) {
        ReplanRequest request = interrupt(small, small_plan, share, {lost.id});
        request.makespan_f_tolerance = f_tolerance;
        ReplanResult result;
        nlohmann::json c = {{"lost", {lost.id}}, {"share_done_per_robot", share}};
        c["time"] = time_replan(request, runs, result);
        c["result"] = describe(request, result);
        if (share == 0.4) worst_ms.push_back(c["time"]["wall_ms"]["median"]);
        if (!skip_quality) compare(c, request, result, memetic_limit_s, ratios, shortest);
        cases.push_back(c);
      }
    }
    out["16t_3r"] = {{"cases", cases},
                     {"target_wall_ms_at_most", 20.0},
                     {"median_wall_ms_at_40_percent", spread(worst_ms)}};

    // The campus (buildings, a no-fly zone, UAVs and UGVs): re-plans on planned path lengths
    // with the coordinator's one leg model, each robot lost in turn at 40 %.
    const Scenario campus = load_scenario(campus_path);
    const Plan campus_plan = coordinator_plan(campus);
    const auto campus_legs = leg_model_for(campus);
    nlohmann::json campus_cases = nlohmann::json::array();
    std::vector<double> campus_ms;
    for (const Robot& lost : campus.robots) {
      ReplanRequest request = interrupt(campus, campus_plan, 0.4, {lost.id});
      request.problem.legs = campus_legs;
      ReplanResult result;
      nlohmann::json c = {{"lost", {lost.id}}, {"share_done_per_robot", 0.4}};
      c["time"] = time_replan(request, runs, result);
      c["result"] = describe(request, result);
      campus_ms.push_back(c["time"]["wall_ms"]["median"]);
      campus_cases.push_back(c);
    }
    out["campus"] = {{"cases", campus_cases},
                     {"target_wall_ms_at_most", 50.0},
                     {"median_wall_ms", spread(campus_ms)}};

    // (2) 1000 x 50 as `tcf generate --tasks 1000 --robots 50 --seed 11`, 10 robots lost
    // (every fifth), 30 % of every sequence done.
    const Scenario large = generated(1000, 50, 11);
    const Plan large_plan = coordinator_plan(large);
    std::vector<int> lost;
    for (int k = 0; k < 10; ++k) lost.push_back(large.robots[5 * k].id);
    ReplanRequest request = interrupt(large, large_plan, 0.3, lost);
    request.makespan_f_tolerance = f_tolerance;
    ReplanResult result;
    nlohmann::json c = {{"lost", lost}, {"share_done_per_robot", 0.3}};
    c["time"] = time_replan(request, large_runs, result);
    c["result"] = describe(request, result);
    c["target_wall_ms_at_most"] = 1000.0;
    if (!skip_quality) compare(c, request, result, memetic_limit_s, ratios, shortest);
    out["1000t_50r"] = c;

    if (!skip_quality) {  // (3) also on 100 x 10 (seed 11): 1, 2, 3 robots lost at 40 %
      const Scenario medium = generated(100, 10, 11);
      const Plan medium_plan = coordinator_plan(medium);
      nlohmann::json medium_cases = nlohmann::json::array();
      for (int count = 1; count <= 3; ++count) {
        std::vector<int> gone;
        for (int k = 0; k < count; ++k) gone.push_back(medium.robots[3 * k].id);
        ReplanRequest r = interrupt(medium, medium_plan, 0.4, gone);
        r.makespan_f_tolerance = f_tolerance;
        ReplanResult rr;
        nlohmann::json m = {{"lost", gone}, {"share_done_per_robot", 0.4}};
        m["time"] = time_replan(r, runs, rr);
        m["result"] = describe(r, rr);
        compare(m, r, rr, memetic_limit_s, ratios, shortest);
        medium_cases.push_back(m);
      }
      out["100t_10r"] = {{"cases", medium_cases}};
      out["makespan_ratio"] = spread(ratios);
      out["makespan_ratio"]["cases"] = ratios.size();
      out["makespan_ratio"]["target_at_most"] = 1.10;
      out["makespan_ratio_vs_shortest"] = spread(shortest);
    }
  } catch (const InputError& e) {
    std::cerr << "bench_replan: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}
