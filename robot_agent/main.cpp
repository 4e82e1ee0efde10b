// robot_agent --id N: one robot's agent process (thesis Table 5.2) over Cyclone DDS.
#include <fmt/format.h>

#include <CLI/CLI.hpp>

#include "common/core/error.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/process.hpp"
#include "robot_agent/agent/robot_agent.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "robot_agent: announces robot N, receives its task sequence and drives it in "
      "lockstep with the sim (reads sim/truth, writes r<N>/cmd_vel)"};
  tcf::agent::AgentConfig config;
  std::string scenario_path;
  std::string robots_csv;
  std::string planner = "orca";
  tcf::dds::DdsOptions dds;
  app.add_option("--id", config.robot_id, "Robot id r_i in the scenario")->required();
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
  tcf::dds::add_dds_options(app, dds);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : tcf::kExitBadInput;
  }
  config.planner = *tcf::motion::planner_from_string(planner);

  return tcf::process::run_main(fmt::format("r{}", config.robot_id), [&] {
    const tcf::Scenario scenario = tcf::process::load_scenario_arg(scenario_path, robots_csv);
    tcf::dds::Participant participant(dds, fmt::format("robot_agent r{}", config.robot_id));
    tcf::agent::RobotAgent agent(participant, scenario, config);
    return agent.run();
  });
}
