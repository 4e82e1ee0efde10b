// coordinator: the thesis's command interface, system monitor and mission planner
// (Table 5.1) as one process over Cyclone DDS. Writes <out>/report.json.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "common/core/clock.hpp"
#include "common/core/command_line.hpp"
#include "common/core/error.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/process.hpp"
#include "common/environment/environment_validate.hpp"
#include "common/motion/task_waypoints.hpp"
#include "common/perception/poi_report.hpp"
#include "coordinator/allocation/allocator.hpp"
#include "coordinator/allocation/environment_legs.hpp"
#include "coordinator/mission/coordinator.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "coordinator: waits for the robots to announce, allocates the scenario's tasks, "
      "publishes the sequences, follows the mission and writes report.json. Exit 0 when "
      "every task is done, 1 when the mission ended incomplete, 2 on bad input or "
      "robots that never announced"};
  tcf::mission::CoordinatorConfig config;
  std::string scenario_path;
  std::string robots_csv;
  std::string algorithm = "grdgenta";
  std::string objective = tcf::alloc::to_string(config.allocation.problem.objective);
  tcf::dds::DdsOptions dds;
  bool print_robots = false;
  bool plan_only = false;
  app.add_option("--scenario", scenario_path, "Scenario YAML, or thesis CSV task list")->required();
  app.add_option("--robots-csv", robots_csv, "Robots CSV (Table A.4) when --scenario is a CSV");
  app.add_option("--algorithm", algorithm, "Allocation algorithm")
      ->check(CLI::IsMember(tcf::alloc::algorithm_names()))
      ->capture_default_str();
  app.add_option("--objective", objective, "Allocation objective")->capture_default_str();
  std::vector<std::string> ignore;
  app.add_option("--ignore", ignore,
                 "Constraints the allocation switches off, comma-separated: "
                 "prerequisites,suitability,capacity (ignored prerequisites are not sent to the "
                 "robots either)")
      ->delimiter(',');
  app.add_option("--iterations", config.allocation.search.iterations,
                 "Iterations of the metaheuristic (HCTA / GenTA)")
      ->check(CLI::Range(0L, 100000000L))
      ->capture_default_str();
  app.add_option("--time-limit", config.allocation.search.time_limit_s,
                 "Wall-clock limit of the metaheuristic's search, s (0: none; e.g. 0.5 for "
                 "fleets of hundreds of robots, where 1000 GrdGenTA iterations take long)")
      ->check(CLI::Range(0.0, 86400.0))
      ->capture_default_str();
  app.add_option("--seed", config.seed, "Seed of the allocation's random generator")
      ->capture_default_str();
  app.add_option("--out", config.out_dir, "Folder for report.json")->capture_default_str();
  app.add_option("--announce-timeout-s", config.announce_timeout_s,
                 "Wait this long for every robot to announce")
      ->check(CLI::Range(0.1, 86400.0))
      ->capture_default_str();
  app.add_option("--mission-timeout-s", config.mission_timeout_s,
                 "End the mission after this much wall-clock time")
      ->check(CLI::Range(1.0, 864000.0))
      ->capture_default_str();
  app.add_option("--silence-timeout-s", config.silence_timeout_s,
                 "End the mission when the sim sends nothing new for this long")
      ->check(CLI::Range(1.0, 86400.0))
      ->capture_default_str();
  app.add_option("--stall-timeout-s", config.stall_timeout_s,
                 "Abort when no robot makes progress against its plan (a task done, a task phase "
                 "changed, a robot closer to its next task) for this much simulated time")
      ->check(CLI::Range(1.0, 1e9))
      ->capture_default_str();
  app.add_option("--liveliness-grace-s", config.liveliness_grace_s,
                 "Report a robot whose fleet/state liveliness ended lost only after it stayed "
                 "silent this long (its agent may be restarted); 0: at once")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str();
  app.add_option("--progress-period-s", config.progress_period_s, "Progress line period")
      ->check(CLI::Range(0.05, 3600.0))
      ->capture_default_str();
  std::string pois_path;
  app.add_option("--pois", pois_path,
                 "Ground-truth POIs (YAML with a pois: list) to evaluate the estimates against; "
                 "default: the scenario's")
      ->check(CLI::ExistingFile);
  app.add_flag("--resume", config.resume,
               "Take over the running mission from <out>/coordinator_journal.json and DDS "
               "(a restarted coordinator) instead of allocating");
  app.add_flag("--print-robots", print_robots,
               "Print the scenario's robot ids (one line, space separated) and exit");
  app.add_flag("--plan-only", plan_only,
               "Load and allocate as at start-up, print one JSON line (load_s, allocate_s, "
               "allocated, objective, planned makespan) and exit; no DDS");
  tcf::dds::add_dds_options(app, dds);
  if (const auto code = tcf::parse_command_line(app, argc, argv)) return *code;

  return tcf::process::run_main("coordinator", [&] {
    config.allocation.algorithm = *tcf::alloc::algorithm_from_string(algorithm);
    const auto parsed_objective = tcf::alloc::objective_from_string(objective);
    if (!parsed_objective)
      throw tcf::InputError("--objective: unknown objective '" + objective + "'");
    config.allocation.problem.objective = *parsed_objective;
    config.allocation.problem.constraints = tcf::alloc::constraints_ignoring(ignore);
    const auto load_started = std::chrono::steady_clock::now();
    tcf::Scenario scenario = tcf::process::load_scenario_arg(scenario_path, robots_csv);
    const double load_s = tcf::seconds_since(load_started);
    // A plan made without prerequisites is executed without them: waiting for them could
    // deadlock robots whose orders were never checked against each other.
    if (!config.allocation.problem.constraints.prerequisites) {
      for (tcf::Task& task : scenario.tasks) task.prerequisites.clear();
    }
    if (!scenario.environment.empty()) {  // reachable tasks, robots clear of obstacles
      tcf::environment::validate_environment(scenario, tcf::motion::task_waypoints(scenario));
      config.allocation.problem.legs = tcf::alloc::leg_model_for(scenario);  // kept for re-plans
    }
    if (print_robots) {
      for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
        std::printf(i == 0 ? "%d" : " %d", scenario.robots[i].id);
      }
      std::printf("\n");
      return 0;
    }
    if (plan_only) {  // the allocation Coordinator::allocate() makes, without DDS
      tcf::Rng rng(config.seed);
      const auto a = tcf::alloc::allocate(scenario, config.allocation, rng);
      const nlohmann::json line = {{"scenario", scenario.name},
                                   {"robots", scenario.robots.size()},
                                   {"tasks", scenario.tasks.size()},
                                   {"algorithm", tcf::alloc::to_string(a.algorithm)},
                                   {"load_s", load_s},
                                   {"allocate_s", a.runtime_s},
                                   {"allocated", a.allocated_tasks},
                                   {"objective", a.objective_value},
                                   {"planned_makespan_s", a.makespan_s}};
      std::printf("%s\n", line.dump().c_str());
      return 0;
    }
    if (!pois_path.empty())
      config.ground_truth_pois = tcf::perception::load_ground_truth_pois(pois_path);
    tcf::dds::Participant participant(dds, "coordinator");
    tcf::mission::Coordinator coordinator(participant, scenario, config);
    return coordinator.run();
  });
}
