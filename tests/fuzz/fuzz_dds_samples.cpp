// Every DDS sample a process accepts, as its validator sees it (see cdr_sample.hpp): the
// first byte picks the type (low bits) and the byte order (bit 7), the rest is its CDR
// payload. Each validator either rejects the sample with a reason or returns a value
// with the properties its callers rely on (finite numbers, known ids, tag ids in range);
// the system monitor's and the dashboard's are in fleet_sample_props.hpp and
// dashboard_sample_props.hpp.
// TCF_FUZZ_WRITE_SEEDS=DIR writes one valid sample of each type to DIR and exits.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "common/dds/sequence.hpp"
#include "common/scenario/scenario_io.hpp"
#include "coordinator/mission/poi_sample_check.hpp"
#include "coordinator/mission/request_check.hpp"
#include "robot_agent/agent/frame_check.hpp"
#include "robot_agent/agent/local_truth_check.hpp"
#include "robot_agent/agent/sequence_check.hpp"
#include "sim/command_check.hpp"
#include "sim/control_check.hpp"
#include "tests/fuzz/cdr_sample.hpp"
#include "tests/fuzz/dashboard_sample_props.hpp"
#include "tests/fuzz/dds_sample_kinds.hpp"
#include "tests/fuzz/fleet_sample_props.hpp"
#include "tests/fuzz/fleet_sample_seeds.hpp"
#include "tests/fuzz/fuzz_input.hpp"
#include "tests/fuzz/host_sample_props.hpp"

