#pragma once
// Seeds of the system monitor's and the dashboard's sample kinds (fuzz_dds_samples.cpp):
// one valid sample of each, checked to pass its validator.
#include <vector>

#include "common/dds/sample_check.hpp"
#include "common/dds/sequence.hpp"
#include "coordinator/mission/fleet_sample_check.hpp"
#include "tests/fuzz/dds_sample_kinds.hpp"
#include "tests/fuzz/fuzz_input.hpp"

namespace tcf::fuzz {

// Samples valid for the system monitor (6T-2R) and the dashboard alike.
inline void write_fleet_seeds(const std::filesystem::path& dir, const Scenario& scenario,
                              const tcf_msg_TaskSequence& seq, const tcf_msg_PoiEstimate& est,
                              std::vector<int32_t>& done) {
  const tcf::Robot& first = scenario.robots.front();
  tcf_msg_RobotAnnounce announce{};
  announce.robot_id = first.id;
  announce.type = const_cast<char*>(to_string(first.type));
  announce.capacity_m = 10.0;
  write_seed(dir, kAnnounce, announce, tcf_msg_RobotAnnounce_desc);
  write_seed(dir, kDashAnnounce, announce, tcf_msg_RobotAnnounce_desc);
  tcf_msg_RobotState state{};
  state.robot_id = first.id;
  state.plan_id = 1;
  state.step = 3;
  state.current_task = done.front();
  write_seed(dir, kState, state, tcf_msg_RobotState_desc);
  write_seed(dir, kDashState, state, tcf_msg_RobotState_desc);
  tcf_msg_TaskStatus status{};
  status.task_id = done.front();
  status.robot_id = first.id;
  status.plan_id = 1;
  status.state = tcf_msg_TASK_DONE;
  status.start_step = 2;
  status.finish_step = 8;
  write_seed(dir, kStatus, status, tcf_msg_TaskStatus_desc);
  write_seed(dir, kDashTaskStatus, status, tcf_msg_TaskStatus_desc);
  std::vector<tcf_msg_RobotTruth> robots(scenario.robots.size());
  for (std::size_t i = 0; i < robots.size(); ++i) {
    robots[i].robot_id = scenario.robots[i].id;
    robots[i].type = const_cast<char*>(to_string(scenario.robots[i].type));
    robots[i].radius_m = 0.3;
    robots[i].task_id = -1;
    robots[i].pose.x = 1.0 + i;
  }
  tcf_msg_TruthSnapshot snapshot{};
  snapshot.step = 8;
  snapshot.time_s = 0.8;
  snapshot.dt_s = 0.1;
  snapshot.plan_id = 1;
  snapshot.min_separation_m = 1.0;
  snapshot.min_obstacle_clearance_m = 1e9;
  snapshot.end_reason = const_cast<char*>("every live robot completed its sequence");
  dds::borrow(snapshot.robots, robots);
  dds::borrow(snapshot.done_tasks, done);
  write_seed(dir, kTruth, snapshot, tcf_msg_TruthSnapshot_desc);
  write_seed(dir, kDashTruth, snapshot, tcf_msg_TruthSnapshot_desc);
  write_seed(dir, kDashSequence, seq, tcf_msg_TaskSequence_desc);
  write_seed(dir, kDashPoi, est, tcf_msg_PoiEstimate_desc);
  tcf_msg_MissionStatus mission{};
  mission.plan_id = 1;
  mission.state = tcf_msg_MISSION_RUNNING;
  mission.scenario = const_cast<char*>("6T-2R");
  mission.algorithm = const_cast<char*>("greedy");
  mission.tasks_total = 6;
  mission.planned_makespan_s = 30.0;
  write_seed(dir, kDashMissionStatus, mission, tcf_msg_MissionStatus_desc);
  tcf_msg_MissionReplan replan{};
  replan.plan_id = 2;
  replan.step = 40;
  replan.reason = const_cast<char*>("robot 1 lost");
  dds::borrow(replan.tasks_moved, done);
  write_seed(dir, kDashReplan, replan, tcf_msg_MissionReplan_desc);
  tcf_msg_TaskRequestReply reply{};
  reply.request_id = const_cast<char*>("host-1-1");
  reply.accepted = true;
  reply.task_id = 90;
  reply.plan_id = 2;
  reply.robot_id = first.id;
  reply.step = 40;
  write_seed(dir, kDashReply, reply, tcf_msg_TaskRequestReply_desc);
  std::vector<tcf_msg_Point2> corners{{0.0, 0.0}, {1.5, 2.0}, {3.0, 2.0}};
  tcf_msg_RobotPath path{};
  path.robot_id = first.id;
  path.plan_id = 1;
  path.step = 12;
  path.task_id = done.front();
  path.revision = 1;
  path.found = true;
  dds::borrow(path.waypoints, corners);
  write_seed(dir, kDashPath, path, tcf_msg_RobotPath_desc);
  require(!dds::check_sample(path), "the fleet/path seed is valid");
  // The seeds must be accepted, or the fuzzer starts from the rejection paths only.
  using dds::check_sample;
  require(!mission::check_announce(announce, scenario) && !mission::check_state(state, scenario) &&
              !rejection(mission::check_status(status, scenario)) &&
              !mission::check_truth(snapshot, scenario),
          "the system monitor's seeds are valid");
  require(!check_sample(announce) && !check_sample(state) && !check_sample(status) &&
              !check_sample(snapshot) && !check_sample(seq) && !check_sample(est) &&
              !check_sample(mission) && !check_sample(replan) && !check_sample(reply),
          "the dashboard's seeds are valid");
}

}  // namespace tcf::fuzz
