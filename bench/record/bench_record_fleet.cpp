// Can the recorder keep up with 1000 robots at 50 steps/s? A seeded synthetic mission
// (dashboard/state/synthetic_fleet.hpp) goes through the dashboard state and the MCAP
// recorder's views (one FrameTransform per robot and step, the scene when it changed, the
// log), as `dashboard --record` does live; prints steps per second of CPU and wall time,
// the file size and the message count as JSON.
#include <CLI/CLI.hpp>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "dashboard/record/mission_recorder.hpp"
#include "dashboard/state/dashboard_state.hpp"
#include "dashboard/state/synthetic_fleet.hpp"

namespace {

double cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_record_fleet: the MCAP recorder on a synthetic many-robot mission"};
  tcf::dash::SyntheticFleetOptions fleet;
  std::string out = (std::filesystem::temp_directory_path() / "bench_record_fleet.mcap").string();
  app.add_option("--robots", fleet.robots)->capture_default_str();
  app.add_option("--steps", fleet.steps)->capture_default_str();
  app.add_option("--out", out, "MCAP file to write")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  const tcf::dash::SyntheticFleet mission = tcf::dash::make_synthetic_fleet(fleet);
  tcf::dash::DashboardState state;
  const double cpu0 = cpu_s();
  const auto wall0 = std::chrono::steady_clock::now();
  std::uint64_t messages = 0;
  {
    tcf::dash::FoxgloveViews views;
    tcf::dash::MissionRecorder recorder(out, views);
    for (const tcf::dash::RecordedMessage& m : mission.messages) {
      const auto notes = state.apply(m.message);
      views.view(state, m.message, notes);
    }
    recorder.close();
    messages = recorder.messages();
  }
  const double cpu = cpu_s() - cpu0;
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  nlohmann::json result{{"robots", fleet.robots},
                        {"steps", fleet.steps},
                        {"input_messages", mission.messages.size()},
                        {"mcap_messages", messages},
                        {"mcap_bytes", std::filesystem::file_size(out)},
                        {"cpu_s", cpu},
                        {"wall_s", wall},
                        {"steps_per_cpu_s", fleet.steps / cpu},
                        {"steps_per_wall_s", fleet.steps / wall}};
  std::cout << result.dump(2) << "\n";
  return 0;
}
