// tcf plot: pictures as standalone SVG.
//   tcf plot plan SCENARIO --algorithm A [--seed N] [--iterations N] [--out FILE.svg]
//   tcf plot mission REPORT [--trajectory FILE] [--out FILE.svg]
//   tcf plot convergence PROGRESS.jsonl... [--out FILE.svg]
// Without --out the SVG goes to stdout.
#include <fmt/format.h>

#include <iostream>
#include <string>
#include <vector>

#include "common/core/error.hpp"
#include "common/core/rng.hpp"
#include "common/plot/plan_plot.hpp"
#include "common/scenario/scenario_io.hpp"
#include "coordinator/allocation/allocator.hpp"
#include "robot_agent/motion/task_path.hpp"
#include "tools/tcf/command.hpp"

namespace {

void emit(const tcf::plot::SvgDocument& svg, const std::string& out) {
  if (out.empty()) {
    std::cout << svg.str();
  } else {
    svg.save(out);
    std::cerr << "tcf plot: wrote " << out << "\n";
  }
}

/// Paths robots follow while performing their tasks (raster C, patrol D), from the motion
/// library, so the picture shows exactly what the agents will fly / drive.
std::map<int, std::vector<Eigen::Vector2d>> task_paths(const tcf::Scenario& scenario,
                                                       const tcf::alloc::AllocationResult& plan) {
  std::map<int, std::vector<Eigen::Vector2d>> paths;
  for (std::size_t r = 0; r < plan.robots.size(); ++r) {
    const tcf::Robot& robot = scenario.robots[scenario.robot_index(plan.robots[r].robot_id)];
    Eigen::Vector3d position = robot.start;
    for (const int id : plan.robots[r].task_ids) {
      const tcf::Task& task = scenario.tasks[scenario.task_index(id)];
      const auto path =
          tcf::motion::plan_task_path(task, robot.type, scenario.params(robot.type), position);
      if (path.waypoints.size() > 1) {
        auto& points = paths[id];
        for (const auto& w : path.waypoints) points.emplace_back(w.position_m.head<2>());
      }
      position = path.waypoints.back().position_m;
    }
  }
  return paths;
}

struct PlanFlags {
  std::string scenario;
  std::string algorithm = "grdgenta";
  std::uint64_t seed = 1;
  long iterations = 1000;
  std::string out;
};

void run_plan(const PlanFlags& flags) {
  const tcf::Scenario scenario = tcf::load_scenario(flags.scenario);
  tcf::alloc::AllocatorOptions options;
  const auto algorithm = tcf::alloc::algorithm_from_string(flags.algorithm);
  if (!algorithm) {
    std::string names;
    for (const auto& n : tcf::alloc::algorithm_names()) names += (names.empty() ? "" : ", ") + n;
    throw tcf::InputError(
        fmt::format("--algorithm: unknown algorithm '{}' (one of {})", flags.algorithm, names));
  }
  options.algorithm = *algorithm;
  options.search.iterations = flags.iterations;
  tcf::Rng rng(flags.seed);
  const tcf::alloc::AllocationResult plan = tcf::alloc::allocate(scenario, options, rng);

  tcf::plot::PlanPlotInput input;
  input.scenario = &scenario;
  for (const auto& robot : plan.robots) {
    input.sequences.push_back(robot.task_ids);
    input.usage_m.push_back(robot.usage);
  }
  input.task_paths = task_paths(scenario, plan);
  input.title = fmt::format("{}: {} allocation", scenario.name, tcf::alloc::to_string(*algorithm));
  input.subtitle = fmt::format(
      "C = {:.2f} m, max u = {:.2f} m, F = {:.2f} m, E = {:.3f}, {} of {} tasks, "
      "makespan {:.1f} s",
      plan.total_cost, plan.max_usage, plan.objective_value, plan.equality_index,
      plan.allocated_tasks, scenario.tasks.size(), plan.makespan_s);
  emit(tcf::plot::plan_plot(input), flags.out);
}

void setup(CLI::App& app) {
  auto* plot = app.add_subcommand("plot", "Pictures (SVG) of plans, missions and convergence");
  plot->require_subcommand(1);

  static PlanFlags plan;
  auto* plan_cmd = plot->add_subcommand("plan", "Allocate a scenario and draw the plan (Fig. 6.2)");
  plan_cmd->add_option("scenario", plan.scenario, "Scenario YAML")
      ->required()
      ->check(CLI::ExistingFile);
  plan_cmd->add_option("--algorithm", plan.algorithm, "grdta, hcta, genta, grdhcta, grdgenta")
      ->capture_default_str();
  plan_cmd->add_option("--seed", plan.seed, "Seed of the random generator")->capture_default_str();
  plan_cmd->add_option("--iterations", plan.iterations, "Iterations of the metaheuristic, >= 0")
      ->capture_default_str();
  plan_cmd->add_option("--out", plan.out, "Output SVG file (default: stdout)");
  plan_cmd->callback([] { run_plan(plan); });
}

const bool registered = tcf::cli::register_command(setup);

}  // namespace
