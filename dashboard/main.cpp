// dashboard: watches a mission. Subscribes to every fleet topic over DDS (it never writes a
// topic) or replays an MCAP recording (--replay FILE.mcap), and shows robots, tasks, mission
// progress and POI estimates in the terminal (80x24 screen, or plain lines for logs) and, with
// --http, as a live web page with a canvas map served on 127.0.0.1. Records the mission as MCAP
// (--record FILE.mcap) and serves the same channels live to Foxglove (--foxglove).
#include <sys/resource.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>

#include "common/core/clock.hpp"
#include "common/core/command_line.hpp"
#include "common/core/error.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/process.hpp"
#include "common/dds/shutdown.hpp"
#include "common/scenario/config_tables.hpp"
#include "common/scenario/scenario_io.hpp"
#include "dashboard/dds/fleet_subscriber.hpp"
#include "dashboard/foxglove/foxglove_server.hpp"
#include "dashboard/record/mission_recorder.hpp"
#include "dashboard/replay_source.hpp"
#include "dashboard/state/environment_json.hpp"
#include "dashboard/state/state_json.hpp"
#include "dashboard/view_driver.hpp"

namespace {

using tcf::seconds_since;

using Clock = std::chrono::steady_clock;
/// The live loop's shortest poll period: the sample histories are deep enough for it (a
/// 2000 steps/s mission writes 100 truths meanwhile, 4096 kept; camera frames: 32 per UAV).
constexpr std::chrono::milliseconds kPollPeriod{50};

struct Flags {
  tcf::dds::DdsOptions dds;
  std::string http;
  std::string foxglove;
  std::string foxglove_port_file;
  bool plain = false;
  bool quiet = false;
  std::string record;
  std::string record_compression = "zstd";
  double record_camera_hz = 2.0;
  std::string replay;
  double replay_speed = 1.0;
  std::string scenario;
  std::string state_out;
  std::string port_file;
  std::string ready_file;
  std::string fleet_ready_file;
  int fleet_agents = 0;
  int fleet_robots = 0;
  bool exit_when_done = false;
  double linger_s = 1.0;
  double timeout_s = 0.0;
  double refresh_hz = 10.0;
  double plain_period_s = 5.0;
};

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) throw tcf::InputError(path + ": cannot open for writing");
  out << text;
}

