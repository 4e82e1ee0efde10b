// Can the recorder keep up with 1000 robots at 50 steps/s? A seeded synthetic mission
// (dashboard/state/synthetic_fleet.hpp) goes through the MCAP recorder as `dashboard
// --record` feeds it live (each message as its raw CDR sample; the recorder's own state and
// views: one FrameTransform per robot and step, the scene when it changed, the log); prints
// steps per second of CPU and wall time,
// the file size and the message count as JSON.
#include <CLI/CLI.hpp>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "common/record/mcap_reader.hpp"
#include "dashboard/dds/recording_writer.hpp"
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
  std::vector<tcf::dash::Message> input;
  for (const tcf::dash::RecordedMessage& m : mission.messages) input.push_back(m.message);
  const double cpu0 = cpu_s();
  const auto wall0 = std::chrono::steady_clock::now();
  tcf::dash::write_recording(out, input);
  const double cpu = cpu_s() - cpu0;
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const std::uint64_t messages =
      tcf::record::McapReader(out).summary().statistics.value().message_count;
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
