// tcf crowd: runs a crowd of agents with RVO (thesis Appendix A3) or ORCA, without DDS, and
// reports arrival, collisions, minimum separation and milliseconds per step.
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "common/core/error.hpp"
#include "robot_agent/motion/crowd_scenarios.hpp"
#include "tools/tcf/command.hpp"

namespace tcf::cli::cmd_crowd {
namespace {

struct CrowdFlags {
  std::string scenario = "circle";
  int agents = -1;
  std::string planner = "orca";
  int steps_max = -1;
  int threads = 1;
  int settle_steps = 0;
  bool json = false;
};

void run(const CrowdFlags& f) {
  const auto planner = tcf::motion::planner_from_string(f.planner);
  if (!planner) throw tcf::InputError("--planner: '" + f.planner + "' is not rvo or orca");
  const bool circle = f.scenario == "circle";
  if (!circle && f.agents >= 0) {
    const auto fixed = tcf::motion::make_crowd_scenario(f.scenario, 0, *planner).agents.size();
    if (static_cast<std::size_t>(f.agents) != fixed) {
      throw tcf::InputError("--agents: scenario " + f.scenario + " has exactly " +
                            std::to_string(fixed) + " agents");
    }
  }
  const auto scenario =
      tcf::motion::make_crowd_scenario(f.scenario, f.agents < 0 ? 100 : f.agents, *planner);
  tcf::motion::CrowdRunOptions options;
  options.steps_max = f.steps_max;
  options.threads = f.threads;
  options.settle_steps = f.settle_steps;
  const auto result = tcf::motion::run_crowd(scenario, options);
  if (f.json) {
    std::cout << tcf::motion::to_json(result).dump() << "\n";
  } else {
    std::cout << tcf::motion::to_json(result).dump(2) << "\n";
  }
  if (!result.all_arrived || result.collisions > 0) tcf::cli::set_exit_code(1);
}

const bool registered = tcf::cli::register_command([](CLI::App& app) {
  auto flags = std::make_shared<CrowdFlags>();
  auto* sub = app.add_subcommand(
      "crowd", "Run a crowd (no DDS) with RVO or ORCA; exit 1 if not all arrive or any collide");
  sub->add_option("--scenario", flags->scenario,
                  "circle | table-a17-1..3 | table-a22-1..3 | blocks | roadmap (RVO2 examples) "
                  "(default circle)");
  sub->add_option("--agents", flags->agents, "number of agents (circle; default 100)")
      ->check(CLI::Range(2, 1000000));
  sub->add_option("--planner", flags->planner, "rvo (thesis Appendix A3) | orca (default)");
  sub->add_option("--steps-max", flags->steps_max, "stop after this many steps")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--threads", flags->threads, "threads computing velocities (default 1)")
      ->check(CLI::Range(1, 64));
  sub->add_option("--settle-steps", flags->settle_steps,
                  "steps to keep running after all arrived (reports settle_motion_m)")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("--json", flags->json, "print one JSON object on one line");
  sub->callback([flags] { run(*flags); });
});

}  // namespace
}  // namespace tcf::cli::cmd_crowd
