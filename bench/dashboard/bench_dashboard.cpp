// bench_dashboard: how fast the dashboard keeps up with a large fleet, and what it sends.
// Replays a seeded synthetic mission (dashboard/state/synthetic_fleet: every robot moves
// every step) in memory and prints JSON: the messages applied per second without views,
// the updates per second with one web frame per truth step (a delta of the rows that
// changed, full frames as the frame policy decides), the bytes per frame, the cost of one
// terminal frame, and, for comparison, the size and cost of the verbose snapshot
// (state_json) the web view sent before the frames.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <nlohmann/json.hpp>

#include "common/core/command_line.hpp"
#include "common/core/cpu_time.hpp"
#include "dashboard/state/state_json.hpp"
#include "dashboard/state/synthetic_fleet.hpp"
#include "dashboard/state/web_frames.hpp"
#include "dashboard/terminal/terminal_view.hpp"

namespace {

using nlohmann::json;
using tcf::dash::DashboardState;

json run(const tcf::dash::SyntheticFleetOptions& options, int repeats) {
  const tcf::dash::SyntheticFleet fleet = tcf::dash::make_synthetic_fleet(options);
  const auto& messages = fleet.messages;

  // The state alone: every message applied, no view.
  double apply_s = 1e300;
  for (int r = 0; r < repeats; ++r) {
    DashboardState state;
    const double t0 = tcf::process_cpu_s();
    for (const auto& m : messages) state.apply(m.message);
    apply_s = std::min(apply_s, tcf::process_cpu_s() - t0);
  }

  // The state and one web frame per truth step (the view driver's most at --refresh-hz
  // above the step rate).
  double web_s = 1e300;
  std::size_t updates = 0, full_frames = 0, delta_bytes = 0, max_delta = 0, full_bytes = 0;
  for (int r = 0; r < repeats; ++r) {
    DashboardState state;
    tcf::dash::WebFrames frames;
    updates = full_frames = delta_bytes = max_delta = full_bytes = 0;
    const double t0 = tcf::process_cpu_s();
    for (const auto& m : messages) {
      state.apply(m.message);
      if (!std::holds_alternative<tcf::dash::TruthMsg>(m.message)) continue;
      const tcf::dash::WebFrame f = frames.next(state);
      ++updates;
      if (f.full) {
        ++full_frames;
        full_bytes = std::max(full_bytes, f.json.size());
      } else {
        delta_bytes += f.json.size();
        max_delta = std::max(max_delta, f.json.size());
      }
    }
    web_s = std::min(web_s, tcf::process_cpu_s() - t0);
  }
  const std::size_t deltas = updates - full_frames;

  // The final state: one terminal frame, one full web frame, one verbose snapshot.
  DashboardState state;
  for (const auto& m : messages) state.apply(m.message);
  double t0 = tcf::process_cpu_s();
  std::size_t lines = 0;
  for (int r = 0; r < repeats; ++r)
    lines = tcf::dash::render_screen(tcf::dash::make_tables(state)).size();
  const double terminal_ms = (tcf::process_cpu_s() - t0) / repeats * 1e3;
  t0 = tcf::process_cpu_s();
  std::size_t full_now = 0;
  for (int r = 0; r < repeats; ++r) full_now = tcf::dash::WebFrames().full(state).json.size();
  const double full_ms = (tcf::process_cpu_s() - t0) / repeats * 1e3;
  t0 = tcf::process_cpu_s();
  std::size_t verbose = 0;
  for (int r = 0; r < repeats; ++r) verbose = tcf::dash::snapshot_json(state).dump().size();
  const double verbose_ms = (tcf::process_cpu_s() - t0) / repeats * 1e3;

  return {{"robots", options.robots},
          {"tasks", fleet.expect.tasks_total},
          {"steps", options.steps},
          {"messages", messages.size()},
          {"state_only",
           {{"cpu_s", apply_s},
            {"messages_per_s", messages.size() / apply_s},
            {"steps_per_s", options.steps / apply_s}}},
          {"with_web_frames",
           {{"cpu_s", web_s},
            {"updates", updates},
            {"updates_per_s", updates / web_s},
            {"full_frames", full_frames},
            {"delta_bytes_mean", deltas ? delta_bytes / deltas : 0},
            {"delta_bytes_max", max_delta},
            {"full_frame_bytes_max", full_bytes}}},
          {"final_state",
           {{"terminal_frame_ms", terminal_ms},
            {"terminal_lines", lines},
            {"full_frame_ms", full_ms},
            {"full_frame_bytes", full_now},
            {"verbose_snapshot_ms", verbose_ms},
            {"verbose_snapshot_bytes", verbose}}}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "bench_dashboard: the dashboard's state, web frames and terminal view on a seeded "
      "synthetic fleet (every robot moving every step); prints JSON, CPU time of this process"};
  tcf::dash::SyntheticFleetOptions options;
  int repeats = 3;
  app.add_option("--robots", options.robots, "Robots")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--steps", options.steps, "Truth snapshots")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--seed", options.seed, "Seed of the synthetic mission")->capture_default_str();
  app.add_option("--repeats", repeats, "Runs; the fastest counts")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  if (const auto code = tcf::parse_command_line(app, argc, argv)) return *code;
  std::cout << run(options, repeats).dump(2) << "\n";
  return 0;
}
