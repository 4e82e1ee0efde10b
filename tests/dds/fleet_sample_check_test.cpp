// The coordinator's validators of fleet samples (coordinator/mission/fleet_sample_check):
// a valid sample passes, and each bad field is rejected with a reason that names it.
#include "coordinator/mission/fleet_sample_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "common/dds/sequence.hpp"
#include "common/scenario/scenario_io.hpp"

namespace tcf::mission {
namespace {

const Scenario& scenario_6t2r() {  // robots 0 (beta) and 1 (epsilon), tasks 0..5
  static const Scenario s =
      load_scenario(std::string(TCF_SOURCE_DIR) + "/configs/scenarios/6T-2R.yaml");
  return s;
}

std::string verdict(const std::optional<std::string>& r) { return r.value_or(""); }
std::string verdict(const Checked<TaskPhase>& c) {
  return rejection(c) == nullptr ? "" : *rejection(c);
}

// Applies each mutation to a copy of `good` and expects the reason to contain the text.
template <class T, class Check>
void expect_rejections(const T& good, Check check,
                       const std::vector<std::pair<std::function<void(T&)>, std::string>>& cases) {
  ASSERT_EQ(verdict(check(good)), "");
  for (const auto& [mutate, text] : cases) {
    T bad = good;
    mutate(bad);
    const std::string reason = verdict(check(bad));
    EXPECT_NE(reason.find(text), std::string::npos) << "'" << reason << "' lacks '" << text << "'";
  }
}

TEST(FleetSampleCheck, AnnounceNeedsTheScenarioRobotAndTypeAFinitePoseAndACapacity) {
  std::string type = "epsilon";
  tcf_msg_RobotAnnounce good{};
  good.robot_id = 1;
  good.type = dds::borrow(type);
  good.capacity_m = INFINITY;  // unlimited
  const auto check = [](const tcf_msg_RobotAnnounce& m) {
    return check_announce(m, scenario_6t2r());
  };
  expect_rejections<tcf_msg_RobotAnnounce>(
      good, check,
      {{[](auto& m) { m.robot_id = 77; }, "unknown robot id 77"},
       {[](auto& m) { m.robot_id = 0; }, "type 'epsilon' but the scenario says 'beta'"},
       {[](auto& m) { m.start.yaw = NAN; }, "non-finite start pose or capacity_m"},
       {[](auto& m) { m.capacity_m = NAN; }, "capacity_m nan"},
       {[](auto& m) { m.capacity_m = -1.0; }, "capacity_m -1"}});
}

TEST(FleetSampleCheck, StateNeedsAKnownRobotFiniteNumbersAndIdsInRange) {
  tcf_msg_RobotState good{};
  good.robot_id = 0;
  good.plan_id = 1;
  good.step = 12;
  good.usage_m = 3.5;
  good.current_task = -1;
  const auto check = [](const tcf_msg_RobotState& m) { return check_state(m, scenario_6t2r()); };
  expect_rejections<tcf_msg_RobotState>(
      good, check,
      {{[](auto& m) { m.robot_id = 2; }, "robot_id not in the scenario"},
       {[](auto& m) { m.pose.x = NAN; }, "non-finite pose"},
       {[](auto& m) { m.velocity.vx = INFINITY; }, "velocity"},
       {[](auto& m) { m.usage_m = NAN; }, "usage_m"},
       {[](auto& m) { m.step = -1; }, "negative step -1"},
       {[](auto& m) { m.plan_id = -3; }, "plan_id -3"},
       {[](auto& m) { m.tasks_done = -2; }, "tasks_done -2"},
       {[](auto& m) { m.no_progress_events = -1; }, "no_progress_events -1"},
       {[](auto& m) { m.current_task = -5; }, "current_task -5 < -1"}});
}

TEST(FleetSampleCheck, StatusGivesThePhaseOrNamesTheBadField) {
  tcf_msg_TaskStatus good{};
  good.task_id = 3;
  good.robot_id = 1;
  good.plan_id = 1;
  good.state = tcf_msg_TASK_DONE;
  good.start_step = 4;
  good.finish_step = 9;
  const auto phase = check_status(good, scenario_6t2r());
  ASSERT_EQ(verdict(phase), "");
  EXPECT_EQ(std::get<TaskPhase>(phase), TaskPhase::kDone);
  const auto check = [](const tcf_msg_TaskStatus& m) { return check_status(m, scenario_6t2r()); };
  expect_rejections<tcf_msg_TaskStatus>(
      good, check,
      {{[](auto& m) { m.task_id = 999; }, "unknown task id 999"},
       {[](auto& m) { m.robot_id = -1; }, "unknown robot id -1"},
       {[](auto& m) { m.state = static_cast<tcf_msg_TaskState>(7); }, "unknown state 7"},
       {[](auto& m) { m.start_step = -2; }, "start_step -2"},
       {[](auto& m) { m.finish_step = -9; }, "finish_step -9"},
       {[](auto& m) { m.plan_id = -1; }, "plan_id -1"},
       {[](auto& m) { m.usage_m = NAN; }, "usage_m"}});
}

// A valid snapshot of 6T-2R (robots listed in reverse order: any order is valid).
struct Truth {
  std::vector<tcf_msg_RobotTruth> robots = std::vector<tcf_msg_RobotTruth>(2);
  std::vector<int32_t> done = {1, 4};
  std::vector<int32_t> lost = {0, 1};
  tcf_msg_TruthSnapshot msg{};
  Truth() {
    for (int i = 0; i < 2; ++i) {
      robots[i].robot_id = 1 - i;
      robots[i].radius_m = 0.4;
      robots[i].body_radius_m = 0.2;
      robots[i].task_id = -1;
      robots[i].phase = tcf_msg_PHASE_TRAVELLING;
    }
    msg.step = 20;
    msg.time_s = 2.0;
    msg.dt_s = 0.1;
    msg.plan_id = 1;
    msg.min_separation_m = 1e9;  // as the sim writes when no pair has come close
    dds::borrow(msg.robots, robots);
    dds::borrow(msg.done_tasks, done);
    dds::borrow(msg.lost_robots, lost);
  }
};

TEST(FleetSampleCheck, TruthRejectsEachBadFieldByName) {
  Truth t;
  ASSERT_EQ(verdict(check_truth(t.msg, scenario_6t2r())), "");
  const std::vector<std::pair<std::function<void(Truth&)>, std::string>> cases = {
      {[](Truth& b) { b.msg.step = -1; }, "step -1 or plan_id 1 negative"},
      {[](Truth& b) { b.msg.plan_id = -4; }, "plan_id -4"},
      {[](Truth& b) { b.msg.time_s = NAN; }, "time_s nan"},
      {[](Truth& b) { b.msg.time_s = -1.0; }, "time_s -1"},
      {[](Truth& b) { b.msg.dt_s = 0.0; }, "dt_s 0"},
      {[](Truth& b) { b.msg.dt_s = INFINITY; }, "dt_s inf"},
      {[](Truth& b) { b.msg.min_separation_m = NAN; }, "min_separation_m nan"},
      {[](Truth& b) { b.msg.min_separation_m = -0.5; }, "min_separation_m -0.5"},
      {[](Truth& b) { b.msg.min_clearance_m = -INFINITY; }, "min_clearance_m -inf"},
      {[](Truth& b) { b.msg.min_obstacle_clearance_m = NAN; }, "min_obstacle_clearance_m nan"},
      {[](Truth& b) { b.msg.min_obstacle_clearance_m = INFINITY; }, "min_obstacle_clearance_m inf"},
      {[](Truth& b) { b.robots[0].pose.y = NAN; }, "robot 1 has a non-finite pose"},
      {[](Truth& b) { b.robots[1].travelled_m = INFINITY; }, "robot 0 has a non-finite pose"},
      {[](Truth& b) { b.robots[1].robot_id = 5; }, "unknown robot id 5"},
      {[](Truth& b) { b.robots[1].robot_id = 1; }, "robots: robot 1 listed twice"},
      {[](Truth& b) { b.robots[0].velocity.yaw_rate = NAN; }, "robot 1: non-finite velocity"},
      {[](Truth& b) { b.robots[0].radius_m = 0.0; }, "radius_m"},
      {[](Truth& b) { b.robots[0].body_radius_m = -0.1; }, "body_radius_m"},
      {[](Truth& b) { b.robots[0].phase = static_cast<tcf_msg_AgentPhase>(9); },
       "robot 1: unknown phase 9"},
      {[](Truth& b) { b.robots[0].task_id = -2; }, "robot 1: task_id -2 < -1"},
      {[](Truth& b) { b.robots[0].poi_revision = -1; }, "negative poi_revision -1"},
      {[](Truth& b) {
         b.done = {4, 1};
       },
       "done_tasks: 1 after 4 (not strictly ascending)"},
      {[](Truth& b) {
         b.done = {1, 1};
       },
       "done_tasks: 1 after 1"},
      {[](Truth& b) {
         b.done = {1, 42};
       },
       "done_tasks: unknown task id 42"},
  };
  for (const auto& [mutate, text] : cases) {
    Truth bad;
    mutate(bad);
    dds::borrow(bad.msg.done_tasks, bad.done);
    dds::borrow(bad.msg.lost_robots, bad.lost);
    const std::string reason = verdict(check_truth(bad.msg, scenario_6t2r()));
    EXPECT_NE(reason.find(text), std::string::npos) << "'" << reason << "' lacks '" << text << "'";
  }
  // Between holds the monitor reads neither the robots nor an unchanged done list.
  Truth between;
  between.robots[0].pose.x = NAN;
  between.done = {4, 1};
  dds::borrow(between.msg.done_tasks, between.done);
  EXPECT_EQ(verdict(check_truth(between.msg, scenario_6t2r(), {false, false})), "");
  EXPECT_EQ(verdict(check_truth(between.msg, scenario_6t2r(), {false, true})),
            "done_tasks: 1 after 4 (not strictly ascending)");
  EXPECT_EQ(verdict(check_truth(between.msg, scenario_6t2r(), {true, false})),
            "robot 1 has a non-finite pose");
  between.robots.pop_back();  // not the fleet's list: read whole even between holds
  dds::borrow(between.msg.robots, between.robots);
  EXPECT_EQ(verdict(check_truth(between.msg, scenario_6t2r(), {false, false})),
            "robot 1 has a non-finite pose");
  between.robots[0].pose.x = 0.0;
  EXPECT_EQ(verdict(check_truth(between.msg, scenario_6t2r(), {false, false})),
            "robots: 1 listed, the mission has 2");
  between.msg.dt_s = NAN;  // step-level fields are always checked
  EXPECT_EQ(verdict(check_truth(between.msg, scenario_6t2r(), {false, false})),
            "time_s 2 must be finite and >= 0, dt_s nan finite and > 0");
  // A task added while the mission runs (a POI's 1000 + tag) is not at its own index.
  Scenario mission = scenario_6t2r();
  mission.tasks.push_back(mission.tasks.front());
  mission.tasks.back().id = 1003;
  t.done = {1, 4, 1003};
  dds::borrow(t.msg.done_tasks, t.done);
  EXPECT_EQ(verdict(check_truth(t.msg, mission)), "");
  EXPECT_EQ(verdict(check_truth(t.msg, scenario_6t2r())), "done_tasks: unknown task id 1003");
  t.done = {1, 4};
  dds::borrow(t.msg.done_tasks, t.done);
  std::string long_reason(kMaxEndReasonChars + 1, 'x');
  t.msg.end_reason = dds::borrow(long_reason);
  EXPECT_EQ(verdict(check_truth(t.msg, scenario_6t2r())), "end_reason longer than 4096 characters");
  long_reason.pop_back();
  EXPECT_EQ(verdict(check_truth(t.msg, scenario_6t2r())), "");
}

}  // namespace
}  // namespace tcf::mission
