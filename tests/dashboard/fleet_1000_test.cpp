// The dashboard at 1000 robots, on a seeded synthetic mission (synthetic_fleet):
// the state counts what the generator counted, the web frames rebuild the full state from
// deltas of bounded size, and the terminal shows the fleet summary and exactly the top rows
// that fit. No timing here (bench/dashboard measures the speed).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>

#include "dashboard/state/synthetic_fleet.hpp"
#include "dashboard/state/tables.hpp"
#include "dashboard/state/web_frames.hpp"
#include "dashboard/terminal/terminal_view.hpp"

namespace tcf::dash {
namespace {

using nlohmann::json;

// "busy 840  done 150  lost 10": the terminal's fleet state line.
std::string fmt_counts(const std::map<std::string, int>& by_status) {
  std::string line;
  for (const char* s : {"busy", "waiting", "idle", "done", "lost"}) {
    const auto it = by_status.find(s);
    if (it == by_status.end()) continue;
    line += (line.empty() ? "" : "  ") + std::string(s) + " " + std::to_string(it->second);
  }
  return line;
}
// The id column of a robot row: "r12   ".
std::string fmt_id(int id) {
  std::string s = "r";
  s += std::to_string(id);
  return s + std::string(6 - s.size(), ' ');
}

const SyntheticFleet& fleet() {
  static const SyntheticFleet f = make_synthetic_fleet({});
  return f;
}

DashboardState replayed() {
  DashboardState state;
  for (const RecordedMessage& m : fleet().messages) state.apply(m.message);
  return state;
}

TEST(Fleet1000, StateCountsEqualTheGenerators) {
  const SyntheticFleetExpect& e = fleet().expect;
  ASSERT_EQ(e.tasks_total, 4000);
  ASSERT_EQ(e.lost.size(), 10u);
  // The mission is part-way: most robots still work, ten are lost.
  ASSERT_GT(e.robots_by_status.at("busy"), 500);
  ASSERT_EQ(e.robots_by_status.at("lost"), 10);
  ASSERT_GT(e.tasks_done, 1000);
  const Tables t = make_tables(replayed());
  ASSERT_EQ(t.robots.size(), 1000u);
  EXPECT_EQ(t.mission.tasks_total, 4000);
  EXPECT_EQ(t.mission.tasks_done, e.tasks_done);
  EXPECT_EQ(t.mission.step, 100);
  std::map<std::string, int> by_status, by_type;
  std::vector<int> lost;
  for (const RobotRow& r : t.robots) {
    ++by_status[r.status];
    ++by_type[r.type];
    if (r.lost) lost.push_back(r.id);
  }
  EXPECT_EQ(by_status, e.robots_by_status);
  EXPECT_EQ(by_type, e.robots_by_type);
  EXPECT_EQ(lost, e.lost);
}

// The page's model: rows by id, as dashboard.js keeps them.
struct PageModel {
  long version = -1;
  std::map<int, json> robots, tasks;
  std::map<int, std::size_t> trail_points;
  json mission;
  bool apply(const json& f) {
    if (f["full"] == true) {
      robots.clear();
      tasks.clear();
      trail_points.clear();
    } else if (f["base"] != version) {
      return false;
    }
    version = f["version"];
    mission = f["mission"];
    for (const json& r : f.value("robots", json::array())) robots[r[0]] = r;
    for (const json& t : f.value("tasks", json::array())) tasks[t[0]] = t;
    for (const json& t : f.value("trails", json::array())) trail_points[t[0]] += (t.size() - 1) / 2;
    return true;
  }
};

TEST(Fleet1000, WebDeltasRebuildTheFullStateAndStaySmall) {
  DashboardState state;
  WebFrames frames;
  PageModel page;
  std::size_t largest_delta = 0, deltas = 0, delta_bytes = 0;
  std::size_t full_frames = 0;
  long last_truth_step = -1;
  for (const RecordedMessage& m : fleet().messages) {
    state.apply(m.message);
    // One frame per truth snapshot, as the view driver publishes at most once per update.
    const auto* truth = std::get_if<TruthMsg>(&m.message);
    if (truth == nullptr) continue;
    const WebFrame f = frames.next(state);
    ASSERT_TRUE(page.apply(json::parse(f.json))) << "delta after version " << page.version;
    if (f.full) {
      ++full_frames;
    } else {
      ++deltas;
      delta_bytes += f.json.size();
      largest_delta = std::max(largest_delta, f.json.size());
    }
    last_truth_step = truth->step;
  }
  ASSERT_EQ(last_truth_step, 100);
  // The first frame is full (sequences); then full frames only when the deltas since the
  // last one outweigh it.
  EXPECT_GE(full_frames, 1u);
  EXPECT_GE(deltas, 80u);
  // Every robot moves every step: a delta holds each moving robot's row (10 numbers at
  // 0.01 m, about 60 bytes) and its new trail point (about 15 bytes), and the tasks that
  // changed state. 100 bytes per robot bounds it with room for the task rows.
  EXPECT_LT(largest_delta, 1000u * 100u) << "largest delta " << largest_delta;
  EXPECT_GT(delta_bytes / deltas, 1000u * 20u);  // the robots' rows are really in them
  // The model the deltas built is the state's full frame.
  const json full = json::parse(frames.full(state).json);
  std::map<int, json> robots, tasks;
  for (const json& r : full["robots"]) robots[r[0]] = r;
  for (const json& t : full["tasks"]) tasks[t[0]] = t;
  EXPECT_EQ(page.robots.size(), 1000u);
  EXPECT_EQ(page.robots, robots);
  EXPECT_EQ(page.tasks.size(), 4000u);
  EXPECT_EQ(page.tasks, tasks);
  EXPECT_EQ(page.mission["tasks_done"], fleet().expect.tasks_done);
  // A full frame thins the trails to 40 000 points in all; deltas add one a step at most.
  std::size_t full_trail_points = 0;
  for (const json& t : full["trails"]) full_trail_points += (t.size() - 1) / 2;
  EXPECT_LE(full_trail_points, 40000u);
}

TEST(Fleet1000, TerminalShowsTheSummaryAndTheTopRowsThatFit) {
  const Tables t = make_tables(replayed());
  const auto lines = render_screen(t, {80, 24}, 12.5);
  ASSERT_EQ(lines.size(), 24u);
  for (const auto& l : lines) EXPECT_LE(l.size(), 80u) << l;
  const SyntheticFleetExpect& e = fleet().expect;
  EXPECT_EQ(lines[2], "FLEET 1000 robots (alpha 250, beta 250, delta 250, rho 250) | 12.5 steps/s");
  EXPECT_EQ(lines[3], fmt_counts(e.robots_by_status));
  // 24 lines: header, progress, 2 fleet lines, the TOP line, the column header, then the
  // rows: 24 - 2 - 2 (tasks) - 2 - 3 = 15 of them, and the task section's 2 lines.
  EXPECT_EQ(lines[4], "TOP 15 OF 1000 ROBOTS (lost first, then most tasks left)");
  const auto top = top_robot_rows(t.robots, 15);
  ASSERT_EQ(top.size(), 15u);
  for (std::size_t i = 0; i < top.size(); ++i) {
    EXPECT_EQ(lines[6 + i].substr(0, 6), fmt_id(top[i].id)) << i;
  }
  // The ten lost robots lead, in id order; then the robots with the most tasks left.
  for (std::size_t i = 0; i < e.lost.size(); ++i) EXPECT_EQ(top[i].id, e.lost[i]);
  int most_left = 0;
  for (const RobotRow& r : t.robots) {
    if (!r.lost) most_left = std::max(most_left, r.tasks_total - r.tasks_done);
  }
  ASSERT_GT(most_left, 0);
  for (std::size_t i = e.lost.size(); i < top.size(); ++i) {
    EXPECT_FALSE(top[i].lost);
    EXPECT_EQ(top[i].tasks_total - top[i].tasks_done, most_left) << "robot " << top[i].id;
  }
  int active = 0, travelling = 0;
  for (const TaskRow& k : t.tasks) {
    active += k.state == "active";
    travelling += k.state == "travelling";
  }
  const int assigned = 4000 - e.tasks_done - active - travelling;
  EXPECT_EQ(lines[21], "TASKS 4000: done " + std::to_string(e.tasks_done) + " actv " +
                           std::to_string(active) + " trav " + std::to_string(travelling) +
                           " asgn " + std::to_string(assigned));
  EXPECT_NE(lines[23].find("more tasks"), std::string::npos);
  // The plain log line counts robots by state instead of listing 1000.
  EXPECT_LT(plain_summary(t).size(), 200u);
}

}  // namespace
}  // namespace tcf::dash
