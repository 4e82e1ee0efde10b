// The web view in a real browser: a recorded 16T-3R mission is served with --replay, Debian's
// headless Chromium loads the page; the canvas map must have drawn every robot and task,
// every robot and task must have its table row, and the screenshot must be a 1600x1000 PNG
// (docs/dashboard.png is this screenshot). Then a seeded synthetic 1000-robot recording
// (the dashboard at fleet scale) is replayed: /api/state holds 1000 robots and the generator's task
// counts, and the page draws 1000 robots on its canvas. A replay with --scenario campus (and
// warehouse-shelves) and two hand-made fleet/path messages: /api/environment holds every
// obstacle (every merged map rectangle) and the page draws them and both paths. Skipped only
// when chromium is not installed (scripts/setup.sh installs it).
// The fleet fixture (Eigen, via the scenario model) comes before httplib.h: the OpenSSL
// headers httplib pulls in define macros that break Eigen's headers included after them.
#include "common/scenario/scenario_io.hpp"
#include "dashboard/dds/recording_writer.hpp"
#include "dashboard/state/synthetic_fleet.hpp"
#include "tests/dashboard/fleet_fixture.hpp"
#include "tests/dds_domains.hpp"
// clang-format off
#include <gtest/gtest.h>
#include <httplib.h>
#include <unistd.h>
// clang-format on

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace tcf::dash {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string find_chromium() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path == nullptr ? "" : path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    for (const char* name : {"chromium", "chromium-browser"}) {
      const fs::path candidate = fs::path(dir) / name;
      if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    }
  }
  return "";
}

std::vector<std::string> chromium_argv(const std::string& chromium, const std::string& profile) {
  return {chromium,
          "--headless",
          "--no-sandbox",
          "--disable-gpu",
          "--disable-quic",
          "--no-first-run",
          "--disable-background-networking",
          "--disable-component-update",
          "--disable-sync",
          "--user-data-dir=" + profile};
}

TEST(DashboardBrowser, ReplayOf16T3RShowsEveryRobotAndTaskMarker) {
  const std::string chromium = find_chromium();
  if (chromium.empty()) GTEST_SKIP() << "chromium is not installed (scripts/setup.sh installs it)";

  tcf::test::ProcessGroup group;
  const auto run = test::run_watched_mission(group, "16T-3R", "dashboard_browser_16T-3R",
                                             tcf::test::domain::kDashboardBrowser);
  ASSERT_EQ(run.launcher_exit, 0) << "see " << run.out << "/mission.launch.log";
  ASSERT_TRUE(run.dashboard_exit.has_value() && *run.dashboard_exit == 0)
      << "see " << run.out << ".dashboard.log";
  const json report = tcf::test::read_json(run.out + "/mission/report.json");

  // Serve the recording (no DDS) on a free loopback port.
  const std::string port_file = run.out + "/port";
  const pid_t server = group.start(
      {test::dashboard_bin(), "--replay", run.out + "/dashboard.mcap", "--replay-speed", "0",
       "--scenario", tcf::test::scenario_path("16T-3R"),  // POI ground truth beside estimates
       "--http", "127.0.0.1:0", "--port-file", port_file, "--quiet"},
      run.out + ".replay.log");
  const int port = test::read_port(port_file);
  ASSERT_GT(port, 0) << "see " << run.out << ".replay.log";
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(5, 0);
  bool replayed = false;
  for (int i = 0; i < 300 && !replayed; ++i) {
    if (auto res = client.Get("/api/state"); res && res->status == 200) {
      const json snapshot = json::parse(res->body, nullptr, false);
      replayed = snapshot.contains("replay") && snapshot["replay"]["done"] == true;
    }
    if (!replayed) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_TRUE(replayed) << "the replay did not finish";
  const std::string url = "http://127.0.0.1:" + std::to_string(port) + "/";

  // The DOM after load: the page draws the inlined snapshot while loading.
  const std::string dom = run.out + "/dom.html";
  auto dump = chromium_argv(chromium, run.out + "/profile-dom");
  dump.insert(dump.end(), {"--dump-dom", url});
  ASSERT_EQ(tcf::test::run_command(dump, dom, std::chrono::seconds(90)), 0);
  const std::string html = tcf::test::read_text(dom);
  ASSERT_EQ(report["robots"].size(), 3u);
  EXPECT_NE(html.find("data-robots-drawn=\"3\""), std::string::npos);
  for (const json& r : report["robots"]) {
    const std::string marker = "id=\"robot-row-" + std::to_string(r["id"].get<int>()) + "\"";
    EXPECT_NE(html.find(marker), std::string::npos) << marker;
  }
  ASSERT_EQ(report["tasks"].size(), 16u);
  EXPECT_NE(html.find("data-tasks-drawn=\"16\""), std::string::npos);
  for (const json& t : report["tasks"]) {
    const std::string marker = "id=\"task-row-" + std::to_string(t["id"].get<int>()) + "\"";
    EXPECT_NE(html.find(marker), std::string::npos) << marker;
  }
  EXPECT_NE(html.find("16 / 16 tasks done"), std::string::npos);

  // The screenshot: a 1600 x 1000 PNG (IHDR width and height, big-endian).
  const std::string png = run.out + "/dashboard.png";
  auto shot = chromium_argv(chromium, run.out + "/profile-shot");
  shot.insert(shot.end(), {"--window-size=1600,1000", "--screenshot=" + png, url});
  ASSERT_EQ(tcf::test::run_command(shot, run.out + "/screenshot.log", std::chrono::seconds(90)), 0);
  const std::string bytes = tcf::test::read_text(png);
  ASSERT_GT(bytes.size(), 24u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  const auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(bytes[at]) << 24) |
           (static_cast<unsigned char>(bytes[at + 1]) << 16) |
           (static_cast<unsigned char>(bytes[at + 2]) << 8) |
           static_cast<unsigned char>(bytes[at + 3]);
  };
  EXPECT_EQ(be32(16), 1600u);
  EXPECT_EQ(be32(20), 1000u);
  EXPECT_GT(bytes.size(), 50000u);  // a drawn map, not a blank page
  group.signal(server, SIGTERM);
  EXPECT_EQ(group.wait(server, std::chrono::seconds(10)), std::optional<int>(0));
}

