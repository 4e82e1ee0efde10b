// Plan changes in the dashboard's tables, fed as messages (no DDS): a task re-assigned
// after a robot loss (in every arrival order, and for a dashboard that joined late), tasks
// added by a request or made from a POI, cancelled (with dependants), unallocatable; the
// re-plan and request-reply rows and notes; the final state's report keys.
#include <gtest/gtest.h>

#include "dashboard/state/dashboard_state.hpp"
#include "dashboard/state/state_json.hpp"
#include "dashboard/state/tables.hpp"
#include "dashboard/state/task_changes.hpp"
#include "tests/dashboard/plan_changes_fixture.hpp"

namespace tcf::dash {
namespace {

DashboardState fed(const std::vector<Message>& first, const std::vector<Message>& then = {}) {
  DashboardState state;
  state.set_robot_types(test::fixture_robot_types());
  for (const auto& m : first) state.apply(m);
  for (const auto& m : then) state.apply(m);
  return state;
}

const TaskRow& row(const Tables& t, int id) {
  for (const TaskRow& r : t.tasks) {
    if (r.id == id) return r;
  }
  throw std::out_of_range("no task row " + std::to_string(id));
}

/// Every field of a task row as one comparable string.
std::string text(const TaskRow& r) {
  std::string robots;
  for (const int id : r.robots) robots += (robots.empty() ? "" : ",") + std::to_string(id);
  return "T" + std::to_string(r.id) + " robot " + std::to_string(r.robot) + " order " +
         std::to_string(r.order) + " " + r.state + " start " + std::to_string(r.start_step) +
         " finish " + std::to_string(r.finish_step) + " robots [" + robots + "] previous " +
         std::to_string(r.previous_robot) + " added " + std::to_string(r.added) + " at " +
         std::to_string(r.added_step) + " unallocatable " + std::to_string(r.unallocatable) +
         " | " + r.change;
}

TEST(PlanChanges, LostRobotsTaskFollowsTheNewerSequenceWithItsPreviousRobot) {
  const Tables t = make_tables(fed(test::fixture_messages(), test::loss_replan_messages()));
  ASSERT_EQ(t.tasks.size(), 3u);
  EXPECT_EQ(text(row(t, 0)),
            "T0 robot 0 order 1 done start 5 finish 20 robots [0] previous -1 added 0 at -1 "
            "unallocatable 0 | ");
  // T1 is done and r1's plan 2 is its open tail only: T1 keeps the robot of its status.
  EXPECT_EQ(text(row(t, 1)),
            "T1 robot 1 order 0 done start 3 finish 30 robots [1] previous -1 added 0 at -1 "
            "unallocatable 0 | ");
  EXPECT_EQ(text(row(t, 2)),
            "T2 robot 1 order 1 assigned start -1 finish -1 robots [0,1] previous 0 added 0 at "
            "-1 unallocatable 0 | moved from r0 at step 40 (robot 0 lost)");
  // r0's stale plan-1 sequence still lists T2, but its tasks are T0 only now.
  EXPECT_EQ(t.robots[0].tasks_total, 1);
  EXPECT_EQ(t.robots[0].status, "lost");
  EXPECT_EQ(t.robots[1].tasks_total, 2);
  EXPECT_EQ(t.robots[1].tasks_done, 1);
  EXPECT_EQ(t.mission.replans, 1);
  EXPECT_EQ(t.mission.tasks_reassigned, 1);
  // On the map, r0's route ends at T0 and r1's goes to T2; T2's label names r0.
  const auto map = map_json(fed(test::fixture_messages(), test::loss_replan_messages()));
  EXPECT_EQ(map["routes"][0]["points"], nlohmann::json::parse("[[0.0, 0.0], [2.0, 0.0]]"));
  EXPECT_EQ(map["routes"][1]["points"], nlohmann::json::parse("[[5.0, 0.0], [4.0, 4.0]]"));
  EXPECT_EQ(map["tasks"][2]["previous_robot"], 0);
  EXPECT_EQ(t.mission.tasks_added, 0);
}

TEST(PlanChanges, ArrivalOrderDoesNotChangeTheTaskTable) {
  const std::string expected =
      text(row(make_tables(fed(test::fixture_messages(), test::loss_replan_messages())), 2));
  auto reordered = test::loss_replan_messages();
  std::reverse(reordered.begin(), reordered.end());
  // r0's plan-1 sequence delivered again after the re-plan (a late latched sample).
  reordered.push_back(test::fixture_messages()[3]);
  const Tables t = make_tables(fed(test::fixture_messages(), reordered));
  EXPECT_EQ(text(row(t, 2)), expected);
  // r0 first emptied by its own plan 2, r1's plan 2 later: the previous robot is kept.
  auto emptied = test::loss_replan_messages();
  emptied.insert(emptied.begin() + 1, SequenceMsg{0, 2, 0.0, false, {}});
  const Tables u = make_tables(fed(test::fixture_messages(), emptied));
  EXPECT_EQ(text(row(u, 2)), expected);
  // An older sequence of a robot that holds a newer one is ignored.
  DashboardState state = fed(test::fixture_messages(), emptied);
  state.apply(test::fixture_messages()[3]);
  EXPECT_EQ(state.robots().at(0).plan_id, 2);
  EXPECT_TRUE(state.robots().at(0).sequence.empty());
}

TEST(PlanChanges, LateJoinerSeesTheMoveButCallsNothingAdded) {
  // Joined after the re-plan: only the latched samples (r1's plan 2, which also lists T1
  // here, r0's stale plan 1, the re-plan record).
  const Tables t = make_tables(fed(
      {test::fixture_messages()[0], test::fixture_messages()[1],
       SequenceMsg{1, 2, 9.0, false, {{1, "F", 5.0, 3.0, 0.0, 0.0, {}, {}}, test::fixture_t2()}},
       test::fixture_messages()[3], ReplanMsg{2, 40, "robot 0 lost", {2}, {}, {}, {}, 0.01}}));
  EXPECT_EQ(text(row(t, 2)),
            "T2 robot 1 order 2 assigned start -1 finish -1 robots [0,1] previous 0 added 0 at "
            "-1 unallocatable 0 | moved from r0 at step 40 (robot 0 lost)");
  // T1 was r1's in plan 1 too, which this dashboard never saw: not "added".
  EXPECT_FALSE(row(t, 1).added);
  EXPECT_EQ(row(t, 1).change, "");
}

TEST(PlanChanges, RequestedTaskIsAddedAtTheStepOfItsReplan) {
  DashboardState state = fed(test::fixture_messages());
  const auto replan_notes =
      state.apply(ReplanMsg{2, 50, "r-7: add task 100", {}, {100}, {}, {}, 0.0042});
  ASSERT_EQ(replan_notes.size(), 1u);
  EXPECT_EQ(replan_notes[0],
            "plan 2 at step 50: r-7: add task 100 (moved 0, added 1, cancelled 0, "
            "unallocatable 0, 4.2 ms)");
  const RequestReplyMsg reply{"r-7", true, 100, 2, 1, 50, ""};
  const auto reply_notes = state.apply(reply);
  ASSERT_EQ(reply_notes.size(), 1u);
  EXPECT_EQ(reply_notes[0], "request r-7 accepted: T100 on r1 (plan 2, step 50)");
  EXPECT_TRUE(state.apply(reply).empty());  // latched repeat: nothing new
  state.apply(SequenceMsg{1, 2, 8.0, false, {{100, "B", 3.0, 4.0, 0.0, 0.0, {}, {}}}});
  const Tables t = make_tables(state);
  EXPECT_EQ(text(row(t, 100)),
            "T100 robot 1 order 1 assigned start -1 finish -1 robots [1] previous -1 added 1 "
            "at 50 unallocatable 0 | added at step 50 (r-7: add task 100)");
  ASSERT_EQ(t.replies.size(), 1u);
  EXPECT_EQ(t.replies[0].request_id, "r-7");
  EXPECT_EQ(t.mission.tasks_added, 1);
  const auto j = tables_json(t);
  EXPECT_EQ(j["replies"][0], nlohmann::json({{"request_id", "r-7"},
                                             {"accepted", true},
                                             {"task_id", 100},
                                             {"plan_id", 2},
                                             {"robot", 1},
                                             {"step", 50},
                                             {"reason", ""}}));
  EXPECT_EQ(j["tasks"][3]["change"], "added at step 50 (r-7: add task 100)");
  EXPECT_EQ(j["tasks"][3]["added_step"], 50);
}

TEST(PlanChanges, PoiTaskWithoutAReplanIsAddedByTheFirstPlan) {
  // r1's plan 2 brings T1003, absent from plan 1 (seen complete: both robots' plan 1).
  const SequenceMsg poi_plan{1, 2, 8.0, false, {{1003, "F", 1.25, 1.0, 0.0, 0.0, {}, {}}}};
  Tables t = make_tables(fed(test::fixture_messages(), {poi_plan}));
  EXPECT_EQ(text(row(t, 1003)),
            "T1003 robot 1 order 1 assigned start -1 finish -1 robots [1] previous -1 added 1 "
            "at -1 unallocatable 0 | added");
  // Its re-plan names the tag that made it.
  t = make_tables(
      fed(test::fixture_messages(),
          {poi_plan,
           ReplanMsg{2, 60, "robot 0 lost; tag 3 -> task 1003", {2}, {1003}, {}, {}, 0.002}}));
  EXPECT_EQ(row(t, 1003).change, "added at step 60 (tag 3 -> task 1003)");
  EXPECT_EQ(row(t, 1003).added_step, 60);
  // The location follows the newest plan (a POI estimate that moved).
  DashboardState state = fed(test::fixture_messages(), {poi_plan});
  state.apply(SequenceMsg{1, 3, 8.0, false, {{1003, "F", 1.5, 1.0, 0.0, 0.0, {}, {}}}});
  state.apply(poi_plan);  // stale: ignored
  EXPECT_DOUBLE_EQ(state.tasks().at(1003).x, 1.5);
  // Scenario tasks are never "added", even when the first plan left them out.
  Scenario s;
  Task extra;
  extra.id = 7;
  extra.type = TaskType::kF;
  s.tasks.push_back(extra);
  DashboardState with_scenario;
  with_scenario.set_scenario(s);
  for (const auto& m : test::fixture_messages()) with_scenario.apply(m);
  with_scenario.apply(SequenceMsg{1, 2, 8.0, false, {{7, "F", 1.0, 1.0, 0.0, 0.0, {}, {}}}});
  EXPECT_FALSE(row(make_tables(with_scenario), 7).added);
}

TEST(PlanChanges, CancelledTaskAndItsDependantSayWhy) {
  auto then =
      std::vector<Message>{SequenceMsg{0,
                                       1,
                                       12.0,
                                       false,
                                       {{0, "F", 2.0, 0.0, 0.0, 0.0, {}, {}},
                                        test::fixture_t2(),
                                        {3, "F", 6.0, 0.0, 0.0, 0.0, {2}, {}}}},
                           ReplanMsg{2, 45, "r-9: cancel task 2", {}, {}, {2, 3}, {}, 0.001},
                           RequestReplyMsg{"r-9", true, 2, 2, -1, 45, "1 dependants cancelled too"},
                           SequenceMsg{0, 2, 4.0, false, {}},
                           TaskStatusMsg{2, 0, 2, TaskState::kCancelled, -1, 45, 4.0},
                           TaskStatusMsg{3, 0, 2, TaskState::kCancelled, -1, 45, 4.0}};
  const Tables t = make_tables(fed(test::fixture_messages(), then));
  EXPECT_EQ(text(row(t, 2)),
            "T2 robot 0 order 0 cancelled start -1 finish 45 robots [0] previous -1 added 0 at "
            "-1 unallocatable 0 | cancelled at step 45 (r-9: cancel task 2)");
  EXPECT_EQ(row(t, 3).change, "cancelled at step 45 (r-9: cancel task 2)");
  EXPECT_EQ(t.mission.tasks_cancelled, 2);
  // Without the re-plan record, the accepted reply names the request.
  then.erase(then.begin() + 1);
  const Tables u = make_tables(fed(test::fixture_messages(), then));
  EXPECT_EQ(row(u, 2).change, "cancelled at step 45 (request r-9)");
  EXPECT_EQ(row(u, 3).change, "cancelled");
}

TEST(PlanChanges, UnallocatableTaskStaysMarkedUntilAPlanHoldsIt) {
  // Plan 2 finds no survivor for T2 (a D task; r1 is an epsilon) and for the requested T100.
  std::vector<Message> then = {
      test::truth_r0_lost(40),
      ReplanMsg{2, 40, "robot 0 lost; r-8: add task 100", {}, {100}, {}, {2, 100}, 0.003},
      RequestReplyMsg{"r-8", true, 100, 2, -1, 40,
                      "accepted but unallocatable: no suitable robot for type D"},
      SequenceMsg{1, 2, 3.0, false, {}}};
  Tables t = make_tables(fed(test::fixture_messages(), then));
  EXPECT_EQ(text(row(t, 2)),
            "T2 robot 0 order 2 assigned start -1 finish -1 robots [0] previous -1 added 0 at "
            "-1 unallocatable 1 | unallocatable since step 40 (robot 0 lost; r-8: add task "
            "100)");
  EXPECT_EQ(text(row(t, 100)),
            "T100 robot -1 order 0 unassigned start -1 finish -1 robots [] previous -1 added 1 "
            "at 40 unallocatable 1 | added at step 40 (r-8: add task 100); unallocatable since "
            "step 40 (no suitable robot for type D)");
  EXPECT_EQ(t.mission.tasks_unallocatable, 2);
  // The map draws the three tasks with a known location, not T100 (known by id only).
  const auto map = map_json(fed(test::fixture_messages(), then));
  ASSERT_EQ(map["tasks"].size(), 3u);
  EXPECT_EQ(map["tasks"][2]["id"], 2);
  EXPECT_EQ(map["tasks"][2]["unallocatable"], true);
  // Plan 3 gives T2 to r1 after all: no longer unallocatable, now moved.
  then.push_back(ReplanMsg{3, 70, "robot 2 announced", {2}, {}, {}, {100}, 0.003});
  then.push_back(SequenceMsg{1, 3, 9.0, false, {test::fixture_t2()}});
  t = make_tables(fed(test::fixture_messages(), then));
  EXPECT_EQ(row(t, 2).change, "moved from r0 at step 70 (robot 2 announced)");
  EXPECT_FALSE(row(t, 2).unallocatable);
  EXPECT_TRUE(row(t, 100).unallocatable);
}

TEST(PlanChanges, RejectedRequestIsANoteAndAReplyRowOnly) {
  DashboardState state = fed(test::fixture_messages());
  const auto before = tables_json(make_tables(state))["tasks"];
  const auto notes =
      state.apply(RequestReplyMsg{"r-3", false, 7, 0, -1, -1, "type: unknown task type 'Z'"});
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0], "request r-3 rejected: type: unknown task type 'Z'");
  const Tables t = make_tables(state);
  EXPECT_EQ(tables_json(t)["tasks"], before);
  ASSERT_EQ(t.replies.size(), 1u);
  EXPECT_FALSE(t.replies[0].accepted);
  // Only the newest kMaxReplyRows replies go into the tables.
  for (int i = 0; i < 30; ++i) {
    state.apply(RequestReplyMsg{"q-" + std::to_string(i), false, i, 0, -1, -1, "x: y"});
  }
  const Tables u = make_tables(state);
  ASSERT_EQ(u.replies.size(), kMaxReplyRows);
  EXPECT_EQ(u.replies.front().request_id, "q-10");
  EXPECT_EQ(u.replies.back().request_id, "q-29");
}

