// Convergence of GenTA (Algorithm 3), GrdGenTA (Algorithm 7) and the memetic allocator on a
// TSPLIB instance (default eil51 with 5 robots, the thesis's Figure 3.6 case): best F against
// computation time. The memetic search reports each new best itself; GenTA and GrdGenTA are
// deterministic per seed, so their curve is sampled by rerunning them with growing iteration
// budgets (the run with budget i is the first i iterations of any longer run) and timing
// each. Writes one JSON-lines file per algorithm (tcf plot convergence reads them) and an SVG.
//
//   convergence_bench [--instance eil51] [--robots 5] [--encoding thesis|depot]
//                     [--time-limit 10] [--seed 1] [--out-dir docs/benchmarks] [--tsplib DIR]
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>

#include "common/core/clock.hpp"
#include "common/core/error.hpp"
#include "common/plot/convergence_plot.hpp"
#include "common/plot/mission_data.hpp"
#include "coordinator/allocation/allocator.hpp"
#include "coordinator/allocation/tsplib.hpp"

namespace {

using tcf::alloc::Algorithm;
using Clock = std::chrono::steady_clock;

struct Flags {
  std::string instance = "eil51";
  int robots = 5;
  std::string encoding = "thesis";
  double time_limit_s = 10.0;
  unsigned long long seed = 1;
  std::string out_dir = std::string(TCF_SOURCE_DIR) + "/docs/benchmarks";
  std::string tsplib = std::string(TCF_SOURCE_DIR) + "/bench/tsplib";
};

tcf::plot::ProgressSeries run(const tcf::alloc::AllocationProblem& problem, Algorithm algorithm,
                              const Flags& flags) {
  tcf::plot::ProgressSeries series;
  series.label = to_string(algorithm);
  tcf::alloc::SearchParams params;
  if (algorithm == Algorithm::kMemetic) {
    params.iterations = std::numeric_limits<long>::max();
    params.time_limit_s = flags.time_limit_s;
    tcf::Rng rng(flags.seed);
    tcf::alloc::solve(problem, algorithm, params, rng, [&](double t, double f, int) {
      series.time_s.push_back(t);
      series.objective.push_back(f);
    });
    series.time_s.push_back(flags.time_limit_s);  // the line runs to the end of the budget
    series.objective.push_back(series.objective.back());
    return series;
  }
  double best = std::numeric_limits<double>::infinity();
  for (double budget = 1.0;; budget = std::ceil(budget * 1.3)) {
    params.iterations = static_cast<long>(budget);
    tcf::Rng rng(flags.seed);
    const auto started = Clock::now();
    const auto outcome = tcf::alloc::solve(problem, algorithm, params, rng);
    const double elapsed = tcf::seconds_since(started);
    if (elapsed > flags.time_limit_s) break;
    if (outcome.solution.eval.objective < best) {
      best = outcome.solution.eval.objective;
      series.time_s.push_back(elapsed);
      series.objective.push_back(best);
    }
  }
  series.time_s.push_back(flags.time_limit_s);
  series.objective.push_back(best);
  return series;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Convergence of GenTA, GrdGenTA and memetic on a TSPLIB instance"};
  Flags flags;
  app.add_option("--instance", flags.instance, "TSPLIB name")->capture_default_str();
  app.add_option("--robots", flags.robots, "Robots (salesmen)")->capture_default_str();
  app.add_option("--encoding", flags.encoding, "thesis (F = C + max u) or depot (makespan)")
      ->check(CLI::IsMember({"thesis", "depot"}))
      ->capture_default_str();
  app.add_option("--time-limit", flags.time_limit_s, "Seconds per algorithm")
      ->capture_default_str();
  app.add_option("--seed", flags.seed, "Seed")->capture_default_str();
  app.add_option("--out-dir", flags.out_dir, "Where the .jsonl and .svg go")->capture_default_str();
  app.add_option("--tsplib", flags.tsplib, "Folder of .tsp files")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    const bool depot = flags.encoding == "depot";
    const tcf::Scenario scenario = tcf::alloc::tsplib_scenario(
        tcf::alloc::read_tsplib(flags.tsplib + "/" + flags.instance + ".tsp"), flags.robots,
        depot ? tcf::alloc::TsplibEncoding::kMtsp : tcf::alloc::TsplibEncoding::kThesis);
    tcf::alloc::ProblemOptions options;
    options.objective = depot ? tcf::alloc::Objective::kMakespan : tcf::alloc::Objective::kMinMax;
    const tcf::alloc::AllocationProblem problem(scenario, options);
    const std::string stem = flags.out_dir + "/convergence-" + flags.instance + "-m" +
                             std::to_string(flags.robots) + "-" + flags.encoding;
    tcf::plot::ConvergencePlotInput plot;
    plot.title = flags.instance + ", " + std::to_string(flags.robots) + " robots, " +
                 (depot ? "min-max mTSP (longest tour)" : "thesis encoding (F = C + max u)");
    plot.y_label = depot ? "longest tour" : "objective F";
    for (Algorithm a : {Algorithm::kGenTA, Algorithm::kGrdGenTA, Algorithm::kMemetic}) {
      tcf::plot::ProgressSeries series = run(problem, a, flags);
      std::ofstream lines(stem + "-" + series.label + ".jsonl");
      for (std::size_t k = 0; k < series.time_s.size(); ++k) {
        lines << tcf::plot::progress_line(series.label, series.time_s[k], series.objective[k])
              << "\n";
      }
      std::cout << series.label << ": " << series.objective.back() << " after "
                << series.time_s.back() << " s\n";
      plot.series.push_back(std::move(series));
    }
    tcf::plot::convergence_plot(plot).save(stem + ".svg");
    std::cout << "wrote " << stem << ".svg\n";
  } catch (const tcf::InputError& e) {
    std::cerr << e.what() << "\n";
    return tcf::kExitBadInput;
  }
  return 0;
}
