// tcf plot: pictures as standalone SVG.
//   tcf plot plan SCENARIO --algorithm A [--seed N] [--iterations N] [--out FILE.svg]
//   tcf plot mission REPORT [--trajectory FILE] [--scenario FILE] [--pois FILE] [--out FILE.svg]
//   tcf plot convergence PROGRESS.jsonl... [--out FILE.svg]
// Without --out the SVG goes to stdout. Progress logs are JSON lines
// {"time_s": t, "objective": F[, "algorithm": name]}, one per improvement.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "common/core/error.hpp"
#include "common/core/rng.hpp"
#include "common/motion/task_path.hpp"
#include "common/perception/poi_report.hpp"
#include "common/plot/convergence_plot.hpp"
#include "common/plot/mission_data.hpp"
#include "common/plot/mission_plot.hpp"
#include "common/plot/plan_plot.hpp"
#include "common/scenario/scenario_io.hpp"
#include "coordinator/allocation/allocator.hpp"
#include "tools/tcf/command.hpp"

namespace tcf::cli::cmd_plot {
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

struct MissionFlags {
  std::string report;
  std::string trajectory;
  std::string scenario;
  std::string pois;  // ground-truth POIs (YAML pois: list); empty: the scenario's
  std::string out;
};

/// The scenario a report belongs to: --scenario, else the report's scenario_file, else
/// configs/scenarios/<name>.yaml when it exists; none means no task locations or POI truth.
std::optional<tcf::Scenario> report_scenario(const MissionFlags& flags,
                                             const tcf::plot::MissionReport& report) {
  if (!flags.scenario.empty()) return tcf::load_scenario(flags.scenario);
  if (!report.scenario_file.empty()) return tcf::load_scenario(report.scenario_file);
  const auto guess = tcf::default_config_dir() / "scenarios" / (report.scenario + ".yaml");
  if (std::filesystem::exists(guess)) return tcf::load_scenario(guess);
  std::cerr << "tcf plot: no scenario for '" << report.scenario
            << "' (use --scenario): task locations and POI ground truth left out\n";
  return std::nullopt;
}

void run_mission(const MissionFlags& flags) {
  const tcf::plot::MissionReport report = tcf::plot::read_mission_report(flags.report);
  const std::optional<tcf::Scenario> scenario = report_scenario(flags, report);
  std::string trajectory = flags.trajectory;
  if (trajectory.empty()) {
    const auto beside = std::filesystem::path(flags.report).parent_path() / "trajectory.jsonl";
    if (std::filesystem::exists(beside)) trajectory = beside.string();
  }
  tcf::plot::MissionPlotInput input;
  input.report = &report;
  input.scenario = scenario ? &*scenario : nullptr;
  std::vector<tcf::Poi> truth;
  if (!flags.pois.empty()) {
    truth = tcf::perception::load_ground_truth_pois(flags.pois);
    input.ground_truth = &truth;
  }
  if (!trajectory.empty()) input.trajectories = tcf::plot::read_trajectory(trajectory);
  emit(tcf::plot::mission_plot(input), flags.out);
}

struct ConvergenceFlags {
  std::vector<std::string> files;
  std::string out;
};

void run_convergence(const ConvergenceFlags& flags) {
  tcf::plot::ConvergencePlotInput input;
  for (const auto& file : flags.files) input.series.push_back(tcf::plot::read_progress(file));
  emit(tcf::plot::convergence_plot(input), flags.out);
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

  static MissionFlags mission;
  auto* mission_cmd = plot->add_subcommand(
      "mission", "Trajectories, usage and POI estimates of a mission (Fig. 6.3, 6.4, 6.7)");
  mission_cmd->add_option("report", mission.report, "report.json of the coordinator")
      ->required()
      ->check(CLI::ExistingFile);
  mission_cmd
      ->add_option("--trajectory", mission.trajectory,
                   "trajectory.jsonl of the sim (default: next to the report)")
      ->check(CLI::ExistingFile);
  mission_cmd
      ->add_option("--scenario", mission.scenario,
                   "Scenario YAML (default: configs/scenarios/<report scenario>.yaml)")
      ->check(CLI::ExistingFile);
  mission_cmd
      ->add_option("--pois", mission.pois,
                   "Ground-truth POIs, YAML with a pois: list (default: the scenario's)")
      ->check(CLI::ExistingFile);
  mission_cmd->add_option("--out", mission.out, "Output SVG file (default: stdout)");
  mission_cmd->callback([] { run_mission(mission); });

  static ConvergenceFlags convergence;
  auto* convergence_cmd = plot->add_subcommand(
      "convergence", "Best objective over computation time, one line per run (Fig. 3.6)");
  convergence_cmd
      ->add_option("progress", convergence.files,
                   "Progress logs: JSON lines {\"time_s\", \"objective\"[, \"algorithm\"]}")
      ->required()
      ->check(CLI::ExistingFile);
  convergence_cmd->add_option("--out", convergence.out, "Output SVG file (default: stdout)");
  convergence_cmd->callback([] { run_convergence(convergence); });
}

const bool registered = tcf::cli::register_command(setup);

}  // namespace
}  // namespace tcf::cli::cmd_plot