int run(const Flags& flags) {
  tcf::dash::DashboardState state;
  const auto types_path = tcf::default_config_dir() / "robot_types.yaml";
  if (std::filesystem::exists(types_path)) {
    state.set_robot_types(tcf::load_robot_types(types_path.string()));
  }
  std::optional<tcf::Scenario> scenario;
  if (!flags.scenario.empty()) {
    scenario = tcf::load_scenario(flags.scenario);
    state.set_scenario(*scenario);
  }

  std::unique_ptr<tcf::dash::WebServer> web;
  if (!flags.http.empty()) {
    web = std::make_unique<tcf::dash::WebServer>(tcf::dash::parse_http_address(flags.http));
    web->set_environment(tcf::dash::environment_json(state.environment()).dump());
    std::fprintf(stderr, "[dashboard] web view at %s\n", web->url().c_str());
    if (!flags.port_file.empty()) write_file(flags.port_file, std::to_string(web->port()) + "\n");
  }
  tcf::dash::ViewOptions view_options;
  view_options.refresh_hz = flags.refresh_hz;
  view_options.plain_period_s = flags.plain_period_s;
  view_options.terminal = flags.quiet ? tcf::dash::TerminalMode::kNone
                          : (flags.plain || !::isatty(STDOUT_FILENO))
                              ? tcf::dash::TerminalMode::kPlain
                              : tcf::dash::TerminalMode::kScreen;
  tcf::dash::ViewDriver views(view_options, web.get(), stdout);

  if ((!flags.record.empty() || !flags.foxglove.empty()) && !flags.replay.empty()) {
    throw tcf::InputError("--record and --foxglove: only live from DDS, not with --replay");
  }
  // The live Foxglove channels, in arrival order (the recorder derives its own per step).
  std::unique_ptr<tcf::dash::FoxgloveViews> fox_views;
  if (!flags.foxglove.empty()) {
    fox_views = std::make_unique<tcf::dash::FoxgloveViews>(
        tcf::dash::ViewsOptions{flags.record_camera_hz, 50});
  }
  std::unique_ptr<tcf::dash::FoxgloveServer> fox_server;
  if (!flags.foxglove.empty()) {
    const auto address = tcf::dash::parse_http_address(flags.foxglove, "--foxglove");
    fox_server = std::make_unique<tcf::dash::FoxgloveServer>(
        tcf::dash::FoxgloveServerOptions{address.host, address.port});
    std::fprintf(stderr, "[dashboard] Foxglove WebSocket at ws://%s:%d\n", address.host.c_str(),
                 fox_server->port());
    if (!flags.foxglove_port_file.empty()) {
      write_file(flags.foxglove_port_file, std::to_string(fox_server->port()) + "\n");
    }
    auto* server = fox_server.get();
    auto* views_ptr = fox_views.get();
    long long time_step = -1;
    fox_views->add_sink([server, views_ptr, time_step](const tcf::dash::ChannelSpec& spec,
                                                       long long step,
                                                       const std::string& data) mutable {
      if (step > time_step && views_ptr->dt_s() > 0.0) {
        time_step = step;
        server->publish_time(views_ptr->ns(step));
      }
      server->publish(spec, views_ptr->ns(step), data);
    });
  }
  std::unique_ptr<tcf::dash::MissionRecorder> mcap;
  if (!flags.record.empty()) {
    tcf::dash::RecordOptions options;
    options.compression = tcf::record::parse_compression(flags.record_compression);
    options.camera_hz = flags.record_camera_hz;
    mcap = std::make_unique<tcf::dash::MissionRecorder>(flags.record, state, options);
  }
  const auto start = Clock::now();
  auto sink = [&](const tcf::dash::Message& m) {
    const auto notes = state.apply(m);
    if (fox_views) fox_views->view(state, m, notes);
    for (const auto& text : notes) views.note(state, text);
  };

  std::unique_ptr<tcf::dash::ReplaySource> replay;
  std::unique_ptr<tcf::dash::FleetSubscriber> fleet;
  if (!flags.replay.empty()) {
    replay = std::make_unique<tcf::dash::ReplaySource>(flags.replay, flags.replay_speed);
  } else {
    fleet = std::make_unique<tcf::dash::FleetSubscriber>(flags.dds);
    if (fox_views || mcap) {
      fleet->set_raw_sink([&](const std::string& topic, const char* type, std::string cdr,
                              long long step, const tcf::dash::Message& m) {
        if (fox_views) fox_views->raw(topic, type, cdr, step);
        if (mcap) mcap->sample(topic, type, std::move(cdr), step, m);
      });
      if (flags.record_camera_hz > 0.0) {
        fleet->set_camera_sink([&](int robot, long long step, int width, int height,
                                   std::shared_ptr<const std::uint8_t> pixels) {
          if (fox_views) fox_views->camera(robot, step, width, height, pixels.get());
          if (mcap) mcap->camera(robot, step, width, height, std::move(pixels));
        });
      }
    }
    if (scenario) {
      for (const tcf::Robot& r : scenario->robots) fleet->watch_robot(r.id);
    }
  }
  auto progress = [&]() -> std::optional<tcf::dash::ReplayProgress> {
    if (!replay) return std::nullopt;
    return tcf::dash::ReplayProgress{replay->delivered(), replay->total(), replay->done()};
  };

  int exit_code = 0;
  bool ready = false;
  bool fleet_ready = false;
  std::optional<Clock::time_point> finished_at;
  Clock::time_point last_poll{};
  while (!tcf::dds::stop_requested()) {
    if (replay) {
      replay->deliver_due(sink);
      const auto wait = std::min(replay->until_next(), std::chrono::duration<double>(0.05));
      if (replay->done() && flags.exit_when_done) break;
      std::this_thread::sleep_for(replay->done() ? std::chrono::duration<double>(0.05) : wait);
    } else {
      // At most one poll per kPollPeriod: the waitset would wake the loop for every sample
      // (frames, truth and estimates of one step apart), each wake-up and its takes on
      // every reader costing more than the few samples it finds; the readers' histories
      // hold the samples meanwhile.
      const auto since_poll = Clock::now() - last_poll;
      if (since_poll < kPollPeriod) std::this_thread::sleep_for(kPollPeriod - since_poll);
      last_poll = Clock::now();
      fleet->poll(std::chrono::milliseconds(50), sink);
      if (!ready && !flags.ready_file.empty() && fleet->truth_writers() > 0) {
        write_file(flags.ready_file, "sim/truth matched\n");
        ready = true;
      }
      if (!fleet_ready && !flags.fleet_ready_file.empty() &&
          fleet->fleet_matched(flags.fleet_agents, flags.fleet_robots)) {
        write_file(flags.fleet_ready_file, "fleet writers matched\n");
        fleet_ready = true;
      }
    }
    views.update(state, progress());
    if (fleet && flags.exit_when_done && state.finished()) {
      if (!finished_at) finished_at = Clock::now();
      if (seconds_since(*finished_at) >= flags.linger_s) break;
    }
    if (flags.timeout_s > 0.0 && seconds_since(start) > flags.timeout_s) {
      std::fprintf(stderr, "[dashboard] timeout after %.1f s without the mission ending\n",
                   flags.timeout_s);
      exit_code = flags.exit_when_done ? 1 : 0;
      break;
    }
  }
  views.update(state, progress(), true);
  if (mcap) {
    mcap->close();
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const double cpu_s = usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
                         1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
    std::fprintf(stderr, "[dashboard] recorded %llu messages to %s; %.2f s CPU\n",
                 static_cast<unsigned long long>(mcap->messages()), flags.record.c_str(), cpu_s);
    if (mcap->late() > 0) {
      std::fprintf(stderr, "[dashboard] %lld samples arrived too late to keep their step\n",
                   mcap->late());
    }
  }
  if (fox_server) {
    fox_server->stop();
    for (const auto& c : fox_server->client_stats()) {
      std::fprintf(stderr, "[dashboard] foxglove client %d: %llu frames sent, %llu dropped%s%s\n",
                   c.client, static_cast<unsigned long long>(c.sent),
                   static_cast<unsigned long long>(c.dropped),
                   c.closed.empty() ? "" : "; closed: ", c.closed.c_str());
    }
    if (fox_server->queue_dropped() > 0) {
      std::fprintf(stderr,
                   "[dashboard] foxglove: %llu messages dropped before the server took them\n",
                   static_cast<unsigned long long>(fox_server->queue_dropped()));
    }
  }
  if (!flags.state_out.empty()) {
    auto json = tcf::dash::final_state_json(state);
    if (fox_server) {
      // Per Foxglove client: frames sent and dropped (it fell behind), why it closed.
      auto& clients = json["foxglove_clients"] = nlohmann::json::array();
      for (const auto& c : fox_server->client_stats()) {
        clients.push_back(
            {{"client", c.client}, {"sent", c.sent}, {"dropped", c.dropped}, {"closed", c.closed}});
      }
    }
    write_file(flags.state_out, json.dump(2) + "\n");
  }
  if (web) web->stop();
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "dashboard: live view of a TCF mission (subscribes to the fleet's DDS topics, never "
      "writes one). Terminal table by default, plain lines when stdout is not a terminal, "
      "a web page with --http 127.0.0.1:PORT."};
  Flags flags;
  tcf::dds::add_dds_options(app, flags.dds);
  app.add_option("--http", flags.http,
                 "Serve the web view on 127.0.0.1:PORT (port 0 picks a free one); no other "
                 "address is accepted");
  app.add_option("--foxglove", flags.foxglove,
                 "Serve the recording's channels live over the Foxglove WebSocket protocol on "
                 "127.0.0.1:PORT (port 0 picks a free one); no other address is accepted");
  app.add_option("--foxglove-port-file", flags.foxglove_port_file,
                 "Write the bound Foxglove WebSocket port to FILE");
  app.add_flag("--plain", flags.plain, "Plain log lines instead of the refreshing screen");
  app.add_flag("--quiet", flags.quiet, "No terminal output");
  app.add_option("--record", flags.record,
                 "Record the mission as MCAP (FILE.mcap: raw DDS samples as CDR with ros2idl "
                 "schemas, and Foxglove's transforms, scene, log, camera frames), for Foxglove, "
                 "Lichtblick or --replay");
  app.add_option("--record-compression", flags.record_compression,
                 "MCAP chunk compression: zstd or none")
      ->check(CLI::IsMember({"zstd", "none"}))
      ->capture_default_str();
  app.add_option("--record-camera-hz", flags.record_camera_hz,
                 "MCAP: UAV camera frames kept per second of sim time, as JPEG; 0: none")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--replay", flags.replay,
                 "Play an MCAP recording (--record's, launch.sh's mission.mcap) instead of "
                 "joining DDS; a file that is not MCAP, truncated or corrupt exits 2")
      ->check(CLI::ExistingFile);
  app.add_option("--replay-speed", flags.replay_speed,
                 "Replay pace: 1 the sim's time, 2 twice as fast, 0 without waiting")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--scenario", flags.scenario,
                 "Scenario YAML: POI ground truth, task locations before sequences arrive, and the "
                 "obstacles and map the views draw (no topic carries them)")
      ->check(CLI::ExistingFile);
  app.add_option("--state-out", flags.state_out,
                 "On exit, write the final state as JSON in report.json's keys");
  app.add_option("--port-file", flags.port_file, "Write the bound HTTP port to FILE");
  app.add_option("--ready-file", flags.ready_file,
                 "Write FILE once the sim's sim/truth writer is matched (launch.sh starts the "
                 "fleet after it, so a recording has every step)");
  app.add_option("--fleet-ready-file", flags.fleet_ready_file,
                 "Write FILE once the writers of --fleet-agents agent processes and the "
                 "coordinator's are matched and --fleet-robots announcements taken (the sim's "
                 "--start-gate: no first sample is lost)");
  app.add_option("--fleet-agents", flags.fleet_agents, "Agent processes of the mission")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--fleet-robots", flags.fleet_robots,
                 "Robots whose fleet/announce must be taken before --fleet-ready-file")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--exit-when-done", flags.exit_when_done,
               "Exit when the mission ends (live: after --linger-s; replay: when played)");
  app.add_option("--linger-s", flags.linger_s, "Seconds to keep reading after the mission ends")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--timeout-s", flags.timeout_s,
                 "Give up after this many seconds (exit 1 with --exit-when-done); 0: never")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--refresh-hz", flags.refresh_hz, "Screen and web updates per second at most")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--plain-period-s", flags.plain_period_s,
                 "Plain mode: seconds between summary lines")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  if (const auto code = tcf::parse_command_line(app, argc, argv)) return *code;
  return tcf::process::run_main("dashboard", [&] { return run(flags); });
}