TEST(PlanChanges, FinalStateHasTheReportsReplanKeysAndAssignments) {
  DashboardState state = fed(test::fixture_messages(), test::loss_replan_messages());
  state.apply(RequestReplyMsg{"r-3", false, 7, 0, -1, -1, "type: unknown task type 'Z'"});
  const auto j = final_state_json(state);
  EXPECT_EQ(j["replans"], nlohmann::json::parse(R"([{"plan_id": 2, "step": 40,
      "reason": "robot 0 lost", "tasks_moved": [2], "tasks_added": [], "tasks_cancelled": [],
      "unallocatable": [], "runtime_s": 0.0123}])"));
  EXPECT_EQ(j["tasks"][2]["assigned_to"], nlohmann::json::array({0, 1}));
  EXPECT_EQ(j["tasks"][2]["robot"], 1);
  EXPECT_EQ(j["requests"][0]["request_id"], "r-3");
  EXPECT_EQ(j["requests"][0]["accepted"], false);
}

TEST(PlanChanges, ReasonForTaskPicksThePartNamingIt) {
  const std::string reason = "robot 1 lost; r-7: add task 100; tag 3 -> task 1003";
  EXPECT_EQ(reason_for_task(reason, 100), "r-7: add task 100");
  EXPECT_EQ(reason_for_task(reason, 1003), "tag 3 -> task 1003");
  EXPECT_EQ(reason_for_task(reason, 10), reason);  // "task 100" is not task 10
  EXPECT_EQ(reason_for_task("", 4), "");
}

}  // namespace
}  // namespace tcf::dash
