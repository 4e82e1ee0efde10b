// The campus mission over DDS with the dashboard attached: the agents publish the global
// path of every travel leg on fleet/path, and the dashboard records each one. Every path
// starts exactly where the robot stood at the step it was planned from (the sim's
// trajectory.jsonl), every robot that travelled published one, each robot's last one is
// empty (its last leg ended), and the replayed recording ends with no path left standing.
#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "dashboard/dds/recording_reader.hpp"
#include "dashboard/state/message_json.hpp"
#include "tests/dashboard/fleet_fixture.hpp"
#include "tests/dds_domains.hpp"

namespace tcf::dash {
namespace {

using nlohmann::json;

/// step -> robot id -> (x, y), from the sim's trajectory log.
std::map<long long, std::map<int, std::array<double, 2>>> positions(const std::string& path) {
  std::map<long long, std::map<int, std::array<double, 2>>> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const json step = json::parse(line);
    auto& robots = out[step.at("step").get<long long>()];
    for (const json& r : step.at("robots")) {
      robots[r.at("id").get<int>()] = {r.at("x").get<double>(), r.at("y").get<double>()};
    }
  }
  return out;
}

TEST(DashboardPaths, CampusPathsStartWhereTheRobotStood) {
  tcf::test::ProcessGroup group;
  const auto run = test::run_watched_mission(group, "campus", "dashboard_campus_paths",
                                             tcf::test::domain::kDashboardCampusPaths);
  ASSERT_TRUE(test::watched_run_ok(run));
  const json report = tcf::test::read_json(run.out + "/mission/report.json");
  ASSERT_TRUE(report["completed"].get<bool>());
  const auto at = positions(run.out + "/mission/trajectory.jsonl");
  ASSERT_FALSE(at.empty());

  std::map<int, int> legs;        // robot -> non-empty paths
  std::map<int, json> last;       // robot -> its last path message
  std::map<int, long long> step;  // robot -> step of its last path
  int paths = 0;
  for (const RecordedMessage& rec : read_recording(run.out + "/dashboard.mcap")) {
    if (!std::holds_alternative<PathMsg>(rec.message)) continue;
    ++paths;
    const json m = to_json(rec.message).at("msg");
    const int robot = m.at("robot_id");
    const long long planned = m.at("step");
    EXPECT_GE(planned, step[robot]) << "r" << robot << ": paths out of step order";
    step[robot] = planned;
    last[robot] = m;
    const json& points = m.at("waypoints");
    if (points.empty()) continue;
    ++legs[robot];
    ASSERT_GE(points.size(), 2u) << m.dump();
    const auto s = at.find(planned);
    ASSERT_NE(s, at.end()) << "no trajectory line for step " << planned;
    const auto& p = s->second.at(robot);
    EXPECT_DOUBLE_EQ(points[0][0].get<double>(), p[0]) << "r" << robot << " step " << planned;
    EXPECT_DOUBLE_EQ(points[0][1].get<double>(), p[1]) << "r" << robot << " step " << planned;
  }
  EXPECT_GT(paths, 0);
  for (const json& r : report["robots"]) {
    const int id = r["id"];
    if (r["sequence"].empty()) continue;
    EXPECT_GE(legs[id], 1) << "r" << id << " travelled without a published path";
    EXPECT_TRUE(last[id]["waypoints"].empty()) << "r" << id << ": its last leg's path stands";
  }
  // The recording replays the paths: at the end no robot follows one.
  const std::string replayed = run.out + "/replayed_state.json";
  ASSERT_EQ(tcf::test::run_command(
                {test::dashboard_bin(), "--replay", run.out + "/dashboard.mcap", "--replay-speed",
                 "0", "--exit-when-done", "--quiet", "--state-out", replayed},
                run.out + ".replay.log", std::chrono::seconds(60)),
            0);
  EXPECT_EQ(tcf::test::read_json(replayed),
            tcf::test::read_json(run.out + "/dashboard_state.json"));
}

}  // namespace
}  // namespace tcf::dash