namespace {
using namespace tcf::fuzz;  // Kind, write_seed, require, the property checks

const tcf::Scenario& scenario() {
  static const tcf::Scenario s =
      tcf::load_scenario(std::filesystem::path(TCF_SOURCE_DIR) / "configs/scenarios/6T-2R.yaml");
  return s;
}
const std::set<int>& task_ids() {
  static const std::set<int> ids = [] {
    std::set<int> out;
    for (const tcf::Task& t : scenario().tasks) out.insert(t.id);
    return out;
  }();
  return ids;
}
int robot() { return scenario().robots.front().id; }
const std::vector<int>& scenario_ids() {  // sorted
  static const std::vector<int> ids = [] {
    std::vector<int> out;
    for (const tcf::Robot& r : scenario().robots) out.push_back(r.id);
    std::sort(out.begin(), out.end());
    return out;
  }();
  return ids;
}

void command(const tcf_msg_VelocityCommand& msg) {
  const tcf::sim::CommandExpectation expected{robot(), 10, 1, &task_ids()};
  if (tcf::sim::is_stale(msg, expected)) return;
  const auto checked = tcf::sim::check_command(msg, expected);
  if (tcf::rejection(checked)) return;
  const tcf::sim::Command& c = std::get<tcf::sim::Command>(checked);
  require(all_finite({c.input.forward_mps, c.input.lateral_mps, c.input.vertical_mps,
                      c.input.yaw_rate_radps, c.usage_m}),
          "accepted command is finite");
  require(c.task_id == -1 || task_ids().contains(c.task_id), "accepted command's task known");
  for (const int id : c.done_tasks) require(task_ids().contains(id), "done task known");
}

void control(const tcf_msg_SimControl& msg) {
  const auto checked = tcf::sim::check_control(msg);
  if (tcf::rejection(checked)) return;
  const tcf::sim::ControlState& s = std::get<tcf::sim::ControlState>(checked);
  require(s.plan_id > 0 && s.release_step >= -1, "accepted control has a plan and a step");
  for (const int id : s.lost_robots) require(id >= 0, "lost robot id >= 0");
  for (const int id : s.added_tasks) require(id >= 0, "added task id >= 0");
}

void sequence(const tcf_msg_TaskSequence& msg) {
  const auto checked = tcf::agent::check_sequence(msg, robot());
  if (tcf::rejection(checked)) return;
  const tcf::agent::TaskSequence& s = std::get<tcf::agent::TaskSequence>(checked);
  require(s.plan_id > 0 && std::isfinite(s.planned_usage_m), "accepted sequence has a plan");
  std::set<int> ids;
  for (const tcf::Task& t : s.tasks) {
    require(ids.insert(t.id).second, "accepted sequence has unique task ids");
    require(t.location.allFinite() && std::isfinite(t.cost), "accepted task is finite");
  }
}

void request(const tcf_msg_TaskRequest& msg) {
  const auto checked = tcf::mission::check_request(msg);
  if (tcf::rejection(checked)) return;
  const tcf::mission::TaskRequestIn& in = std::get<tcf::mission::TaskRequestIn>(checked);
  require(!in.request_id.empty() && in.request_id.size() <= 200, "request id of 1..200 chars");
  if (in.cancel) return;
  try {  // what OnlineMission::check_and_queue does next with an add
    const tcf::Task task = tcf::parse_task_text(in.task_yaml, scenario());
    require(task.location.allFinite(), "requested task is finite");
  } catch (const tcf::InputError&) {
  }
}

void estimate(const tcf_msg_PoiEstimate& msg) {
  const auto checked = tcf::mission::check_poi_estimate(msg, scenario());
  if (tcf::rejection(checked)) return;
  const auto& e = std::get<tcf::perception::PoiEstimate>(checked);
  require(e.position_m.allFinite() && e.covariance_m2.allFinite(), "accepted estimate finite");
  require(e.observations >= 1, "accepted estimate has observations");
  require(e.tag_id >= -1 && e.tag_id <= tcf::mission::kMaxTagId, "accepted tag id in range");
}

void detections(const tcf_msg_PoiDetections& msg) {
  const auto checked = tcf::mission::check_poi_detections(msg, scenario());
  if (tcf::rejection(checked)) return;
  for (const auto& o : std::get<std::vector<tcf::perception::RawObservation>>(checked)) {
    require(o.position_m.allFinite() && std::isfinite(o.range_m), "accepted detection finite");
    require(o.tag_id >= -1 && o.tag_id <= tcf::mission::kMaxTagId, "detection tag in range");
  }
}

bool finite_robot(const tcf_msg_RobotTruth& r) {
  return all_finite({r.pose.x, r.pose.y, r.pose.z, r.pose.yaw, r.velocity.vx, r.velocity.vy,
                     r.velocity.vz, r.velocity.yaw_rate}) &&
         r.radius_m > 0.0 && r.body_radius_m >= 0.0;
}

void local_truth(const tcf_msg_LocalTruth& msg) {
  if (tcf::agent::check_local_truth(msg, robot())) return;
  require(msg.step >= 0 && msg.dt_s > 0.0 && all_finite({msg.dt_s, msg.time_s}),
          "accepted truth has a step and a finite time");
  require(msg.self.robot_id == robot() && finite_robot(msg.self), "accepted truth is ours");
  long long previous = -1;
  for (const tcf_msg_RobotTruth& n : tcf::dds::view(msg.neighbours)) {
    require(finite_robot(n) && n.robot_id != robot(), "accepted neighbour finite, not us");
    require(n.robot_id > previous, "accepted neighbours ascend");
    previous = n.robot_id;
  }
}

template <class T>
void run(const dds_topic_descriptor_t& desc, const std::uint8_t* data, std::size_t size, bool bswap,
         void (*check)(const T&)) {
  tcf::fuzz::CdrSample<T> sample(desc);
  if (sample.decode(data, size, bswap)) check(sample.value());
}

void write_seeds(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::vector<int32_t> done(task_ids().begin(), task_ids().end());
  tcf_msg_VelocityCommand cmd{};
  cmd.robot_id = robot();
  cmd.step = 10;
  cmd.plan_id = 1;
  cmd.v_forward_mps = 0.5;
  cmd.task_id = done.front();
  cmd.phase = tcf_msg_PHASE_ACTIVE;
  tcf::dds::borrow(cmd.done_tasks, done);
  write_seed(dir, kCommand, cmd, tcf_msg_VelocityCommand_desc);
  tcf_msg_SimControl control{};
  control.plan_id = 2;
  control.release_step = 5;
  tcf::dds::borrow(control.added_tasks, done);
  write_seed(dir, kControl, control, tcf_msg_SimControl_desc);
  std::vector<tcf_msg_TaskSpec> specs(2);
  std::vector<int32_t> prerequisites{done.front()};
  for (std::size_t i = 0; i < specs.size(); ++i) {
    specs[i].id = done[i];
    specs[i].type = const_cast<char*>("A1");
    specs[i].x = 1.0 + i;
    tcf::dds::borrow(specs[i].prerequisites, prerequisites);
  }
  tcf_msg_TaskSequence seq{};
  seq.robot_id = robot();
  seq.plan_id = 1;
  tcf::dds::borrow(seq.tasks, specs);
  write_seed(dir, kSequence, seq, tcf_msg_TaskSequence_desc);
  tcf_msg_TaskRequest req{};
  req.request_id = const_cast<char*>("host-1-1");
  req.kind = tcf_msg_REQUEST_ADD;
  req.task_yaml = const_cast<char*>("{id: 90, type: A1, location: [1.0, 2.0], cost: 0.5}");
  write_seed(dir, kRequest, req, tcf_msg_TaskRequest_desc);
  tcf_msg_PoiEstimate est{};
  est.robot_id = robot();
  est.tag_id = 3;
  est.observations = 4;
  est.covariance_m2[0] = est.covariance_m2[4] = est.covariance_m2[8] = 0.01;
  write_seed(dir, kEstimate, est, tcf_msg_PoiEstimate_desc);
  std::vector<tcf_msg_PoiDetection> found{{3, 1.0, 2.0, 0.0, 5.0}, {7, -1.0, 0.5, 0.0, 4.0}};
  tcf_msg_PoiDetections det{};
  det.robot_id = robot();
  det.step = 9;
  tcf::dds::borrow(det.detections, found);
  write_seed(dir, kDetections, det, tcf_msg_PoiDetections_desc);
  std::vector<tcf_msg_RobotTruth> near(2);
  tcf_msg_LocalTruth truth{};
  truth.robot_id = truth.self.robot_id = robot();
  truth.self.radius_m = 0.3;
  truth.step = 7;
  truth.dt_s = 0.1;
  truth.time_s = 0.7;
  truth.plan_id = 1;
  for (std::size_t i = 0; i < near.size(); ++i) {
    near[i].robot_id = robot() + 1 + static_cast<int>(i);
    near[i].radius_m = 0.3;
    near[i].pose.x = 2.0 + i;
  }
  tcf::dds::borrow(truth.neighbours, near);
  tcf::dds::borrow(truth.newly_done_tasks, done);
  write_seed(dir, kLocalTruth, truth, tcf_msg_LocalTruth_desc);
  write_fleet_seeds(dir, scenario(), seq, est, done);
  std::vector<std::uint8_t> pixels(12, 128);
  tcf_msg_CameraFrame frame{};
  frame.robot_id = robot();
  frame.step = 3;
  frame.width = 4;
  frame.height = 3;
  frame.encoding = const_cast<char*>("mono8");
  frame.camera_pose.z = 2.0;
  tcf::dds::borrow(frame.pixels, pixels);
  write_seed(dir, kCameraFrame, frame, tcf_msg_CameraFrame_desc);
  write_host_seeds(dir, std::vector<int32_t>(scenario_ids().begin(), scenario_ids().end()));
}

// A 4 x 3 camera: an accepted frame has exactly its pixels, mono8 and a finite pose.
void camera_frame(const tcf_msg_CameraFrame& f) {
  if (tcf::agent::check_camera_frame(f, {robot(), 4, 3})) return;
  require(f.pixels._length == 12 && f.pixels._buffer != nullptr, "accepted frame has 4 x 3 pixels");
  const tcf_msg_Pose& p = f.camera_pose;
  for (const double v : {p.x, p.y, p.z, p.roll, p.pitch, p.yaw}) {
    require(std::isfinite(v), "accepted frame has a finite pose");
  }
}

// The system monitor's and the dashboard's samples.
void fleet(int kind, const std::uint8_t* data, std::size_t size, bool bswap) {
  switch (kind) {
    case kAnnounce:
      run(
          tcf_msg_RobotAnnounce_desc, data, size, bswap,
          +[](const tcf_msg_RobotAnnounce& m) { fleet_announce(m, scenario()); });
      break;
    case kState:
      run(
          tcf_msg_RobotState_desc, data, size, bswap,
          +[](const tcf_msg_RobotState& m) { fleet_state(m, scenario()); });
      break;
    case kStatus:
      run(
          tcf_msg_TaskStatus_desc, data, size, bswap,
          +[](const tcf_msg_TaskStatus& m) { fleet_status(m, scenario()); });
      break;
    case kTruth:
      run(
          tcf_msg_TruthSnapshot_desc, data, size, bswap,
          +[](const tcf_msg_TruthSnapshot& m) { fleet_truth(m, scenario()); });
      break;
    case kDashAnnounce:
      run(tcf_msg_RobotAnnounce_desc, data, size, bswap, dash_announce);
      break;
    case kDashState:
      run(tcf_msg_RobotState_desc, data, size, bswap, dash_state);
      break;
    case kDashSequence:
      run(tcf_msg_TaskSequence_desc, data, size, bswap, dash_sequence);
      break;
    case kDashTaskStatus:
      run(tcf_msg_TaskStatus_desc, data, size, bswap, dash_task_status);
      break;
    case kDashMissionStatus:
      run(tcf_msg_MissionStatus_desc, data, size, bswap, dash_mission_status);
      break;
    case kDashPoi:
      run(tcf_msg_PoiEstimate_desc, data, size, bswap, dash_poi);
      break;
    case kDashTruth:
      run(tcf_msg_TruthSnapshot_desc, data, size, bswap, dash_truth);
      break;
    case kHostHello:
      run(
          tcf_msg_AgentHostHello_desc, data, size, bswap,
          +[](const tcf_msg_AgentHostHello& m) { host_hello(m, scenario_ids()); });
      break;
    case kHostTruth:
      run(
          tcf_msg_HostTruth_desc, data, size, bswap, +[](const tcf_msg_HostTruth& m) {
            host_truth(m, scenario_ids().front(), scenario_ids());
          });
      break;
    case kHostCommands:
      run(
          tcf_msg_HostCommands_desc, data, size, bswap,
          +[](const tcf_msg_HostCommands& m) { host_commands(m, scenario_ids()); });
      break;
    case kDashReplan:
      run(tcf_msg_MissionReplan_desc, data, size, bswap, dash_replan);
      break;
    case kDashPath:
      run(tcf_msg_RobotPath_desc, data, size, bswap, dash_path);
      break;
    default:
      run(tcf_msg_TaskRequestReply_desc, data, size, bswap, dash_reply);
      break;
  }
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* dir = std::getenv("TCF_FUZZ_WRITE_SEEDS")) {
    write_seeds(dir);
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int kind = (data[0] & 0x7f) % kKinds;
  const bool bswap = (data[0] & 0x80) != 0;
  ++data;
  --size;
  switch (kind) {
    case kCommand:
      run(tcf_msg_VelocityCommand_desc, data, size, bswap, command);
      break;
    case kControl:
      run(tcf_msg_SimControl_desc, data, size, bswap, control);
      break;
    case kSequence:
      run(tcf_msg_TaskSequence_desc, data, size, bswap, sequence);
      break;
    case kRequest:
      run(tcf_msg_TaskRequest_desc, data, size, bswap, request);
      break;
    case kEstimate:
      run(tcf_msg_PoiEstimate_desc, data, size, bswap, estimate);
      break;
    case kDetections:
      run(tcf_msg_PoiDetections_desc, data, size, bswap, detections);
      break;
    case kLocalTruth:
      run(tcf_msg_LocalTruth_desc, data, size, bswap, local_truth);
      break;
    case kCameraFrame:
      run(tcf_msg_CameraFrame_desc, data, size, bswap, camera_frame);
      break;
    default:
      fleet(kind, data, size, bswap);
      break;
  }
  return 0;
}
