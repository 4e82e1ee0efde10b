#pragma once
// One robot's agent (thesis Table 5.2 as classes): announces itself, receives its task
// sequence, and answers every lockstep truth snapshot with a velocity command (an
// AgentHost drives one or many of them in a process):
//   PoseReporter -> RobotUsage -> StatusTaskManager (+ TaskListSubscriber)
//   -> AvoidancePlanner -> VelocityPublisher.
#include <memory>
#include <string>
#include <vector>

#include "common/dds/participant.hpp"
#include "common/scenario/scenario.hpp"
#include "idl/sim.h"
#include "robot_agent/motion/crowd_planner.hpp"
#include "robot_agent/perception/pose_noise.hpp"

namespace tcf::agent {

struct AgentConfig {
  int robot_id = 0;                                  ///< r_i, must be in the scenario
  motion::Planner planner = motion::Planner::kOrca;  ///< collision avoidance method
  /// ORCA time horizon tau, > 0. 2 s: at V_max = 0.26 m/s a robot reacts 0.5 m ahead, about
  /// the combined inflated radii; the library default of 10 s (2.6 m) makes robots in the
  /// thesis's 3 m x 3 m 11T-2R arena swerve for each other from across it.
  double time_horizon_s = 2.0;
  /// Give up when no truth arrives for this long, > 0; longer than the sim's wait for a
  /// re-plan (120 s), which may include a coordinator's restart.
  double idle_timeout_s = 300.0;
  double plan_timeout_s = 30.0;   ///< wait this long for the sequence the truth names, > 0
  double frame_timeout_s = 10.0;  ///< wait this long for a camera frame the truth announces
  /// Error of the camera pose used to localise tags (off by default: the scenario's sensing).
  perception::PoseNoise pose_noise;
  std::uint64_t pose_noise_seed = 13;  ///< seed of that error (plus the robot id)
};

/// Where an agent is after a poll().
enum class AgentStatus {
  kRunning,   ///< answered what came, waits for the next step
  kFinished,  ///< the sim's last snapshot came (exit code 0)
  kFailed     ///< lost, no plan, no truth for too long (exit code 1)
};

class AgentJournal;
struct JournalRecord;

class RobotAgent {
 public:
  /// Throws InputError when the robot id is not in the scenario.
  RobotAgent(const dds::Participant& participant, const Scenario& scenario,
             const AgentConfig& config);
  ~RobotAgent();

  int robot_id() const;
  /// Announces the robot on fleet/announce (once, before the first poll).
  void announce();
  /// The reader of this robot's r<i>/truth (for an ArrivalGate).
  dds_entity_t truth_reader() const;
  /// Answers the step that arrived, if any; fails when no truth came for idle_timeout_s.
  AgentStatus poll();
  /// Answers this robot's entry of an agent host's batch (h<host>/truth, named `topic` in
  /// the log) like a sample of its own r<i>/truth, but appends the command to `commands`
  /// instead of writing it (valid until this agent answers again).
  AgentStatus answer_batched(const tcf_msg_LocalTruth& msg, const std::string& topic,
                             std::vector<tcf_msg_VelocityCommand>* commands);

  /// Every live step answered is journaled in `journal` (owned by the host, outlives the
  /// agent) before its answer goes out: written at once for a command of its own, at the
  /// host's flush for a batch.
  void set_journal(AgentJournal* journal);
  /// A restarted agent replays its journaled steps in order (step 0, 1, ...) before it takes
  /// any snapshot: the same decisions, nothing published. Throws InputError naming the
  /// journal for a record out of order or a plan without its sequence.
  void replay(const JournalRecord& record);
  /// Ends the replay: publishes the robot's state (and path), and with `publish_command` its
  /// answer to the last step replayed on r<i>/cmd_vel (an agent host re-sends its batch).
  void finish_replay(bool publish_command);
  /// The last step answered or replayed, -1 before the first.
  long long last_step() const;
  /// The command of that step (valid until the agent answers again).
  const tcf_msg_VelocityCommand& last_command() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tcf::agent
