// tcf allocate SCENARIO --algorithm A [--objective O] [--ignore LIST] [--seed N]
//              [--iterations N] [--time-limit S] [--return-to-start] [--progress FILE] [--json]
// Runs one of the thesis's task allocation algorithms (Chapter 3) on a scenario and prints
// the allocation as a table, or as exactly one JSON object with --json. --progress FILE
// writes one JSON line {"time_s", "objective", "allocated", "algorithm"} per new best
// ("-": stderr), the input of `tcf plot convergence`.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "common/core/error.hpp"
#include "common/plot/mission_data.hpp"
#include "common/scenario/scenario_io.hpp"
#include "coordinator/allocation/allocator.hpp"
#include "tools/tcf/command.hpp"

namespace tcf::cli::cmd_allocate {
namespace {

using tcf::alloc::AllocationResult;

struct Flags {
  std::string scenario;
  std::string algorithm;
  std::string objective = "minmax";
  std::vector<std::string> ignore;
  unsigned long long seed = 1;
  long iterations = -1;  // -1: default (1000, or unlimited with a time limit)
  double time_limit_s = 0.0;
  double min_suitability = -1.0;  // < 0: the scenario's
  bool json = false;
  std::string progress;          // file for a JSON line per new best; "-": stderr
  bool return_to_start = false;  // routes end at their start (mTSP)
};

nlohmann::json to_json(const AllocationResult& r, const Flags& flags) {
  nlohmann::json robots = nlohmann::json::array();
  for (const auto& plan : r.robots) {
    robots.push_back({{"id", plan.robot_id},
                      {"sequence", plan.task_ids},
                      {"usage", plan.usage},
                      {"finish_s", plan.finish_s}});
  }
  nlohmann::json timeline = nlohmann::json::array();
  for (const auto& t : r.timeline) {
    timeline.push_back({{"task", t.task_id},
                        {"robot", t.robot_id},
                        {"arrive_s", t.arrive_s},
                        {"start_s", t.start_s},
                        {"finish_s", t.finish_s}});
  }
  return {{"scenario", r.scenario},
          {"algorithm", to_string(r.algorithm)},
          {"objective", to_string(r.objective)},
          {"ignore", flags.ignore},
          {"seed", flags.seed},
          {"objective_value", r.objective_value},
          {"total_cost", r.total_cost},
          {"max_usage", r.max_usage},
          {"equality_index", r.equality_index},
          {"allocated_tasks", r.allocated_tasks},
          {"unallocated", r.unallocated},
          {"robots", robots},
          {"makespan_s", r.makespan_s},
          {"timeline", timeline},
          {"iterations", r.iterations},
          {"runtime_s", r.runtime_s}};
}

void print_table(const AllocationResult& r, std::ostream& out) {
  const int tasks = r.allocated_tasks + static_cast<int>(r.unallocated.size());
  out << "scenario " << r.scenario << ", " << to_string(r.algorithm) << ", objective "
      << to_string(r.objective) << "\n\n";
  out << "robot  usage (m)  done (s)  task sequence\n";
  char line[64];
  for (const auto& plan : r.robots) {
    std::snprintf(line, sizeof line, "%5d  %9.2f  %8.1f  ", plan.robot_id, plan.usage,
                  plan.finish_s);
    out << line;
    for (size_t k = 0; k < plan.task_ids.size(); ++k) {
      out << (k ? ", " : "") << plan.task_ids[k];
    }
    out << (plan.task_ids.empty() ? "-" : "") << "\n";
  }
  std::snprintf(line, sizeof line, "%.2f", r.total_cost);
  out << "\ntotal cost C          " << line << "\n";
  std::snprintf(line, sizeof line, "%.2f", r.max_usage);
  out << "max usage             " << line << "\n";
  std::snprintf(line, sizeof line, "%.2f", r.objective_value);
  out << "objective F           " << line << "\n";
  std::snprintf(line, sizeof line, "%.2f", r.equality_index);
  out << "equality index E      " << line << "\n";
  out << "tasks allocated       " << r.allocated_tasks << "/" << tasks << "\n";
  if (!r.unallocated.empty()) {
    out << "unallocated           ";
    for (size_t k = 0; k < r.unallocated.size(); ++k) out << (k ? ", " : "") << r.unallocated[k];
    out << "\n";
  }
  std::snprintf(line, sizeof line, "%.1f", r.makespan_s);
  out << "makespan (s)          " << line << "\n";
  std::snprintf(line, sizeof line, "%.4f", r.runtime_s);
  out << "iterations            " << r.iterations << "\nruntime (s)           " << line << "\n";
}

void run(const Flags& flags) {
  tcf::alloc::AllocatorOptions options;
  options.algorithm = *tcf::alloc::algorithm_from_string(flags.algorithm);
  options.problem.objective = *tcf::alloc::objective_from_string(flags.objective);
  options.problem.constraints = tcf::alloc::constraints_ignoring(flags.ignore);
  if (flags.min_suitability >= 0.0) options.problem.min_suitability = flags.min_suitability;
  options.search.time_limit_s = flags.time_limit_s;
  if (flags.iterations >= 0) {
    options.search.iterations = flags.iterations;
  } else if (flags.time_limit_s > 0.0) {
    options.search.iterations = std::numeric_limits<long>::max();
  }
  tcf::Scenario scenario = tcf::load_scenario(flags.scenario);
  if (flags.return_to_start) scenario.return_to_start = true;
  std::ofstream progress_file;
  std::ostream* progress_out = nullptr;
  if (flags.progress == "-") {
    progress_out = &std::cerr;
  } else if (!flags.progress.empty()) {
    progress_file.open(flags.progress);
    if (!progress_file) throw tcf::InputError("--progress: " + flags.progress + ": cannot write");
    progress_out = &progress_file;
  }
  if (progress_out != nullptr) {
    const std::string algorithm = tcf::alloc::to_string(options.algorithm);
    options.progress = [progress_out, algorithm](double time_s, double objective, int allocated) {
      // flushed: a cut-off run keeps its lines
      *progress_out << tcf::plot::progress_line(algorithm, time_s, objective, allocated)
                    << std::endl;
    };
  }
  tcf::Rng rng(flags.seed);
  const AllocationResult result = tcf::alloc::allocate(scenario, options, rng);
  if (flags.json) {
    std::cout << to_json(result, flags).dump(2) << "\n";
  } else {
    print_table(result, std::cout);
  }
}

void setup(CLI::App& app) {
  static Flags flags;
  auto* sub = app.add_subcommand(
      "allocate", "Allocate a scenario's tasks to its robots (thesis Chapter 3 algorithms)");
  sub->add_option("scenario", flags.scenario, "Scenario YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--algorithm,-a", flags.algorithm,
                  "grdta (greedy, Alg. 1), hcta (Alg. 2), genta (Alg. 3), grdhcta (Alg. 6), "
                  "grdgenta (Alg. 7), exact (optimal; small instances only), memetic "
                  "(HGS-style memetic search)")
      ->required()
      ->check(CLI::IsMember(tcf::alloc::algorithm_names()));
  sub->add_option("--objective", flags.objective,
                  "minmax (F = C + max u_i, eq. 3.12), mincost (F = C, eq. 3.26), makespan "
                  "(F = max u_i), sum (F = C)")
      ->check(CLI::IsMember({"minmax", "mincost", "makespan", "sum"}))
      ->capture_default_str();
  sub->add_option("--ignore", flags.ignore,
                  "Constraints to switch off, comma-separated: prerequisites,suitability,capacity")
      ->delimiter(',');
  sub->add_option("--seed", flags.seed, "Random seed (same seed, same result)")
      ->capture_default_str();
  sub->add_option("--iterations", flags.iterations,
                  "Iterations of the metaheuristic (default 1000; unlimited with --time-limit)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--time-limit", flags.time_limit_s,
                  "Wall-clock limit in seconds for the metaheuristic (0: none)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--min-suitability", flags.min_suitability,
                  "s_min in [0, 1] (default: the scenario's, Table A.1: 0.65)")
      ->check(CLI::Range(0.0, 1.0));
  sub->add_flag("--json", flags.json, "Print exactly one JSON object");
  sub->add_option("--progress", flags.progress,
                  "Write one JSON line {time_s, objective, allocated, algorithm} per new best "
                  "to FILE ('-': stderr), for tcf plot convergence; grdta and exact write one");
  sub->add_flag("--return-to-start", flags.return_to_start,
                "Routes end at each robot's start (as scenario key return_to_start: true); "
                "usage includes the way back");
  sub->callback([] { run(flags); });
}

const bool registered = tcf::cli::register_command(setup);

}  // namespace
}  // namespace tcf::cli::cmd_allocate
