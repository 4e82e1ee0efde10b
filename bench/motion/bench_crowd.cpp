// bench_motion_crowd: the circle scenario (N agents on a circle of radius 0.8 N m swap to
// antipodal points; radius 1.5 m, V_max 2 m/s, preferred speed 1 m/s, neighbour distance
// 15 m, 10 neighbours, tau 10 s, dt 0.25 s) for several N, planners and thread counts, and
// with --scenarios blocks roadmap RVO2's obstacle examples (rvo2_examples.hpp; fixed 100
// agents, so --agents does not apply to them).
// Prints one JSON object per run (one line each) and, with --out, writes them as an array.
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "common/core/error.hpp"
#include "robot_agent/motion/crowd_scenarios.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Circle-scenario crowd benchmark of tcf_motion (RVO of Appendix A3 and ORCA)"};
  std::vector<int> agents{100, 250, 1000, 5000};
  std::vector<std::string> planners{"orca"};
  std::vector<int> threads{1, 2};
  std::vector<std::string> scenarios{"circle"};
  int steps_max = -1;
  double skin_m = tcf::motion::CrowdParams{}.neighbor_skin_m;
  std::string out;
  app.add_option("--agents", agents, "agent counts (default 100 250 1000 5000)");
  app.add_option("--planners", planners, "orca and/or rvo (default orca)");
  app.add_option("--threads", threads, "thread counts (default 1 2)");
  app.add_option("--scenarios", scenarios, "circle, blocks, roadmap, ... (default circle)");
  app.add_option("--steps-max", steps_max, "cap on steps per run (default: the scenario's)");
  app.add_option("--neighbor-skin-m", skin_m,
                 "skin of the neighbour lists, >= 0.001 (0: k-d tree search every step; default "
                 "the planner's)");
  app.add_option("--out", out, "write the results as a JSON array to this file");
  CLI11_PARSE(app, argc, argv);

  nlohmann::json all = nlohmann::json::array();
  try {
    if (!(skin_m == 0.0 || skin_m >= 1e-3)) {
      throw tcf::InputError("--neighbor-skin-m: must be 0 or >= 0.001 (got " +
                            std::to_string(skin_m) + ")");
    }
    for (const std::string& name : planners) {
      const auto planner = tcf::motion::planner_from_string(name);
      if (!planner) throw tcf::InputError("--planners: '" + name + "' is not rvo or orca");
      for (const std::string& scenario : scenarios) {
        const bool circle = scenario == "circle";
        for (const int n : circle ? agents : std::vector<int>{0}) {
          for (const int t : threads) {
            tcf::motion::CrowdRunOptions options;
            options.threads = t;
            options.steps_max = steps_max;
            auto s = tcf::motion::make_crowd_scenario(scenario, n, *planner);
            s.crowd.neighbor_skin_m = skin_m;
            const auto r = tcf::motion::run_crowd(s, options);
            nlohmann::json j = tcf::motion::to_json(r);
            j["hardware_threads"] = std::thread::hardware_concurrency();
            j["neighbor_skin_m"] = skin_m;
            std::cout << j.dump() << std::endl;
            all.push_back(j);
          }
        }
      }
    }
  } catch (const tcf::InputError& e) {
    std::cerr << "bench_motion_crowd: " << e.what() << "\n";
    return tcf::kExitBadInput;
  }
  if (!out.empty()) {
    std::ofstream f(out);
    if (!f) {
      std::cerr << "bench_motion_crowd: cannot write " << out << "\n";
      return tcf::kExitBadInput;
    }
    f << all.dump(2) << "\n";
  }
  return 0;
}
