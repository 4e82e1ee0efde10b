// sim: owns time. Integrates every robot's kinematic model in lockstep with the agents
// over Cyclone DDS (DESIGN.md, Lockstep time) and writes the trajectory log.
#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>

#include "common/core/clock.hpp"
#include "common/core/command_line.hpp"
#include "common/core/cpu_time.hpp"
#include "common/core/error.hpp"
#include "common/dds/log.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/process.hpp"
#include "common/perception/poi_report.hpp"
#include "sim/camera_publisher.hpp"
#include "sim/hold_schedule.hpp"
#include "sim/lockstep.hpp"
#include "sim/sim_checkpoint.hpp"
#include "sim/world/trajectory_log.hpp"
#include "sim/world/world.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "sim: lockstep world simulation of a TCF fleet (publishes sim/truth, reads "
      "r<i>/cmd_vel, writes trajectory.jsonl)"};
  std::string scenario_path;
  std::string robots_csv;
  std::string out_dir = ".";
  double dt_s = 0.1;
  tcf::sim::LockstepParams params;
  tcf::dds::DdsOptions dds;
  std::string camera = "auto";
  std::string pois_path;
  tcf::sim::RenderParams render;
  std::uint64_t camera_seed = 7;
  app.add_option("--scenario", scenario_path, "Scenario YAML, or thesis CSV task list")->required();
  app.add_option("--robots-csv", robots_csv, "Robots CSV (Table A.4) when --scenario is a CSV");
  app.add_option("--out", out_dir, "Folder for the trajectory log")->capture_default_str();
  std::string trajectory_format = "jsonl";
  app.add_option("--trajectory-format", trajectory_format,
                 "Trajectory log: jsonl (trajectory.jsonl) or compact (trajectory.tcft, the same "
                 "lines by `tcf trajectory cat`; for large fleets)")
      ->check(CLI::IsMember({"jsonl", "compact"}))
      ->capture_default_str();
  app.add_option("--dt", dt_s, "Step length in seconds")
      ->check(CLI::Range(1e-4, 10.0))
      ->capture_default_str();
  app.add_option("--step-timeout-s", params.step_timeout_s,
                 "Wall-clock seconds a robot has to answer a step before it is reported lost")
      ->check(CLI::Range(0.01, 3600.0))
      ->capture_default_str();
  app.add_option("--start-timeout-s", params.start_timeout_s,
                 "Wall-clock seconds to wait for the mission to start and the first answers")
      ->check(CLI::Range(0.01, 3600.0))
      ->capture_default_str();
  app.add_option("--max-steps", params.max_steps, "Stop after this many steps")
      ->check(CLI::Range(1LL, 100000000LL))
      ->capture_default_str();
  app.add_option("--camera", camera,
                 "UAV camera frames: on, off, or auto (on when there are POIs to see)")
      ->check(CLI::IsMember({"auto", "on", "off"}))
      ->capture_default_str();
  app.add_option("--pois", pois_path,
                 "POIs to draw (YAML with a pois: list); default: the scenario's")
      ->check(CLI::ExistingFile);
  app.add_option("--image-noise-gray", render.noise_sigma_gray,
                 "Gaussian image noise, standard deviation in gray levels")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  app.add_option("--image-blur-px", render.blur_sigma_px, "Gaussian blur of the frames (px)")
      ->check(CLI::Range(0.0, 20.0))
      ->capture_default_str();
  app.add_option("--camera-seed", camera_seed, "Seed of the image noise (plus the robot id)")
      ->capture_default_str();
  std::vector<std::string> failures;
  app.add_option("--fail", failures,
                 "ROBOT@STEP: treat that robot as lost at that lockstep step (its agent stops, "
                 "the coordinator re-plans); repeatable");
  app.add_option("--start-gate", params.start_gate_file,
                 "Before the first step wait (at most 30 s) until FILE exists (launch.sh: the "
                 "recording dashboard's fleet-ready file)");
  app.add_option("--rate-hz", params.max_rate_hz,
                 "At most this many steps per second (0: as fast as possible); for watching "
                 "and operator requests, never changes the trajectories")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  app.add_option("--hold-timeout-s", params.hold_timeout_s,
                 "Wall-clock seconds a re-plan hold waits for the coordinator")
      ->check(CLI::Range(0.01, 86400.0))
      ->capture_default_str();
  bool resume = false;
  app.add_flag("--resume", resume,
               "Go on from <out>/sim_checkpoint.{0,1}, at the step a killed sim was at (the "
               "launcher restarts a sim that dies with this); a fresh run without a checkpoint");
  bool no_checkpoint = false;
  app.add_flag("--no-checkpoint", no_checkpoint,
               "Write no checkpoint (then a killed sim cannot resume; for measuring its cost)");
  tcf::dds::add_dds_options(app, dds);
  if (const auto code = tcf::parse_command_line(app, argc, argv)) return *code;

  return tcf::process::run_main("sim", [&] {
    const tcf::Scenario scenario = tcf::process::load_scenario_arg(scenario_path, robots_csv);
    params.holds = tcf::sim::hold_schedule(scenario, failures);
    std::filesystem::create_directories(out_dir);
    tcf::sim::World world(scenario, dt_s);
    tcf::dds::Participant participant(dds, "sim");
    const std::vector<tcf::Poi> pois =
        pois_path.empty() ? scenario.pois : tcf::perception::load_ground_truth_pois(pois_path);
    std::unique_ptr<tcf::sim::CameraPublisher> cameras;
    if (camera == "on" || (camera == "auto" && !pois.empty())) {
      cameras = std::make_unique<tcf::sim::CameraPublisher>(participant, scenario, pois, render,
                                                            camera_seed);
      tcf::log::info("{} UAV cameras, {} POIs drawn", cameras->cameras(), pois.size());
    }
    tcf::sim::Lockstep::StepHook hook;
    if (cameras) hook = [&](const tcf::sim::World& w) { return cameras->publish_due(w); };
    // A resumed sim truncates the log where its checkpoint counted and does that step again.
    std::unique_ptr<tcf::sim::SimCheckpoint> checkpoint;
    std::optional<tcf::sim::SimCheckpoint::Loaded> loaded;
    if (!no_checkpoint || resume) checkpoint = std::make_unique<tcf::sim::SimCheckpoint>(out_dir);
    if (resume) {
      loaded = checkpoint->load(world, cameras.get());
      if (!loaded) tcf::log::info("--resume: no complete checkpoint in {}: a fresh run", out_dir);
    }
    if (!loaded && checkpoint) checkpoint->clear();
    const auto format = trajectory_format == "compact" ? tcf::sim::TrajectoryFormat::kCompact
                                                       : tcf::sim::TrajectoryFormat::kJsonLines;
    const std::filesystem::path log_path =
        std::filesystem::path(out_dir) / tcf::sim::trajectory_file_name(format);
    std::unique_ptr<tcf::sim::TrajectoryLog> log =
        loaded ? std::make_unique<tcf::sim::TrajectoryLog>(log_path, format, dt_s,
                                                           loaded->trajectory_bytes)
               : std::make_unique<tcf::sim::TrajectoryLog>(log_path, format, dt_s);
    tcf::sim::Checkpointing checkpointing;
    double checkpoint_s = 0.0;      // wall time spent writing checkpoints (their cost)
    tcf::SampledCpuTime checkpoint_cpu;  // CPU time of that (a shared machine inflates the wall)
    long long checkpoints = 0;
    const double start_cpu_s = tcf::process_cpu_s();
    if (loaded) checkpointing.resume = &loaded->state;
    if (checkpoint && !no_checkpoint) {
      checkpointing.save = [&](const tcf::sim::LockstepState& state) {
        const auto begin = std::chrono::steady_clock::now();
        checkpoint_cpu.begin();
        checkpoint->save(world, state, cameras.get(), *log);
        checkpoint_cpu.end();
        checkpoint_s += tcf::seconds_since(begin);
        ++checkpoints;
      };
    }
    tcf::sim::Lockstep lockstep(participant, scenario, world, *log, params, hook,
                                std::move(checkpointing));
    tcf::log::info("scenario {}: {} robots, waiting for the mission on domain {}", scenario.name,
                   scenario.robots.size(), dds.domain_id);
    try {
      const tcf::sim::LockstepResult result = lockstep.run();
      tcf::log::info(
          "stopped at step {} (t = {} s): {}; {:.1f} steps/s, {} camera frames ({} previews)",
          result.steps, world.time_s(), result.end_reason,
          result.wall_time_s > 0 ? result.steps / result.wall_time_s : 0.0,
          cameras ? cameras->frames_published() : 0, cameras ? cameras->previews_published() : 0);
      const double cpu_s = tcf::process_cpu_s() - start_cpu_s;
      tcf::log::info("{:.3f} s CPU, {:.1f} us CPU per step", cpu_s,
                     result.steps > 0 ? 1e6 * cpu_s / static_cast<double>(result.steps) : 0.0);
      if (checkpoints > 0) {
        const auto n = static_cast<double>(checkpoints);
        tcf::log::info(
            "{} checkpoints, {:.1f} us each ({:.1f} us CPU), {:.2f} % of the run's wall time, "
            "{:.2f} % of the sim's CPU time",
            checkpoints, 1e6 * checkpoint_s / n, 1e6 * checkpoint_cpu.total_s() / n,
            result.wall_time_s > 0 ? 100.0 * checkpoint_s / result.wall_time_s : 0.0,
            cpu_s > 0 ? 100.0 * checkpoint_cpu.total_s() / cpu_s : 0.0);
      }
    } catch (const tcf::sim::StartTimeout& e) {
      tcf::log::error("{}", e.what());
      return 1;  // no mission (a missing peer or a stop signal), not bad input
    }
    return 0;
  });
}
