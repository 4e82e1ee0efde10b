// robot_agent --id N: one robot's agent process (thesis Table 5.2) over Cyclone DDS;
// robot_agent --ids 0-99: many robots' agents in one process (simulation at scale).
#include <fmt/format.h>

#include <CLI/CLI.hpp>

#include "common/core/command_line.hpp"
#include "common/core/error.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/process.hpp"
#include "robot_agent/agent/agent_host.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "robot_agent: announces robot N, receives its task sequence and drives it in "
      "lockstep with the sim (reads r<N>/truth, writes r<N>/cmd_vel); with --ids, one agent "
      "per robot in this process, each with its own topics"};
  tcf::agent::AgentConfig config;
  std::string scenario_path;
  std::string robots_csv;
  std::string planner = "orca";
  tcf::dds::DdsOptions dds;
  std::string ids_text;
  auto* id_option = app.add_option("--id", config.robot_id, "Robot id r_i in the scenario");
  auto* ids_option = app.add_option("--ids", ids_text,
                                    "Robots of this process: ids and ranges, e.g. 0-99 or 1,4,7-9");
  id_option->excludes(ids_option);
  ids_option->excludes(id_option);
  app.add_option("--scenario", scenario_path,
                 "Scenario YAML or thesis CSV task list (the robot's own type and start)")
      ->required();
  app.add_option("--robots-csv", robots_csv, "Robots CSV (Table A.4) when --scenario is a CSV");
  app.add_option("--planner", planner, "Collision avoidance: orca or rvo (Appendix A3)")
      ->check(CLI::IsMember({"orca", "rvo"}))
      ->capture_default_str();
  app.add_option("--time-horizon-s", config.time_horizon_s, "ORCA time horizon tau in seconds")
      ->check(CLI::Range(0.1, 100.0))
      ->capture_default_str();
  app.add_option("--idle-timeout-s", config.idle_timeout_s,
                 "Give up when no truth snapshot arrives for this many seconds")
      ->check(CLI::Range(0.1, 86400.0))
      ->capture_default_str();
  app.add_option("--plan-timeout-s", config.plan_timeout_s,
                 "Wait this long for the task sequence a snapshot names")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  app.add_option("--pose-noise-m", config.pose_noise.position_m,
                 "UAV cameras: error (standard deviation per axis, m) of the pose the tags are "
                 "localised from, per frame")
      ->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  app.add_option("--pose-noise-rad", config.pose_noise.angle_rad,
                 "UAV cameras: error (standard deviation of roll, pitch, yaw, rad) of that pose")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--pose-noise-seed", config.pose_noise_seed, "Seed of that error (plus the id)")
      ->capture_default_str();
  bool per_robot_lockstep = false;
  app.add_flag("--per-robot-lockstep", per_robot_lockstep,
               "With several --ids: keep each robot's own r<i>/truth and r<i>/cmd_vel instead of "
               "one batch per step each way for the process (same results, slower)");
  std::string journal_path;
  bool resume = false;
  app.add_option("--journal", journal_path,
                 "Journal every answered step of this process's robots to FILE (written before "
                 "each answer goes out), so that a restarted process can --resume");
  app.add_flag("--resume", resume,
               "Restarted after a crash: replay the --journal FILE (same arguments as before) and "
               "carry on from the step after it; no journal yet: start afresh. A journal that "
               "does not hold is bad input (exit 2, naming the file)")
      ->needs("--journal");
  tcf::dds::add_dds_options(app, dds);
  if (const auto code = tcf::parse_command_line(app, argc, argv)) return *code;
  config.planner = *tcf::motion::planner_from_string(planner);
  if (id_option->count() == 0 && ids_option->count() == 0) {
    fmt::print(stderr, "robot_agent: --id or --ids is required (see --help)\n");
    return tcf::kExitBadInput;
  }
  const std::string label =
      id_option->count() > 0 ? fmt::format("r{}", config.robot_id) : "r" + ids_text;
  return tcf::process::run_main(label, [&] {
    const std::vector<int> ids = id_option->count() > 0
                                     ? std::vector<int>{config.robot_id}
                                     : tcf::agent::parse_robot_ids(ids_text, "--ids");
    const tcf::Scenario scenario = tcf::process::load_scenario_arg(scenario_path, robots_csv);
    // Read (or started) before joining DDS: a bad journal is bad input, found at once.
    std::unique_ptr<tcf::agent::AgentJournal> journal;
    if (!journal_path.empty()) {
      journal = std::make_unique<tcf::agent::AgentJournal>(journal_path, ids, resume);
    }
    tcf::dds::Participant participant(dds, "robot_agent " + label);
    tcf::agent::AgentHost host(participant, scenario, ids, config, !per_robot_lockstep,
                               std::move(journal));
    return host.run();
  });
}
