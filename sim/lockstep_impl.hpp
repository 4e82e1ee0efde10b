#pragma once
// Internal to the sim's lockstep (sim/lockstep.hpp): its state and steps, in three files:
// lockstep.cpp (the step loop: gather the answers, apply them), lockstep_control.cpp (the
// mission, sim/control, holds, agent hosts) and lockstep_resume.cpp (checkpoint state).
#include <chrono>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/dds/arrival_gate.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/waitset.hpp"
#include "sim/agent_hosts.hpp"
#include "sim/command_inbox.hpp"
#include "sim/control_inbox.hpp"
#include "sim/lockstep.hpp"
#include "sim/lockstep_state.hpp"
#include "sim/truth_publisher.hpp"

namespace tcf::sim {

using Clock = std::chrono::steady_clock;
// WaitSet args of the readers other than the commands (those carry their robot's index).
constexpr dds_attach_t kMissionArg = -1;
constexpr dds_attach_t kControlArg = -2;
constexpr dds_attach_t kCommandsArg = -3;
// How long the sim waits at its end for every reader to acknowledge the final snapshot: its
// history dies with the sim's writers, so an agent or coordinator that has not taken it by
// then never learns that the mission ended. On loopback acknowledgements take milliseconds;
// 3 s covers a loaded machine and still bounds the exit when a reader is gone for good.
constexpr double kFinalAckTimeoutS = 3.0;

struct Lockstep::Impl {
  Impl(const dds::Participant& participant, const Scenario& scenario, World& world,
       TrajectoryLog& log, const LockstepParams& params, StepHook hook,
       Checkpointing checkpointing);

  // The mission, sim/control, holds and agent hosts (lockstep_control.cpp).
  std::optional<std::string> poll_mission();
  void mark_lost(int robot_id, const char* why);
  void poll_control();
  void wait_for_gate() const;
  void wait_for_start();
  bool new_estimates() const;
  bool hold_due(long long k);
  SnapshotContent snapshot(SnapshotKind kind) const;
  std::optional<std::string> hold(long long k);
  void poll_hosts();

  // Checkpoint state (lockstep_resume.cpp).
  const LockstepState& capture(bool finished, const std::string& end_reason);
  void restore(const LockstepState& s);
  void wait_for_hosts(const std::vector<int>& ids);

  // The step loop (lockstep.cpp). Robots still to answer step k, and the samples that can
  // answer them: one per robot on its own topic, one per agent host with a robot to answer.
  struct Pending {
    std::size_t robots = 0;
    std::size_t sources = 0;
  };
  Pending count_pending();
  void collect_arrived(long long k);
  std::optional<std::string> gather(long long k, double timeout_s);
  void apply_answers();
  const std::vector<AgentReport>& log_reports(std::vector<std::vector<int>>* done_ids = nullptr);
  std::optional<std::string> finished_reason(long long k) const;
  LockstepResult run();

  World& world;
  TrajectoryLog& log;
  LockstepParams params;
  StepHook hook;
  Checkpointing checkpointing;
  const dds::Participant& participant;
  CommandInbox inbox;
  AgentHosts hosts;  // agent processes hosting several robots
  ControlInbox control;
  TruthPublisher truth;
  dds::Topic<tcf_msg_MissionStatus> mission_topic;
  dds::Reader<tcf_msg_MissionStatus> mission_reader;
  dds::WaitSet waitset;
  dds::ArrivalGate commands_arrived;  // after inbox: stops its listeners before the readers go
  // Everything a checkpoint keeps (its finished and end_reason only in `saved`), one member
  // so that capture() and restore() cannot miss a field.
  LockstepState state;
  std::optional<std::string> ended_before_start;  // the mission ended as it started
  LockstepState saved;                            // the last checkpoint's state, reused
  std::vector<int> arrived;                       // robot indices of the last drain, reused
  int host_commands_index = 0;                    // arrival index of sim/host_cmd_vel
  std::vector<char> lost_flags;                   // per body, for poll_hosts
  std::vector<char> host_waiting;                 // per host: a robot of it still to answer
  std::vector<motion::ControlInput> inputs;       // per step, reused
  std::vector<AgentReport> rows;                  // the log's rows of a step, reused
  std::vector<std::vector<int>> done_now;         // per step, reused
};

}  // namespace tcf::sim
