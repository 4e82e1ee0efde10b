// bench_fleet: runs whole missions over DDS through scripts/launch.sh (the README's main
// job) and prints one JSON object with, per mission, the launcher's wall time (process
// start to exit, discovery included), the mission's wall time from the report (sequences
// published to the sim's last snapshot), the steps and the step rate; median and range
// over --rounds runs, and the planned and flown total cost C and objective F (the thesis's
// Tables 6.3, 6.7, 6.10, 6.11 compare the same). Each run uses its own DDS domain.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "bench/fleet/scale_missions.hpp"
#include "common/core/clock.hpp"
#include "common/core/error.hpp"
#include "tests/integration/harness.hpp"

namespace {

struct Mission {
  std::string label;
  std::string scenario;
  std::vector<std::string> extra;  ///< launcher options
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_fleet: whole missions over DDS (launch.sh), wall time and step rate"};
  int rounds = 3;
  int domain = 190;
  bool camera = true;
  app.add_option("--rounds", rounds, "Runs per mission")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  app.add_option("--domain", domain, "First DDS domain id (one per run)")->capture_default_str();
  app.add_flag("!--no-camera", camera, "Skip the 16T-3R mission with camera frames");
  bool scale = false;
  bool thousand = true;
  app.add_flag("--scale", scale,
               "Instead: generated fleets of 100 robots (one process each, and 10 per process) "
               "and 1000 robots (100 per process), cameras off: steps/s, start-up, memory");
  app.add_flag("!--no-thousand", thousand, "With --scale: skip the 1000-robot mission");
  CLI11_PARSE(app, argc, argv);
  if (scale) {
    nlohmann::json out;
    out["rounds"] = rounds;
    out["scale"] = tcf::bench::run_scale_missions({rounds, domain, thousand});
    std::cout << out.dump(2) << std::endl;
    return 0;
  }

  using tcf::test::scenario_path;
  std::vector<Mission> missions = {
      {"6T-2R grdta", "6T-2R", {"--algorithm", "grdta"}},
      // As the thesis ran it (Section 6.2.2, Tables 6.8 and 6.10).
      {"6T-2R grdta, no suitability or prerequisites",
       "6T-2R",
       {"--algorithm", "grdta", "--ignore", "suitability,prerequisites"}},
      {"11T-2R grdta", "11T-2R", {"--algorithm", "grdta"}},
      {"16T-3R grdgenta", "16T-3R", {"--algorithm", "grdgenta", "--camera", "off"}},
      {"31T-6R50 grdgenta", "31T-6R50", {"--algorithm", "grdgenta"}},
  };
  if (camera) {
    missions.push_back({"16T-3R grdgenta + cameras (30 POIs)",
                        "16T-3R",
                        {"--algorithm", "grdgenta", "--camera", "on", "--pois",
                         tcf::test::source_dir() + "/configs/pois/16T-3R.yaml"}});
  }
  nlohmann::json out;
  out["rounds"] = rounds;
  out["missions"] = nlohmann::json::array();
  int run = 0;
  for (const Mission& m : missions) {
    std::vector<double> launcher_s, mission_s, rate;
    long long steps = 0;
    bool completed = true;
    nlohmann::json costs;  // planned and flown C and F (deterministic: any round's)
    for (int r = 0; r < rounds; ++r) {
      const std::string dir = tcf::test::fresh_dir("bench_fleet_" + std::to_string(run));
      const auto start = std::chrono::steady_clock::now();
      // Step rates as measured before missions were recorded: no recording dashboard.
      std::vector<std::string> extra = m.extra;
      extra.push_back("--no-record");
      const int code =
          tcf::test::run_launcher(scenario_path(m.scenario), dir, domain + run, extra, 300.0);
      launcher_s.push_back(tcf::seconds_since(start));
      ++run;
      const nlohmann::json report = tcf::test::read_json(dir + "/report.json");
      completed = completed && code == 0 && report["completed"].get<bool>();
      steps = report["steps"];
      mission_s.push_back(report["wall_time_s"]);
      rate.push_back(report["step_rate_hz"]);
      costs = {{"planned_total_cost_m", report["planned_total_cost_m"]},
               {"flown_total_cost_m", report["actual_total_cost_m"]},
               {"planned_objective", report["planned_objective"]},
               {"flown_objective", report["actual_objective"]}};
    }
    out["missions"].push_back(
        {{"mission", m.label},
         {"completed", completed},
         {"steps", steps},
         {"launcher_wall_s_median", median(launcher_s)},
         {"launcher_wall_s_max", *std::max_element(launcher_s.begin(), launcher_s.end())},
         {"mission_wall_s_median", median(mission_s)},
         {"mission_wall_s_max", *std::max_element(mission_s.begin(), mission_s.end())},
         {"step_rate_hz_median", median(rate)},
         {"costs", costs}});
  }
  std::cout << out.dump(2) << std::endl;
  return 0;
}
