// Terminal view: fits 80 x 24 whatever the fleet size, shows the rows of the tables.
#include "dashboard/terminal/terminal_view.hpp"

#include <gtest/gtest.h>

#include "dashboard/state/dashboard_state.hpp"
#include "tests/dashboard/plan_changes_fixture.hpp"

namespace tcf::dash {
namespace {

Tables fixture_tables() {
  DashboardState state;
  state.set_robot_types(test::fixture_robot_types());
  for (const auto& m : test::fixture_messages()) state.apply(m);
  return make_tables(state);
}

void expect_fits(const std::vector<std::string>& lines, int width, int height) {
  EXPECT_LE(static_cast<int>(lines.size()), height);
  for (const auto& l : lines) EXPECT_LE(static_cast<int>(l.size()), width) << l;
}

TEST(TerminalView, FixtureScreenShowsEveryRow) {
  const auto lines = render_screen(fixture_tables());
  expect_fits(lines, 80, 24);
  ASSERT_GE(lines.size(), 8u);
  EXPECT_EQ(lines[0], "TCF fleet | fixture grdta plan 1 | RUNNING | step 30 t=3.0 s");
  EXPECT_EQ(lines[1], "done 2/3 (3 assigned) | makespan est 15.0 s, plan 20.0 s | min sep 2.50 m");
  // r0: x 2, y 0, yaw 0.5 rad = 29 deg, task T0, usage 4 of 10 m, 1 of 2 tasks done.
  EXPECT_EQ(lines[3], "r0    beta        2.00    0.00   29 T0       4.00 /   10.00   1/2   busy");
  EXPECT_EQ(lines[4], "r1    epsilon     5.00    3.00   57 -        3.00 /    3.00   1/1   done");
  EXPECT_EQ(lines[6], "T0  r0  done    20  T1  r1  done    30  T2  r0  asgn      ");
  EXPECT_EQ(lines[7], "POIS (fused estimate vs ground truth, m)");
  EXPECT_EQ(lines[8].substr(0, 40), "tag 3    est (   1.25,   1.00) obs 4    ");
}

TEST(TerminalView, LargeFleetIsTruncatedToTheScreen) {
  Tables t = fixture_tables();
  t.robots.assign(30, t.robots[0]);
  t.tasks.assign(200, t.tasks[0]);
  t.pois.assign(10, t.pois[0]);
  const auto lines = render_screen(t);
  expect_fits(lines, 80, 24);
  EXPECT_EQ(lines.size(), 24u);
  bool more_tasks = false;
  for (const auto& l : lines)
    more_tasks |= l.rfind("+", 0) == 0 && l.find("more tasks") != std::string::npos;
  EXPECT_TRUE(more_tasks);
}

TEST(TerminalView, ThirtyOneTasksSixRobotsFitWithoutTruncation) {
  Tables t = fixture_tables();
  t.robots.assign(6, t.robots[0]);
  t.tasks.assign(31, t.tasks[0]);
  const auto lines = render_screen(t);
  expect_fits(lines, 80, 24);
  for (const auto& l : lines) EXPECT_EQ(l.find("more"), std::string::npos) << l;
  // 2 header + 1 + 6 robots + 1 + ceil(31 / 4) = 8 task lines + POI header + 1 POI.
  EXPECT_EQ(lines.size(), 20u);
}

TEST(TerminalView, PlainSummaryIsOneLine) {
  const std::string s = plain_summary(fixture_tables());
  EXPECT_EQ(s.find('\n'), std::string::npos);
  EXPECT_EQ(s,
            "step 30 t=3.0s running tasks 2/3 est 15.0s | r0 T0 4.00/10.00 m busy | r1 - "
            "3.00/3.00 m done");
}

Tables changed_tables() {
  DashboardState state;
  state.set_robot_types(test::fixture_robot_types());
  for (const auto& m : test::fixture_messages()) state.apply(m);
  for (const auto& m : test::loss_replan_messages()) state.apply(m);
  state.apply(ReplanMsg{3, 50, "r-7: add task 100", {}, {100}, {}, {}, 0.0042});
  state.apply(RequestReplyMsg{"r-7", true, 100, 3, 1, 50, ""});
  state.apply(SequenceMsg{1, 3, 9.0, false, {test::fixture_t2(), {100, "B", 3, 4, 0, 0, {}, {}}}});
  state.apply(RequestReplyMsg{"r-8", false, 7, 0, -1, -1, "type: unknown task type 'Z'"});
  return make_tables(state);
}

TEST(TerminalView, PlanChangesSectionAndTaskMarkers) {
  const auto lines = render_screen(changed_tables());
  expect_fits(lines, 80, 24);
  const std::vector<std::string> expected = {
      "TCF fleet | fixture grdta plan 3 | RUNNING | step 40 t=4.0 s",
      "done 2/4 (3 assigned) | makespan est 28.0 s, plan 20.0 s | min sep 2.50 m",
      "ROBOT TYPE           X       Y  YAW TASK  USAGE / PLAN (m)  DONE    STATE",
      "r0    beta        2.00    0.00   29 T0       4.00 /   10.00   1/1   lost",
      "r1    epsilon     5.00    3.00   57 -        3.00 /    9.00   1/3   idle",
      "TASKS (id robot state step; + added, > re-assigned, ! unallocatable)",
      "T0  r0  done    20  T1  r1  done    30  T2  r1  asgn      > T100 r1 asgn      +",
      "PLAN CHANGES: 2 re-plans, 1 moved, 1 added, 0 cancelled, 0 unalloc",
      "plan 2 @40 mv 1 add 0 cncl 0 unal 0 12.3 ms: robot 0 lost",
      "plan 3 @50 mv 0 add 1 cncl 0 unal 0 4.2 ms: r-7: add task 100",
      "req r-7 ok T100 -> r1 plan 3 @50",
      "req r-8 REJECTED: type: unknown task type 'Z'",
      "POIS (fused estimate vs ground truth, m)",
      "tag 3    est (   1.25,   1.00) obs 4     truth - err     -"};
  EXPECT_EQ(lines, expected);
}

TEST(TerminalView, ManyPlanChangesShowTheNewestThatFit) {
  Tables t = changed_tables();
  t.robots.assign(6, t.robots[0]);
  t.tasks.assign(31, t.tasks[0]);
  for (int plan = 4; plan < 12; ++plan) {
    t.replans.push_back(ReplanMsg{plan, plan * 100LL, "robot 1 lost", {}, {}, {}, {}, 0.001});
  }
  const auto lines = render_screen(t);
  expect_fits(lines, 80, 24);
  EXPECT_EQ(lines.size(), 24u);
  const auto header = std::find_if(lines.begin(), lines.end(), [](const std::string& l) {
    return l.rfind("PLAN CHANGES", 0) == 0;
  });
  ASSERT_NE(header, lines.end());
  // 10 re-plans + 2 replies: the section keeps its 1 + 4 lines (the tasks end in "+N
  // more" for them) and shows the newest 4.
  EXPECT_EQ(*header,
            "PLAN CHANGES: 2 re-plans, 1 moved, 1 added, 0 cancelled, 0 unalloc (+8 older)");
  EXPECT_EQ(*(header + 1), "plan 10 @1000 mv 0 add 0 cncl 0 unal 0 1.0 ms: robot 1 lost");
  EXPECT_EQ(*(header + 4), "req r-8 REJECTED: type: unknown task type 'Z'");
}

TEST(TerminalView, AnsiFrameRedrawsInPlace) {
  EXPECT_EQ(ansi_frame({"a", "b"}), "\x1b[Ha\x1b[K\nb\x1b[K\n\x1b[J");
  EXPECT_EQ(short_state("failed"), "FAIL");
}

}  // namespace
}  // namespace tcf::dash
