// The dashboard's validators of every sample it subscribes to (common/dds/sample_check):
// a valid sample passes, and each bad field is rejected with a reason that names it.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "common/dds/sample_check.hpp"
#include "common/dds/sequence.hpp"

namespace tcf::dds {
namespace {

template <class T>
using Cases = std::vector<std::pair<std::function<void(T&)>, std::string>>;

// Applies each mutation to a copy of `good` and expects the reason to contain the text.
template <class T>
void expect_rejections(const T& good, const Cases<T>& cases) {
  ASSERT_EQ(check_sample(good).value_or(""), "");
  for (const auto& [mutate, text] : cases) {
    T bad = good;
    mutate(bad);
    const std::string reason = check_sample(bad).value_or("");
    EXPECT_NE(reason.find(text), std::string::npos) << "'" << reason << "' lacks '" << text << "'";
  }
}

std::string alpha = "alpha";
std::string task_type = "C";
std::string oversize(kMaxSampleTextChars + 1, 'x');
std::vector<int32_t> negative_ids = {3, -1};
std::vector<int32_t> descending_ids = {4, 2};
std::vector<int32_t> too_many_ids(kMaxSampleItems + 1, 1);

TEST(DashboardSampleCheck, AnnounceAndState) {
  tcf_msg_RobotAnnounce announce{};
  announce.robot_id = 2;
  announce.type = dds::borrow(alpha);
  announce.capacity_m = INFINITY;  // unlimited
  expect_rejections<tcf_msg_RobotAnnounce>(
      announce, {{[](auto& m) { m.robot_id = -4; }, "robot_id: negative (-4)"},
                 {[](auto& m) { m.type = nullptr; }, "type: unknown robot type ''"},
                 {[](auto& m) { m.start.x = NAN; }, "start: non-finite pose"},
                 {[](auto& m) { m.capacity_m = NAN; }, "capacity_m: nan is not >= 0"}});
  tcf_msg_RobotState state{};
  state.robot_id = 2;
  state.step = 5;
  state.current_task = -1;
  expect_rejections<tcf_msg_RobotState>(
      state, {{[](auto& m) { m.robot_id = -1; }, "robot_id: negative"},
              {[](auto& m) { m.step = -3; }, "step -3"},
              {[](auto& m) { m.plan_id = -3; }, "plan_id -3"},
              {[](auto& m) { m.tasks_done = -3; }, "tasks_done -3"},
              {[](auto& m) { m.no_progress_events = -4; }, "no_progress_events -4"},
              {[](auto& m) { m.pose.yaw = INFINITY; }, "pose: non-finite"},
              {[](auto& m) { m.usage_m = NAN; }, "usage_m: not finite"},
              {[](auto& m) { m.current_task = -2; }, "current_task: -2 < -1"}});
}

TEST(DashboardSampleCheck, Path) {
  static std::vector<tcf_msg_Point2> corners{{0, 0}, {1, 2}, {3, 2}};
  static std::vector<tcf_msg_Point2> one{{0, 0}};
  static std::vector<tcf_msg_Point2> nan_corner{{0, 0}, {NAN, 2}};
  tcf_msg_RobotPath path{};
  path.robot_id = 1;
  path.plan_id = 1;
  path.step = 7;
  path.task_id = -1;  // the way home
  path.revision = 2;
  dds::borrow(path.waypoints, corners);
  expect_rejections<tcf_msg_RobotPath>(
      path, {{[](auto& m) { m.robot_id = -2; }, "robot_id: negative (-2)"},
             {[](auto& m) { m.step = -1; }, "step -1"},
             {[](auto& m) { m.revision = -1; }, "revision -1"},
             {[](auto& m) { m.task_id = -2; }, "task_id: -2 < -1"},
             {[](auto& m) { dds::borrow(m.waypoints, one); }, "waypoints: a path of one point"},
             {[](auto& m) { dds::borrow(m.waypoints, nan_corner); }, "waypoints: not finite"}});
  path.waypoints._length = 0;  // the leg ended
  EXPECT_EQ(check_sample(path), std::nullopt);
}

TEST(DashboardSampleCheck, SequenceTasks) {
  std::vector<int32_t> prerequisites = {0};
  std::vector<tcf_msg_TaskSpec> specs(2);
  for (int i = 0; i < 2; ++i) {
    specs[i].id = 7 + i;
    specs[i].type = dds::borrow(task_type);
    dds::borrow(specs[i].prerequisites, prerequisites);
  }
  specs[0].geometry.height_m = NAN;  // not flagged: not shown, not checked
  tcf_msg_TaskSequence seq{};
  seq.robot_id = 1;
  seq.plan_id = 2;
  dds::borrow(seq.tasks, specs);
  ASSERT_EQ(check_sample(seq).value_or(""), "");
  const Cases<tcf_msg_TaskSpec> cases = {
      {[](auto& t) { t.id = -7; }, "tasks: negative task id -7"},
      {[](auto& t) { t.type = dds::borrow(alpha); }, "tasks: task 7 has unknown type 'alpha'"},
      {[](auto& t) { t.cost_m = NAN; }, "tasks: task 7 has a non-finite location, cost"},
      {[](auto& t) { t.geometry.has_height = true; }, "geometry"},
      {[](auto& t) { dds::borrow(t.prerequisites, negative_ids); },
       "tasks.prerequisites: negative id -1"},
      {[](auto& t) { t.id = 8; }, "tasks: task 8 listed twice"},
  };
  for (const auto& [mutate, text] : cases) {
    std::vector<tcf_msg_TaskSpec> bad = specs;
    mutate(bad[0]);
    dds::borrow(seq.tasks, bad);
    const std::string reason = check_sample(seq).value_or("");
    EXPECT_NE(reason.find(text), std::string::npos) << "'" << reason << "' lacks '" << text << "'";
  }
  dds::borrow(seq.tasks, specs);
  expect_rejections<tcf_msg_TaskSequence>(
      seq, {{[](auto& m) { m.robot_id = -1; }, "robot_id: negative"},
            {[](auto& m) { m.plan_id = 0; }, "plan_id: 0 is not > 0"},
            {[](auto& m) { m.planned_usage_m = NAN; }, "planned_usage_m: not finite"},
            {[](auto& m) { m.tasks._length = kMaxSampleItems + 1; }, "tasks: 100001 entries"}});
}

TEST(DashboardSampleCheck, TaskAndMissionStatus) {
  tcf_msg_TaskStatus status{};
  status.state = tcf_msg_TASK_ACTIVE;
  status.start_step = 3;
  status.finish_step = -1;
  expect_rejections<tcf_msg_TaskStatus>(
      status, {{[](auto& m) { m.task_id = -1; }, "task_id -1"},
               {[](auto& m) { m.robot_id = -1; }, "robot_id -1"},
               {[](auto& m) { m.state = static_cast<tcf_msg_TaskState>(7); }, "state: unknown"},
               {[](auto& m) { m.start_step = -2; }, "start_step -2"},
               {[](auto& m) { m.usage_m = INFINITY; }, "usage_m: not finite"}});
  tcf_msg_MissionStatus mission{};
  mission.state = tcf_msg_MISSION_RUNNING;
  mission.planned_makespan_s = INFINITY;
  expect_rejections<tcf_msg_MissionStatus>(
      mission,
      {{[](auto& m) { m.plan_id = -1; }, "plan_id: negative"},
       {[](auto& m) { m.state = static_cast<tcf_msg_MissionState>(4); }, "state: unknown value 4"},
       {[](auto& m) { m.reason = dds::borrow(oversize); }, "reason: longer than 65536"},
       {[](auto& m) { m.scenario = dds::borrow(oversize); }, "scenario: longer"},
       {[](auto& m) { m.tasks_done = -1; }, "tasks_done -1"},
       {[](auto& m) { m.planned_makespan_s = NAN; }, "planned_makespan_s nan"},
       {[](auto& m) { m.total_cost_m = -1.0; }, "total_cost_m -1"}});
}

TEST(DashboardSampleCheck, PoiEstimate) {
  tcf_msg_PoiEstimate est{};
  est.tag_id = kMaxPoiTagId;
  est.observations = 1;
  expect_rejections<tcf_msg_PoiEstimate>(
      est, {{[](auto& m) { m.robot_id = -1; }, "robot_id: negative"},
            {[](auto& m) { m.tag_id = 587; }, "tag_id: 587 not in tag36h11"},
            {[](auto& m) { m.z = NAN; }, "x, y, z or covariance_m2"},
            {[](auto& m) { m.covariance_m2[4] = INFINITY; }, "covariance_m2"},
            {[](auto& m) { m.observations = 0; }, "observations: 0"},
            {[](auto& m) { m.step = -1; }, "step: negative"}});
}

TEST(DashboardSampleCheck, TruthSnapshot) {
  std::vector<tcf_msg_RobotTruth> robots(2);
  for (int i = 0; i < 2; ++i) {
    robots[i].robot_id = 3 * i;
    robots[i].type = dds::borrow(alpha);
    robots[i].radius_m = 0.5;
    robots[i].task_id = -1;
  }
  std::vector<int32_t> done = {0, 2};
  tcf_msg_TruthSnapshot truth{};
  truth.dt_s = 0.1;
  truth.min_clearance_m = -0.2;           // bodies overlapping: negative, still finite
  truth.min_obstacle_clearance_m = -0.1;  // a body in a wall: negative, still finite
  dds::borrow(truth.robots, robots);
  dds::borrow(truth.done_tasks, done);
  ASSERT_EQ(check_sample(truth).value_or(""), "");
  const Cases<tcf_msg_RobotTruth> robot_cases = {
      {[](auto& r) { r.robot_id = -2; }, "robots: negative robot id -2"},
      {[](auto& r) { r.robot_id = 3; }, "robots: robot 3 listed twice"},
      {[](auto& r) { r.type = dds::borrow(task_type); }, "robots: robot 0 has unknown type 'C'"},
      {[](auto& r) { r.pose.x = NAN; }, "robots: robot 0 has a non-finite pose"},
      {[](auto& r) { r.travelled_m = NAN; }, "distance"},
      {[](auto& r) { r.radius_m = 0.0; }, "radius_m"},
      {[](auto& r) { r.phase = static_cast<tcf_msg_AgentPhase>(4); }, "unknown phase 4"},
      {[](auto& r) { r.task_id = -3; }, "task_id -3"},
  };
  for (const auto& [mutate, text] : robot_cases) {
    std::vector<tcf_msg_RobotTruth> bad = robots;
    mutate(bad[0]);
    dds::borrow(truth.robots, bad);
    const std::string reason = check_sample(truth).value_or("");
    EXPECT_NE(reason.find(text), std::string::npos) << "'" << reason << "' lacks '" << text << "'";
  }
  dds::borrow(truth.robots, robots);
  expect_rejections<tcf_msg_TruthSnapshot>(
      truth, {{[](auto& m) { m.step = -1; }, "step -1"},
              {[](auto& m) { m.time_s = NAN; }, "time_s nan"},
              {[](auto& m) { m.dt_s = -0.1; }, "dt_s -0.1"},
              {[](auto& m) { m.min_separation_m = INFINITY; }, "min_separation_m inf"},
              {[](auto& m) { m.robots._length = kMaxSampleItems + 1; }, "robots: 100001 entries"},
              {[](auto& m) { dds::borrow(m.done_tasks, negative_ids); }, "done_tasks: negative"},
              {[](auto& m) { dds::borrow(m.lost_robots, negative_ids); }, "lost_robots: negative"},
              {[](auto& m) { dds::borrow(m.done_tasks, descending_ids); },
               "done_tasks: 2 after 4 (not strictly ascending)"},
              {[](auto& m) { dds::borrow(m.done_tasks, too_many_ids); }, "done_tasks: 100001"},
              {[](auto& m) { m.end_reason = dds::borrow(oversize); }, "end_reason: longer"}});
}

TEST(DashboardSampleCheck, ReplanAndRequestReply) {
  tcf_msg_MissionReplan replan{};
  replan.plan_id = 2;
  replan.step = 40;
  replan.runtime_s = 0.01;
  expect_rejections<tcf_msg_MissionReplan>(
      replan,
      {{[](auto& m) { m.plan_id = -2; }, "plan_id -2"},
       {[](auto& m) { m.step = -1; }, "step -1"},
       {[](auto& m) { m.runtime_s = NAN; }, "runtime_s: nan"},
       {[](auto& m) { dds::borrow(m.tasks_moved, negative_ids); }, "tasks_moved: negative"},
       {[](auto& m) { dds::borrow(m.unallocatable, too_many_ids); }, "unallocatable: 100001"},
       {[](auto& m) { m.reason = dds::borrow(oversize); }, "reason: longer"}});
  std::string id = "host-1-1";
  tcf_msg_TaskRequestReply reply{};
  reply.request_id = dds::borrow(id);
  reply.task_id = -7;  // a rejected cancel of a task that never existed: shown as is
  reply.robot_id = -1;
  reply.step = -1;
  expect_rejections<tcf_msg_TaskRequestReply>(
      reply, {{[](auto& m) { m.request_id = nullptr; }, "request_id: must have 1 to 200"},
              {[](auto& m) { m.request_id = dds::borrow(oversize); }, "request_id"},
              {[](auto& m) { m.plan_id = -1; }, "plan_id -1"},
              {[](auto& m) { m.robot_id = -2; }, "robot_id -2"},
              {[](auto& m) { m.step = -2; }, "step -2"},
              {[](auto& m) { m.reason = dds::borrow(oversize); }, "reason: longer"}});
}

}  // namespace
}  // namespace tcf::dds
