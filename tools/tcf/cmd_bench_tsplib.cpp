// tcf bench-tsplib [--encoding depot|thesis] [--instances eil51:5,...] [--algorithm A]
//                  [--objective O] [--time-limit S] [--iterations N] [--seeds 1,2,...]
//                  [--dir DIR] [--json-out FILE] [--markdown-out FILE] [--progress-dir DIR]
// Runs an allocator over TSPLIB instances and compares each result with a reference value:
//   depot (standard min-max mTSP, --objective makespan): the best longest tours known (He &
//     Hao's set, LKH-3), target within 1 %;
//   thesis (Section 3.3.1 encoding, --objective minmax): GrdGenTA's F of Tables 3.3/3.4,
//     target at least 10 % lower.
// Prints one JSON object (or writes it to --json-out) and optionally a markdown table.

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "common/core/cpu_time.hpp"
#include "common/core/error.hpp"
#include "common/plot/mission_data.hpp"
#include "coordinator/allocation/allocator.hpp"
#include "coordinator/allocation/tsplib.hpp"
#include "tools/tcf/command.hpp"

namespace tcf::cli::cmd_bench_tsplib {
namespace {

using nlohmann::json;
namespace alloc = tcf::alloc;

struct Reference {
  std::string instance;
  int robots;
  double value;  // best known (depot) or thesis GrdGenTA (thesis)
};

// Standard min-max mTSP, longest tour (docs/benchmarks/allocation_advanced.md; eil51 m7, berlin52
// m5/m7, eil76 m7 provably optimal: twice the distance to the farthest city).
const Reference kDepot[] = {
    {"eil51", 3, 159.57},     {"eil51", 5, 118.13},     {"eil51", 7, 112.07},
    {"berlin52", 3, 3069.59}, {"berlin52", 5, 2440.92}, {"berlin52", 7, 2440.92},
    {"eil76", 3, 195.72},     {"eil76", 5, 142.88},     {"eil76", 7, 127.56},
    {"rat99", 3, 517.72},     {"rat99", 5, 450.33},     {"rat99", 7, 437.48},
};
// Thesis encoding, F = C + max u_i: GrdGenTA (Table 3.3: eil51 m5 at 6000 iterations;
// Table 3.4: 3000 iterations).
const Reference kThesis[] = {
    {"eil51", 3, 772.13},      {"eil51", 5, 710.99},  {"eil51", 7, 785.06},
    {"berlin52", 5, 14377.49}, {"eil76", 7, 1133.42},
};

struct Flags {
  std::string encoding = "depot";
  std::vector<std::string> instances;
  std::string algorithm = "memetic";
  std::string objective;       // empty: makespan (depot) / minmax (thesis)
  double time_limit_s = -1.0;  // < 0: 10 (depot) / 5 (thesis)
  long iterations = -1;
  std::vector<unsigned long long> seeds{1};
  std::string dir = std::string(TCF_SOURCE_DIR) + "/bench/tsplib";
  std::string json_out;
  std::string markdown_out;
  std::string progress_dir;
};

struct Run {
  std::string instance;
  int robots = 0;
  unsigned long long seed = 0;
  double value = 0.0;
  double runtime_s = 0.0;
  double time_to_best_s = 0.0;
  double time_to_target_s = -1.0;  // first time the target was met, -1 if never
  double cpu_s = 0.0;              // process CPU time of the run
  double cpu_to_target_s = -1.0;   // CPU time when the target was first met
  long iterations = 0;
};

// The 1-minute load average (Linux), to tell whether the machine was shared.
double load_average() {
  std::ifstream file("/proc/loadavg");
  double load = -1.0;
  file >> load;
  return load;
}

std::vector<Reference> selected(const Flags& flags) {
  const bool depot = flags.encoding == "depot";
  std::vector<Reference> all(depot ? std::begin(kDepot) : std::begin(kThesis),
                             depot ? std::end(kDepot) : std::end(kThesis));
  if (flags.instances.empty()) return all;
  std::vector<Reference> out;
  for (const std::string& item : flags.instances) {
    const auto colon = item.find(':');
    if (colon == std::string::npos) {
      throw tcf::InputError("--instances: '" + item + "' is not NAME:ROBOTS (e.g. eil51:5)");
    }
    Reference r{item.substr(0, colon), 0, std::numeric_limits<double>::quiet_NaN()};
    try {
      r.robots = std::stoi(item.substr(colon + 1));
    } catch (const std::exception&) {
      throw tcf::InputError("--instances: '" + item + "': robots must be an integer");
    }
    if (r.robots < 1) throw tcf::InputError("--instances: '" + item + "': robots must be >= 1");
    for (const Reference& known : all) {
      if (known.instance == r.instance && known.robots == r.robots) r.value = known.value;
    }
    out.push_back(r);
  }
  return out;
}

// Target: within 1 % of the best known (depot), 10 % below GrdGenTA (thesis).
double target_of(const Flags& flags, double reference) {
  return flags.encoding == "depot" ? reference * 1.01 : reference * 0.9;
}

Run run_one(const Flags& flags, const Reference& ref, unsigned long long seed, double target) {
  const auto encoding =
      flags.encoding == "depot" ? alloc::TsplibEncoding::kMtsp : alloc::TsplibEncoding::kThesis;
  const std::string path = flags.dir + "/" + ref.instance + ".tsp";
  const tcf::Scenario scenario =
      alloc::tsplib_scenario(alloc::read_tsplib(path), ref.robots, encoding);
  alloc::AllocatorOptions options;
  options.algorithm = *alloc::algorithm_from_string(flags.algorithm);
  options.problem.objective = *alloc::objective_from_string(flags.objective);
  options.search.time_limit_s = flags.time_limit_s;
  options.search.iterations =
      flags.iterations >= 0 ? flags.iterations : std::numeric_limits<long>::max();
  Run run;
  run.instance = ref.instance;
  run.robots = ref.robots;
  run.seed = seed;
  std::ofstream progress;
  if (!flags.progress_dir.empty()) {
    const std::string file = flags.progress_dir + "/" + ref.instance + "-m" +
                             std::to_string(ref.robots) + "-" + flags.algorithm + "-s" +
                             std::to_string(seed) + ".jsonl";
    progress.open(file);
    if (!progress) throw tcf::InputError("--progress-dir: cannot write " + file);
  }
  const double cpu_start = tcf::process_cpu_s();
  if (options.algorithm == alloc::Algorithm::kMemetic) {
    options.progress = [&](double time_s, double objective, int) {
      run.time_to_best_s = time_s;
      if (run.time_to_target_s < 0.0 && objective <= target) {
        run.time_to_target_s = time_s;
        run.cpu_to_target_s = tcf::process_cpu_s() - cpu_start;
      }
      if (progress) {
        progress << tcf::plot::progress_line(flags.algorithm, time_s, objective) << "\n";
      }
    };
  }
  tcf::Rng rng(seed);
  const alloc::AllocationResult result = alloc::allocate(scenario, options, rng);
  run.cpu_s = tcf::process_cpu_s() - cpu_start;
  run.value = result.objective_value;
  run.runtime_s = result.runtime_s;
  run.iterations = result.iterations;
  if (options.algorithm != alloc::Algorithm::kMemetic) {
    run.time_to_best_s = result.runtime_s;
    if (run.value <= target)
      run.time_to_target_s = result.runtime_s, run.cpu_to_target_s = run.cpu_s;
  }
  return run;
}

std::string fixed(double x, int decimals) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(decimals);
  out << x;
  return out.str();
}

void run(Flags flags) {
  const bool depot = flags.encoding == "depot";
  if (flags.objective.empty()) flags.objective = depot ? "makespan" : "minmax";
  if (flags.time_limit_s < 0.0) flags.time_limit_s = depot ? 10.0 : 5.0;
  if (flags.time_limit_s <= 0.0 && flags.iterations < 0) {
    throw tcf::InputError("--time-limit 0 needs --iterations");
  }
  if (!std::filesystem::is_directory(flags.dir)) {
    throw tcf::InputError("--dir: " + flags.dir + " is not a directory");
  }
  const double load_before = load_average();
  json runs = json::array(), summary = json::array();
  std::ostringstream table;
  table << "| instance | m | reference | target | best | mean | worst | mean gap | "
           "time to best (s) | time to target (s) | CPU to target (s) | target met |\n"
           "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Reference& ref : selected(flags)) {
    const double target = target_of(flags, ref.value);
    double best = std::numeric_limits<double>::infinity(), worst = -best, sum = 0.0;
    double time_sum = 0.0, target_sum = 0.0, cpu_sum = 0.0;
    int met = 0;
    for (unsigned long long seed : flags.seeds) {
      const Run r = run_one(flags, ref, seed, target);
      const double gap = (r.value - ref.value) / ref.value * 100.0;
      runs.push_back(
          {{"instance", r.instance},
           {"robots", r.robots},
           {"seed", r.seed},
           {"value", r.value},
           {"reference", std::isnan(ref.value) ? json() : json(ref.value)},
           {"gap_percent", std::isnan(gap) ? json() : json(gap)},
           {"target", std::isnan(target) ? json() : json(target)},
           {"target_met", r.value <= target},
           {"runtime_s", r.runtime_s},
           {"time_to_best_s", r.time_to_best_s},
           {"time_to_target_s", r.time_to_target_s < 0 ? json() : json(r.time_to_target_s)},
           {"iterations", r.iterations}});
      best = std::min(best, r.value);
      worst = std::max(worst, r.value);
      sum += r.value;
      time_sum += r.time_to_best_s;
      if (r.value <= target) {
        ++met;
        target_sum += r.time_to_target_s;
        cpu_sum += r.cpu_to_target_s;
      }
    }
    const int n = static_cast<int>(flags.seeds.size());
    const double mean = sum / n;
    const double gap = (mean - ref.value) / ref.value * 100.0;
    summary.push_back({{"instance", ref.instance},
                       {"robots", ref.robots},
                       {"reference", std::isnan(ref.value) ? json() : json(ref.value)},
                       {"best", best},
                       {"mean", mean},
                       {"worst", worst},
                       {"mean_gap_percent", std::isnan(gap) ? json() : json(gap)},
                       {"mean_time_to_best_s", time_sum / n},
                       {"mean_time_to_target_s", met ? json(target_sum / met) : json()},
                       {"mean_cpu_to_target_s", met ? json(cpu_sum / met) : json()},
                       {"runs_meeting_target", met},
                       {"runs", n}});
    const int d = 2;
    table << "| " << ref.instance << " | " << ref.robots << " | "
          << (std::isnan(ref.value) ? "-" : fixed(ref.value, d)) << " | "
          << (std::isnan(target) ? "-" : fixed(target, d)) << " | " << fixed(best, d) << " | "
          << fixed(mean, d) << " | " << fixed(worst, d) << " | "
          << (std::isnan(gap) ? "-" : fixed(gap, 2) + " %") << " | " << fixed(time_sum / n, 2)
          << " | " << (met ? fixed(target_sum / met, 2) : "-") << " | "
          << (met ? fixed(cpu_sum / met, 2) : "-") << " | " << met << "/" << n << " |\n";
  }
  const json out = {{"benchmark", "tsplib"},
                    {"encoding", flags.encoding},
                    {"algorithm", flags.algorithm},
                    {"objective", flags.objective},
                    {"time_limit_s", flags.time_limit_s},
                    {"iterations", flags.iterations},
                    {"seeds", flags.seeds},
                    {"load_average_before", load_before},
                    {"load_average_after", load_average()},
                    {"summary", summary},
                    {"runs", runs}};
  if (flags.json_out.empty()) {
    std::cout << out.dump(2) << "\n";
  } else {
    std::ofstream(flags.json_out) << out.dump(2) << "\n";
  }
  if (!flags.markdown_out.empty()) std::ofstream(flags.markdown_out) << table.str();
}