/// Waits (bounded) until the replay served on `port` has played; its last full frame.
json replayed_frame(int port) {
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(10, 0);
  for (int i = 0; i < 600; ++i) {
    if (auto res = client.Get("/api/state"); res && res->status == 200) {
      const json frame = json::parse(res->body, nullptr, false);
      if (frame.is_object() && frame.contains("replay") && frame["replay"]["done"] == true) {
        return frame;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return nullptr;
}

TEST(DashboardBrowser, ReplayOf1000RobotsIsDrawnOnTheCanvas) {
  const std::string out = tcf::test::fresh_dir("dashboard_browser_1000R");
  SyntheticFleetOptions options;
  options.steps = 40;
  const SyntheticFleet fleet = make_synthetic_fleet(options);
  std::vector<Message> messages;
  for (const RecordedMessage& m : fleet.messages) messages.push_back(m.message);
  write_recording(out + "/fleet.mcap", messages);
  tcf::test::ProcessGroup group;
  const pid_t server =
      group.start({test::dashboard_bin(), "--replay", out + "/fleet.mcap", "--replay-speed", "0",
                   "--http", "127.0.0.1:0", "--port-file", out + "/port", "--quiet"},
                  out + "/replay.log");
  const int port = test::read_port(out + "/port");
  ASSERT_GT(port, 0) << "see " << out << "/replay.log";
  const json frame = replayed_frame(port);
  ASSERT_TRUE(frame.is_object()) << "the replay did not finish";
  EXPECT_EQ(frame["robots"].size(), 1000u);
  EXPECT_EQ(frame["tasks"].size(), 4000u);
  EXPECT_EQ(frame["mission"]["tasks_done"], fleet.expect.tasks_done);
  EXPECT_EQ(frame["mission"]["step"], 40);
  // 1000 robot rows (~60 B), 4000 task rows (~80 B), trails thinned to 40 000 points in
  // all (~12 B each): under 1 MB.
  EXPECT_LT(frame.dump().size(), 1000000u);

  const std::string chromium = find_chromium();
  if (!chromium.empty()) {
    auto dump = chromium_argv(chromium, out + "/profile-dom");
    dump.insert(dump.end(), {"--dump-dom", "http://127.0.0.1:" + std::to_string(port) + "/"});
    ASSERT_EQ(tcf::test::run_command(dump, out + "/dom.html", std::chrono::seconds(90)), 0);
    const std::string html = tcf::test::read_text(out + "/dom.html");
    EXPECT_NE(html.find("data-robots=\"1000\""), std::string::npos);
    EXPECT_NE(html.find("data-robots-drawn=\"1000\""), std::string::npos);
    EXPECT_NE(html.find("1000 robots: busy"), std::string::npos);
    EXPECT_NE(html.find("+900 more robots"), std::string::npos);  // the table's top 100
  }
  group.signal(server, SIGTERM);
  EXPECT_EQ(group.wait(server, std::chrono::seconds(10)), std::optional<int>(0));
  if (chromium.empty()) GTEST_SKIP() << "chromium is not installed (the replay part passed)";
}

struct EnvironmentPage {
  json environment;  ///< /api/environment
  std::string html;  ///< the page as Chromium drew it, empty without chromium
};

/// Replays a mission status and two global paths (robots 0 and 2) with `scenario`'s world.
EnvironmentPage replay_environment(const std::string& out, const std::string& scenario) {
  {
    write_recording(
        out + "/paths.mcap",
        {MissionStatusMsg{1, MissionState::kRunning, scenario, "grdta", 1, 1, 0, 10.0, 10.0, ""},
         PathMsg{0, 1, 0, 1, 1, true, {{0, 0}, {5, 5}, {10, 5}}},
         PathMsg{2, 1, 0, 2, 1, true, {{1, 0}, {6, 1}}}});
  }
  tcf::test::ProcessGroup group;
  const pid_t server =
      group.start({test::dashboard_bin(), "--replay", out + "/paths.mcap", "--replay-speed", "0",
                   "--scenario", tcf::test::scenario_path(scenario), "--http", "127.0.0.1:0",
                   "--port-file", out + "/port", "--quiet"},
                  out + "/replay.log");
  EnvironmentPage page;
  const int port = test::read_port(out + "/port");
  EXPECT_GT(port, 0) << "see " << out << "/replay.log";
  if (port <= 0 || !replayed_frame(port).is_object()) return page;
  httplib::Client client("127.0.0.1", port);
  if (auto res = client.Get("/api/environment"); res && res->status == 200) {
    page.environment = json::parse(res->body, nullptr, false);
  }
  const std::string chromium = find_chromium();
  if (!chromium.empty()) {
    auto dump = chromium_argv(chromium, out + "/profile-dom");
    dump.insert(dump.end(), {"--dump-dom", "http://127.0.0.1:" + std::to_string(port) + "/"});
    EXPECT_EQ(tcf::test::run_command(dump, out + "/dom.html", std::chrono::seconds(90)), 0);
    page.html = tcf::test::read_text(out + "/dom.html");
  }
  group.signal(server, SIGTERM);
  EXPECT_EQ(group.wait(server, std::chrono::seconds(10)), std::optional<int>(0));
  return page;
}

std::string drawn(const char* what, std::size_t n) {
  return fmt::format("data-{}-drawn=\"{}\"", what, n);
}

TEST(DashboardBrowser, ScenarioObstaclesMapCellsAndPathsAreDrawn) {
  const Scenario campus = load_scenario(tcf::test::scenario_path("campus"));
  const auto a = replay_environment(tcf::test::fresh_dir("dashboard_browser_campus"), "campus");
  ASSERT_TRUE(a.environment.is_object());
  ASSERT_EQ(a.environment["obstacles"].size(), campus.environment.obstacles.size());
  EXPECT_TRUE(a.environment["map_cells"].empty());
  const auto b =
      replay_environment(tcf::test::fresh_dir("dashboard_browser_warehouse"), "warehouse-shelves");
  ASSERT_TRUE(b.environment.is_object());
  const std::size_t cells = b.environment["map_cells"].size();
  EXPECT_GT(cells, 0u);
  if (a.html.empty()) GTEST_SKIP() << "chromium is not installed (the environment JSON passed)";
  EXPECT_NE(a.html.find(drawn("obstacles", campus.environment.obstacles.size())),
            std::string::npos);
  EXPECT_NE(a.html.find(drawn("paths", 2)), std::string::npos);
  EXPECT_NE(a.html.find("no-fly zone"), std::string::npos);  // the legend
  EXPECT_NE(b.html.find(drawn("map-cells", cells)), std::string::npos);
  EXPECT_NE(b.html.find(drawn("paths", 2)), std::string::npos);
}

}  // namespace
}  // namespace tcf::dash
