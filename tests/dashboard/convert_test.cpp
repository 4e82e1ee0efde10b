// Received IDL samples become the state model's messages field by field (no participant
// needed: the C structs are filled by hand, sequences borrowed as a writer would).
#include "dashboard/dds/convert.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "common/dds/sequence.hpp"
#include "dashboard/dds/online_samples.hpp"

namespace tcf::dash {
namespace {

TEST(ConvertDds, TaskSequenceWithGeometryAndPrerequisites) {
  std::string type = "C";
  std::vector<int32_t> prerequisites = {3, 4};
  std::vector<tcf_msg_TaskSpec> specs(1);
  specs[0].id = 9;
  specs[0].type = dds::borrow(type);
  specs[0].x = 1.5;
  specs[0].y = -2.0;
  specs[0].z = 3.0;
  specs[0].cost_m = 12.5;
  specs[0].geometry.has_side = true;
  specs[0].geometry.side_m = 2.0;
  specs[0].geometry.has_swath = true;
  specs[0].geometry.swath_m = 0.4;
  dds::borrow(specs[0].prerequisites, prerequisites);
  tcf_msg_TaskSequence sample{};
  sample.robot_id = 2;
  sample.plan_id = 7;
  sample.planned_usage_m = 33.0;
  sample.return_to_start = true;
  dds::borrow(sample.tasks, specs);

  const SequenceMsg m = from_dds(sample);
  EXPECT_EQ(m.robot_id, 2);
  EXPECT_EQ(m.plan_id, 7);
  EXPECT_DOUBLE_EQ(m.planned_usage_m, 33.0);
  EXPECT_TRUE(m.return_to_start);
  ASSERT_EQ(m.tasks.size(), 1u);
  const TaskSpecMsg& t = m.tasks[0];
  EXPECT_EQ(t.id, 9);
  EXPECT_EQ(t.type, "C");
  EXPECT_DOUBLE_EQ(t.y, -2.0);
  EXPECT_EQ(t.prerequisites, (std::vector<int>{3, 4}));
  EXPECT_EQ(t.geometry.side_m, 2.0);
  EXPECT_EQ(t.geometry.swath_m, 0.4);
  EXPECT_FALSE(t.geometry.height_m.has_value());
}

TEST(ConvertDds, TruthSnapshotRobotsPhasesAndDoneTasks) {
  std::string alpha = "alpha";
  std::string reason = "every live robot completed its sequence";
  std::vector<tcf_msg_RobotTruth> robots(1);
  robots[0].robot_id = 4;
  robots[0].type = dds::borrow(alpha);
  robots[0].pose.x = 1.0;
  robots[0].pose.yaw = 0.25;
  robots[0].radius_m = 0.3;
  robots[0].body_radius_m = 0.16;
  robots[0].lost = true;
  robots[0].task_id = 5;
  robots[0].phase = tcf_msg_PHASE_TRAVELLING;
  robots[0].usage_m = 6.5;
  robots[0].travelled_m = 6.6;
  std::vector<int32_t> done = {1, 5};
  tcf_msg_TruthSnapshot sample{};
  sample.step = 120;
  sample.time_s = 12.0;
  sample.dt_s = 0.1;
  sample.min_separation_m = 0.9;
  sample.finished = true;
  sample.end_reason = dds::borrow(reason);
  dds::borrow(sample.robots, robots);
  dds::borrow(sample.done_tasks, done);

  const TruthMsg m = from_dds(sample);
  EXPECT_EQ(m.step, 120);
  EXPECT_DOUBLE_EQ(m.dt_s, 0.1);
  EXPECT_TRUE(m.finished);
  EXPECT_EQ(m.end_reason, reason);
  EXPECT_EQ(m.done_tasks, (std::vector<int>{1, 5}));
  ASSERT_EQ(m.robots.size(), 1u);
  EXPECT_EQ(m.robots[0].type, "alpha");
  EXPECT_DOUBLE_EQ(m.robots[0].pose.yaw_rad, 0.25);
  EXPECT_TRUE(m.robots[0].lost);
  EXPECT_EQ(m.robots[0].phase, AgentPhase::kTravelling);
  EXPECT_DOUBLE_EQ(m.robots[0].travelled_m, 6.6);
}

TEST(ConvertDds, StatusEnumsMapOneToOne) {
  tcf_msg_TaskStatus status{};
  status.task_id = 3;
  status.state = tcf_msg_TASK_WAITING;
  status.start_step = -1;
  status.finish_step = -1;
  EXPECT_EQ(from_dds(status).state, TaskState::kWaiting);
  status.state = tcf_msg_TASK_DONE;
  EXPECT_EQ(from_dds(status).state, TaskState::kDone);
  tcf_msg_MissionStatus mission{};
  std::string name = "6T-2R";
  mission.scenario = dds::borrow(name);
  mission.state = tcf_msg_MISSION_ABORTED;
  const MissionStatusMsg m = from_dds(mission);
  EXPECT_EQ(m.state, MissionState::kAborted);
  EXPECT_EQ(m.scenario, "6T-2R");
  EXPECT_EQ(m.algorithm, "");  // null string field
}

TEST(ConvertDds, ReplanAndRequestReply) {
  std::string reason = "robot 0 lost; r-7: add task 100";
  std::vector<int32_t> moved = {2, 5};
  std::vector<int32_t> added = {100};
  std::vector<int32_t> none;
  std::vector<int32_t> stuck = {9};
  ReplanSample replan{};
  replan.plan_id = 3;
  replan.step = 800;
  replan.reason = dds::borrow(reason);
  dds::borrow(replan.tasks_moved, moved);
  dds::borrow(replan.tasks_added, added);
  dds::borrow(replan.tasks_cancelled, none);
  dds::borrow(replan.unallocatable, stuck);
  replan.runtime_s = 0.0125;
  const ReplanMsg r = from_dds(replan);
  EXPECT_EQ(r.plan_id, 3);
  EXPECT_EQ(r.step, 800);
  EXPECT_EQ(r.reason, reason);
  EXPECT_EQ(r.tasks_moved, (std::vector<int>{2, 5}));
  EXPECT_EQ(r.tasks_added, (std::vector<int>{100}));
  EXPECT_TRUE(r.tasks_cancelled.empty());
  EXPECT_EQ(r.unallocatable, (std::vector<int>{9}));
  EXPECT_DOUBLE_EQ(r.runtime_s, 0.0125);

  std::string id = "host-12-1";
  std::string why = "type: unknown task type 'Z'";
  RequestReplySample reply{};
  reply.request_id = dds::borrow(id);
  reply.accepted = false;
  reply.task_id = 100;
  reply.robot_id = -1;
  reply.step = -1;
  reply.reason = dds::borrow(why);
  const RequestReplyMsg m = from_dds(reply);
  EXPECT_EQ(m.request_id, id);
  EXPECT_FALSE(m.accepted);
  EXPECT_EQ(m.task_id, 100);
  EXPECT_EQ(m.plan_id, 0);
  EXPECT_EQ(m.robot_id, -1);
  EXPECT_EQ(m.reason, why);
}

}  // namespace
}  // namespace tcf::dash