void setup(CLI::App& app) {
  static Flags flags;
  auto* sub = app.add_subcommand("bench-tsplib",
                                 "Run an allocator over TSPLIB instances against reference values");
  sub->add_option("--encoding", flags.encoding,
                  "depot: standard min-max mTSP (reference: best known longest tour, target "
                  "+1 %); thesis: Section 3.3.1 encoding (reference: GrdGenTA, target -10 %)")
      ->check(CLI::IsMember({"depot", "thesis"}))
      ->capture_default_str();
  sub->add_option("--instances", flags.instances,
                  "NAME:ROBOTS list, comma-separated (default: every reference instance)")
      ->delimiter(',');
  sub->add_option("--algorithm", flags.algorithm, "Any tcf allocate algorithm")
      ->check(CLI::IsMember(alloc::algorithm_names()))
      ->capture_default_str();
  sub->add_option("--objective", flags.objective,
                  "minmax, mincost, makespan or sum (default: makespan for depot, minmax for "
                  "thesis)")
      ->check(CLI::IsMember({"minmax", "mincost", "makespan", "sum"}));
  sub->add_option("--time-limit", flags.time_limit_s,
                  "Seconds per run (default 10 for depot, 5 for thesis)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--iterations", flags.iterations, "Iteration budget per run (default none)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--seeds", flags.seeds, "Seeds, comma-separated (one run each)")->delimiter(',');
  sub->add_option("--dir", flags.dir, "Folder with NAME.tsp files")->capture_default_str();
  sub->add_option("--json-out", flags.json_out, "Write the JSON here instead of stdout");
  sub->add_option("--markdown-out", flags.markdown_out, "Also write a markdown table here");
  sub->add_option("--progress-dir", flags.progress_dir,
                  "memetic: write each run's progress as JSON lines (for tcf plot convergence)");
  sub->callback([] { run(flags); });
}

const bool registered = tcf::cli::register_command(setup);

}  // namespace
}  // namespace tcf::cli::cmd_bench_tsplib
