// tcf_inject_malformed: test tool that joins a TCF domain and publishes one malformed
// message of every kind the fleet must reject (unknown task id, unknown robot id,
// non-finite poses, commands and POI estimates, agent hosts that claim no scenario robot or
// never said hello), then stays until --linger-s has passed so that
// late-joining readers still receive them (all are latched or transient-local).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "common/core/error.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/process.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/shutdown.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/topic_names.hpp"

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tcf_inject_malformed: publishes malformed TCF messages (test tool)"};
  tcf::dds::DdsOptions dds;
  int robot = 0;
  double linger_s = 30.0;
  app.add_option("--robot", robot, "Robot whose topics get malformed samples")
      ->capture_default_str();
  app.add_option("--linger-s", linger_s, "Keep the samples available this long")
      ->capture_default_str();
  tcf::dds::add_dds_options(app, dds);
  CLI11_PARSE(app, argc, argv);

  return tcf::process::run_main("inject", [&] {
    using namespace tcf;
    dds::Participant participant(dds, "inject_malformed");

    dds::Topic<tcf_msg_TaskStatus> status_topic(participant, topics::kTaskStatus);
    dds::Writer<tcf_msg_TaskStatus> status_writer(participant, status_topic, dds::qos::latched());
    tcf_msg_TaskStatus status{};
    status.task_id = 999;  // no such task
    status.robot_id = robot;
    status.plan_id = 1;
    status.state = tcf_msg_TASK_DONE;
    status_writer.write(status);

    dds::Topic<tcf_msg_RobotAnnounce> announce_topic(participant, topics::kAnnounce);
    dds::Writer<tcf_msg_RobotAnnounce> announce_writer(participant, announce_topic,
                                                       dds::qos::latched());
    std::string type = "beta";
    tcf_msg_RobotAnnounce announce{};
    announce.robot_id = 77;  // no such robot
    announce.type = dds::borrow(type);
    announce.capacity_m = 1.0;
    announce_writer.write(announce);

    dds::Topic<tcf_msg_RobotState> state_topic(participant, topics::kState);
    dds::Writer<tcf_msg_RobotState> state_writer(participant, state_topic, dds::qos::state());

    dds::Topic<tcf_msg_TaskSequence> sequence_topic(participant, topics::task_sequence(robot));
    dds::Writer<tcf_msg_TaskSequence> sequence_writer(participant, sequence_topic,
                                                      dds::qos::latched());
    std::string task_type = "E";
    std::vector<tcf_msg_TaskSpec> specs(1);
    specs[0].id = 0;
    specs[0].type = dds::borrow(task_type);
    specs[0].x = kNaN;  // non-finite task location
    tcf_msg_TaskSequence sequence{};
    sequence.robot_id = robot;
    sequence.plan_id = 5;
    dds::borrow(sequence.tasks, specs);
    sequence_writer.write(sequence);

    dds::Topic<tcf_msg_VelocityCommand> cmd_topic(participant, topics::cmd_vel(robot));
    dds::Writer<tcf_msg_VelocityCommand> cmd_writer(participant, cmd_topic, dds::qos::lockstep());
    tcf_msg_VelocityCommand cmd{};
    cmd.robot_id = robot;
    cmd.step = 0;
    cmd.plan_id = 1;
    cmd.v_forward_mps = kNaN;  // non-finite control input
    cmd_writer.write(cmd);

    dds::Topic<tcf_msg_TruthSnapshot> truth_topic(participant, topics::kTruth);
    dds::Writer<tcf_msg_TruthSnapshot> truth_writer(participant, truth_topic, dds::qos::lockstep());
    std::vector<tcf_msg_RobotTruth> robots(1);
    robots[0].robot_id = robot;
    robots[0].type = dds::borrow(type);
    robots[0].pose.x = kNaN;  // non-finite pose
    robots[0].radius_m = 0.3;
    tcf_msg_TruthSnapshot truth{};
    truth.step = 1000000;
    truth.dt_s = 0.1;
    truth.plan_id = 1;
    dds::borrow(truth.robots, robots);
    truth_writer.write(truth);

    // The same on the robot's own r<i>/truth, which its agent reads.
    dds::Topic<tcf_msg_LocalTruth> local_topic(participant, topics::truth(robot));
    dds::Writer<tcf_msg_LocalTruth> local_writer(participant, local_topic, dds::qos::lockstep());
    tcf_msg_LocalTruth local{};
    local.robot_id = robot;
    local.step = 1000000;
    local.dt_s = 0.1;
    local.plan_id = 1;
    local.self = robots[0];
    local_writer.write(local);

    dds::Topic<tcf_msg_PoiEstimate> estimate_topic(participant, topics::kPoiEstimates);
    dds::Writer<tcf_msg_PoiEstimate> estimate_writer(participant, estimate_topic,
                                                     dds::qos::latched());
    tcf_msg_PoiEstimate estimate{};
    estimate.robot_id = robot;
    estimate.tag_id = 3;
    estimate.x = kNaN;  // non-finite POI position
    estimate.observations = 2;
    estimate_writer.write(estimate);

    dds::Topic<tcf_msg_PoiDetections> detections_topic(participant, topics::kPoiDetections);
    dds::Writer<tcf_msg_PoiDetections> detections_writer(participant, detections_topic,
                                                         dds::qos::latched());
    std::vector<tcf_msg_PoiDetection> seen = {{5, 1.0, 2.0, 0.0, 1.5}};
    tcf_msg_PoiDetections detections{};
    detections.robot_id = 77;  // no such robot
    detections.step = 10;
    dds::borrow(detections.detections, seen);
    detections_writer.write(detections);

    // The batched lockstep: a hello naming a robot the scenario lacks, commands of a host
    // that never said hello.
    dds::Topic<tcf_msg_AgentHostHello> hello_topic(participant, topics::kAgentHosts);
    dds::Writer<tcf_msg_AgentHostHello> hello_writer(participant, hello_topic, dds::qos::latched());
    std::vector<int32_t> claimed = {77};
    tcf_msg_AgentHostHello hello{};
    hello.host_id = 77;
    dds::borrow(hello.robot_ids, claimed);
    hello_writer.write(hello);
    dds::Topic<tcf_msg_HostCommands> host_cmd_topic(participant, topics::kHostCmdVel);
    dds::Writer<tcf_msg_HostCommands> host_cmd_writer(participant, host_cmd_topic,
                                                      dds::qos::lockstep());
    std::vector<tcf_msg_VelocityCommand> host_cmds = {cmd};
    host_cmds[0].v_forward_mps = 0.0;
    tcf_msg_HostCommands host_answers{};
    host_answers.host_id = 55;
    dds::borrow(host_answers.commands, host_cmds);

    // fleet/state is volatile: repeat it while lingering so the coordinator sees it. The
    // command too: the sim may take its latched copy only after it has left step 0.
    tcf_msg_RobotState state{};
    state.robot_id = robot;
    state.pose.y = kNaN;  // non-finite pose
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(linger_s);
    while (std::chrono::steady_clock::now() < deadline && !dds::stop_requested()) {
      state_writer.write(state);
      cmd_writer.write(cmd);  // also while the sim steps, whenever it joined
      host_cmd_writer.write(host_answers);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return 0;
  });
}
