// The dashboard's state model fed with a recorded mission gives the right tables.
#include "dashboard/state/dashboard_state.hpp"

#include <gtest/gtest.h>

#include "dashboard/state/state_json.hpp"
#include "dashboard/state/tables.hpp"
#include "tests/dashboard/mission_fixture.hpp"

namespace tcf::dash {
namespace {

DashboardState fed(const std::vector<Message>& messages) {
  DashboardState state;
  state.set_robot_types(test::fixture_robot_types());
  for (const auto& m : messages) state.apply(m);
  return state;
}

TEST(DashboardState, RobotTableFromRecordedMission) {
  const Tables t = make_tables(fed(test::fixture_messages()));
  ASSERT_EQ(t.robots.size(), 2u);
  const RobotRow& r0 = t.robots[0];
  EXPECT_EQ(r0.id, 0);
  EXPECT_EQ(r0.type, "beta");
  ASSERT_TRUE(r0.pose);
  EXPECT_DOUBLE_EQ(r0.pose->x, 2.0);  // the step-30 truth, newer than the step-10 state
  EXPECT_DOUBLE_EQ(r0.pose->yaw_rad, 0.5);
  EXPECT_DOUBLE_EQ(r0.usage_m, 4.0);  // from truth once truth arrived
  EXPECT_DOUBLE_EQ(*r0.planned_usage_m, 10.0);
  EXPECT_EQ(r0.tasks_done, 1);
  EXPECT_EQ(r0.tasks_total, 2);
  EXPECT_EQ(r0.current_task, 0);
  EXPECT_EQ(r0.status, "busy");
  const RobotRow& r1 = t.robots[1];
  EXPECT_EQ(r1.tasks_done, 1);
  EXPECT_EQ(r1.tasks_total, 1);
  EXPECT_EQ(r1.status, "done");
  EXPECT_FALSE(r1.lost);
}

TEST(DashboardState, TaskTableHasRobotOrderStateAndSteps) {
  const Tables t = make_tables(fed(test::fixture_messages()));
  ASSERT_EQ(t.tasks.size(), 3u);
  EXPECT_EQ(t.tasks[0].robot, 0);
  EXPECT_EQ(t.tasks[0].order, 1);
  EXPECT_EQ(t.tasks[0].state, "done");
  EXPECT_EQ(t.tasks[0].start_step, 5);
  EXPECT_EQ(t.tasks[0].finish_step, 20);
  EXPECT_EQ(t.tasks[1].robot, 1);
  EXPECT_EQ(t.tasks[1].state, "done");
  EXPECT_EQ(t.tasks[1].finish_step, 30);
  EXPECT_EQ(t.tasks[2].robot, 0);
  EXPECT_EQ(t.tasks[2].order, 2);
  EXPECT_EQ(t.tasks[2].state, "assigned");  // in a sequence, no status yet
  EXPECT_EQ(t.tasks[2].start_step, -1);
}

TEST(DashboardState, MissionRowProgressAndMakespanEstimate) {
  const Tables t = make_tables(fed(test::fixture_messages()));
  const MissionRow& m = t.mission;
  EXPECT_EQ(m.state, "running");
  EXPECT_EQ(m.scenario, "fixture");
  EXPECT_EQ(m.tasks_total, 3);
  EXPECT_EQ(m.tasks_done, 2);
  EXPECT_EQ(m.step, 30);
  EXPECT_DOUBLE_EQ(m.time_s, 3.0);
  EXPECT_DOUBLE_EQ(m.planned_makespan_s, 20.0);
  // now 3.0 s + max((10 - 4) m / 0.5 m/s, (3 - 3) m / 0.25 m/s) = 3 + 12 = 15 s.
  EXPECT_DOUBLE_EQ(m.makespan_estimate_s, 15.0);
  EXPECT_DOUBLE_EQ(m.min_separation_m, 2.5);
  EXPECT_FALSE(m.finished);
}

TEST(DashboardState, PatrolTaskPathComesFromTheMotionLibrary) {
  const DashboardState state = fed(test::fixture_messages());
  const TaskEntry& t2 = state.tasks().at(2);
  // Patrol square of side 0.5 around (4, 4): starts and ends at the bottom-left corner.
  ASSERT_EQ(t2.path.size(), 5u);
  EXPECT_DOUBLE_EQ(t2.path.front()[0], 3.75);
  EXPECT_DOUBLE_EQ(t2.path.front()[1], 3.75);
  EXPECT_EQ(t2.path.front(), t2.path.back());
  EXPECT_TRUE(state.tasks().at(0).path.empty());  // go-to-goal: location only
}

TEST(DashboardState, PoiEstimatesAreFusedByObservationCount) {
  DashboardState state = fed(test::fixture_messages());
  Scenario s;
  s.pois.push_back({0, 3, Eigen::Vector3d(1.2, 1.0, 0.0), 0.5, 0.0});
  state.set_scenario(s);
  const Tables t = make_tables(state);
  ASSERT_EQ(t.pois.size(), 1u);
  const PoiRow& p = t.pois[0];
  EXPECT_EQ(p.tag_id, 3);
  EXPECT_EQ(p.observations, 4);
  EXPECT_EQ(p.robots, 2);
  // (3 * (1, 1) + 1 * (2, 1)) / 4 = (1.25, 1); truth (1.2, 1): error 0.05.
  EXPECT_DOUBLE_EQ(p.estimate->x(), 1.25);
  EXPECT_DOUBLE_EQ(p.estimate->y(), 1.0);
  EXPECT_NEAR(*p.error_m, 0.05, 1e-12);
}

TEST(DashboardState, LostRobotAndFinishedMission) {
  auto messages = test::fixture_messages();
  messages.push_back(test::truth(40, 2.0, 5.0, true));
  DashboardState state = fed(messages);
  const auto notes = state.apply(MissionStatusMsg{1, MissionState::kAborted, "fixture", "grdta", 3,
                                                  3, 2, 20.0, 13.0, "robot 1 lost"});
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("aborted - robot 1 lost"), std::string::npos);
  const Tables t = make_tables(state);
  EXPECT_EQ(t.robots[1].status, "lost");
  EXPECT_TRUE(t.mission.finished);
  // Finished: the last finish step 30 x 0.1 s.
  EXPECT_DOUBLE_EQ(t.mission.makespan_estimate_s, 3.0);
  const auto final_state = final_state_json(state);
  EXPECT_EQ(final_state["lost_robots"], nlohmann::json::array({1}));
  EXPECT_EQ(final_state["completed"], false);
  EXPECT_EQ(final_state["steps"], 40);
  EXPECT_DOUBLE_EQ(final_state["makespan_s"].get<double>(), 3.0);
  EXPECT_EQ(final_state["robots"][0]["sequence"], nlohmann::json::array({0, 2}));
  EXPECT_DOUBLE_EQ(final_state["robots"][0]["planned_usage"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(final_state["robots"][1]["actual_usage"].get<double>(), 3.0);
  EXPECT_EQ(final_state["tasks"][2]["state"], "assigned");
}

TEST(DashboardState, NotesNameTaskStateChangesOnce) {
  DashboardState state;
  const TaskStatusMsg active{7, 2, 1, TaskState::kActive, 12, -1, 0.0};
  const auto first = state.apply(active);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0], "T7 active on r2 (start 12, finish -1)");
  EXPECT_TRUE(state.apply(active).empty());  // repeated: nothing new
  EXPECT_EQ(state.version(), 2);
}

TEST(DashboardState, NewPlanUnassignsTasksTheRobotNoLongerHolds) {
  auto messages = test::fixture_messages();
  messages.push_back(SequenceMsg{0, 2, 5.0, false, {{0, "F", 2.0, 0.0, 0.0, 0.0, {}, {}}}});
  const Tables t = make_tables(fed(messages));
  EXPECT_EQ(t.tasks[2].robot, -1);
  EXPECT_EQ(t.tasks[2].state, "unassigned");
  EXPECT_EQ(t.robots[0].tasks_total, 1);
}

TEST(DashboardState, TrailIsDecimatedKeepingFirstAndNewestPoint) {
  StateOptions options;
  options.trail_spacing_m = 0.02;
  options.max_trail_points = 100;
  DashboardState state(options);
  for (int k = 0; k <= 1000; ++k) {
    state.apply(StateMsg{0, 1, k, {0.01 * k, 0.0, 0.0, 0.0}, 0.0, false, -1, 0});
  }
  const auto& trail = state.robots().at(0).trail;
  EXPECT_LE(trail.size(), 100u);
  EXPECT_GE(trail.size(), 40u);
  EXPECT_DOUBLE_EQ(trail.front()[0], 0.0);
  EXPECT_NEAR(trail.back()[0], 10.0, 0.2);  // within the final spacing of the newest pose
}

}  // namespace
}  // namespace tcf::dash
