// The pure validators of received DDS samples (the ones libFuzzer drives in
// tests/fuzz/fuzz_dds_samples.cpp): each bad field is rejected with its reason, a good
// sample is converted field by field.
#include <gtest/gtest.h>

#include <cmath>

#include "common/dds/sequence.hpp"
#include "common/scenario/scenario_io.hpp"
#include "coordinator/mission/poi_sample_check.hpp"
#include "coordinator/mission/request_check.hpp"
#include "robot_agent/agent/sequence_check.hpp"
#include "sim/command_check.hpp"
#include "sim/control_check.hpp"

namespace tcf {
namespace {

template <class T>
std::string reason(const Checked<T>& c) {
  const std::string* r = rejection(c);
  return r == nullptr ? "" : *r;
}

const Scenario& scenario_6t2r() {  // robots 0 and 1, tasks 0..5
  static const Scenario s =
      load_scenario(std::string(TCF_SOURCE_DIR) + "/configs/scenarios/6T-2R.yaml");
  return s;
}

TEST(SampleCheck, CommandRejectsEachBadFieldAndConvertsAGoodOne) {
  const std::set<int> ids = {0, 1, 2};
  const sim::CommandExpectation expected{1, 10, 3, &ids};
  std::vector<int32_t> done = {0, 2};
  tcf_msg_VelocityCommand msg{};
  msg.robot_id = 1;
  msg.step = 10;
  msg.plan_id = 3;
  msg.task_id = 1;
  msg.v_forward_mps = 0.25;
  msg.phase = tcf_msg_PHASE_ACTIVE;
  dds::borrow(msg.done_tasks, done);
  const auto good = sim::check_command(msg, expected);
  ASSERT_EQ(reason(good), "");
  EXPECT_EQ(std::get<sim::Command>(good).done_tasks, std::vector<int>({0, 2}));
  EXPECT_DOUBLE_EQ(std::get<sim::Command>(good).input.forward_mps, 0.25);
  tcf_msg_VelocityCommand bad = msg;
  bad.usage_m = NAN;
  EXPECT_EQ(reason(sim::check_command(bad, expected)), "non-finite control input or usage");
  EXPECT_FALSE(sim::is_stale(bad, {1, 11, 3, &ids}));  // reported, not dropped
  bad = msg;
  bad.step = 11;
  EXPECT_EQ(reason(sim::check_command(bad, expected)), "stamped step 11 while the sim is at 10");
  std::vector<int32_t> failed = {98};
  bad = msg;
  dds::borrow(bad.failed_tasks, failed);
  EXPECT_EQ(reason(sim::check_command(bad, expected)), "unknown failed task id 98");
  done[1] = 99;
  EXPECT_EQ(reason(sim::check_command(msg, expected)), "unknown done task id 99");
}

TEST(SampleCheck, ControlRejectsBadIds) {
  std::vector<int32_t> lost = {1};
  tcf_msg_SimControl msg{};
  msg.plan_id = 2;
  msg.release_step = 40;
  dds::borrow(msg.lost_robots, lost);
  const auto good = sim::check_control(msg);
  ASSERT_EQ(reason(good), "");
  EXPECT_EQ(std::get<sim::ControlState>(good).lost_robots, std::vector<int>({1}));
  EXPECT_EQ(std::get<sim::ControlState>(good).release_step, 40);
  lost[0] = -3;
  EXPECT_EQ(reason(sim::check_control(msg)), "negative robot id");
  msg.plan_id = 0;
  EXPECT_EQ(reason(sim::check_control(msg)), "plan id must be > 0");
}

TEST(SampleCheck, SequenceRejectsOtherRobotDuplicatesAndNaN) {
  std::vector<tcf_msg_TaskSpec> specs(2);
  for (int i = 0; i < 2; ++i) {
    specs[i].id = 4 + i;
    specs[i].type = const_cast<char*>("F");
    specs[i].x = 1.5 * i;
  }
  tcf_msg_TaskSequence msg{};
  msg.robot_id = 0;
  msg.plan_id = 1;
  dds::borrow(msg.tasks, specs);
  const auto good = agent::check_sequence(msg, 0);
  ASSERT_EQ(reason(good), "");
  ASSERT_EQ(std::get<agent::TaskSequence>(good).tasks.size(), 2u);
  EXPECT_DOUBLE_EQ(std::get<agent::TaskSequence>(good).tasks[1].location.x(), 1.5);
  EXPECT_EQ(reason(agent::check_sequence(msg, 1)), "addressed to robot 0");
  specs[1].y = INFINITY;
  EXPECT_EQ(reason(agent::check_sequence(msg, 0)), "task 5: non-finite number");
  specs[1].id = 4;
  EXPECT_EQ(reason(agent::check_sequence(msg, 0)), "task 4 appears twice");
}

TEST(SampleCheck, RequestNeedsAnIdOf1To200CharactersAndAKnownKind) {
  tcf_msg_TaskRequest msg{};
  std::string id = "host-1-1";
  msg.request_id = dds::borrow(id);
  msg.kind = tcf_msg_REQUEST_CANCEL;
  msg.task_id = 3;
  const auto good = mission::check_request(msg);
  ASSERT_EQ(reason(good), "");
  EXPECT_TRUE(std::get<mission::TaskRequestIn>(good).cancel);
  EXPECT_EQ(std::get<mission::TaskRequestIn>(good).task_id, 3);
  msg.kind = static_cast<tcf_msg_TaskRequestKind>(7);
  EXPECT_EQ(reason(mission::check_request(msg)), "kind: unknown request kind");
  EXPECT_TRUE(mission::has_usable_request_id(msg));  // answered in a reply
  id = std::string(201, 'x');
  msg.request_id = dds::borrow(id);
  EXPECT_FALSE(mission::has_usable_request_id(msg));
  msg.request_id = nullptr;
  EXPECT_EQ(reason(mission::check_request(msg)), "request_id must have 1 to 200 characters");
}

TEST(SampleCheck, PoiSamplesNeedAKnownRobotFiniteNumbersAndATag36h11Id) {
  tcf_msg_PoiEstimate est{};
  est.robot_id = 1;
  est.tag_id = 586;
  est.x = 2.0;
  est.observations = 3;
  const auto good = mission::check_poi_estimate(est, scenario_6t2r());
  ASSERT_EQ(reason(good), "");
  EXPECT_DOUBLE_EQ(std::get<perception::PoiEstimate>(good).position_m.x(), 2.0);
  est.tag_id = 2147483647;  // first_task_id + tag_id would overflow
  EXPECT_EQ(reason(mission::check_poi_estimate(est, scenario_6t2r())),
            "robot 1: tag 2147483647 not in tag36h11 (0..586)");
  est.robot_id = 7;
  EXPECT_EQ(reason(mission::check_poi_estimate(est, scenario_6t2r())), "unknown robot id 7");

  std::vector<tcf_msg_PoiDetection> found{{3, 1.0, 2.0, 0.0, 5.0}, {4, 0.0, 0.0, 0.0, 1.0}};
  tcf_msg_PoiDetections det{};
  det.robot_id = 0;
  det.step = 12;
  dds::borrow(det.detections, found);
  const auto detections = mission::check_poi_detections(det, scenario_6t2r());
  ASSERT_EQ(reason(detections), "");
  ASSERT_EQ(std::get<0>(detections).size(), 2u);
  EXPECT_EQ(std::get<0>(detections)[1].step, 12);
  found[1].range_m = NAN;
  EXPECT_EQ(reason(mission::check_poi_detections(det, scenario_6t2r())),
            "robot 0 step 12: non-finite position");
}

}  // namespace
}  // namespace tcf
